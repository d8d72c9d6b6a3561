#include <cmath>
#include <limits>

#include "decision_internal.h"

namespace kicklab::core::detail {
namespace {

constexpr double kNearGoalDistance = 1.5;     // m: rules instead of the field near the goal
constexpr double kAimTolerance = 0.1745329;   // rad (10°): "facing the goal"
constexpr double kKickTolerance = 0.5235988;  // rad (30°): a kick close enough to the gradient
constexpr double kGradientStep = 0.01;        // m: central differences

Vec2 descentDirection(const PotentialField& potential, const Vec2& p) {
  const Vec2 dx(kGradientStep, 0.0), dy(0.0, kGradientStep);
  const Vec2 gradient((potential.value(p + dx) - potential.value(p - dx)) / (2 * kGradientStep),
                      (potential.value(p + dy) - potential.value(p - dy)) / (2 * kGradientStep));
  return -gradient;
}

void turnBy(Decision& d, double angle) {
  d.action = ActionType::Turn;
  d.turnAngle = normalizeAngle(angle);
}

}  // namespace

void applyLegacy(const WorldState& state, const FieldGeometry& field, const DecisionParams& params,
                 const PotentialField& potential, Decision& d) {
  const Vec2 goal(field.xOpponentGoal, 0.0);
  if ((goal - state.ball).norm() < kNearGoalDistance) {
    const double aim =
        normalizeAngle(angleToOpponentGoal(state.ball, field) - state.robot.rotation);
    if (std::abs(aim) > kAimTolerance) return turnBy(d, aim);
    d.action = ActionType::KickShort;
    d.turnAngle = 0.0;
    return;
  }
  const Vec2 down = descentDirection(potential, state.ball);
  const double wanted = std::atan2(down.y(), down.x());
  double bestDiff = std::numeric_limits<double>::infinity();
  ActionType best = ActionType::Turn;
  for (const KickAction& k : params.kicks) {
    const double diff = std::abs(normalizeAngle(state.robot.rotation + k.angle - wanted));
    if (diff < bestDiff - 1e-9) {
      bestDiff = diff;
      best = k.type;
    }
  }
  if (bestDiff > kKickTolerance) return turnBy(d, wanted - state.robot.rotation);
  d.action = best;
  d.turnAngle = 0.0;
}

}  // namespace kicklab::core::detail
