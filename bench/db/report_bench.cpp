// Report generation on the thesis-sized data set (359 labeled kicks): building the statistics,
// Markdown, and the HTML report with its Qt-drawn charts.

#include <benchmark/benchmark.h>

#include <cstdlib>

#include "kicklab/labels/scheme.h"
#include "kicklab/report/report.h"

namespace {

using kicklab::db::Database;

Database thesisSized() {
  auto db = Database::open(":memory:");
  if (!db) std::abort();
  auto scheme = kicklab::labels::ensureLabelScheme(*db, "default15");
  if (!scheme) std::abort();
  const char* combos[][3] = {{"moved", "balldirection", "ballToOppGoal"},
                             {"moved", "balldirection", "sideOut"},
                             {"moved", "pushed", "fall"},
                             {"nokick", "delocalized", "badView"}};
  for (int group = 0; group < 2; ++group) {
    kicklab::db::Game g;
    g.name = group == 0 ? "rc15" : "go15";
    g.half = 1;
    g.groupTag = group == 0 ? "new" : "old";
    const auto gid = *db->upsertGame(g);
    kicklab::db::RobotLog log;
    log.gameId = gid;
    log.path = g.name + "/game.log";
    const auto lid = *db->upsertRobotLog(log);
    const int n = group == 0 ? 163 : 196;
    for (int i = 0; i < n; ++i) {
      kicklab::db::KickEvent e;
      e.robotLogId = lid;
      e.beginFrame = 100 * i;
      e.endFrame = e.beginFrame + 30;
      e.poseX = (i % 90) / 10.0 - 4.5;
      e.poseY = (i % 60) / 10.0 - 3.0;
      const auto eid = *db->upsertKickEvent(e);
      const auto& c = combos[(i * 7 + group) % 4];
      if (!db->putAnnotation({eid, "a", "default15"}, {c[0], c[1], c[2]}, "")) std::abort();
    }
  }
  return std::move(db).value();
}

void BM_ReportMarkdown(benchmark::State& state) {
  Database db = thesisSized();
  for (auto _ : state) {
    auto r = kicklab::report::buildReport(db, {});
    if (!r) std::abort();
    benchmark::DoNotOptimize(kicklab::report::formatReportMarkdown(*r));
  }
}
BENCHMARK(BM_ReportMarkdown)->Unit(benchmark::kMillisecond);

void BM_ReportHtml(benchmark::State& state) {
  Database db = thesisSized();
  for (auto _ : state) {
    auto r = kicklab::report::buildReport(db, {});
    if (!r) std::abort();
    auto html = kicklab::report::formatReportHtml(*r);
    if (!html) std::abort();
    benchmark::DoNotOptimize(*html);
  }
}
BENCHMARK(BM_ReportHtml)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
