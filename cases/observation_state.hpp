// Helpers for Case::observation_state: optional values and windows of doubles as JSON, exact
// (nlohmann::json writes doubles in their shortest round-trip form).
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

namespace cascade {

inline nlohmann::json optional_json(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(); }

inline std::optional<double> optional_from(const nlohmann::json& j) {
    if (j.is_null()) return std::nullopt;
    return j.get<double>();
}

}  // namespace cascade
