#include "kicklab/experiments/field.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "kicklab/base/parallel_for.h"

namespace kicklab::experiments {

GroundedField computeGroundedField(const GroundedFieldConfig& config,
                                   const core::FieldGeometry& field,
                                   const core::DecisionParams& params,
                                   const core::PotentialField& potential, std::uint64_t seed,
                                   int threads) {
  config::GridData t;
  t.step = config.step;
  t.x0 = -field.xOpponentGoal;
  t.y0 = -field.ySideline;
  t.nx = static_cast<int>(std::lround(2.0 * field.xOpponentGoal / config.step)) + 1;
  t.ny = static_cast<int>(std::lround(2.0 * field.ySideline / config.step)) + 1;
  t.values.assign(size_t(t.nx) * size_t(t.ny), 0.0);
  const int rotations = std::max(config.rotations, 1);
  const int reps = std::max(config.repetitions, 1);

  base::parallelFor(t.values.size(), threads, [&](size_t cell) {
    const int ix = int(cell % size_t(t.nx)), iy = int(cell / size_t(t.nx));
    // Start 1 cm inside the lines so that border cells are on the field.
    const double x =
        std::clamp(t.x0 + ix * t.step, -field.xOpponentGoal + 0.01, field.xOpponentGoal - 0.01);
    const double y =
        std::clamp(t.y0 + iy * t.step, -field.ySideline + 0.01, field.ySideline - 0.01);
    core::Rng rng(core::Rng::deriveSeed(seed, cell));
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0; r < rotations; ++r) {
      core::Pose2D start;
      start.translation = {x, y};
      start.rotation = -std::numbers::pi + 2.0 * std::numbers::pi * r / rotations;
      double sum = 0.0;
      for (int k = 0; k < reps; ++k) {
        const core::sim::ScoreRun run = core::sim::timeToScore(start, start.translation, field,
                                                               params, potential, config.sim, rng);
        sum += run.scored ? run.time : config.sim.maxTime;  // no goal counts as the time limit
      }
      best = std::min(best, sum / reps);
    }
    t.values[cell] = best;
  });

  GroundedField out;
  out.potential = t;
  for (int iy = 0; iy < t.ny; ++iy)
    for (int ix = 0; ix < t.nx; ++ix)
      out.potential.values[size_t(iy) * t.nx + ix] =
          t.values[size_t(iy) * t.nx + ix] - t.values[size_t(iy) * t.nx + (t.nx - 1 - ix)];
  out.timeToGoal = std::move(t);
  return out;
}

}  // namespace kicklab::experiments
