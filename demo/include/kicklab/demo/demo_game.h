#pragma once
// The bundled synthetic match: plays game halves in core/sim and writes what a competition
// leaves behind, in the log-archive layout of DESIGN.md §3:
//   <out>/<game>/game_logs/<player>_<number>_<NaoXXXX>_<yymmdd-hhmm>/game.log   (home robots)
//   <out>/<game>/game_logs/<...>/labels-truth.json   (synthetic ground-truth labels, annotator
//                                                    "truth", in the labeling tool's format of
//                                                    labels_io.h, written from the log's runs)
//   <out>/<game>/gc_logs/gc_<yymmdd-hhmm>.yaml        (GameController 3 log)
//   <out>/<game>/videos/<game>.mp4                    (H.264 + AAC, starts at READY), or
//   <out>/<game>/videos/GH010042.MP4, GH020042.MP4, ... (the same video as GoPro chapters)
//   <out>/<game>/truth.json                           (clock offsets/drifts, kicks, outcomes,
//   labels)
// Deterministic for a seed. Needs a QGuiApplication (offscreen is fine) for rendering.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "kicklab/core/decision.h"
#include "kicklab/core/result.h"

namespace kicklab::demo {

struct DemoVideoSettings {
  int width = 1280;
  int height = 720;
  int gop = 120;
  std::string x264Preset = "ultrafast";
  int crf = 26;
  /// 1: one file <game>.mp4. N > 1 (at most 99): N GoPro chapter files (demoChapterName), the
  /// video cut at frame boundaries into N nearly equal parts, the sound continuous across them.
  int chapters = 1;
};

/// The file name of chapter `chapter` (1-based) of the demo's video: "GH" + 2-digit chapter +
/// the file number 0042, e.g. "GH020042.MP4".
std::string demoChapterName(int chapter);

struct DemoGameSpec {
  std::string name;                 ///< folder name, e.g. "RC15-demo-half1"
  std::string group;                ///< group tag the demo imports it with ("old", "new")
  core::DecisionParams home, away;  ///< decision presets of the logged team and the opponent
  std::uint64_t seed = 1;
  double minutes = 3.0;  ///< PLAYING time of the half
  /// Whose logging conventions the robots follow. 2015 (the thesis' GO15/RC15 games): no
  /// WhistlePercept, robots learn every state from GameController packets; 2019: robots hear
  /// whistles and log them, as NaoTH does from 2018 on.
  std::string logStyle = "2015";  ///< "2015" or "2019"
  /// Which program's GameController log: "java" (the Java program of RoboCup 2015, its text
  /// log), "gc3" (GameController 3 YAML) or "auto": java for the 2015 style, gc3 for 2019.
  std::string gcLog = "auto";
};

/// Called with (game name, fraction done in [0, 1]).
using DemoProgress = std::function<void(const std::string&, double)>;

/// Writes one game into `outDir / spec.name`. Errors name the file that could not be written.
core::Status generateDemoGame(const DemoGameSpec& spec, const DemoVideoSettings& video,
                              const std::filesystem::path& outDir, const DemoProgress& progress);

/// The default demo: the same opponent (legacy) against a home team deciding with `legacy`
/// (group "old", game "GO15-demo-half1") and with `rc15` (group "new", game "RC15-demo-half1").
/// Presets come from dataDir(). Returns the games written.
core::Result<std::vector<DemoGameSpec>> defaultDemoGames(std::uint64_t seed, double minutes,
                                                         const std::string& logStyle = "2015",
                                                         const std::string& gcLog = "auto");

}  // namespace kicklab::demo
