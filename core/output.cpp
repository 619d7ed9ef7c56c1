#include "core/output.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace cascade {

AppendableCsv::AppendableCsv(const std::string& path, const std::string& header) : out_(path), path_(path) {
    if (!out_) throw std::runtime_error("cannot write " + path);
    if (!header.empty()) line(header);
}

AppendableCsv::AppendableCsv(const std::string& path, std::uintmax_t keep_bytes) : path_(path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec || size < keep_bytes)
        throw std::runtime_error(path + " is shorter than at the checkpoint: it was changed since");
    std::filesystem::resize_file(path, keep_bytes);
    out_.open(path, std::ios::app);
    if (!out_) throw std::runtime_error("cannot append to " + path);
    bytes_ = keep_bytes;
}

void AppendableCsv::line(const std::string& text) {
    out_ << text << '\n';
    out_.flush();
    if (!out_) throw std::runtime_error("write failed: " + path_);
    bytes_ = static_cast<std::uintmax_t>(out_.tellp());
}

std::string csv_number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", x);
    return text;
}

void EnergyCsv::write(double time, std::uint64_t step, const LedgerSnapshot& s) {
    if (file_.empty()) {
        std::string header = "time,step";
        for (const auto& [name, value] : s.channels) header += ',' + name;
        file_.line(header + ",residual_J,residual_rel");
    }
    std::string row = csv_number(time) + ',' + std::to_string(step);
    for (const auto& [name, value] : s.channels) row += ',' + csv_number(static_cast<double>(value));
    row += ',' + csv_number(static_cast<double>(s.residual)) + ',' + csv_number(static_cast<double>(s.residual_rel));
    file_.line(row);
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
