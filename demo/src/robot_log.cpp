#include "robot_log.h"

#include <cmath>

namespace kicklab::demo {
namespace {

using core::ActionType;
using core::sim::Activity;
using log::ActiveOptionRecord;
using log::EnumElementName;

std::string gameStateElement(core::sim::GameState s) {
  return std::string(core::sim::gameStateName(s));
}

}  // namespace

std::uint32_t RobotClock::logMs(double trueTime) const {
  return static_cast<std::uint32_t>(std::llround(logSeconds(trueTime) * 1000.0));
}

log::BehaviorDefinition demoBehavior(log::LogStyle style) {
  log::BehaviorDefinition d;
  d.agents = {{"soccer", "play_soccer"}};
  d.options = {
      {"play_soccer", {"initial", "ready", "set", "playing", "finished"}},
      {"ready_positioning", {"walk"}},
      {"positioning", {"walk", "stand"}},
      {"goalie", {"guard"}},
      {"stand_up", {"get_up"}},
  };
  for (auto& o : log::rc15AttackOptions()) d.options.push_back(std::move(o));
  d.enumerations = {log::gameStateEnumeration(style), log::actionTypeEnumeration(style),
                    log::motionTypeEnumeration(style), log::fallDownStateEnumeration()};
  d.inputSymbols = {
      {"robot_pose.x", 0.0, ""},
      {"robot_pose.y", 0.0, ""},
      {"robot_pose.rotation", 0.0, ""},
      {"robot_pose.is_valid", false, ""},
      {"ball.position.field.x", 0.0, ""},
      {"ball.position.field.y", 0.0, ""},
      {"ball.know_where_itis", false, ""},
      {"ball.time_since_last_seen", 0.0, ""},
      {"game.state", EnumElementName{log::gameStateElement("initial")}, "game.state"},
      {"attack.best_action", EnumElementName{log::actionTypeElement(style, ActionType::None)},
       "attack.action_type"},
      {"fall_down_state", EnumElementName{log::fallDownStateElement("upright")}, "fall_down_state"},
      {"executed_motion.type", EnumElementName{log::motionTypeElement("stand")}, "motion.type"},
  };
  for (const auto& name : log::collisionSymbols(style)) d.inputSymbols.push_back({name, false, ""});
  return d;
}

core::Result<RobotLog> RobotLog::create(const std::filesystem::path& path, RobotClock clock,
                                        log::LogStyle style, std::uint64_t noiseSeed) {
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  auto out = log::LogWriter::create(path);
  if (!out) return core::Error{out.error()};
  RobotLog r(std::make_unique<log::LogWriter>(std::move(*out)), clock, style, noiseSeed);
  auto behavior = log::BehaviorLogWriter::create(*r.out_, demoBehavior(style));
  if (!behavior) return core::Error{path.string() + ": " + behavior.error()};
  r.behavior_ = std::make_unique<log::BehaviorLogWriter>(std::move(*behavior));
  return r;
}

RobotLog::RobotLog(std::unique_ptr<log::LogWriter> out, RobotClock clock, log::LogStyle style,
                   std::uint64_t noiseSeed)
    : out_(std::move(out)), clock_(clock), style_(style), noise_(noiseSeed) {}
RobotLog::RobotLog(RobotLog&&) noexcept = default;
RobotLog& RobotLog::operator=(RobotLog&&) noexcept = default;
RobotLog::~RobotLog() = default;

void RobotLog::bodyEvidence(int cycle, const core::sim::RobotSnapshot& r, log::FrameRecord& f) {
  // Falls: the state the body state filter shows, a few cycles late (robot_log.h).
  if (r.activity == Activity::Fallen && !fall_) {
    Fall fall;
    fall.startCycle = cycle;
    fall.front = noise_.uniform() < 0.6;
    fall.shownCycle = cycle + 4 + static_cast<int>(noise_.uniform(0.0, 4.0));
    fall.uprightCycle = fall.shownCycle + static_cast<int>(noise_.uniform(45.0, 75.0));
    fall.sidePrelude = noise_.uniform() < 0.15;
    if (noise_.uniform() < 0.05)
      fall.flickerCycle = static_cast<int>(noise_.uniform(fall.shownCycle + 2, fall.uprightCycle));
    fall_ = fall;
  }
  std::string state = "upright";
  if (fall_) {
    const Fall& fl = *fall_;
    const bool lying =
        cycle >= fl.shownCycle && cycle < fl.uprightCycle &&
        !(fl.flickerCycle >= 0 && cycle >= fl.flickerCycle && cycle < fl.flickerCycle + 2);
    if (lying)
      state = fl.sidePrelude && cycle == fl.shownCycle ? "lying_on_left_side"
              : fl.front                               ? "lying_on_front"
                                                       : "lying_on_back";
    if (cycle > fl.shownCycle) standingUp_ = true;
    if (r.activity != Activity::Fallen) {
      fall_.reset();
      standingUp_ = false;
    }
  }
  std::string motion;
  if (standingUp_) {
    motion = fall_ && !fall_->front ? "stand_up_from_back" : "stand_up_from_front";
  } else if (r.activity == Activity::Fallen) {
    motion = lastMotion_;  // the motion runs on until the behavior reacts to the fall
  } else {
    const bool walking = r.activity == Activity::Positioning ||
                         r.activity == Activity::Approaching || r.activity == Activity::Turning ||
                         r.activity == Activity::Kicking;
    motion = walking ? "walk" : "stand";
  }
  lastMotion_ = motion;
  f.symbols["fall_down_state"] = EnumElementName{log::fallDownStateElement(state)};
  f.symbols["executed_motion.type"] = EnumElementName{log::motionTypeElement(motion)};

  // Arm collisions (2019): SensorSymbols' symbol is true for 100 ms after a detection.
  if (style_ == log::LogStyle::Naoth2015) return;  // collision.colliding stays false
  const bool contactStarts = r.contact && !wasInContact_;
  wasInContact_ = r.contact;
  const bool spurious = noise_.uniform() < 1.0 / (60.0 * 30.0);
  if ((contactStarts && noise_.uniform() < 0.6) || (spurious && cycle >= armCollisionUntil_)) {
    armCollisionFrom_ = cycle + 1 + static_cast<int>(noise_.uniform(0.0, 2.0));
    armCollisionUntil_ = armCollisionFrom_ + 3;
    leftArm_ = noise_.uniform() < 0.5;
  }
  const bool colliding = cycle >= armCollisionFrom_ && cycle < armCollisionUntil_;
  const auto names = log::collisionSymbols(style_);
  f.symbols[names[0]] = colliding && leftArm_;
  f.symbols[names[1]] = colliding && !leftArm_;
}

core::Status RobotLog::write(int cycle, double time, const core::sim::RobotSnapshot& r) {
  // GameLogger.cpp (2015): in INITIAL only the first frame is recorded. The body evidence
  // runs on every cycle, logged or not.
  const bool initial = r.believedState == core::sim::GameState::Initial;
  log::FrameRecord f;
  bodyEvidence(cycle, r, f);
  if (style_ == log::LogStyle::Naoth2015 && initial && wasInitial_) return core::Ok{};
  wasInitial_ = initial;
  f.frameNumber = clock_.frameBase + static_cast<std::uint32_t>(cycle);
  f.timeMs = clock_.logMs(time);
  if (r.activity != lastActivity_) {
    lastActivity_ = r.activity;
    activitySinceMs_ = f.timeMs;
  }
  const std::int64_t inActivity = std::int64_t(f.timeMs) - activitySinceMs_;

  ActiveOptionRecord root{"play_soccer", gameStateElement(r.believedState), {}};
  using core::sim::GameState;
  if (r.believedState == GameState::Ready) {
    root.children.push_back({"ready_positioning", "walk", {}});
  } else if (r.believedState == GameState::Playing) {
    switch (r.activity) {
      case Activity::Kicking:
        root.children.push_back(log::rc15AttackTree(r.kick, false, inActivity));
        break;
      case Activity::Turning:
        root.children.push_back(log::rc15AttackTree(r.kick, true, inActivity));
        break;
      case Activity::Approaching:
        root.children.push_back(log::rc15ApproachTree());
        break;
      case Activity::Fallen:
        root.children.push_back({"stand_up", "get_up", {}});
        break;
      case Activity::Goalie:
        root.children.push_back({"goalie", "guard", {}});
        break;
      case Activity::Positioning:
        root.children.push_back({"positioning", "walk", {}});
        break;
      case Activity::Standing:
        root.children.push_back({"positioning", "stand", {}});
        break;
    }
  }
  f.activeOptions.push_back(std::move(root));

  const core::Pose2D& p = r.believedPose;
  f.symbols["robot_pose.x"] = p.translation.x() * 1000.0;
  f.symbols["robot_pose.y"] = p.translation.y() * 1000.0;
  f.symbols["robot_pose.rotation"] = core::radToDeg(p.rotation);
  f.symbols["robot_pose.is_valid"] = r.poseValid;
  f.symbols["ball.position.field.x"] = r.believedBall.x() * 1000.0;
  f.symbols["ball.position.field.y"] = r.believedBall.y() * 1000.0;
  f.symbols["ball.know_where_itis"] = r.ballKnown;
  f.symbols["ball.time_since_last_seen"] = std::round(r.ballAge * 1000.0);
  f.symbols["game.state"] =
      EnumElementName{log::gameStateElement(gameStateElement(r.believedState))};
  const ActionType best = r.attacking ? r.bestAction : ActionType::None;
  f.symbols["attack.best_action"] = EnumElementName{log::actionTypeElement(style_, best)};

  // GameLogger.cpp logs no RobotPose in any year; BallModel and WhistlePercept from 2016/2018.
  if (log::logsBallModel(style_)) {
    const core::Vec2 rel = p.toLocal(r.believedBall);
    log::BallModel ball;
    ball.valid = ball.knows = r.ballKnown;
    ball.position = {rel.x() * 1000.0, rel.y() * 1000.0};
    ball.positionPreview = ball.position;
    f.ball = ball;
  }
  if (r.heardWhistle && log::logsWhistlePercept(style_))
    f.whistle = log::WhistlePercept{f.frameNumber, true};
  return behavior_->writeFrame(f);
}

core::Status RobotLog::close() {
  return out_->close();
}

}  // namespace kicklab::demo
