// One full kick decision as the robot makes it every cycle: rc15 preset (4 kicks × 30 samples,
// plus `none`), the strategic potential of eq. 3.20, no obstacles. Counters: ns per sample
// (decision time / 120 kick samples) and decisions per second, single-threaded.
//
// Run: build/bench/core/kicklab_core_bench [--benchmark_repetitions=5]

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "kicklab/core/decision.h"

namespace kicklab::core {
namespace {

DecisionParams rc15() {
  DecisionParams p;
  p.name = "rc15";
  p.rollingResistance = 0.024;
  p.samples = 30;
  p.t0 = 0.85;
  p.t1 = 0.0;
  p.averaging = Averaging::All;
  p.kicks = {{ActionType::KickShort, 0.78, 0.15, 0.0, degToRad(10)},
             {ActionType::KickLong, 1.02, 0.15, 0.0, degToRad(10)},
             {ActionType::SidekickLeft, 0.75, 0.15, degToRad(85), degToRad(15)},
             {ActionType::SidekickRight, 0.75, 0.15, degToRad(-85), degToRad(15)}};
  return p;
}

WorldState stateAt(double x, double y, double rotDeg) {
  WorldState s;
  s.robot.translation = {x, y};
  s.robot.rotation = degToRad(rotDeg);
  s.ball = {x + 0.15 * std::cos(s.robot.rotation), y + 0.15 * std::sin(s.robot.rotation)};
  return s;
}

void report(benchmark::State& st, int kickSamples) {
  st.counters["ns_per_sample"] =
      benchmark::Counter(double(st.iterations()) * kickSamples,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  st.counters["decisions_per_s"] =
      benchmark::Counter(double(st.iterations()), benchmark::Counter::kIsRate);
}

// A fixed state in midfield: no goal frame within reach, the common case on the robot.
void BM_DecideMidfield(benchmark::State& st) {
  const FieldGeometry field;
  const StrategicPotential potential(field);
  const DecisionParams params = rc15();
  const WorldState state = stateAt(0.5, 0.8, 20);
  Rng rng(1);
  for (auto _ : st) benchmark::DoNotOptimize(decide(state, field, params, potential, rng));
  report(st, 4 * params.samples);
}
BENCHMARK(BM_DecideMidfield);

// Close to the opponent goal: trajectories are tested against the goal frame and posts.
void BM_DecideNearGoal(benchmark::State& st) {
  const FieldGeometry field;
  const StrategicPotential potential(field);
  const DecisionParams params = rc15();
  const WorldState state = stateAt(3.6, 0.3, 10);
  Rng rng(1);
  for (auto _ : st) benchmark::DoNotOptimize(decide(state, field, params, potential, rng));
  report(st, 4 * params.samples);
}
BENCHMARK(BM_DecideNearGoal);

// Decides `states` one after another, round and round, for as long as the benchmark runs.
void decideCycling(benchmark::State& st, const std::vector<WorldState>& states) {
  const FieldGeometry field;
  const StrategicPotential potential(field);
  const DecisionParams params = rc15();
  Rng rng(1);
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(decide(states[i], field, params, potential, rng));
    if (++i == states.size()) i = 0;
  }
  report(st, 4 * params.samples);
}

// States cycling over the whole field (1 m grid, 45° steps): the average over positions.
void BM_DecideFieldGrid(benchmark::State& st) {
  std::vector<WorldState> states;
  for (double x = -4.0; x <= 4.01; x += 1.0)
    for (double y = -2.5; y <= 2.51; y += 1.0)
      for (int r = 0; r < 8; ++r) states.push_back(stateAt(x, y, 45.0 * r));
  decideCycling(st, states);
}
BENCHMARK(BM_DecideFieldGrid);

// The states a `replay run --events decisions --out FILE.csv` decided (their pose_x, pose_y,
// pose_rot_deg, ball_x and ball_y columns), in the file named by $KICKLAB_BENCH_STATES: the
// core's own rate on exactly the work of a run, the baseline of bench/pipeline/competition.sh.
std::vector<WorldState> loggedStates() {
  std::vector<WorldState> states;
  const char* path = std::getenv("KICKLAB_BENCH_STATES");
  if (path == nullptr) return states;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // the header; the columns are replay_run.cpp's
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  const auto column = [&](const char* name) {
    return std::find(header.begin(), header.end(), name) - header.begin();
  };
  const auto px = column("pose_x"), py = column("pose_y"), pr = column("pose_rot_deg"),
             bx = column("ball_x"), by = column("ball_y");
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    for (std::stringstream c(line); std::getline(c, line, ',');) cells.push_back(line);
    if (static_cast<std::ptrdiff_t>(cells.size()) <= std::max({px, py, pr, bx, by})) continue;
    WorldState s;
    s.robot.translation = {std::stod(cells[px]), std::stod(cells[py])};
    s.robot.rotation = degToRad(std::stod(cells[pr]));
    s.ball = {std::stod(cells[bx]), std::stod(cells[by])};
    states.push_back(s);
  }
  return states;
}

void BM_DecideLoggedStates(benchmark::State& st) {
  static const std::vector<WorldState> states = loggedStates();
  if (states.empty()) {
    st.SkipWithError("no states read: set KICKLAB_BENCH_STATES to a replay run --out CSV file");
    return;
  }
  decideCycling(st, states);
  st.counters["states"] = double(states.size());
}
BENCHMARK(BM_DecideLoggedStates);

}  // namespace
}  // namespace kicklab::core

BENCHMARK_MAIN();
