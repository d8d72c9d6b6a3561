#pragma once
// Thesis section 4.1 / Figure 4.2: how stable is the decision for a given number of samples per
// action? For every state of a grid (robot at the ball, all rotations) decide R times and count
// the states whose most frequent decision has less than half of the votes.

#include <cstdint>
#include <vector>

#include "kicklab/core/decision.h"

namespace kicklab::experiments {

struct SamplesConfig {
  double step = 0.2;  ///< grid spacing in x and y (m), from the ground line to the other
  double rotationStepDeg = 20.0;
  int repetitions = 100;  ///< R decisions per state and sample count
  std::vector<int> sampleCounts{1, 5, 10, 20, 30, 50, 100, 200};
  double unstableBelow = 0.5;  ///< a state is unstable when its top decision has < this share
};

struct SamplesResult {
  std::vector<int> sampleCounts;
  std::vector<int> unstable;  ///< per sample count: states with an unstable decision
  /// Per sample count: mean share of the most frequent decision over all states.
  std::vector<double> meanTopShare;
  int states = 0;
  int nx = 0, ny = 0, rotations = 0;
  /// Per sample count and state (index = (iy * nx + ix) * rotations + ir): top decision share.
  std::vector<std::vector<float>> topShare;
};

/// The grid: x from -xOpponentGoal to +xOpponentGoal, y from -ySideline to +ySideline (both
/// inclusive), rotations from 0 in steps. State i uses Rng(Rng::deriveSeed(seed, i)) for all its
/// decisions; `threads` only changes the speed.
SamplesResult runSamplesExperiment(const SamplesConfig& config, const core::FieldGeometry& field,
                                   const core::DecisionParams& params,
                                   const core::PotentialField& potential, std::uint64_t seed,
                                   int threads);

}  // namespace kicklab::experiments
