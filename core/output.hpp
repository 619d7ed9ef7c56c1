// Output stage: energy.csv (one row per output interval, flushed so that a crash keeps every
// completed row) and summary.json (written whole to a temporary file, then renamed).
#pragma once

#include <cstdint>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/ledger.hpp"

namespace cascade {

class EnergyCsv {
public:
    explicit EnergyCsv(const std::string& path);
    // Resume: keep the first `keep_bytes` bytes (the rows written up to a checkpoint, header
    // included) and append after them.
    EnergyCsv(const std::string& path, std::uintmax_t keep_bytes);
    // Bytes written so far (every row is flushed as it is written).
    std::uintmax_t bytes() const { return bytes_; }
    // Header from the first snapshot's channel names.
    void write(double time, std::uint64_t step, const LedgerSnapshot& s);

private:
    std::ofstream out_;
    bool header_written_ = false;
    std::string path_;
    std::uintmax_t bytes_ = 0;
};

// nlohmann::json has no long double: values are written as the nearest double.
inline double to_json_number(Energy x) { return static_cast<double>(x); }

void write_json_atomically(const std::string& path, const nlohmann::json& value);

}  // namespace cascade
