// One label change committed (its own transaction, audit row, synchronous=FULL in WAL mode) on
// a database file on disk, and (issue 17) the same on a PostgreSQL server database when
// $KICKLAB_BENCH_PG names one (an empty database; bench/db/server_vs_file.sh starts a local
// durable server for it). Reports p50/p99/max latency per change as counters (aim: p99 < 5 ms).
// The file lives in $KICKLAB_BENCH_DIR or the current directory (the disk under test).
// Baseline in the same process: appending 4 KiB to a file and fdatasync()ing it, the least a
// durable commit costs on this disk.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "kicklab/db/database.h"

namespace {

using kicklab::db::Database;

std::filesystem::path benchFile(const char* name) {
  const char* dir = std::getenv("KICKLAB_BENCH_DIR");
  return std::filesystem::path(dir != nullptr ? dir : ".") / name;
}

struct Fixture {
  Database db;
  std::vector<std::int64_t> events;
};

void reportPercentiles(benchmark::State& state, std::vector<double>& ms) {
  if (ms.empty()) return;
  std::sort(ms.begin(), ms.end());
  auto pct = [&](double q) { return ms[std::min(ms.size() - 1, std::size_t(q * ms.size()))]; };
  state.counters["p50_ms"] = pct(0.50);
  state.counters["p99_ms"] = pct(0.99);
  state.counters["max_ms"] = ms.back();
}

// `spec` is a file (recreated) or a server URI (upserts are idempotent, so a database filled by
// an earlier run of the benchmark is reused as it is).
Fixture makeFixture(const std::string& spec, int events, bool syncEveryCommit) {
  if (!kicklab::db::isServerUri(spec)) {
    std::filesystem::remove(spec);
    std::filesystem::remove(spec + "-wal");
    std::filesystem::remove(spec + "-shm");
  }
  kicklab::db::OpenOptions options;
  options.syncEveryCommit = syncEveryCommit;
  auto db = Database::open(spec, options);
  if (!db) std::abort();
  kicklab::db::LabelScheme s;
  s.name = "bench";
  for (int i = 0; i < 15; ++i) {
    s.labels.push_back({"l" + std::to_string(i), kicklab::db::LabelGroup::kSituation, "", "", i});
  }
  if (!db->upsertLabelScheme(s)) std::abort();
  kicklab::db::Game g;
  g.name = "bench";
  g.half = 1;
  const auto gid = *db->upsertGame(g);
  kicklab::db::RobotLog log;
  log.gameId = gid;
  log.path = "bench/game.log";
  const auto lid = *db->upsertRobotLog(log);
  Fixture f{std::move(db).value(), {}};
  auto tx = f.db.begin();
  for (int i = 0; i < events; ++i) {
    kicklab::db::KickEvent e;
    e.robotLogId = lid;
    e.beginFrame = 10 * i;
    e.endFrame = 10 * i + 5;
    e.action = "kick_short";
    f.events.push_back(*f.db.upsertKickEvent(e));
  }
  if (!tx || !tx->commit()) std::abort();
  return f;
}

void measureLabelChanges(benchmark::State& state, Fixture& f) {
  std::vector<double> ms;
  ms.reserve(100000);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto event = f.events[i % f.events.size()];
    const std::string key = "l" + std::to_string((i / f.events.size()) % 15);
    const bool on = ((i / (15 * f.events.size())) % 2) == 0;
    const auto t0 = std::chrono::steady_clock::now();
    auto s = f.db.setLabel({event, "bench", "bench"}, key, on);
    const auto t1 = std::chrono::steady_clock::now();
    if (!s) {
      state.SkipWithError(s.error().c_str());
      break;
    }
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    ++i;
  }
  reportPercentiles(state, ms);
}

void BM_LabelChangeCommitted(benchmark::State& state) {
  const auto file = benchFile("kicklab-bench-labels.db");
  Fixture f = makeFixture(file.string(), 400, state.range(0) != 0);
  measureLabelChanges(state, f);
  std::filesystem::remove(file);
  std::filesystem::remove(file.string() + "-wal");
  std::filesystem::remove(file.string() + "-shm");
}
// Arg 1: synchronous=FULL (default, fsync per commit); arg 0: synchronous=NORMAL.
BENCHMARK(BM_LabelChangeCommitted)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// The same label change on the server ($KICKLAB_BENCH_PG): a round trip per statement over the
// socket and the server's own WAL flush per commit.
void BM_LabelChangeCommittedOnServer(benchmark::State& state) {
  const char* uri = std::getenv("KICKLAB_BENCH_PG");
  if (uri == nullptr) return state.SkipWithError("KICKLAB_BENCH_PG not set (no server)");
  Fixture f = makeFixture(uri, 400, true);
  measureLabelChanges(state, f);
}
BENCHMARK(BM_LabelChangeCommittedOnServer)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_RawFdatasyncBaseline(benchmark::State& state) {
  const auto file = benchFile("kicklab-bench-fsync.tmp");
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) return state.SkipWithError("cannot create the baseline file");
  const std::vector<char> block(4096, 'x');
  std::vector<double> ms;
  for (auto _ : state) {
    if (::write(fd, block.data(), block.size()) != static_cast<ssize_t>(block.size())) {
      state.SkipWithError("write failed");
      break;
    }
    const auto t0 = std::chrono::steady_clock::now();
    if (::fdatasync(fd) != 0) {
      state.SkipWithError("fdatasync failed");
      break;
    }
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  ::close(fd);
  std::filesystem::remove(file);
  reportPercentiles(state, ms);
}
BENCHMARK(BM_RawFdatasyncBaseline)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
