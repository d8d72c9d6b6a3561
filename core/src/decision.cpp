#include "kicklab/core/decision.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "decision_internal.h"
#include "kicklab/core/ball.h"

namespace kicklab::core {

double ActionEvaluation::share(SampleLabel l) const {
  return labels.empty() ? 0.0 : double(counts[static_cast<int>(l)]) / double(labels.size());
}

double ActionEvaluation::inPlayShare() const {
  return share(SampleLabel::Infield) + share(SampleLabel::GoalOpp) + share(SampleLabel::Collision);
}

ActionEvaluation simulateAction(const WorldState& state, const KickAction& a, int samples,
                                const FieldGeometry& field, const PotentialField& potential,
                                const DecisionParams& params, Rng& rng) {
  ActionEvaluation ev;
  ev.type = a.type;
  const int n = a.type == ActionType::None ? std::max(samples, 1) : samples;
  Eigen::ArrayXd xs(n), ys(n);
  if (a.type == ActionType::None) {
    xs.setConstant(state.ball.x());
    ys.setConstant(state.ball.y());
  } else {
    Eigen::ArrayXd nv(n), na(n);
    rng.fillNormal(nv);
    rng.fillNormal(na);
    const Eigen::ArrayXd speed = (a.speed + a.speedStd * nv).max(0.0);
    const Eigen::ArrayXd dist = speed.square() / (2.0 * params.rollingResistance * kGravity);
    const Eigen::ArrayXd dir = state.robot.rotation + a.angle + a.angleStd * na;
    xs = state.ball.x() + dist * dir.cos();
    ys = state.ball.y() + dist * dir.sin();
  }

  ev.ends.resize(n);
  ev.labels.resize(n);
  for (int i = 0; i < n; ++i) {
    const ClippedTrajectory t =
        clipTrajectory(state.ball, Vec2(xs[i], ys[i]), field, state.obstacles);
    xs[i] = t.end.x();
    ys[i] = t.end.y();
    ev.ends[i] = t.end;
    ev.labels[i] =
        a.type == ActionType::None ? classifyPosition(t.end, field) : classifySample(t, field);
    ++ev.counts[static_cast<int>(ev.labels[i])];
  }

  Eigen::ArrayXd pot;
  potential.values(xs, ys, pot);
  double sum = 0.0;
  int used = 0;
  for (int i = 0; i < n; ++i) {
    if (params.averaging == Averaging::All || isInPlayOrGoal(ev.labels[i])) {
      sum += pot[i];
      ++used;
    }
  }
  ev.meanPotential = used > 0 ? sum / used : std::numeric_limits<double>::infinity();
  ev.acceptable =
      ev.inPlayShare() >= params.t0 - 1e-12 && ev.share(SampleLabel::GoalOwn) <= params.t1 + 1e-12;
  return ev;
}

namespace {

bool reachesGoalPreference(const ActionEvaluation& ev, const DecisionParams& params) {
  const int goals = ev.counts[static_cast<int>(SampleLabel::GoalOpp)];
  if (goals < std::max(params.minGoalSamples, 1)) return false;
  return ev.share(SampleLabel::GoalOpp) >= params.minGoalLikelihood - 1e-12;
}

// Eq. 3.29–3.32: acceptable actions, goal preference, lowest mean potential, seeded tie-break.
void applySimulation(const WorldState& state, const FieldGeometry& field, Decision& d,
                     const DecisionParams& params, Rng& rng) {
  std::vector<const ActionEvaluation*> acceptable, goal;
  for (const ActionEvaluation& ev : d.evaluations) {
    if (!ev.acceptable) continue;
    acceptable.push_back(&ev);
    if (ev.type != ActionType::None && reachesGoalPreference(ev, params)) goal.push_back(&ev);
  }
  std::vector<const ActionEvaluation*> candidates;
  if (!goal.empty()) {
    int most = 0;
    for (const auto* ev : goal) most = std::max(most, ev->counts[int(SampleLabel::GoalOpp)]);
    for (const auto* ev : goal)
      if (ev->counts[int(SampleLabel::GoalOpp)] == most) candidates.push_back(ev);
  } else {
    candidates = acceptable;
  }
  d.action = ActionType::Turn;
  d.turnAngle =
      normalizeAngle(detail::angleToOpponentGoal(state.ball, field) - state.robot.rotation);
  if (candidates.empty()) return;

  double bestValue = std::numeric_limits<double>::infinity();
  for (const auto* ev : candidates) bestValue = std::min(bestValue, ev->meanPotential);
  std::vector<const ActionEvaluation*> best;
  for (const auto* ev : candidates)
    if (ev->meanPotential <= bestValue + 1e-12) best.push_back(ev);
  if (best.empty()) return;  // every candidate's value is +inf
  const auto* chosen = best.size() == 1 ? best.front() : best[rng.below(best.size())];
  if (chosen->type != ActionType::None) {
    d.action = chosen->type;
    d.turnAngle = 0.0;
  }
}

}  // namespace

Decision decide(const WorldState& state, const FieldGeometry& field, const DecisionParams& params,
                const PotentialField& potential, Rng& rng) {
  Decision d;
  d.evaluations.reserve(params.kicks.size() + 1);
  d.evaluations.push_back(
      simulateAction(state, KickAction{}, params.samples, field, potential, params, rng));
  for (const KickAction& k : params.kicks)
    d.evaluations.push_back(
        simulateAction(state, k, params.samples, field, potential, params, rng));

  switch (params.algorithm) {
    case Algorithm::Simulation:
      applySimulation(state, field, d, params, rng);
      break;
    case Algorithm::TurnStrategy:
      detail::applyTurnStrategy(state, field, params, potential, rng, d);
      break;
    case Algorithm::Legacy:
      detail::applyLegacy(state, field, params, potential, d);
      break;
  }
  return d;
}

namespace detail {

double angleToOpponentGoal(const Vec2& ball, const FieldGeometry& field) {
  return std::atan2(-ball.y(), field.xOpponentGoal - ball.x());
}

}  // namespace detail
}  // namespace kicklab::core
