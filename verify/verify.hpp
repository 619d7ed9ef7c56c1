// `cascade verify`: checks of Cascade against references its own code did not produce.
#pragma once

#include <string>

namespace cascade::verify {

// Runs the checks whose names match `only` (ECMAScript regex, empty: all), prints the table,
// writes `report` (JSON) if given; returns 0 only if every selected check passed.
int run_verification(const std::string& only, const std::string& report);

}  // namespace cascade::verify
