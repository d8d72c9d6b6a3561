#include "kicklab/core/sim/score_time.h"

#include <algorithm>
#include <cmath>

namespace kicklab::core::sim {
namespace {

const ActionEvaluation* evaluationOf(const Decision& d, ActionType type) {
  for (const ActionEvaluation& ev : d.evaluations)
    if (ev.type == type) return &ev;
  return nullptr;
}

Vec2 meanEnd(const ActionEvaluation& ev) {
  Vec2 sum = Vec2::Zero();
  for (const Vec2& e : ev.ends) sum += e;
  return ev.ends.empty() ? sum : Vec2(sum / double(ev.ends.size()));
}

Vec2 backIntoField(const Vec2& p, const FieldGeometry& field) {
  const double mx = field.xOpponentGoal - 0.1, my = field.ySideline - 0.1;
  return {std::clamp(p.x(), -mx, mx), std::clamp(p.y(), -my, my)};
}

}  // namespace

ScoreRun timeToScore(const Pose2D& robot, const Vec2& ball, const FieldGeometry& field,
                     const DecisionParams& params, const PotentialField& potential,
                     const ScoreTimeParams& sim, Rng& rng) {
  ScoreRun run;
  Pose2D pose = robot;
  Vec2 b = ball;
  int turnsInARow = 0;
  for (int step = 0; step < sim.maxActions && run.time < sim.maxTime; ++step) {
    // Go to the ball: turn towards it, then walk straight; the robot ends at the ball, facing the
    // way it walked (the decision model only uses the heading and the ball).
    const Vec2 toBall = b - pose.translation;
    if (toBall.norm() > 1e-6) {
      const double heading = std::atan2(toBall.y(), toBall.x());
      run.time += std::abs(normalizeAngle(heading - pose.rotation)) / sim.turnSpeed;
      run.time += toBall.norm() / sim.walkSpeed;
      pose.rotation = heading;
    }
    pose.translation = b;

    WorldState state;
    state.robot = pose;
    state.ball = b;
    const Decision d = decide(state, field, params, potential, rng);
    ActionType action = d.action;
    if (action == ActionType::Turn && ++turnsInARow > sim.maxTurnsInARow) {
      double bestShare = -1.0;
      for (const ActionEvaluation& ev : d.evaluations)
        if (ev.type != ActionType::None && ev.inPlayShare() > bestShare) {
          bestShare = ev.inPlayShare();
          action = ev.type;
        }
    }
    if (action == ActionType::Turn) {
      ++run.turns;
      run.time += std::abs(d.turnAngle) / sim.turnSpeed;
      pose.rotation = normalizeAngle(pose.rotation + d.turnAngle);
      continue;
    }
    turnsInARow = 0;
    const ActionEvaluation* ev = evaluationOf(d, action);
    if (ev == nullptr || ev->ends.empty()) break;  // the action list has no such kick
    ++run.kicks;
    Vec2 next;
    SampleLabel label;
    if (sim.futureBall == FutureBall::Mean) {
      next = meanEnd(*ev);
      label = classifyPosition(next, field);
    } else {
      const size_t i = static_cast<size_t>(rng.below(ev->ends.size()));
      next = ev->ends[i];
      label = ev->labels[i];
    }
    if (label == SampleLabel::GoalOpp) {
      run.scored = true;
      return run;
    }
    if (label == SampleLabel::GoalOwn) {
      run.ownGoal = true;
      return run;
    }
    b = backIntoField(next, field);
  }
  run.time = std::max(run.time, 0.0);
  return run;
}

}  // namespace kicklab::core::sim
