#pragma once
// Turns a core::Decision into JSON and into the human-readable table `replay decide` prints.

#include <nlohmann/json.hpp>
#include <string>

#include "kicklab/core/decision.h"

namespace kicklab::replay {

/// {"best_action", "turn_angle_deg", "actions": [{"action", "acceptable", "mean_potential",
///  "shares": {LABEL: share}, "counts": {...}, "rotation_deg", "samples": [[x, y, LABEL]...]}]}.
/// Samples are included only when `withSamples`.
nlohmann::json decisionToJson(const core::Decision& d, bool withSamples);

/// A fixed-width table: one row per action with label shares and mean potential.
std::string formatDecision(const core::Decision& d);

}  // namespace kicklab::replay
