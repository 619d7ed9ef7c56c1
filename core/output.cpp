#include "core/output.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace cascade {

EnergyCsv::EnergyCsv(const std::string& path) : out_(path), path_(path) {
    if (!out_) throw std::runtime_error("cannot write " + path);
    out_.precision(17);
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
