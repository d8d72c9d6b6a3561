#pragma once
// A synthetic NaoTH game log for benchmarks: the RC15 striker's attack cycling through approach,
// sidekick, fast forward kick, turn and long kick, with moving robot and ball, plus opaque
// representations of realistic sizes (filler) so entry counts and frame sizes resemble a robot's
// game.log (~12 entries per frame). Names, numbering and representations follow the 2019 robot
// code (naoth_conventions.h): qualified enum elements, best_action an input symbol, BallModel
// each frame, WhistlePercept when heard, no RobotPose.

#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "kicklab/log/behavior_writer.h"
#include "kicklab/log/naoth_conventions.h"

namespace kicklab::log::bench {

inline BehaviorDefinition syntheticBehavior() {
  BehaviorDefinition d;
  d.agents = {{"soccer", "play_soccer"}};
  d.options = {
      {"play_soccer", {"initial", "playing"}},
      {"head_control", {"look_at_ball", "search"}},
  };
  for (auto& o : rc15AttackOptions()) d.options.push_back(std::move(o));
  d.enumerations = {gameStateEnumeration(LogStyle::Naoth2019),
                    actionTypeEnumeration(LogStyle::Naoth2019)};
  d.inputSymbols = {
      {"robot_pose.x", 0.0, ""},
      {"robot_pose.y", 0.0, ""},
      {"robot_pose.rotation", 0.0, ""},
      {"robot_pose.is_valid", false, ""},
      {"ball.position.field.x", 0.0, ""},
      {"ball.position.field.y", 0.0, ""},
      {"ball.know_where_itis", false, ""},
      {"ball.time_since_last_seen", 0.0, ""},
      {"game.state", EnumElementName{gameStateElement("initial")}, "game.state"},
      {"attack.best_action",
       EnumElementName{actionTypeElement(LogStyle::Naoth2019, core::ActionType::None)},
       "attack.action_type"},
      {"motion.walk.speed.x", 0.0, ""},
      {"motion.walk.speed.y", 0.0, ""},
  };
  d.outputSymbols = {
      {"head.look_at_ball", false, ""},
  };
  return d;
}

/// Writes `frames` frames starting at frame 1; `fillerBytes` of opaque payload per frame are
/// spread over several non-behavior representations (0: behavior, ball, pose and FrameInfo only).
inline core::Status writeSyntheticGame(LogWriter& out, std::uint32_t frames,
                                       std::uint32_t fillerBytes, std::uint32_t seed = 1) {
  auto writer = BehaviorLogWriter::create(out, syntheticBehavior());
  if (!writer) return core::Error{writer.error()};
  std::mt19937 rng(seed);
  struct Filler {
    const char* name;
    double share;
    std::string bytes;
  };
  Filler fillers[] = {{"CameraMatrix", 0.03, {}},         {"CameraMatrixTop", 0.03, {}},
                      {"OdometryData", 0.01, {}},         {"BodyStatus", 0.08, {}},
                      {"MotionStatus", 0.02, {}},         {"GoalPercept", 0.05, {}},
                      {"ScanLineEdgelPercept", 0.48, {}}, {"FieldPercept", 0.30, {}}};
  for (auto& f : fillers) {
    f.bytes.resize(static_cast<std::size_t>(f.share * fillerBytes));
    for (auto& c : f.bytes) c = static_cast<char>(rng());
  }
  const ActiveOptionRecord approach = rc15ApproachTree();
  for (std::uint32_t n = 1; n <= frames; ++n) {
    FrameRecord r;
    r.frameNumber = n;
    r.timeMs = 33 * n + n / 3;
    const double t = n * 0.033;
    const double x = 2000.0 * std::sin(t * 0.05), y = 1500.0 * std::cos(t * 0.07);
    const double rot = std::fmod(t * 10.0, 360.0) - 180.0;
    r.symbols["robot_pose.x"] = x;
    r.symbols["robot_pose.y"] = y;
    r.symbols["robot_pose.rotation"] = rot;
    r.symbols["robot_pose.is_valid"] = n % 97 != 0;
    r.symbols["ball.position.field.x"] = x + 200.0;
    r.symbols["ball.position.field.y"] = y - 50.0;
    r.symbols["ball.know_where_itis"] = n % 13 != 0;
    r.symbols["ball.time_since_last_seen"] = n % 13 == 0 ? 400.0 : 0.0;
    r.symbols["game.state"] = EnumElementName{gameStateElement(n < 300 ? "ready" : "playing")};
    r.symbols["motion.walk.speed.x"] = 100.0 * std::sin(t);
    r.symbols["head.look_at_ball"] = n % 5 != 0;
    // Every 120 frames: approach 40, sidekick 20, approach 10, fast kick 15, turn 15, long 20.
    const std::uint32_t phase = n % 120;
    using core::ActionType;
    ActiveOptionRecord attack = approach;
    ActionType best = ActionType::None;
    if (phase >= 40 && phase < 60) {
      best = phase < 50 ? ActionType::SidekickRight : ActionType::SidekickLeft;
      attack = rc15AttackTree(best, false, 33 * (phase - 40));
    } else if (phase >= 70 && phase < 85) {
      best = ActionType::KickShort;
      attack = rc15AttackTree(best, false, 33 * (phase - 70));
    } else if (phase >= 85 && phase < 100) {
      attack = rc15AttackTree(ActionType::None, true, 33 * (phase - 85));
    } else if (phase >= 100) {
      best = ActionType::KickLong;
      attack = rc15AttackTree(best, false, 33 * (phase - 100));
    }
    r.symbols["attack.best_action"] = EnumElementName{actionTypeElement(LogStyle::Naoth2019, best)};
    r.activeOptions = {{"play_soccer", "playing", {attack}, static_cast<std::int64_t>(33 * n), 0},
                       {"head_control", "look_at_ball", {}, 0, 0}};
    r.ball = BallModel{true, n % 13 != 0, {200.0, -50.0}, {0.0, 0.0}, {200.0, -50.0}};
    if (n % 900 == 0) r.whistle = WhistlePercept{n, true};
    if (fillerBytes > 0) {
      for (const auto& f : fillers) r.extra.emplace_back(f.name, f.bytes);
    }
    if (auto s = writer->writeFrame(r); !s) return s;
  }
  return core::Ok{};
}

}  // namespace kicklab::log::bench
