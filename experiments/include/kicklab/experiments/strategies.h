#pragma once
// Thesis section 4.2 / Figures 4.3, 4.4: time to score on an empty field from start positions,
// the simulation-based decision against the turn strategy, in the abstract 2D simulator of
// core/sim/score_time.h.

#include <cstdint>
#include <vector>

#include "kicklab/core/decision.h"
#include "kicklab/core/sim/score_time.h"

namespace kicklab::experiments {

struct StrategiesConfig {
  double step = 1.0;  ///< spacing of start positions (m), grid centred, >= 0.25 m inside the lines
  std::vector<double> rotationsDeg{0.0, 90.0, 180.0};
  int repetitions = 100;
  core::sim::ScoreTimeParams sim;
  double significantSeconds = 5.0;  ///< the ±5 s classes of Figure 4.3
};

/// One start state, averaged over the repetitions, per strategy.
struct StrategyCell {
  double x = 0.0, y = 0.0, rotationDeg = 0.0;
  /// Mean time to score (s) over all runs; a run without a goal counts as sim.maxTime.
  double meanTimeNormal = 0.0, meanTimeTurn = 0.0;
  double meanKicksNormal = 0.0, meanKicksTurn = 0.0;  ///< kick motions
  double scoredNormal = 0.0, scoredTurn = 0.0;        ///< share of runs that scored
};

struct StrategiesResult {
  std::vector<StrategyCell> cells;
  int repetitions = 0;
};

/// Runs both strategies from every start (ball at the start, robot at the ball with the
/// rotation). `normal` and `turn` are complete parameter sets (Simulation / TurnStrategy); cell i
/// repetition r uses Rng(deriveSeed(seed, i * repetitions + r)) for each strategy, so both
/// strategies see the same seeds and the result does not depend on `threads`.
StrategiesResult runStrategiesExperiment(const StrategiesConfig& config,
                                         const core::FieldGeometry& field,
                                         const core::DecisionParams& normal,
                                         const core::DecisionParams& turn,
                                         const core::PotentialField& potential, std::uint64_t seed,
                                         int threads);

}  // namespace kicklab::experiments
