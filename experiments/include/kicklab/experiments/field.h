#pragma once
// Thesis eq. 3.25: the grounded potential field P(x, y) = T_goal(x, y) − T_goal(−x, y), where
// T_goal is the shortest time to score from (x, y) over all robot rotations in the abstract 2D
// simulator (core/sim/score_time.h), computed on a grid that is symmetric in x.

#include <cstdint>

#include "kicklab/config/grid_potential_file.h"
#include "kicklab/core/decision.h"
#include "kicklab/core/sim/score_time.h"

namespace kicklab::experiments {

struct GroundedFieldConfig {
  double step = 0.1;    ///< grid spacing (m); must divide the field length and width
  int rotations = 36;   ///< robot rotations tried per cell (evenly spaced)
  int repetitions = 1;  ///< runs per rotation (the time is their mean)
  core::sim::ScoreTimeParams sim;
};

struct GroundedField {
  config::GridData timeToGoal;  ///< T_goal (s) per cell
  config::GridData
      potential;  ///< eq. 3.25 (s); negative = closer to scoring than the mirrored point
};

/// Cell i uses Rng(deriveSeed(seed, i)); independent of `threads`.
GroundedField computeGroundedField(const GroundedFieldConfig& config,
                                   const core::FieldGeometry& field,
                                   const core::DecisionParams& params,
                                   const core::PotentialField& potential, std::uint64_t seed,
                                   int threads);

}  // namespace kicklab::experiments
