#pragma once

namespace cascade {

// Parse and run one command line; returns the exit status (0, 2 bad input, 3 run failure).
int run_command_line(int argc, const char* const* argv);

}  // namespace cascade
