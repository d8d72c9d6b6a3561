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
  d.enumerations = {log::gameStateEnumeration(style), log::actionTypeEnumeration(style)};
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
  };
  return d;
}

core::Result<RobotLog> RobotLog::create(const std::filesystem::path& path, RobotClock clock,
                                        log::LogStyle style) {
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  auto out = log::LogWriter::create(path);
  if (!out) return core::Error{out.error()};
  RobotLog r(std::make_unique<log::LogWriter>(std::move(*out)), clock, style);
  auto behavior = log::BehaviorLogWriter::create(*r.out_, demoBehavior(style));
  if (!behavior) return core::Error{path.string() + ": " + behavior.error()};
  r.behavior_ = std::make_unique<log::BehaviorLogWriter>(std::move(*behavior));
  return r;
}

RobotLog::RobotLog(std::unique_ptr<log::LogWriter> out, RobotClock clock, log::LogStyle style)
    : out_(std::move(out)), clock_(clock), style_(style) {}
RobotLog::RobotLog(RobotLog&&) noexcept = default;
RobotLog& RobotLog::operator=(RobotLog&&) noexcept = default;
RobotLog::~RobotLog() = default;

core::Status RobotLog::write(int cycle, double time, const core::sim::RobotSnapshot& r) {
  // GameLogger.cpp (2015): in INITIAL only the first frame is recorded.
  const bool initial = r.believedState == core::sim::GameState::Initial;
  if (style_ == log::LogStyle::Naoth2015 && initial && wasInitial_) return core::Ok{};
  wasInitial_ = initial;
  log::FrameRecord f;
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
