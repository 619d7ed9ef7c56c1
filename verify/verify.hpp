// `cascade verify`: checks of Cascade against references its own code did not produce.
#pragma once

#include <string>

namespace cascade::verify {

// Runs the checks whose names match `only` (ECMAScript regex, empty: all), prints the table,
// writes `report` (JSON) if given; returns 0 only if every selected check passed. With `fast`
// only the fast subset runs (the groups marked fast in checks.cpp, seconds in all); without it
// the full set (minutes). A check group whose name the regex names (as a substring) or matches
// is run alone; a regex that names no group runs them all and filters the results.
int run_verification(const std::string& only, const std::string& report, bool fast = false);

}  // namespace cascade::verify
