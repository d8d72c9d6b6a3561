#include "kicklab/experiments/strategies.h"

#include <cmath>

#include "kicklab/base/parallel_for.h"

namespace kicklab::experiments {

StrategiesResult runStrategiesExperiment(const StrategiesConfig& config,
                                         const core::FieldGeometry& field,
                                         const core::DecisionParams& normal,
                                         const core::DecisionParams& turn,
                                         const core::PotentialField& potential, std::uint64_t seed,
                                         int threads) {
  StrategiesResult result;
  const int reps = std::max(config.repetitions, 1);
  result.repetitions = reps;
  // Start positions on a grid centred on the field, at least 0.25 m inside the lines.
  const auto axis = [&](double extent) {
    const int n = static_cast<int>(std::floor(2.0 * (extent - 0.25) / config.step + 1e-9)) + 1;
    std::vector<double> v;
    for (int i = 0; i < n; ++i) v.push_back((i - 0.5 * (n - 1)) * config.step);
    return v;
  };
  const std::vector<double> xs = axis(field.xOpponentGoal), ys = axis(field.ySideline);
  for (double rot : config.rotationsDeg)
    for (double y : ys)
      for (double x : xs) {
        StrategyCell c;
        c.x = x;
        c.y = y;
        c.rotationDeg = rot;
        result.cells.push_back(c);
      }

  // One task per (cell, repetition) keeps both cores busy on small grids.
  struct Run {
    core::sim::ScoreRun normal, turn;
  };
  std::vector<Run> runs(result.cells.size() * size_t(reps));
  base::parallelFor(runs.size(), threads, [&](size_t task) {
    const StrategyCell& c = result.cells[task / size_t(reps)];
    core::Pose2D start;
    start.translation = {c.x, c.y};
    start.rotation = core::degToRad(c.rotationDeg);
    const std::uint64_t s = core::Rng::deriveSeed(seed, task);
    core::Rng a(s), b(s);
    runs[task].normal =
        core::sim::timeToScore(start, start.translation, field, normal, potential, config.sim, a);
    runs[task].turn =
        core::sim::timeToScore(start, start.translation, field, turn, potential, config.sim, b);
  });

  for (size_t i = 0; i < result.cells.size(); ++i) {
    StrategyCell& c = result.cells[i];
    for (int r = 0; r < reps; ++r) {
      const Run& run = runs[i * size_t(reps) + size_t(r)];
      c.meanTimeNormal += (run.normal.scored ? run.normal.time : config.sim.maxTime) / reps;
      c.meanTimeTurn += (run.turn.scored ? run.turn.time : config.sim.maxTime) / reps;
      c.meanKicksNormal += double(run.normal.kicks) / reps;
      c.meanKicksTurn += double(run.turn.kicks) / reps;
      c.scoredNormal += run.normal.scored ? 1.0 / reps : 0.0;
      c.scoredTurn += run.turn.scored ? 1.0 / reps : 0.0;
    }
  }
  return result;
}

}  // namespace kicklab::experiments
