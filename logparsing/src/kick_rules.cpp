#include "kicklab/log/kick_rules.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "kicklab/base/input_file.h"

namespace kicklab::log {
using core::Error;
using nlohmann::json;

core::Result<KickRules> KickRules::parse(const std::string& text, const std::string& source) {
  json doc;
  try {
    // A UTF-8 byte order mark (Windows editors) is skipped by the parser. A number literal too
    // large for a double ("1e999") is json::out_of_range, not a parse_error: catch both.
    doc = json::parse(text);
  } catch (const json::exception& e) {
    return Error{source + ": " + e.what()};
  }
  if (!doc.is_object() || !doc.contains("rules") || !doc["rules"].is_array()) {
    return Error{source + ": expected an object with a \"rules\" array"};
  }
  KickRules rules;
  const auto& list = doc["rules"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = source + ": rules[" + std::to_string(i) + "]: ";
    const auto& r = list[i];
    if (!r.is_object()) return Error{where + "expected an object"};
    const auto str = [&](const char* key) -> std::optional<std::string> {
      const auto it = r.find(key);
      if (it == r.end() || !it->is_string()) return std::nullopt;
      return it->get<std::string>();
    };
    KickRule rule;
    const auto option = str("option");
    if (!option || option->empty()) return Error{where + "\"option\" must be a non-empty string"};
    rule.option = *option;
    if (r.contains("state")) {
      const auto state = str("state");
      if (!state) return Error{where + "\"state\" must be a string"};
      rule.state = *state;
    }
    const auto action = str("action");
    if (!action) return Error{where + "\"action\" must be a string"};
    const auto type = core::parseActionType(*action);
    if (!type) return Error{where + "unknown action '" + *action + "'"};
    rule.action = *type;
    rules.rules.push_back(std::move(rule));
  }
  return rules;
}

core::Result<KickRules> KickRules::load(const std::filesystem::path& path) {
  auto text = base::readInputFile(path, base::kConfigFileLimit, "kick rules file");
  if (!text) return Error{text.error()};
  return parse(*text, path.string());
}

KickRules KickRules::naoth2015() {
  using core::ActionType;
  return KickRules{{
      {"turn_to_attack_direction", "", ActionType::Turn},
      {"sidekick", "sidekick_left_foot", ActionType::SidekickRight},
      {"sidekick", "sidekick_right_foot", ActionType::SidekickLeft},
      {"fast_forward_kick", "", ActionType::KickShort},
      {"kick_with_foot", "", ActionType::KickLong},
  }};
}

KickClassifier::KickClassifier(const KickRules& rules, const BehaviorModel& model)
    : byOption_(model.definition().options.size()) {
  for (std::size_t i = 0; i < rules.rules.size(); ++i) {
    const KickRule& r = rules.rules[i];
    const auto option = model.findOption(r.option);
    if (!option) continue;
    std::int32_t state = -1;
    if (!r.state.empty()) {
      const auto s = model.findState(*option, r.state);
      if (!s) continue;
      state = *s;
    }
    byOption_[*option].push_back({state, i, r.action});
  }
}

std::optional<core::ActionType> KickClassifier::classify(const BehaviorFrame& frame) const {
  const Match* best = nullptr;
  for (const ActiveOption& a : frame.activeOptions) {
    if (a.option < 0 || static_cast<std::size_t>(a.option) >= byOption_.size()) continue;
    for (const Match& m : byOption_[a.option]) {
      if ((m.state < 0 || m.state == a.state) && (best == nullptr || m.rule < best->rule)) {
        best = &m;
      }
    }
  }
  if (best == nullptr) return std::nullopt;
  return best->action;
}

}  // namespace kicklab::log
