#pragma once
// A small NaoTH-like behavior for tests: the options and symbols a kick needs.

#include <cstdint>
#include <string>

#include "kicklab/log/behavior_definition.h"
#include "kicklab/log/behavior_writer.h"

namespace kicklab::log::testing {

inline BehaviorDefinition kickBehavior() {
  BehaviorDefinition d;
  d.agents = {{"soccer", "play_soccer"}};
  d.options = {
      {"play_soccer", {"initial", "playing"}},
      {"attack", {"approach", "kick"}},
      {"sidekick", {"sidekick_left_foot", "sidekick_right_foot"}},
      {"fast_forward_kick", {"kick"}},
      {"kick_with_foot", {"kick"}},
      {"turn_to_attack_direction", {"turn"}},
  };
  d.enumerations = {
      {"game.state_type",
       {{"initial", 0}, {"ready", 1}, {"set", 2}, {"playing", 3}, {"finished", 4}}},
      {"attack.action_type",
       {{"none", 0},
        {"kick_short", 1},
        {"kick_long", 2},
        {"sidekick_left", 3},
        {"sidekick_right", 4}}},
  };
  d.inputSymbols = {
      {"robot_pose.x", 0.0, ""},
      {"robot_pose.y", 0.0, ""},
      {"robot_pose.rotation", 0.0, ""},
      {"robot_pose.is_valid", false, ""},
      {"ball.position.field.x", 0.0, ""},
      {"ball.position.field.y", 0.0, ""},
      {"ball.know_where_itis", false, ""},
      {"ball.time_since_last_seen", 0.0, ""},
      {"game.state", EnumElementName{"initial"}, "game.state_type"},
  };
  d.outputSymbols = {
      {"attack.best_action", EnumElementName{"none"}, "attack.action_type"},
      {"head.look_at_ball", true, ""},
  };
  return d;
}

/// A log of kickBehavior(): `frames` frames numbered from `first`, the k-th (1-based) at 33·k ms,
/// each playing, with robot_pose.x = 10·k and a ball; "" when the writer fails.
inline std::string playingLog(std::uint32_t first, std::uint32_t frames) {
  std::string bytes;
  LogWriter out(bytes);
  auto writer = BehaviorLogWriter::create(out, kickBehavior());
  for (std::uint32_t k = 1; k <= frames; ++k) {
    FrameRecord r;
    r.frameNumber = first + k - 1;
    r.timeMs = 33 * k;
    r.activeOptions = {{"play_soccer", "playing", {}, 0, 0}};
    r.symbols["robot_pose.x"] = 10.0 * k;
    r.ball = BallModel{true, true, {10, 20}, {}, {}};
    if (!writer->writeFrame(r).ok()) return {};
  }
  return bytes;
}

}  // namespace kicklab::log::testing
