// Reconstruction and indexing throughput on a synthetic in-memory log (synthetic_game.h),
// and import's work on one robot log file named by KICKLAB_BENCH_LOG (e.g. a demo half's
// game.log; skipped when unset). Reported as items (frames) per second.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <map>

#include "kicklab/base/batch_allocator.h"
#include "kicklab/base/content_hash.h"
#include "kicklab/log/log_analysis.h"
#include "synthetic_game.h"

namespace kicklab::log {
namespace {

const std::string& syntheticLog(std::uint32_t filler) {
  static std::map<std::uint32_t, std::string> logs;
  auto& bytes = logs[filler];
  if (bytes.empty()) {
    LogWriter out(bytes);
    if (!bench::writeSyntheticGame(out, 18000, filler).ok()) std::abort();
  }
  return bytes;
}

// Full reconstruction: FrameInfo + BehaviorStateSparse + every symbol, per frame.
void BM_ReconstructBehavior(benchmark::State& state) {
  const auto reader = LogReader::fromBuffer("bench.log", syntheticLog(0));
  std::size_t frames = 0;
  double checksum = 0;
  const auto x = std::make_shared<std::optional<SymbolRef>>();
  for (auto _ : state) {
    frames += forEachBehaviorFrame(reader, [&](const FrameRef&, const BehaviorFrame& f) {
      if (!*x) *x = f.model->findSymbol("robot_pose.x");
      checksum += f.decimal(**x) + static_cast<double>(f.activeOptions.size());
    });
  }
  benchmark::DoNotOptimize(checksum);
  state.SetItemsProcessed(static_cast<std::int64_t>(frames));
}
BENCHMARK(BM_ReconstructBehavior)->Unit(benchmark::kMillisecond);

// Reconstruction plus LoggedState, BallModel/RobotPose decode and kick events (what import does).
void BM_AnalyzeLog(benchmark::State& state) {
  const auto reader = LogReader::fromBuffer("bench.log", syntheticLog(0));
  const auto rules = KickRules::naoth2015();
  std::size_t frames = 0;
  for (auto _ : state) {
    const auto a = analyzeLog(reader, rules);
    frames += a.states.size();
    benchmark::DoNotOptimize(a.events.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(frames));
}
BENCHMARK(BM_AnalyzeLog)->Unit(benchmark::kMillisecond);

// Indexing only (entry headers), with realistic frame sizes; bytes/s comparable to memcpy.
void BM_BuildIndex(benchmark::State& state) {
  const std::string& bytes = syntheticLog(3000);
  std::size_t frames = 0;
  for (auto _ : state) {
    const LogIndex index = buildIndex(bytes, "bench.log", {});
    frames += index.frames().size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(frames));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_BuildIndex)->Unit(benchmark::kMillisecond);

// As replay's main() does, before any benchmark allocates.
const bool kReusesFreedMemory = (base::keepFreedMemoryForReuse(), true);

const char* benchLog() {
  return std::getenv("KICKLAB_BENCH_LOG");
}

// Opening (reading and indexing) a log file, as every command that reads a log does.
void BM_OpenLogFile(benchmark::State& state) {
  if (benchLog() == nullptr) return state.SkipWithError("KICKLAB_BENCH_LOG not set");
  std::size_t frames = 0;
  for (auto _ : state) {
    auto reader = LogReader::open(benchLog());
    if (!reader) return state.SkipWithError(reader.error().c_str());
    frames += reader->index().frames().size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(frames));
}
BENCHMARK(BM_OpenLogFile)->Unit(benchmark::kMillisecond);

// What `replay import` does with each robot log: open, analyse keeping the first and last
// state, hash the bytes read. With replay's allocator setting (base/batch_allocator.h, set
// below for the whole benchmark), as in import.
void BM_ImportLogFile(benchmark::State& state) {
  if (benchLog() == nullptr) return state.SkipWithError("KICKLAB_BENCH_LOG not set");
  const auto rules = KickRules::naoth2015();
  std::size_t frames = 0;
  for (auto _ : state) {
    auto reader = LogReader::open(benchLog());
    if (!reader) return state.SkipWithError(reader.error().c_str());
    const auto a = analyzeLog(*reader, rules, {}, KeepStates::kFirstAndLast);
    benchmark::DoNotOptimize(base::contentHash(reader->data()));
    frames += a.stateCount;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(frames));
}
BENCHMARK(BM_ImportLogFile)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace kicklab::log

BENCHMARK_MAIN();
