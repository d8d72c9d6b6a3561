#include <cmath>

#include "kicklab/core/sim/game.h"

namespace kicklab::core::sim {

bool KickRecord::moved() const {
  return !missed && (ballAfter - trueBall).norm() > 0.1;
}

bool KickRecord::inDesiredDirection() const {
  if (!moved()) return false;
  const Vec2 d = ballAfter - trueBall;
  // An annotator judges the direction against the robot's body, as the video shows it.
  double intended = truePose.rotation;
  if (action == ActionType::SidekickLeft) intended += std::numbers::pi / 2;
  if (action == ActionType::SidekickRight) intended -= std::numbers::pi / 2;
  return std::abs(normalizeAngle(std::atan2(d.y(), d.x()) - intended)) < degToRad(35);
}

std::vector<std::pair<std::string_view, bool>> KickRecord::labels(
    const FieldGeometry& field) const {
  const Vec2 opp(field.xOpponentGoal, 0.0), own(field.xOwnGoal(), 0.0);
  const bool movedBall = moved();
  const double toOpp = (trueBall - opp).norm() - (ballAfter - opp).norm();
  const double toOwn = (trueBall - own).norm() - (ballAfter - own).norm();
  const bool closerOpp = movedBall && !ownGoal && (goal || toOpp > 0.2);
  const bool closerOwn = movedBall && !closerOpp && (ownGoal || toOwn > 0.2);
  const bool sideOut = out && (*out == SampleLabel::LeftOut || *out == SampleLabel::RightOut);
  return {
      {"badView", false},
      {"nokick", false},
      {"delocalized", delocalized},
      {"noBall", noBall},
      {"moved", movedBall},
      {"touch", false},
      {"pushed", pushed},
      {"fall", fell},
      {"balldirection", inDesiredDirection()},
      {"oppgoal", goal},
      {"sideOut", sideOut},
      {"ownOut", out && *out == SampleLabel::OwnOut},
      {"oppOut", out && *out == SampleLabel::OppOut},
      {"ballToOwnGoal", closerOwn},
      {"ballToOppGoal", closerOpp},
  };
}

std::string_view setPlayName(SetPlayKind kind) {
  switch (kind) {
    case SetPlayKind::KickIn:
      return "kickIn";
    case SetPlayKind::GoalKick:
      return "goalKick";
    case SetPlayKind::CornerKick:
      return "cornerKick";
    case SetPlayKind::PushingFreeKick:
      return "pushingFreeKick";
  }
  return "unknown";
}

std::string_view gameStateName(GameState s) {
  switch (s) {
    case GameState::Initial:
      return "initial";
    case GameState::Ready:
      return "ready";
    case GameState::Set:
      return "set";
    case GameState::Playing:
      return "playing";
    case GameState::Finished:
      return "finished";
  }
  return "unknown";
}

}  // namespace kicklab::core::sim
