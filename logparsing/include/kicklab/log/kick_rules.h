#pragma once
// The option/state -> action rule table that classifies a frame from its active options
// (DESIGN.md §3), kept as data (data/kick_rules.json) so other years' behaviors can be added.
//
// File format (JSON):
//   {"rules": [{"option": "sidekick", "state": "sidekick_left_foot", "action": "sidekick_right"},
//              {"option": "kick_with_foot", "action": "kick_long"}, ...]}
// "state" is optional (any state). "action" is a core::ActionType name (none, kick_short,
// kick_long, sidekick_left, sidekick_right, turn). Rules are tried in file order; the first
// rule matching any node of the active option tree classifies the frame.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "kicklab/core/action.h"
#include "kicklab/core/result.h"
#include "kicklab/log/behavior.h"

namespace kicklab::log {

struct KickRule {
  std::string option;
  std::string state;  ///< empty: any state
  core::ActionType action = core::ActionType::None;
};

struct KickRules {
  std::vector<KickRule> rules;

  /// Errors name the source and the rule: "<source>: rules[3]: unknown action 'kik_long'".
  static core::Result<KickRules> parse(const std::string& json, const std::string& source);
  static core::Result<KickRules> load(const std::filesystem::path& path);
  /// The table of DESIGN.md §3 (the content of data/kick_rules.json), for tests and fallbacks.
  static KickRules naoth2015();
};

/// KickRules bound to one BehaviorModel (names resolved to indices). Options or states the model
/// does not have simply never match.
class KickClassifier {
 public:
  KickClassifier(const KickRules& rules, const BehaviorModel& model);
  /// The action of the frame's active options, or nullopt when no rule matches.
  std::optional<core::ActionType> classify(const BehaviorFrame& frame) const;

 private:
  struct Match {
    std::int32_t state = -1;  ///< -1: any
    std::size_t rule = 0;
    core::ActionType action = core::ActionType::None;
  };
  std::vector<std::vector<Match>> byOption_;  ///< option index -> matching rules
};

}  // namespace kicklab::log
