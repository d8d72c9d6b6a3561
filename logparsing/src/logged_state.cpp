#include "kicklab/log/logged_state.h"

namespace kicklab::log {

namespace {

std::optional<SymbolRef> find(const BehaviorModel& model, std::string_view name, SymbolType type) {
  const auto ref = model.findSymbol(name);
  return ref && ref->type == type ? ref : std::nullopt;
}

constexpr double kMmToM = 0.001;

std::string elementKeyOf(const BehaviorFrame& frame, const std::optional<SymbolRef>& ref) {
  if (!ref) return {};
  const auto name =
      frame.model->elementKey(frame.model->enumerationOf(*ref), frame.enumValue(*ref));
  return name ? *name : std::string();
}

}  // namespace

LoggedStateExtractor::LoggedStateExtractor(const BehaviorModel& model)
    : poseX_(find(model, "robot_pose.x", SymbolType::Decimal)),
      poseY_(find(model, "robot_pose.y", SymbolType::Decimal)),
      poseRotation_(find(model, "robot_pose.rotation", SymbolType::Decimal)),
      poseValid_(find(model, "robot_pose.is_valid", SymbolType::Boolean)),
      ballX_(find(model, "ball.position.field.x", SymbolType::Decimal)),
      ballY_(find(model, "ball.position.field.y", SymbolType::Decimal)),
      ballKnown_(find(model, "ball.know_where_itis", SymbolType::Boolean)),
      ballAge_(find(model, "ball.time_since_last_seen", SymbolType::Decimal)),
      gameState_(find(model, "game.state", SymbolType::Enum)),
      bestAction_(find(model, "attack.best_action", SymbolType::Enum)),
      fallDownState_(find(model, "fall_down_state", SymbolType::Enum)),
      executedMotion_(find(model, "executed_motion.type", SymbolType::Enum)),
      armCollisionLeft_(find(model, "body.collision.arm.left", SymbolType::Boolean)),
      armCollisionRight_(find(model, "body.collision.arm.right", SymbolType::Boolean)) {}

std::vector<std::string> LoggedStateExtractor::missingSymbols() const {
  std::vector<std::string> out;
  const auto need = [&](const std::optional<SymbolRef>& ref, const char* name, const char* type) {
    if (!ref) out.push_back(std::string(name) + " (" + type + ")");
  };
  need(poseX_, "robot_pose.x", "decimal");
  need(poseY_, "robot_pose.y", "decimal");
  need(poseRotation_, "robot_pose.rotation", "decimal");
  need(poseValid_, "robot_pose.is_valid", "boolean");
  need(ballX_, "ball.position.field.x", "decimal");
  need(ballY_, "ball.position.field.y", "decimal");
  need(ballKnown_, "ball.know_where_itis", "boolean");
  need(ballAge_, "ball.time_since_last_seen", "decimal");
  need(gameState_, "game.state", "enum");
  need(bestAction_, "attack.best_action", "enum");
  return out;
}

LoggedState LoggedStateExtractor::extract(const BehaviorFrame& frame, const BallModel* ball,
                                          const RobotPose* pose) const {
  LoggedState s;
  s.frame = frame.frameNumber;
  s.timeMs = frame.timeMs;
  if (poseX_ && poseY_ && poseRotation_) {
    s.hasPose = true;
    s.robotPose.translation = core::Vec2(frame.decimal(*poseX_), frame.decimal(*poseY_)) * kMmToM;
    s.robotPose.rotation = core::degToRad(frame.decimal(*poseRotation_));
    s.poseValid = poseValid_ && frame.boolean(*poseValid_);
  } else if (pose != nullptr) {
    s.hasPose = true;
    s.robotPose.translation = core::Vec2(pose->translation.x, pose->translation.y) * kMmToM;
    s.robotPose.rotation = pose->rotation;  // RobotPose carries radians already
    s.poseValid = pose->valid;
  }
  if (ballX_ && ballY_) {
    s.hasBall = true;
    s.ballField = core::Vec2(frame.decimal(*ballX_), frame.decimal(*ballY_)) * kMmToM;
    s.ballRelative = s.robotPose.toLocal(s.ballField);
  }
  if (ball != nullptr) s.ballRelative = core::Vec2(ball->position.x, ball->position.y) * kMmToM;
  s.ballKnown = ballKnown_ ? frame.boolean(*ballKnown_) : (ball != nullptr && ball->knows);
  if (ballAge_) s.ballAge = frame.decimal(*ballAge_) * 0.001;
  s.gameState = elementKeyOf(frame, gameState_);
  if (bestAction_) {
    const auto name = frame.model->elementKey(frame.model->enumerationOf(*bestAction_),
                                              frame.enumValue(*bestAction_));
    if (name) s.bestAction = core::parseActionType(*name);
  }
  s.fallDownState = elementKeyOf(frame, fallDownState_);
  s.executedMotion = elementKeyOf(frame, executedMotion_);
  if (armCollisionLeft_ || armCollisionRight_)
    s.armCollision = (armCollisionLeft_ && frame.boolean(*armCollisionLeft_)) ||
                     (armCollisionRight_ && frame.boolean(*armCollisionRight_));
  return s;
}

}  // namespace kicklab::log
