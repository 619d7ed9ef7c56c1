#include "verify/harness.hpp"

#include <fstream>
#include <stdexcept>

#include <unistd.h>

#include "cases/command_line.hpp"

namespace cascade::verify {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
    // The process id keeps concurrent runs (parallel CTest, two users) out of each other's way.
    fs::path p = fs::temp_directory_path() / ("cascade_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(p);
    return p;
}

int run_case_command(std::vector<std::string> args) {
    args.insert(args.begin(), "cascade");
    args.push_back("--quiet");
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    return run_command_line(static_cast<int>(argv.size()), argv.data());
}

nlohmann::json read_summary(const fs::path& out) {
    std::ifstream in(out / "summary.json");
    if (!in) throw std::runtime_error("no summary.json in " + out.string());
    return nlohmann::json::parse(in);
}

nlohmann::json run_summary(const std::string& name, std::vector<std::string> args) {
    const fs::path out = scratch("verify_" + name);
    args.insert(args.begin(), "run");
    args.insert(args.end(), {"--out", out.string()});
    const int status = run_case_command(args);
    if (status != 0) throw std::runtime_error("case run exited with status " + std::to_string(status));
    nlohmann::json s = read_summary(out);
    fs::remove_all(out);
    ClosureRecord& record = closure_record();
    ++record.runs;
    const double residual = s["audit"]["max_residual_rel"];
    if (residual > record.worst) {
        record.worst = residual;
        record.worst_run = name + ": cascade " + [&] {
            std::string joined;
            for (std::size_t k = 0; k + 2 < args.size(); ++k) joined += (k ? " " : "") + args[k];
            return joined;
        }();
    }
    return s;
}

ClosureRecord& closure_record() {
    static ClosureRecord record;
    return record;
}

}  // namespace cascade::verify
