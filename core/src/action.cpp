#include "kicklab/core/action.h"

#include <array>
#include <utility>

namespace kicklab::core {
namespace {

constexpr std::array<std::pair<ActionType, std::string_view>, 6> kNames{{
    {ActionType::None, "none"},
    {ActionType::KickShort, "kick_short"},
    {ActionType::KickLong, "kick_long"},
    {ActionType::SidekickLeft, "sidekick_left"},
    {ActionType::SidekickRight, "sidekick_right"},
    {ActionType::Turn, "turn"},
}};

}  // namespace

std::string_view actionName(ActionType type) {
  for (const auto& [t, n] : kNames)
    if (t == type) return n;
  return "unknown";
}

std::optional<ActionType> parseActionType(std::string_view name) {
  for (const auto& [t, n] : kNames)
    if (n == name) return t;
  if (name == "ball_position") return ActionType::None;
  return std::nullopt;
}

}  // namespace kicklab::core
