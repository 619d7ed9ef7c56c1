#pragma once

#include <string>
#include <vector>

namespace cascade {

// The runner of `cascade verify`: the verification suite (verify/verify.hpp) sits above the
// cases and uses them, so the program (cases/main.cpp) hands it in. Returns the exit status.
using VerifyRunner = int (*)(const std::string& only, const std::string& report, bool fast);

// Parse and run one command line; returns the exit status (0, 2 bad input, 3 run failure).
// Without a `verify` runner, `cascade verify` is refused as bad input.
int run_command_line(int argc, const char* const* argv, VerifyRunner verify = nullptr);

struct RunOutcome;
struct CaseRequest;
// A case run in this process from typed options (cases/case_options.hpp, case_request in
// cases/case.hpp), quiet: the same validation and run as the command line's, with the run's
// summary and ledger rows handed back in `outcome` (its files are written too, in
// request.common.out). Returns the exit status, as run_command_line.
int run_case_in_process(const CaseRequest& request, RunOutcome& outcome);

// The command-line words after `cascade run` that give `request` (the case, then every option
// that differs from its default; without --out, --overwrite and --stop-after-steps, as a
// checkpoint keeps them).
std::vector<std::string> request_arguments(const CaseRequest& request);

// `cascade run <arguments>` in this process, quiet: the command line itself (parsing, --config,
// --resume), with the outcome handed back as run_case_in_process does.
int run_command_in_process(const std::vector<std::string>& arguments, RunOutcome& outcome);

}  // namespace cascade
