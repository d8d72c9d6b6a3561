#include "kicklab/pipeline/sync.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "kicklab/config/kick_rules_file.h"
#include "kicklab/config/presets.h"
#include "kicklab/db/database.h"
#include "kicklab/log/log_analysis.h"
#include "kicklab/media/media.h"
#include "kicklab/pipeline/gc_choice.h"
#include "kicklab/pipeline/gc_events.h"
#include "kicklab/pipeline/media.h"

namespace kicklab::pipeline {
namespace fs = std::filesystem;

namespace {

constexpr int kAudioRate = 16000;  // enough for the 2–4 kHz whistle band

core::Status store(db::Database& db, std::int64_t robotLogId, const SyncResult& r,
                   int videoWhistles) {
  db::SyncResult s;
  s.robotLogId = robotLogId;
  s.offsetMs = r.offset * 1000.0;
  s.drift = r.drift;
  s.method = r.method;
  s.residualMs = r.rms * 1000.0;
  s.anchorsJson = anchorsToJson(r);
  s.basis = r.basis;
  s.uncertaintyMs = r.uncertainty * 1000.0;
  s.videoWhistles = videoWhistles;
  if (auto id = db.addSyncResult(s); !id) return core::Error{id.error()};
  return core::Ok{};
}

int usedAnchors(const std::vector<SyncAnchor>& anchors) {
  return static_cast<int>(
      std::count_if(anchors.begin(), anchors.end(), [](const SyncAnchor& a) { return a.used; }));
}

// "residual 0.5 ms, 4 anchors, 2 video whistles" (whistles left out when unknown).
std::string describe(double residualMs, int anchors, int whistles) {
  char text[96];
  std::snprintf(text, sizeof text, "residual %.1f ms, %d anchors", residualMs, anchors);
  return std::string(text) +
         (whistles >= 0 ? ", " + std::to_string(whistles) + " video whistles" : std::string());
}

}  // namespace

std::string anchorsToJson(const SyncResult& r) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : r.anchors)
    a.push_back({{"kind", x.kind},
                 {"log_s", x.logTime},
                 {"video_s", x.videoTime},
                 {"residual_ms", x.residual * 1000.0},
                 {"weight", x.weight},
                 {"used", x.used}});
  return a.dump();
}

std::vector<SyncAnchor> anchorsFromJson(const std::string& text) {
  std::vector<SyncAnchor> out;
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_array()) return out;
  for (const auto& a : j) {
    if (!a.is_object() || !a.contains("kind") || !a["kind"].is_string() || !a.contains("log_s") ||
        !a["log_s"].is_number() || !a.contains("video_s") || !a["video_s"].is_number())
      continue;
    SyncAnchor x;
    x.kind = a["kind"].get<std::string>();
    x.logTime = a["log_s"].get<double>();
    x.videoTime = a["video_s"].get<double>();
    x.residual = a.value("residual_ms", 0.0) / 1000.0;
    x.weight = a.value("weight", 1.0);
    x.used = a.value("used", true);
    out.push_back(std::move(x));
  }
  return out;
}

namespace {

// Whistles heard in the video that `fit` rests on: its used whistle anchors, and the whistles
// that placed the GameController log on the video when GameController anchors are used.
int videoWhistlesOf(const SyncResult& fit, const std::optional<GcPlacement>& gc) {
  int whistles = 0;
  bool usesGc = false;
  for (const auto& a : fit.anchors) {
    if (!a.used) continue;
    whistles += a.kind == "whistle";
    usesGc = usesGc || a.kind.rfind("gc:", 0) == 0;
  }
  return whistles + (usesGc && gc ? gc->whistlesPaired : 0);
}

// Why the stored result is clearly better than the new automatic one (issue 14), or "" when it
// is not. In order: a manual sync is kept; then more video whistles win (the evidence that ties
// the log to the video), then more used anchors; with equal evidence a residual less than half
// (and 1 ms) of the new one's wins. Anything else lets the new result in.
std::string storedIsBetter(const db::SyncResult& stored, const SyncResult& fresh,
                           int freshWhistles) {
  const int storedAnchors = usedAnchors(anchorsFromJson(stored.anchorsJson));
  const int freshAnchors = usedAnchors(fresh.anchors);
  const std::string versus =
      " (" + describe(stored.residualMs, storedAnchors, stored.videoWhistles) + " against " +
      describe(fresh.rms * 1000.0, freshAnchors, freshWhistles) + ")";
  if (stored.method == "manual") return "the stored manual sync" + versus;
  if (stored.videoWhistles >= 0 && stored.videoWhistles != freshWhistles)
    return stored.videoWhistles > freshWhistles ? "the stored sync, on more video whistles" + versus
                                                : "";
  if (storedAnchors != freshAnchors)
    return storedAnchors > freshAnchors ? "the stored sync, on more anchors" + versus : "";
  if (stored.residualMs + 1.0 < fresh.rms * 1000.0 / 2.0)
    return "the stored sync, with a much smaller residual" + versus;
  return "";
}

// A stored result as the model's SyncResult (what `sync` reports when it keeps it).
SyncResult fromStored(const db::SyncResult& stored) {
  SyncResult r;
  r.offset = stored.offsetMs / 1000.0;
  r.drift = stored.drift;
  r.method = stored.method;
  r.rms = stored.residualMs / 1000.0;
  r.uncertainty = stored.uncertaintyMs / 1000.0;
  r.basis = "stored result kept" + (stored.basis.empty() ? "" : ": " + stored.basis);
  r.anchors = anchorsFromJson(stored.anchorsJson);
  return r;
}

core::Result<std::vector<LogMoment>> logMoments(const fs::path& path, const log::KickRules& rules) {
  auto reader = log::LogReader::open(path);
  if (!reader) return core::Error{reader.error()};
  std::vector<LogMoment> moments;
  for (std::uint32_t ms : log::heardWhistles(*reader)) moments.push_back({ms / 1000.0, "whistle"});
  const log::LogAnalysis analysis = log::analyzeLog(*reader, rules);
  std::string state;
  for (const auto& s : analysis.states) {
    if (!s.gameState.empty() && s.gameState != state) {
      if (!state.empty()) moments.push_back({s.timeMs / 1000.0, "state:" + s.gameState});
      state = s.gameState;
    }
  }
  std::sort(moments.begin(), moments.end(),
            [](const LogMoment& a, const LogMoment& b) { return a.time < b.time; });
  return moments;
}

}  // namespace

core::Result<std::vector<LogMoment>> readLogMoments(const fs::path& path) {
  auto rules = config::loadKickRules();
  if (!rules) return core::Error{rules.error()};
  return logMoments(path, *rules);
}

core::Result<std::vector<VideoMoment>> detectVideoWhistles(const fs::path& path) {
  return detectVideoWhistles(std::vector<fs::path>{path});
}

core::Result<std::vector<VideoMoment>> detectVideoWhistles(const std::vector<fs::path>& chapters) {
  if (chapters.empty()) return core::Error{"no video file"};
  auto loaded = media::load();
  if (!loaded) return core::Error{chapters.front().string() + ": " + loaded.error()};
  std::vector<std::string> files;
  for (const auto& c : chapters) files.push_back(c.string());
  const auto onsets = (*loaded)->whistles(files, kAudioRate);
  if (!onsets) return core::Error{onsets.error()};
  std::vector<VideoMoment> out;
  double strongest = 1e-9;
  for (const auto& o : *onsets) strongest = std::max(strongest, o.strength);
  for (const auto& o : *onsets) out.push_back({o.time, "whistle", o.strength / strongest});
  return out;
}

core::Result<std::vector<RobotSync>> syncGames(db::Database& db, const SyncOptions& options) {
  auto games = db.games();
  if (!games) return core::Error{games.error()};
  const auto rules = config::loadKickRules();
  if (!rules) return core::Error{rules.error()};
  std::vector<RobotSync> out;
  MediaLocator storedPaths;
  MediaLocator& media = options.media != nullptr ? *options.media : storedPaths;
  // Whistles are found by the media module: without it nothing is synchronised, rather than
  // results that lack every video anchor.
  for (const auto& game : *games) {
    if (!options.game.empty() && game.name != options.game) continue;
    auto videos = db.videos(game.id);
    if (!videos) return core::Error{videos.error()};
    if (videos->empty()) continue;
    if (auto loaded = media::load(); !loaded)
      return core::Error{loaded.error() + " (needed for the video of game " + game.name + ")"};
    break;
  }
  bool found = false;
  for (const auto& game : *games) {
    if (!options.game.empty() && game.name != options.game) continue;
    found = true;
    auto videos = db.videos(game.id);
    if (!videos) return core::Error{videos.error()};
    auto logs = db.robotLogs(game.id);
    if (!logs) return core::Error{logs.error()};

    std::vector<VideoMoment> videoMoments;
    if (videos->empty()) {
      if (options.report)
        options.report("game " + game.name + ": no video; only video-start anchors");
    } else {
      std::vector<fs::path> chapters;
      std::string missing;
      for (const auto& c : videos->front().chapters) {
        auto local = media.locate(mediaRef(c));
        if (!local) {
          missing = local.error();
          break;
        }
        chapters.push_back(*local);
      }
      auto whistles = missing.empty() ? detectVideoWhistles(chapters)
                                      : core::Result<std::vector<VideoMoment>>(
                                            core::Error{missing + " (no video whistles)"});
      if (!whistles) {
        if (options.report) options.report(whistles.error());
      } else {
        videoMoments = *whistles;
        if (options.report)
          options.report("game " + game.name + ": " + std::to_string(whistles->size()) +
                         " whistles in " + chapters.front().string() +
                         (chapters.size() > 1 ? " (" + std::to_string(chapters.size()) +
                                                    " chapter files, one clock)"
                                              : ""));
      }
    }
    // Each robot log's moments, read once: for the choice of the GameController log (when the
    // game has several) and for its own fit below.
    std::map<std::int64_t, core::Result<std::vector<LogMoment>>> momentsOf;
    const auto moments = [&](const db::RobotLog& l) -> const core::Result<std::vector<LogMoment>>& {
      auto it = momentsOf.find(l.id);
      if (it == momentsOf.end()) {
        auto local = media.locate(mediaRef(l));
        it = momentsOf
                 .emplace(l.id,
                          local ? logMoments(*local, *rules)
                                : core::Result<std::vector<LogMoment>>(core::Error{local.error()}))
                 .first;
      }
      return it->second;
    };
    std::optional<GcPlacement> gcPlacement;
    std::string gcProblem;  // the GameController log could not be used: an input problem
    auto choice =
        chooseGcLog(db, game, media, moments, options.report, "(no GameController anchors)");
    if (!choice) return core::Error{choice.error()};
    if (options.report && !choice->line.empty()) options.report(choice->line);
    if (choice->storedPath.empty() && !choice->line.empty()) gcProblem = choice->line;
    if (choice->storedPath.empty() && !choice->problems.empty())
      gcProblem = choice->problems.front();
    if (!choice->storedPath.empty()) {
      auto gc = gameControllerMoments(choice->path, videoMoments, options.operatorDelay);
      if (!gc) {
        gcProblem = gc.error() + " (synced without it)";
        if (options.report) options.report(gcProblem);
      } else {
        if (options.report && !gc->problems.empty()) {
          // One line, not one per malformed entry: the first with its place, and the count.
          options.report(gc->problems.front() +
                         (gc->problems.size() > 1
                              ? " (and " + std::to_string(gc->problems.size() - 1) +
                                    " more malformed entries, skipped)"
                              : " (skipped)"));
        }
        if (options.report)
          options.report("game " + game.name + ": " + std::to_string(gc->moments.size()) +
                         " GameController events on the video clock from " + choice->path.string() +
                         " (" + gc->basis + ")");
        videoMoments.insert(videoMoments.end(), gc->moments.begin(), gc->moments.end());
        gcPlacement = std::move(*gc);
      }
    }

    for (const auto& l : *logs) {
      RobotSync rs{l.id, game.name, l.path, l.playerNumber, std::nullopt, "", "", gcProblem};
      const auto& logMomentsOfL = moments(l);
      if (!logMomentsOfL) {
        rs.error = logMomentsOfL.error();
      } else {
        // Entries of whole seconds (Java logs) widen every state change's lag window by 1 s.
        auto fit = autoSync(*logMomentsOfL, videoMoments, options.whistleLatency, 0.4,
                            0.5 + (gcPlacement ? gcPlacement->resolution : 0.0));
        if (fit && gcPlacement && fit->basis.find("game-state") != std::string::npos) {
          // The states are placed through the GameController log: its own placement on the
          // video adds to the packet range.
          fit->uncertainty = std::hypot(fit->uncertainty, gcPlacement->uncertainty);
          fit->basis += "; GameController on the video: " + gcPlacement->basis;
        }
        if (!fit) {
          rs.error = l.path + ": " + fit.error();
        } else {
          const int whistles = videoWhistlesOf(*fit, gcPlacement);
          auto stored = db.latestSync(l.id);
          if (!stored) return core::Error{stored.error()};
          const std::string better =
              *stored && !options.replaceBetter ? storedIsBetter(**stored, *fit, whistles) : "";
          if (!better.empty()) {
            rs.kept = l.path + " (robot " + std::to_string(l.playerNumber) + "): kept " + better +
                      "; --replace-better stores the new one";
            rs.result = fromStored(**stored);
          } else if (auto s = store(db, l.id, *fit, whistles); !s) {
            rs.error = s.error();
          } else {
            rs.result = std::move(*fit);
          }
        }
      }
      if (!rs.error.empty() && options.report) options.report(rs.error);
      out.push_back(std::move(rs));
    }
  }
  if (!found && !options.game.empty())
    return core::Error{db.path() + ": no game named '" + options.game + "'"};
  return out;
}

std::string checkManualPoints(const std::vector<std::pair<double, double>>& points) {
  const auto text = [](double l, double v) {
    char t[64];
    std::snprintf(t, sizeof t, "%g=%g", l, v);
    return std::string(t);
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto [l, v] = points[i];
    if (!std::isfinite(l) || !std::isfinite(v) || l < 0 || v < 0 || l > kMaxPointSeconds ||
        v > kMaxPointSeconds)
      return "sync point " + text(l, v) + ": times must be finite seconds in [0, " +
             std::to_string(static_cast<long>(kMaxPointSeconds)) + "]";
    for (std::size_t j = 0; j < i; ++j) {
      const auto [l0, v0] = points[j];
      if (l == l0 && v == v0) return "sync point " + text(l, v) + " is given twice";
      if (l == l0)
        return "sync points " + text(l0, v0) + " and " + text(l, v) +
               " contradict: one log time, two video times";
      if (v == v0)
        return "sync points " + text(l0, v0) + " and " + text(l, v) +
               " contradict: two log times, one video time";
    }
  }
  return "";
}

core::Result<SyncResult> syncManually(db::Database& db, std::int64_t robotLogId,
                                      const std::vector<std::pair<double, double>>& points) {
  // Checked here, not left to the foreign key: the user gets the id, not SQLite's words.
  auto log = db.robotLog(robotLogId);
  if (!log) return core::Error{log.error()};
  if (!*log)
    return core::Error{db.path() + ": no robot log with id " + std::to_string(robotLogId) +
                       " (replay sync --json lists the ids)"};
  if (auto bad = checkManualPoints(points); !bad.empty()) return core::Error{bad};
  std::vector<SyncAnchor> anchors;
  for (const auto& [logTime, videoTime] : points)
    anchors.push_back({logTime, videoTime, "manual", 1.0});
  // Manual points are trusted: no outlier rejection.
  auto fit = fitSync(std::move(anchors), 1e9);
  if (!fit) return fit;
  fit->method = "manual";
  if (auto s = store(db, robotLogId, *fit, -1); !s) return core::Error{s.error()};
  return fit;
}

}  // namespace kicklab::pipeline
