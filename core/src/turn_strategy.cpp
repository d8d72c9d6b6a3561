#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "decision_internal.h"

namespace kicklab::core::detail {
namespace {

// Stochastic universal sampling: `weights` sum to 1; returns the indices of the survivors.
std::vector<int> universalResample(const std::vector<double>& weights, Rng& rng) {
  const int n = static_cast<int>(weights.size());
  std::vector<int> picked;
  picked.reserve(n);
  const double step = 1.0 / n;
  double pointer = rng.uniform() * step;
  double cumulative = weights[0];
  int i = 0;
  for (int k = 0; k < n; ++k) {
    while (pointer > cumulative && i < n - 1) cumulative += weights[++i];
    picked.push_back(i);
    pointer += step;
  }
  return picked;
}

double circularMean(const std::vector<double>& angles) {
  double s = 0.0, c = 0.0;
  for (double a : angles) {
    s += std::sin(a);
    c += std::cos(a);
  }
  return std::atan2(s, c);
}

// Runs the particle filter for one kick; returns the rotation (rad, relative to the robot).
double bestRotation(const WorldState& state, const KickAction& kick, const FieldGeometry& field,
                    const DecisionParams& params, const PotentialField& potential, Rng& rng) {
  const int n = std::max(params.turn.particles, 1);
  std::vector<double> particles(n), weights(n);
  for (double& p : particles) p = rng.uniform(-std::numbers::pi, std::numbers::pi);

  WorldState turned = state;
  for (int it = 0; it < params.turn.iterations; ++it) {
    std::vector<SampleLabel> labels(n);
    double maxW = -std::numeric_limits<double>::infinity();
    double minW = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      turned.robot.rotation = state.robot.rotation + particles[i];
      const ActionEvaluation ev = simulateAction(turned, kick, 1, field, potential, params, rng);
      labels[i] = ev.labels[0];
      if (labels[i] == SampleLabel::Infield) {
        weights[i] = -potential.value(ev.ends[0]);
        maxW = std::max(maxW, weights[i]);
        minW = std::min(minW, weights[i]);
      }
    }
    // A goal is worth the best in-field outcome, anything else the worst one; with no in-field
    // sample at all, goals still beat everything else.
    if (!std::isfinite(maxW)) {
      maxW = 1.0;
      minW = 0.0;
    }
    for (int i = 0; i < n; ++i) {
      if (labels[i] == SampleLabel::GoalOpp)
        weights[i] = maxW;
      else if (labels[i] != SampleLabel::Infield)
        weights[i] = minW;
    }
    const double lo = *std::min_element(weights.begin(), weights.end());
    double sum = 0.0;
    for (double& w : weights) sum += (w -= lo);
    if (sum <= 0.0) {
      std::fill(weights.begin(), weights.end(), 1.0 / n);
    } else {
      double sq = 0.0;
      for (double& w : weights) sq += (w = (w / sum) * (w / sum));
      for (double& w : weights) w /= sq;
    }
    const std::vector<int> survivors = universalResample(weights, rng);
    std::vector<double> next(n);
    for (int i = 0; i < n; ++i)
      next[i] = normalizeAngle(particles[survivors[i]] +
                               rng.uniform(-params.turn.jitter, params.turn.jitter));
    particles = std::move(next);
  }
  return circularMean(particles);
}

}  // namespace

void applyTurnStrategy(const WorldState& state, const FieldGeometry& field,
                       const DecisionParams& params, const PotentialField& potential, Rng& rng,
                       Decision& decision) {
  double bestAbs = std::numeric_limits<double>::infinity();
  const ActionEvaluation* best = nullptr;
  size_t k = 0;
  for (ActionEvaluation& ev : decision.evaluations) {
    if (ev.type == ActionType::None) continue;
    ev.rotation = bestRotation(state, params.kicks[k++], field, params, potential, rng);
    if (std::abs(ev.rotation) < bestAbs) {
      bestAbs = std::abs(ev.rotation);
      best = &ev;
    }
  }
  if (best == nullptr) {
    decision.action = ActionType::Turn;
    decision.turnAngle =
        normalizeAngle(angleToOpponentGoal(state.ball, field) - state.robot.rotation);
  } else if (bestAbs < params.turn.executeThreshold) {
    decision.action = best->type;
    decision.turnAngle = 0.0;
  } else {
    decision.action = ActionType::Turn;
    decision.turnAngle = best->rotation;
  }
}

}  // namespace kicklab::core::detail
