// cascade: the program. Everything is in the library (cases/command_line.cpp) so that the tests
// drive the same code path.
#include "cases/command_line.hpp"

int main(int argc, char** argv) { return cascade::run_command_line(argc, argv); }
