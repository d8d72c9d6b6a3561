#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "kicklab/db/database.h"
#include "kicklab/pipeline/sync.h"
#include "kicklab/pipeline/sync_check.h"

namespace kicklab::cli {
namespace {

nlohmann::json toJson(const pipeline::RobotSync& r) {
  nlohmann::json j{{"robot_log_id", r.robotLogId},
                   {"game", r.gameName},
                   {"log", r.logPath},
                   {"robot", r.playerNumber}};
  if (!r.result) {
    j["error"] = r.error;
    return j;
  }
  const pipeline::SyncResult& s = *r.result;
  int used = 0;
  for (const auto& a : s.anchors) used += a.used;
  j["offset_s"] = s.offset;
  j["drift_ppm"] = s.drift * 1e6;
  j["method"] = s.method;
  j["residual_ms"] = s.rms * 1000.0;
  j["uncertainty_ms"] = s.uncertainty * 1000.0;
  j["basis"] = s.basis;
  j["anchors_used"] = used;
  j["anchors"] = nlohmann::json::parse(pipeline::anchorsToJson(s));
  if (!r.kept.empty()) j["kept_stored"] = r.kept;
  return j;
}

void printTable(const std::vector<pipeline::RobotSync>& rows) {
  std::printf("%-22s %5s %14s %10s %8s %12s %8s %s\n", "game", "robot", "offset s", "drift ppm",
              "anchors", "residual ms", "± ms", "method: basis");
  for (const auto& r : rows) {
    if (!r.result) {
      std::printf("%-22s %5d  failed: %s\n", r.gameName.c_str(), r.playerNumber, r.error.c_str());
      continue;
    }
    const pipeline::SyncResult& s = *r.result;
    int used = 0;
    for (const auto& a : s.anchors) used += a.used;
    char anchors[32];
    std::snprintf(anchors, sizeof anchors, "%d/%zu", used, s.anchors.size());
    std::printf("%-22s %5d %14.3f %10.1f %8s %12.1f %8.0f %s%s%s\n", r.gameName.c_str(),
                r.playerNumber, s.offset, s.drift * 1e6, anchors, s.rms * 1000.0,
                s.uncertainty * 1000.0, s.method.c_str(), s.basis.empty() ? "" : ": ",
                s.basis.c_str());
  }
}

}  // namespace

void addSyncCommand(CLI::App& app, int& exitCode) {
  struct Options {
    std::string db, game, media;
    bool json = false, replaceBetter = false;
    double latency = 0.067;
    double operatorDelay = 0.65;
    std::int64_t log = 0;
    std::vector<std::string> points;
    std::vector<std::string> truths;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("sync", "Synchronise every robot log with its game's video");
  cmd->add_option("--db", opt->db, "KickLab database: a file or a postgresql:// URI")
      ->required()
      ->check(keptDatabase());
  cmd->add_option("--game", opt->game, "Only this game");
  addMediaOption(cmd, opt->media);
  cmd->add_flag("--json", opt->json, "Print JSON (with every anchor and its residual)");
  cmd->add_option("--whistle-latency", opt->latency,
                  "s from a whistle's start to the robot's detection frame")
      ->capture_default_str()
      ->check(finiteRange(0.0, 1.0));
  cmd->add_option("--operator-delay", opt->operatorDelay,
                  "s from a whistle to the operator's PLAYING/goal entry in the GameController, "
                  "on average")
      ->capture_default_str()
      ->check(finiteRange(0.0, 3.0));
  auto* log = cmd->add_option("--log", opt->log, "Manual sync: the robot log id (see --json)");
  cmd->add_option("--point", opt->points,
                  "Manual sync point LOG_SECONDS=VIDEO_SECONDS (repeat: 1 fixes the offset, 2+ "
                  "also the drift)")
      ->needs(log);
  cmd->add_option("--check-against", opt->truths,
                  "A truth file (the demo's truth.json shape): print each log's true error "
                  "beside its ± (repeatable, one per game)");
  cmd->add_flag("--replace-better", opt->replaceBetter,
                "Store every new automatic result, even where the stored one is better or manual");
  cmd->callback([opt, log, &exitCode] {
    const auto fail = [&exitCode](const std::string& m, int code = 1) {
      std::cerr << "replay sync: " << m << "\n";
      exitCode = code;
    };
    // Manual points are checked before the database is opened: a usage error changes nothing.
    std::vector<std::pair<double, double>> points;
    for (const auto& p : opt->points) {
      double l = 0, v = 0;
      char rest = 0;
      if (std::sscanf(p.c_str(), "%lf=%lf%c", &l, &v, &rest) != 2)
        return fail("--point " + p + ": expected LOG_SECONDS=VIDEO_SECONDS", kUsageExit);
      points.emplace_back(l, v);
    }
    const bool manual = log->count() > 0;
    if (manual && points.empty()) return fail("--log needs at least one --point", kUsageExit);
    if (auto bad = pipeline::checkManualPoints(points); !bad.empty())
      return fail("--point: " + bad + "; nothing stored", kUsageExit);
    auto media = mediaLocator(opt->media);
    if (!media) return fail(media.error(), kUsageExit);
    std::vector<pipeline::SyncTruth> truths;
    for (const auto& path : opt->truths) {
      auto t = pipeline::loadSyncTruth(path);
      if (!t) return fail(t.error() + "; nothing synchronised");
      truths.push_back(std::move(*t));
    }
    auto db = db::Database::open(opt->db, openMode(db::OpenMode::kExisting));
    if (!db) return fail(db.error());
    if (!truths.empty()) {
      auto games = db->games();
      if (!games) return fail(games.error());
      for (const auto& t : truths) {
        const bool known = std::any_of(games->begin(), games->end(), [&](const db::Game& g) {
          return g.name == t.game && (opt->game.empty() || g.name == opt->game);
        });
        if (!known)
          return fail(t.file + ": game '" + t.game + "' is not " +
                      (opt->game.empty() ? "in " + db->path() : "the --game synchronised") +
                      "; nothing synchronised");
      }
    }
    std::vector<pipeline::RobotSync> rows;
    if (manual) {
      auto r = pipeline::syncManually(*db, opt->log, points);
      if (!r) return fail(r.error());
      rows.push_back({opt->log, "", "", 0, *r, "", "", ""});
    } else {
      pipeline::SyncOptions o;
      o.game = opt->game;
      o.whistleLatency = opt->latency;
      o.operatorDelay = opt->operatorDelay;
      o.replaceBetter = opt->replaceBetter;
      o.media = &*media;
      if (!opt->json) o.report = [](const std::string& line) { std::cerr << line << "\n"; };
      auto r = pipeline::syncGames(*db, o);
      if (!r) return fail(r.error());
      rows = std::move(*r);
    }
    for (const auto& r : rows)
      if (!r.kept.empty()) std::cerr << "replay sync: " << r.kept << "\n";
    std::vector<pipeline::SyncCheck> checks;
    if (!truths.empty()) {
      std::map<std::int64_t, std::pair<double, double>> spans;
      for (const auto& r : rows) {
        auto l = db->robotLog(r.robotLogId);
        if (!l) return fail(l.error());
        if (*l) spans[r.robotLogId] = {(*l)->beginMs / 1000.0, (*l)->endMs / 1000.0};
      }
      checks = pipeline::checkSync(rows, truths, spans);
      for (const auto& t : truths) {
        const bool any =
            std::any_of(checks.begin(), checks.end(),
                        [&](const pipeline::SyncCheck& c) { return c.game == t.game; });
        if (!any)
          return fail(t.file + ": no synchronised robot log of game '" + t.game +
                      "' is one of its robots (the new sync results are stored)");
      }
    }
    if (opt->json) {
      nlohmann::json all = nlohmann::json::array();
      for (const auto& r : rows) {
        auto j = toJson(r);
        for (const auto& c : checks)
          if (c.log == r.logPath && c.game == r.gameName) {
            j["true_error_ms"] = c.errorMs;
            j["covered"] = c.covered();
          }
        all.push_back(std::move(j));
      }
      std::cout << all.dump(2) << "\n";
    } else {
      printTable(rows);
      if (!truths.empty()) std::cout << "\n" << pipeline::formatSyncChecks(checks);
    }
    // A log that failed, whose new result was not stored, or whose game's GameController log
    // could not be used: an input problem reported.
    for (const auto& r : rows)
      if (!r.result || !r.kept.empty() || !r.gcProblem.empty()) exitCode = 3;
  });
}

}  // namespace kicklab::cli
