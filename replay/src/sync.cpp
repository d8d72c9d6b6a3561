#include "kicklab/replay/sync.h"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "kick_rules_file.h"
#include "kicklab/db/database.h"
#include "kicklab/log/log_analysis.h"
#include "kicklab/replay/gc_events.h"
#include "kicklab/replay/presets.h"
#include "kicklab/video/audio.h"
#include "kicklab/video/whistle_detector.h"

namespace kicklab::replay {
namespace fs = std::filesystem;

namespace {

constexpr int kAudioRate = 16000;  // enough for the 2–4 kHz whistle band

core::Status store(db::Database& db, std::int64_t robotLogId, const SyncResult& r) {
  db::SyncResult s;
  s.robotLogId = robotLogId;
  s.offsetMs = r.offset * 1000.0;
  s.drift = r.drift;
  s.method = r.method;
  s.residualMs = r.rms * 1000.0;
  s.anchorsJson = anchorsToJson(r);
  if (auto id = db.addSyncResult(s); !id) return core::Error{id.error()};
  return core::Ok{};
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
  auto rules = loadKickRules();
  if (!rules) return core::Error{rules.error()};
  return logMoments(path, *rules);
}

core::Result<std::vector<VideoMoment>> detectVideoWhistles(const fs::path& path) {
  return detectVideoWhistles(std::vector<fs::path>{path});
}

core::Result<std::vector<VideoMoment>> detectVideoWhistles(const std::vector<fs::path>& chapters) {
  if (chapters.empty()) return core::Error{"no video file"};
  const fs::path& path = chapters.front();
  const auto decode = [&]() -> video::Result<video::AudioTrack> {
    if (chapters.size() == 1) return video::decodeAudioMono(path.string(), kAudioRate);
    // The chapters' audio on the one clock of the recording: every chapter's whistles count.
    std::vector<std::string> files;
    for (const auto& c : chapters) files.push_back(c.string());
    auto recording = video::openRecording(files);
    if (!recording) return video::Error{recording.error()};
    return video::decodeAudioMono(*recording, kAudioRate);
  };
  auto audio = decode();
  if (!audio) return core::Error{audio.error()};
  auto coarse = video::detectWhistles(*audio);
  if (!coarse) return core::Error{path.string() + ": " + coarse.error()};
  const auto onsets = video::refineWhistleOnsets(*audio, std::move(*coarse));
  std::vector<VideoMoment> out;
  double strongest = 1e-9;
  for (const auto& o : onsets) strongest = std::max(strongest, o.strength);
  for (const auto& o : onsets) out.push_back({o.time, "whistle", o.strength / strongest});
  return out;
}

core::Result<std::vector<RobotSync>> syncGames(db::Database& db, const SyncOptions& options) {
  auto games = db.games();
  if (!games) return core::Error{games.error()};
  const auto rules = loadKickRules();
  if (!rules) return core::Error{rules.error()};
  std::vector<RobotSync> out;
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
      for (const auto& c : videos->front().chapters) chapters.push_back(c.path);
      auto whistles = detectVideoWhistles(chapters);
      if (!whistles) {
        if (options.report) options.report(whistles.error());
      } else {
        videoMoments = *whistles;
        if (options.report)
          options.report("game " + game.name + ": " + std::to_string(whistles->size()) +
                         " whistles in " + videos->front().path +
                         (chapters.size() > 1 ? " (" + std::to_string(chapters.size()) +
                                                    " chapter files, one clock)"
                                              : ""));
      }
    }
    auto files = db.gameFiles(game.id);
    if (!files) return core::Error{files.error()};
    std::optional<GcPlacement> gcPlacement;
    for (const auto& f : *files) {
      if (f.kind != "gc_log") continue;
      auto gc = gameControllerMoments(f.path, videoMoments, options.operatorDelay);
      if (!gc) {
        if (options.report) options.report(gc.error());
        continue;
      }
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
                       " GameController events on the video clock from " + f.path + " (" +
                       gc->basis + ")");
      videoMoments.insert(videoMoments.end(), gc->moments.begin(), gc->moments.end());
      if (!gcPlacement) gcPlacement = std::move(*gc);
    }

    for (const auto& l : *logs) {
      RobotSync rs{l.id, game.name, l.path, l.playerNumber, std::nullopt, ""};
      auto moments = logMoments(l.path, *rules);
      if (!moments) {
        rs.error = moments.error();
      } else {
        auto fit = autoSync(*moments, videoMoments, options.whistleLatency);
        if (fit && gcPlacement && fit->basis.find("game-state") != std::string::npos) {
          // The states are placed through the GameController log: its own placement on the
          // video adds to the packet range.
          fit->uncertainty = std::hypot(fit->uncertainty, gcPlacement->uncertainty);
          fit->basis += "; GameController on the video: " + gcPlacement->basis;
        }
        if (!fit) {
          rs.error = l.path + ": " + fit.error();
        } else if (auto s = store(db, l.id, *fit); !s) {
          rs.error = s.error();
        } else {
          rs.result = std::move(*fit);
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

core::Result<SyncResult> syncManually(db::Database& db, std::int64_t robotLogId,
                                      const std::vector<std::pair<double, double>>& points) {
  std::vector<SyncAnchor> anchors;
  for (const auto& [logTime, videoTime] : points)
    anchors.push_back({logTime, videoTime, "manual", 1.0});
  // Manual points are trusted: no outlier rejection.
  auto fit = fitSync(std::move(anchors), 1e9);
  if (!fit) return fit;
  fit->method = "manual";
  if (auto s = store(db, robotLogId, *fit); !s) return core::Error{s.error()};
  return fit;
}

}  // namespace kicklab::replay
