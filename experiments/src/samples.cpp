#include "kicklab/experiments/samples.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "kicklab/base/parallel_for.h"

namespace kicklab::experiments {

namespace {
int gridCount(double extent, double step) {
  return static_cast<int>(std::floor(2.0 * extent / step + 1e-9)) + 1;
}
}  // namespace

SamplesResult runSamplesExperiment(const SamplesConfig& config, const core::FieldGeometry& field,
                                   const core::DecisionParams& params,
                                   const core::PotentialField& potential, std::uint64_t seed,
                                   int threads) {
  SamplesResult result;
  result.sampleCounts = config.sampleCounts;
  result.nx = gridCount(field.xOpponentGoal, config.step);
  result.ny = gridCount(field.ySideline, config.step);
  result.rotations = std::max(1, static_cast<int>(std::lround(360.0 / config.rotationStepDeg)));
  result.states = result.nx * result.ny * result.rotations;
  const size_t counts = config.sampleCounts.size();
  result.topShare.assign(counts, std::vector<float>(size_t(result.states), 0.0f));
  const int reps = std::max(config.repetitions, 1);

  base::parallelFor(size_t(result.states), threads, [&](size_t state) {
    const int ir = int(state % size_t(result.rotations));
    const int cell = int(state / size_t(result.rotations));
    const int ix = cell % result.nx, iy = cell / result.nx;
    core::WorldState s;
    s.ball = {-field.xOpponentGoal + ix * config.step, -field.ySideline + iy * config.step};
    s.robot.translation = s.ball;
    s.robot.rotation = core::degToRad(ir * config.rotationStepDeg);
    core::Rng rng(core::Rng::deriveSeed(seed, state));
    core::DecisionParams p = params;
    for (size_t k = 0; k < counts; ++k) {
      p.samples = config.sampleCounts[k];
      std::array<int, 8> votes{};
      for (int r = 0; r < reps; ++r) {
        const core::Decision d = core::decide(s, field, p, potential, rng);
        ++votes[static_cast<size_t>(d.action)];
      }
      const int top = *std::max_element(votes.begin(), votes.end());
      result.topShare[k][state] = float(double(top) / reps);
    }
  });

  for (size_t k = 0; k < counts; ++k) {
    int unstable = 0;
    double sum = 0.0;
    for (float share : result.topShare[k]) {
      // Votes are integers: compare counts, not rounded shares.
      if (std::lround(double(share) * reps) < config.unstableBelow * reps) ++unstable;
      sum += share;
    }
    result.unstable.push_back(unstable);
    result.meanTopShare.push_back(result.states > 0 ? sum / result.states : 0.0);
  }
  return result;
}

}  // namespace kicklab::experiments
