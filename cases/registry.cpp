// The one table of cases: adding a case edits this file and the case's own.
#include "cases/case.hpp"

namespace cascade {

std::unique_ptr<Case> make_impact_case();
std::unique_ptr<Case> make_rolling_case();
std::unique_ptr<Case> make_settling_case();
std::unique_ptr<Case> make_cooling_case();
std::unique_ptr<Case> make_stack_case();
std::unique_ptr<Case> make_fluidization_case();

std::vector<std::unique_ptr<Case>> make_cases() {
    std::vector<std::unique_ptr<Case>> cases;
    cases.push_back(make_impact_case());
    cases.push_back(make_rolling_case());
    cases.push_back(make_settling_case());
    cases.push_back(make_cooling_case());
    cases.push_back(make_stack_case());
    cases.push_back(make_fluidization_case());
    return cases;
}

}  // namespace cascade
