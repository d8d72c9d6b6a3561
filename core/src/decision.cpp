#include "kicklab/core/decision.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "decision_internal.h"
#include "fast_math.h"
#include "kicklab/core/ball.h"
#include "rng_internal.h"

namespace kicklab::core {

int ActionEvaluation::sampleCount() const {
  int n = 0;
  for (const int c : counts) n += c;
  return n;
}

void ActionEvaluation::dropSamples() {
  std::vector<Vec2>().swap(ends);
  std::vector<SampleLabel>().swap(labels);
}

double ActionEvaluation::share(SampleLabel l) const {
  const int n = sampleCount();
  return n == 0 ? 0.0 : double(counts[static_cast<int>(l)]) / double(n);
}

double ActionEvaluation::inPlayShare() const {
  return share(SampleLabel::Infield) + share(SampleLabel::GoalOpp) + share(SampleLabel::Collision);
}

namespace {

// Per-thread scratch for the potentials of one action's samples: PotentialField::values() takes
// Eigen arrays, and allocating three of them per action cost more than the simulation itself.
struct SampleScratch {
  Eigen::ArrayXd xs, ys, pot;
};

SampleScratch& sampleScratch(Eigen::Index n) {
  thread_local SampleScratch scratch;
  if (scratch.xs.size() != n) {
    scratch.xs.resize(n);
    scratch.ys.resize(n);
  }
  return scratch;
}

}  // namespace

ActionEvaluation simulateAction(const WorldState& state, const KickAction& a, int samples,
                                const FieldGeometry& field, const PotentialField& potential,
                                const DecisionParams& params, Rng& rng) {
  ActionEvaluation ev;
  ev.type = a.type;
  const bool inPlayOnly = params.averaging == Averaging::InPlay;
  if (a.type == ActionType::None) {
    // The ball stays: every sample is the same point, so evaluate it once.
    const int n = std::max(samples, 1);
    const ClippedTrajectory t = clipTrajectory(state.ball, state.ball, field, state.obstacles);
    const SampleLabel label = classifyPosition(t.end, field);
    ev.ends.assign(n, t.end);
    ev.labels.assign(n, label);
    ev.counts[static_cast<int>(label)] = n;
    ev.meanPotential = !inPlayOnly || isInPlayOrGoal(label)
                           ? potential.value(t.end)
                           : std::numeric_limits<double>::infinity();
  } else {
    const int n = samples;
    ev.ends.resize(n);
    ev.labels.resize(n);
    SampleScratch& scratch = sampleScratch(n);
    const double bx = state.ball.x(), by = state.ball.y();
    const double toDistance = 1.0 / (2.0 * params.rollingResistance * kGravity);
    const detail::SinCos base = detail::sinCos(state.robot.rotation + a.angle);
    // No goal frame, post or obstacle within reach of a path whose ends both stay this far from
    // the ground lines: such samples need no collision test (clipTrajectory's own shortcut).
    const double clearX = field.xOpponentGoal - field.postRadius - field.ballRadius;
    const bool noObstacles = state.obstacles.empty();
    // Samples go in chunks through passes over small arrays: the polynomial and log/sqrt passes
    // then run as SIMD and the long per-sample dependency chain no longer bounds the loop.
    constexpr Eigen::Index K = detail::kChunk;
    alignas(32) double u1[K], th1[K], s1[K], c1[K], th2[K], s2[K], c2[K], speed[K];
    std::uint64_t q1[K], q2[K];
    for (int i0 = 0; i0 < n; i0 += int(K)) {
      const int m = std::min<int>(int(K), n - i0);
      // One Box–Muller pair per sample (as Rng::normal() builds it): u1 sets the radius; the
      // second draw's top two bits the quadrant and 52 more bits the angle within it.
      std::uint64_t raw[2 * K];
      detail::fillRaw(rng, raw, 2 * m);
      for (int j = 0; j < m; ++j) {
        const std::uint64_t r1 = raw[2 * j];
        const std::uint64_t r2 = raw[2 * j + 1];
        u1[j] = 1.0 - static_cast<double>(r1 >> 11) * 0x1.0p-53;
        const double f =
            static_cast<double>((r2 >> 10) & ((std::uint64_t{1} << 52) - 1)) * 0x1.0p-52;
        th1[j] = (f - 0.5) * 1.57079632679489661923;
        q1[j] = r2 >> 62;
      }
      Eigen::Map<Eigen::ArrayXd> radius(u1, m);
      radius = (-2.0 * radius.log()).sqrt();
      detail::sinCosReduced(th1, s1, c1, m);
      // The cosine part perturbs the speed, the sine part the direction.
      for (int j = 0; j < m; ++j) {
        const detail::SinCos z = detail::toQuadrant(q1[j], s1[j], c1[j]);
        speed[j] = std::max(a.speed + a.speedStd * (u1[j] * z.cos), 0.0);
        std::int64_t q = 0;
        th2[j] = detail::reduceQuadrant(a.angleStd * (u1[j] * z.sin), q);
        q2[j] = static_cast<std::uint64_t>(q);
      }
      detail::sinCosReduced(th2, s2, c2, m);
      for (int j = 0; j < m; ++j) {
        const int i = i0 + j;
        const detail::SinCos d = detail::toQuadrant(q2[j], s2[j], c2[j]);
        const double dist = speed[j] * speed[j] * toDistance;
        const double cosDir = base.cos * d.cos - base.sin * d.sin;
        const double sinDir = base.sin * d.cos + base.cos * d.sin;
        Vec2 end(bx + dist * cosDir, by + dist * sinDir);
        SampleLabel label;
        if (noObstacles && std::abs(bx) < clearX && std::abs(end.x()) < clearX) {
          // classifyPosition()'s answer for a point between the lines, without the call.
          label = std::abs(end.y()) <= field.ySideline ? SampleLabel::Infield
                                                       : classifyPosition(end, field);
        } else {
          const ClippedTrajectory t = clipTrajectory(state.ball, end, field, state.obstacles);
          end = t.end;
          label = classifySample(t, field);
        }
        scratch.xs[i] = end.x();
        scratch.ys[i] = end.y();
        ev.ends[i] = end;
        ev.labels[i] = label;
        ++ev.counts[static_cast<int>(label)];
      }
    }

    potential.values(scratch.xs, scratch.ys, scratch.pot);
    double sum = 0.0;
    int used = 0;
    for (int i = 0; i < n; ++i) {
      if (!inPlayOnly || isInPlayOrGoal(ev.labels[i])) {
        sum += scratch.pot[i];
        ++used;
      }
    }
    ev.meanPotential = used > 0 ? sum / used : std::numeric_limits<double>::infinity();
  }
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
