#include "core/output.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace cascade {

EnergyCsv::EnergyCsv(const std::string& path) : out_(path), path_(path) {
    if (!out_) throw std::runtime_error("cannot write " + path);
    out_.precision(17);
}

EnergyCsv::EnergyCsv(const std::string& path, std::uintmax_t keep_bytes) : path_(path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec || size < keep_bytes)
        throw std::runtime_error(path + " is shorter than at the checkpoint: it was changed since");
    std::filesystem::resize_file(path, keep_bytes);
    out_.open(path, std::ios::app);
    if (!out_) throw std::runtime_error("cannot append to " + path);
    out_.precision(17);
    header_written_ = keep_bytes > 0;
    bytes_ = keep_bytes;
}

void EnergyCsv::write(double time, std::uint64_t step, const LedgerSnapshot& s) {
    if (!header_written_) {
        out_ << "time,step";
        for (const auto& [name, value] : s.channels) out_ << ',' << name;
        out_ << ",residual_J,residual_rel\n";
        header_written_ = true;
    }
    out_ << time << ',' << step;
    for (const auto& [name, value] : s.channels) out_ << ',' << static_cast<double>(value);
    out_ << ',' << static_cast<double>(s.residual) << ',' << static_cast<double>(s.residual_rel) << '\n';
    out_.flush();
    if (!out_) throw std::runtime_error("write failed: " + path_);
    bytes_ = static_cast<std::uintmax_t>(out_.tellp());
}

void write_json_atomically(const std::string& path, const nlohmann::json& value) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        if (!out) throw std::runtime_error("cannot write " + tmp);
        out << value.dump(2) << '\n';
        if (!out) throw std::runtime_error("write failed: " + tmp);
    }
    std::filesystem::rename(tmp, path);
}

}  // namespace cascade
