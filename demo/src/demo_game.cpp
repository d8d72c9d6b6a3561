#include "kicklab/demo/demo_game.h"
#include "kicklab/config/defaults.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "audio_track.h"
#include "gc_log_writer.h"
#include "java_gc_log_writer.h"
#include "kicklab/config/presets.h"
#include "kicklab/core/sim/game.h"
#include "kicklab/labels/io.h"
#include "kicklab/media/media.h"
#include "robot_log.h"

namespace kicklab::demo {
namespace fs = std::filesystem;
using core::sim::GameSimulator;
using core::sim::Team;
using nlohmann::json;

namespace {

constexpr std::array<const char*, 5> kPlayers{"Anna", "Bert", "Carl", "Dora", "Emil"};
constexpr int kAudioRate = 48000;
constexpr int kDemoTake = 42;  // the GoPro file number of the demo's chaptered video

// Which scheme group a default label key belongs to, in the labeling tool's JSON.
const char* labelGroup(std::string_view key) {
  static const std::map<std::string_view, const char*> groups{
      {"badView", "basisLabels"},           {"nokick", "basisLabels"},
      {"delocalized", "basisLabels"},       {"noBall", "basisLabels"},
      {"moved", "situationLabels"},         {"touch", "situationLabels"},
      {"pushed", "situationLabels"},        {"fall", "situationLabels"},
      {"balldirection", "situationLabels"}, {"oppgoal", "resultLabels"},
      {"sideOut", "resultLabels"},          {"ownOut", "resultLabels"},
      {"oppOut", "resultLabels"},           {"ballToOwnGoal", "resultLabels"},
      {"ballToOppGoal", "resultLabels"}};
  return groups.at(key);
}

core::sim::GameConfig gameConfig(const DemoGameSpec& spec) {
  core::sim::GameConfig c;
  c.home = spec.home;
  c.away = spec.away;
  c.playSeconds = spec.minutes * 60.0;
  c.seed = spec.seed;
  c.gameController.robotsHearWhistles = spec.logStyle != "2015";
  return c;
}

core::Status writeJson(const fs::path& path, const json& j) {
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  out.close();
  if (!out) return core::Error{path.string() + ": cannot write"};
  return core::Ok{};
}

struct RobotFolder {
  std::string folder;  // game_logs/<player>_<number>_<NaoXXXX>_<yymmdd-hhmm>
  demo::RobotClock clock;
};

}  // namespace

std::string demoChapterName(int chapter) {
  char name[16];
  std::snprintf(name, sizeof name, "GH%02d%04d.MP4", std::clamp(chapter, 1, 99), kDemoTake);
  return name;
}

core::Status generateDemoGame(const DemoGameSpec& spec, const DemoVideoSettings& videoSettings,
                              const fs::path& outDir, const DemoProgress& progress) {
  const auto style = log::parseLogStyle(spec.logStyle);
  if (!style) return core::Error{"log style '" + spec.logStyle + "': expected 2015 or 2019"};
  if (spec.gcLog != "auto" && spec.gcLog != "java" && spec.gcLog != "gc3")
    return core::Error{"GameController log '" + spec.gcLog + "': expected auto, java or gc3"};
  const bool javaGcLog =
      spec.gcLog == "java" || (spec.gcLog == "auto" && *style == log::LogStyle::Naoth2015);
  const fs::path dir = outDir / spec.name;
  std::error_code ec;
  fs::remove_all(dir, ec);
  for (const char* sub : {"game_logs", "gc_logs", "videos"}) fs::create_directories(dir / sub, ec);
  if (ec) return core::Error{dir.string() + ": cannot create folder: " + ec.message()};

  // Pass 1: play the half once for what must be known up front (whistles for the sound track,
  // the GameController log, kick outcomes). The simulation is deterministic, so pass 2 replays it.
  const core::sim::GameConfig config = gameConfig(spec);
  GameSimulator truthRun(config);
  core::sim::CycleSnapshot snap;
  int cycles = 0;
  std::vector<double> cycleTimes;
  while (truthRun.step(snap)) {
    ++cycles;
    cycleTimes.push_back(snap.time);
  }
  double videoStart = 0.0;
  for (const auto& c : truthRun.stateChanges())
    if (c.state == core::sim::GameState::Ready) {
      videoStart = c.time;
      break;
    }
  // The video as one file, or as GoPro chapters cut at frame boundaries (each its own file and
  // encoder, starting on a keyframe, as the camera writes them).
  const auto videoFrames = static_cast<std::int64_t>(std::count_if(
      cycleTimes.begin(), cycleTimes.end(), [&](double t) { return t + 1e-9 >= videoStart; }));
  const int chapterCount = std::clamp(videoSettings.chapters, 1, 99);
  std::vector<std::string> videoFiles;
  std::vector<std::int64_t> chapterFirst;
  for (int c = 0; c < chapterCount; ++c) {
    videoFiles.push_back(chapterCount == 1 ? spec.name + ".mp4" : demoChapterName(c + 1));
    chapterFirst.push_back(videoFrames * c / chapterCount);
  }
  chapterFirst.push_back(videoFrames);

  core::Rng clockRng(core::Rng::deriveSeed(spec.seed, 0xC10C));
  const std::string stamp = "150720-1400";
  std::vector<RobotFolder> robots;
  std::vector<demo::RobotLog> logs;
  for (int n = 1; n <= 5; ++n) {
    RobotFolder r;
    r.folder = std::string("game_logs/") + kPlayers[n - 1] + "_" + std::to_string(n) + "_Nao02" +
               std::to_string(20 + n) + "_" + stamp;
    r.clock.bootTime = -clockRng.uniform(60.0, 900.0);
    r.clock.drift = clockRng.uniform(-40e-6, 40e-6);
    r.clock.phase = clockRng.uniform(0.0, 1.0 / config.cyclesPerSecond);
    r.clock.frameBase =
        static_cast<std::uint32_t>(std::lround(-r.clock.bootTime * config.cyclesPerSecond));
    auto log = demo::RobotLog::create(dir / r.folder / "game.log", r.clock, *style,
                                      core::Rng::deriveSeed(spec.seed, 0xB0D7 + n));
    if (!log) return core::Error{log.error()};
    logs.push_back(std::move(*log));
    robots.push_back(r);
  }

  const double gcStart = -clockRng.uniform(30.0, 120.0);
  // The GameController log as the program of the style's year wrote it (spec.gcLog): 2015 the
  // Java program's text log (whole seconds), 2019 style a GameController 3 YAML log. gcZero is
  // the true time of the log's own time 0.
  double gcZero = gcStart;
  if (javaGcLog) {
    core::Rng wallRng(core::Rng::deriveSeed(spec.seed, 0x1A7A));
    // 2015-07-20 14:00 local time, with the milliseconds of whenever Start was pressed.
    const double wallStart = 1437400800.0 + std::floor(wallRng.uniform(0.0, 1000.0)) / 1000.0;
    auto file = demo::writeJavaGcLog(dir / "gc_logs", truthRun, {gcStart, wallStart},
                                     {"Berlin United", "Red"}, {"Nao-Team HTWK", "Blue"});
    if (!file) return core::Error{file.error()};
    gcZero = file->zeroTime;
  } else if (auto s = demo::writeGcLog(dir / "gc_logs" / ("gc_" + stamp + ".yaml"), truthRun,
                                       {gcStart, "2015-07-20T14:00:00Z"}, "NaoTH", "Opponents");
             !s) {
    return s;
  }

  std::vector<double> whistleVideoTimes;
  for (const auto& w : truthRun.whistles()) whistleVideoTimes.push_back(w.time - videoStart);

  video::EncoderSettings es;
  es.width = videoSettings.width;
  es.height = videoSettings.height;
  es.fps = config.cyclesPerSecond;
  es.gop = videoSettings.gop;
  es.preset = videoSettings.x264Preset;
  es.crf = videoSettings.crf;
  es.audioSampleRate = kAudioRate;
  // Drawn and encoded in the video and chart module (media.h).
  auto loaded = media::load();
  if (!loaded) return core::Error{loaded.error()};
  auto video =
      (*loaded)->openDemoVideo((dir / "videos" / videoFiles[0]).string(), es, config.field);
  if (!video) return core::Error{video.error()};
  int chapter = 0;
  std::int64_t videoFrame = 0;
  AudioSynth audio(whistleVideoTimes, core::Rng::deriveSeed(spec.seed, 0xA0D10));
  std::vector<float> chunk(kAudioRate / config.cyclesPerSecond);

  // Pass 2: write every robot's frames and, from READY on, the video with its sound.
  GameSimulator game(config);
  int cycle = 0;
  while (game.step(snap)) {
    for (int n = 0; n < 5; ++n)
      if (auto s = logs[n].write(snap.cycle, snap.time, snap.robots[n]); !s)
        return core::Error{(dir / robots[n].folder / "game.log").string() + ": " + s.error()};
    if (snap.time + 1e-9 >= videoStart) {
      if (videoFrame == chapterFirst[static_cast<size_t>(chapter) + 1] &&
          chapter + 1 < chapterCount) {
        ++chapter;
        if (auto s = (*video)->nextChapter(
                (dir / "videos" / videoFiles[static_cast<size_t>(chapter)]).string());
            !s)
          return core::Error{s.error()};
      }
      ++videoFrame;
      if (auto s = (*video)->addFrame(snap); !s) return core::Error{s.error()};
      audio.generate(chunk.data(), chunk.size());
      if (auto s = (*video)->addAudio(chunk.data(), chunk.size()); !s)
        return core::Error{s.error()};
    }
    if (progress && cycle % 300 == 0) progress(spec.name, double(cycle) / cycles);
    ++cycle;
  }
  if (auto s = (*video)->finish(); !s) return core::Error{s.error()};
  for (auto& l : logs)
    if (auto s = l.close(); !s) return s;

  // Ground truth, and the labels a careful annotator would give, as the labeling tool's JSON.
  json truth;
  truth["game"] = spec.name;
  truth["group"] = spec.group;
  truth["home_preset"] = spec.home.name;
  truth["away_preset"] = spec.away.name;
  truth["seed"] = spec.seed;
  truth["minutes"] = spec.minutes;
  truth["log_style"] = spec.logStyle;
  truth["note"] = "synthetic ground truth of a simulated game; labels by annotator 'truth'";
  json chaptersJson = json::array();
  for (int c = 0; c < chapterCount; ++c)
    chaptersJson.push_back({{"path", "videos/" + videoFiles[static_cast<size_t>(c)]},
                            {"first_frame", chapterFirst[static_cast<size_t>(c)]},
                            {"frames", chapterFirst[static_cast<size_t>(c) + 1] -
                                           chapterFirst[static_cast<size_t>(c)]}});
  truth["video"] = {{"path", "videos/" + videoFiles[0]},
                    {"fps", config.cyclesPerSecond},
                    {"frames", videoFrames},
                    {"chapters", chaptersJson},
                    {"start_true_time_s", videoStart}};
  truth["whistles_video_s"] = whistleVideoTimes;
  // t_video = t_gc + offset for the GameController log's own clock; and each whistled entry's
  // delay after its whistle (the operator's reaction), for judging sync from 2015 logs.
  json reactions = json::array();
  for (const auto& c : truthRun.stateChanges())  // a goal's READY is the goal's own entry
    if (c.gcTime > c.time && c.state != core::sim::GameState::Ready)
      reactions.push_back(c.gcTime - c.time);
  for (const auto& g : truthRun.goals()) reactions.push_back(g.gcTime - g.time);
  truth["gc_log"] = {{"format", javaGcLog ? "java-2015" : "gc3"},
                     {"video_offset_s", gcZero - videoStart},
                     {"operator_delays_s", reactions}};
  json goals = json::array();
  for (const auto& g : truthRun.goals())
    goals.push_back(
        {{"video_s", g.time - videoStart}, {"scorer", g.scorer == Team::Home ? "home" : "away"}});
  truth["goals"] = goals;
  truth["outs"] = truthRun.outs();
  // What the referee called (the GameController log has the entered ones, gc_s on its clock).
  const auto side = [](Team t) { return t == Team::Home ? "home" : "away"; };
  json setPlays = json::array();
  for (const auto& c : truthRun.setPlays())
    setPlays.push_back({{"video_s", c.time - videoStart},
                        {"set_play", core::sim::setPlayName(c.kind)},
                        {"side", side(c.team)},
                        {"out", core::labelName(c.out)},
                        {"entered", c.entered},
                        {"gc_s", c.gcTime - gcZero}});
  truth["set_plays"] = setPlays;
  json fouls = json::array();
  for (const auto& f : truthRun.pushingFouls()) {
    const auto& k = truthRun.kicks()[static_cast<std::size_t>(f.kick)];
    fouls.push_back({{"video_s", f.time - videoStart},
                     {"side", side(f.offender)},
                     {"player", f.player},
                     {"kick_robot", k.number},
                     {"kick_begin_frame", robots[k.number - 1].clock.frameBase + k.beginCycle},
                     {"entered", f.entered},
                     {"gc_s", f.gcTime - gcZero}});
  }
  truth["pushing_fouls"] = fouls;
  // The truth labels per robot, by the first frame of their kick.
  std::vector<std::map<std::uint32_t, labels::LabeledInterval>> truthLabels(5);
  json kicks = json::array();
  for (const auto& k : truthRun.kicks()) {
    const RobotFolder& r = robots[k.number - 1];
    json labels = json::object();
    const std::uint32_t begin = r.clock.frameBase + k.beginCycle;
    const std::uint32_t end = r.clock.frameBase + k.endCycle;
    labels::LabeledInterval& grouped = truthLabels[k.number - 1][begin];
    grouped.type = labels::toolTypeOfAction(std::string(core::actionName(k.action)));
    grouped.comment = "synthetic ground truth";
    for (const auto& [key, value] : k.labels(config.field)) {
      labels[std::string(key)] = value;
      if (!value) continue;
      const std::string_view group = labelGroup(key);
      (group == "basisLabels"       ? grouped.basis
       : group == "situationLabels" ? grouped.situation
                                    : grouped.result)
          .push_back(std::string(key));
    }
    kicks.push_back({{"robot", k.number},
                     {"log", r.folder + "/game.log"},
                     {"action", core::actionName(k.action)},
                     {"begin_frame", begin},
                     {"end_frame", end},
                     {"video_s", k.beginCycle / double(config.cyclesPerSecond) - videoStart},
                     {"missed", k.missed},
                     {"pushed", k.pushed},
                     {"fell", k.fell},
                     {"goal", k.goal},
                     {"out", k.out ? std::string(core::labelName(*k.out)) : ""},
                     {"labels", labels}});
  }
  truth["kicks"] = kicks;
  json robotsJson = json::array();
  for (int n = 0; n < 5; ++n) {
    const auto& c = robots[n].clock;
    robotsJson.push_back({{"number", n + 1},
                          {"player", kPlayers[n]},
                          {"log", robots[n].folder + "/game.log"},
                          {"offset_s", c.videoOffset(videoStart) - c.phase},
                          {"drift", c.videoDrift()},
                          {"drift_ppm", c.videoDrift() * 1e6},
                          {"first_frame", c.frameBase}});
    // The truth labels as the labeling tool's file: the log's runs, read back as the tool does.
    const fs::path logPath = dir / robots[n].folder / "game.log";
    auto runs = labels::logRuns(logPath);
    if (!runs) return core::Error{runs.error()};
    std::vector<labels::LabeledInterval> intervals;
    std::size_t placed = 0;
    for (labels::LogRun& run : *runs) {
      const auto it = truthLabels[n].find(static_cast<std::uint32_t>(run.firstFrame));
      if (it != truthLabels[n].end() && it->second.type == run.interval.type) {
        run.interval.basis = it->second.basis;
        run.interval.situation = it->second.situation;
        run.interval.result = it->second.result;
        run.interval.comment = it->second.comment;
        ++placed;
      }
      run.interval.hasLabels = true;
      intervals.push_back(std::move(run.interval));
    }
    if (placed != truthLabels[n].size()) {
      return core::Error{logPath.string() + ": " + std::to_string(truthLabels[n].size() - placed) +
                         " simulated kicks are not kick events of the written log"};
    }
    const fs::path labelsPath = dir / robots[n].folder / "labels-truth.json";
    std::ofstream out(labelsPath, std::ios::binary | std::ios::trunc);
    out << labels::intervalsToJson(intervals);
    out.close();
    if (!out) return core::Error{labelsPath.string() + ": cannot write"};
  }
  truth["robots"] = robotsJson;
  if (progress) progress(spec.name, 1.0);
  return writeJson(dir / "truth.json", truth);
}

core::Result<std::vector<DemoGameSpec>> defaultDemoGames(std::uint64_t seed, double minutes,
                                                         const std::string& style,
                                                         const std::string& gcLog) {
  auto legacy = config::loadPreset(config::kBaselinePreset);
  if (!legacy) return core::Error{legacy.error()};
  auto rc15 = config::loadPreset(config::kDefaultPreset);
  if (!rc15) return core::Error{rc15.error()};
  std::vector<DemoGameSpec> games;
  games.push_back({"GO15-demo-half1", "old", *legacy, *legacy, seed, minutes, style, gcLog});
  games.push_back({"RC15-demo-half1", "new", *rc15, *legacy, seed + 1, minutes, style, gcLog});
  return games;
}

}  // namespace kicklab::demo
