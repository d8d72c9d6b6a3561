// Issue 4: the generated game imports, its events match truth.json, its video decodes with the
// ffmpeg CLI and its whistles are where truth.json says.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "kicklab/db/database.h"
#include "kicklab/log/log_analysis.h"
#include "kicklab/log/log_reader.h"
#include "kicklab/replay/demo_game.h"
#include "kicklab/replay/import.h"
#include "kicklab/replay/labels_io.h"
#include "kicklab/replay/offscreen_gui.h"
#include "kicklab/replay/presets.h"
#include "kicklab/replay/replay_run.h"
#include "kicklab/replay/sync.h"
#include "kicklab/video/audio.h"
#include "kicklab/video/whistle_detector.h"

namespace kicklab::replay {
namespace fs = std::filesystem;

namespace {

// One short game per log style (generation takes a few seconds). ctest runs every test in its
// own process: the game is generated once into the build tree (in a private folder, then
// renamed into place) and reused by the others. Bump the "-v3" when the generator changes what
// it writes. Returns the folder that holds RC15-test-half1/, or "" when generation failed.
fs::path sharedDemoGame(const std::string& style) {
  ensureOffscreenGui();  // rendering needs Qt's fonts
  const fs::path shared =
      fs::path(KICKLAB_BINARY_DIR) / "test-data" / ("demo-rc15-seed5-v3-" + style);
  if (!fs::exists(shared / "RC15-test-half1" / "truth.json")) {
    const fs::path mine = shared.string() + ".tmp" + std::to_string(getpid());
    fs::remove_all(mine);
    auto rc15 = loadPreset("rc15");
    auto legacy = loadPreset("legacy");
    if (!rc15 || !legacy) return {};
    DemoGameSpec spec{"RC15-test-half1", "new", *rc15, *legacy, 5, 1.5, style};
    DemoVideoSettings video;
    video.width = 320;
    video.height = 180;
    if (!generateDemoGame(spec, video, mine, {})) return {};
    std::error_code ec;
    fs::rename(mine, shared, ec);  // fails harmlessly when another process was first
    if (ec) fs::remove_all(mine);
  }
  return fs::exists(shared / "RC15-test-half1" / "truth.json") ? shared : fs::path();
}

// The 2019 style: robots hear whistles and log WhistlePercepts.
class DemoGame : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = sharedDemoGame("2019");
    status_ = dir_.empty() ? "generation failed" : "";
    if (!status_.empty()) return;
    std::ifstream in(game() / "truth.json");
    truth_ = nlohmann::json::parse(in);
  }
  static fs::path game() { return dir_ / "RC15-test-half1"; }

  static inline fs::path dir_;
  static inline std::string status_;
  static inline nlohmann::json truth_;
};

}  // namespace

TEST_F(DemoGame, WritesTheArchiveLayout) {
  ASSERT_EQ(status_, "");
  EXPECT_TRUE(fs::exists(game() / "videos" / "RC15-test-half1.mp4"));
  EXPECT_EQ(std::distance(fs::directory_iterator(game() / "gc_logs"), fs::directory_iterator{}), 1);
  EXPECT_EQ(truth_["robots"].size(), 5u);
  for (const auto& r : truth_["robots"]) {
    EXPECT_TRUE(fs::exists(game() / r["log"].get<std::string>()));
    EXPECT_LT(std::abs(r["drift_ppm"].get<double>()), 45.0);
  }
  EXPECT_FALSE(truth_["kicks"].empty());
}

// Every truth kick is an imported event with the same action (both log styles).
void expectImportedEventsMatchTheTruthKicks(const fs::path& game, const nlohmann::json& truth) {
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db) << db.error();
  auto summary = importGames(game, *db, {"new", "", {}});
  ASSERT_TRUE(summary) << summary.error();
  EXPECT_EQ(summary->robotLogs, 5);
  EXPECT_EQ(summary->skipped, 0);
  std::map<std::pair<int, std::int64_t>, std::string> extracted;  // (robot, begin frame) → action
  auto games = db->games();
  ASSERT_TRUE(games);
  auto logs = db->robotLogs(games->front().id);
  ASSERT_TRUE(logs);
  for (const auto& l : *logs) {
    auto events = db->kickEvents(l.id);
    ASSERT_TRUE(events);
    for (const auto& e : *events)
      if (e.action != "turn") extracted[{l.playerNumber, e.beginFrame}] = e.action;
  }
  EXPECT_EQ(extracted.size(), truth["kicks"].size());
  for (const auto& k : truth["kicks"]) {
    const auto it = extracted.find({k["robot"].get<int>(), k["begin_frame"].get<std::int64_t>()});
    ASSERT_NE(it, extracted.end()) << "kick at frame " << k["begin_frame"];
    EXPECT_EQ(it->second, k["action"].get<std::string>());
  }
}

// Issue 12: labels-truth.json is the labeling tool's file (seconds, none intervals, r in rad),
// written by the one writer: it imports onto every truth kick and exports to the same text.
TEST_F(DemoGame, TruthLabelsAreTheLabelingToolsFormat) {
  ASSERT_EQ(status_, "");
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db) << db.error();
  ASSERT_TRUE(importGames(game(), *db, {"new", "", {}}));
  int annotations = 0;
  std::map<std::string, std::string> files;  // robot folder → labels-truth.json text
  for (const auto& r : truth_["robots"]) {
    const fs::path log = game() / r["log"].get<std::string>();
    const fs::path labels = log.parent_path() / "labels-truth.json";
    std::ifstream in(labels);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto list = parseIntervals(text, labels.string());
    ASSERT_TRUE(list) << list.error();
    EXPECT_EQ(list->unit, IntervalUnit::kSeconds);
    ASSERT_FALSE(list->intervals.empty());
    EXPECT_EQ(list->intervals.front().type, "none");
    for (const auto& i : list->intervals) EXPECT_LE(std::abs(i.poseR), 3.1415927);
    auto s = importLabels(*db, labels, {});
    ASSERT_TRUE(s) << s.error();
    annotations += s->annotations;
    files[log.parent_path().filename().string()] = text;
  }
  EXPECT_EQ(annotations, static_cast<int>(truth_["kicks"].size()));
  auto exported = exportLabels(*db, LabelExportFormat::kVideoLogLabeling);
  ASSERT_TRUE(exported) << exported.error();
  auto archive = parseLabelArchive(*exported, "export");
  ASSERT_TRUE(archive) << archive.error();
  const auto& entries = archive->at("RC15-test-half1-half1");
  auto games = db->games();
  auto logs = db->robotLogs(games->front().id);
  ASSERT_EQ(entries.size(), logs->size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const std::string folder = fs::path((*logs)[k].path).parent_path().filename().string();
    if (!entries[k].count("truth")) continue;  // a robot that never kicked
    EXPECT_EQ(intervalsToJson(entries[k].at("truth").intervals), files.at(folder)) << folder;
  }
}

// Replaying with the team's own preset agrees with the logged attack.best_action (both styles).
void expectReplayAgreesWithTheLoggedDecisions(const fs::path& game) {
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db);
  ASSERT_TRUE(importGames(game, *db, {"new", "", {}}));
  RunOptions o;
  o.params = *loadPreset("rc15");
  RunSummary same, other;
  ASSERT_TRUE(replayRun(*db, o, same));
  EXPECT_GT(same.withLogged, 0u);
  EXPECT_GE(same.agreements, same.withLogged * 8 / 10);  // the logs record the same decision
  o.params = *loadPreset("legacy");
  ASSERT_TRUE(replayRun(*db, o, other));
  EXPECT_LT(other.agreements, same.agreements);
}

TEST_F(DemoGame, ImportedEventsMatchTheTruthKicks) {
  ASSERT_EQ(status_, "");
  expectImportedEventsMatchTheTruthKicks(game(), truth_);
}

TEST_F(DemoGame, ReplayWithTheTeamsPresetAgreesWithTheLoggedDecisions) {
  ASSERT_EQ(status_, "");
  expectReplayAgreesWithTheLoggedDecisions(game());
}

TEST_F(DemoGame, ResultsDoNotDependOnTheThreadCount) {
  ASSERT_EQ(status_, "");
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db);
  ASSERT_TRUE(importGames(game(), *db, {"new", "", {}}));
  RunOptions o;
  o.params = *loadPreset("rc15");
  o.events = EventSelection::Decisions;
  RunSummary s1, s2;
  o.threads = 1;
  auto a = replayRun(*db, o, s1);
  o.threads = 2;
  auto b = replayRun(*db, o, s2);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->size(), b->size());
  for (size_t i = 0; i < a->size(); ++i) {
    EXPECT_EQ((*a)[i].decision.action, (*b)[i].decision.action);
    EXPECT_EQ((*a)[i].decision.evaluations[1].ends, (*b)[i].decision.evaluations[1].ends);
  }
}

TEST_F(DemoGame, VideoDecodesWithFfmpegAndHasTheHalfsDuration) {
  ASSERT_EQ(status_, "");
  if (std::system("ffmpeg -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg CLI";
  const fs::path video = game() / "videos" / "RC15-test-half1.mp4";
  const fs::path out = fs::temp_directory_path() / ("kicklab_frames_" + std::to_string(getpid()));
  const std::string cmd =
      "ffmpeg -v error -i '" + video.string() + "' -f framecrc - > '" + out.string() + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  struct Remove {
    fs::path p;
    ~Remove() { fs::remove(p); }
  } cleanup{out};
  std::ifstream in(out);
  int frames = 0;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("0,", 0) == 0) ++frames;
  // Video from READY to the end: half + the READY/SET time of every kick-off.
  const double expected = 1.5 * 60.0 + 14.0;
  EXPECT_GE(frames / 30.0, expected - 1.0);
}

TEST_F(DemoGame, WhistlesAreAudibleWhereTruthSaysAndNowhereElse) {
  ASSERT_EQ(status_, "");
  auto audio = video::decodeAudioMono((game() / "videos" / "RC15-test-half1.mp4").string(), 16000);
  ASSERT_TRUE(audio) << audio.error();
  auto onsets = video::detectWhistles(*audio);
  ASSERT_TRUE(onsets) << onsets.error();
  const auto truth = truth_["whistles_video_s"];
  ASSERT_EQ(onsets->size(), truth.size());
  for (size_t i = 0; i < truth.size(); ++i)
    EXPECT_NEAR((*onsets)[i].time, truth[i].get<double>(), 0.05);
}

}  // namespace kicklab::replay

namespace kicklab::replay {

// Issue 5: automatic anchors alone recover every robot's clock within one video frame and 20 ppm.
TEST_F(DemoGame, SyncRecoversTheTrueClocksFromAutomaticAnchors) {
  ASSERT_EQ(status_, "");
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db);
  ASSERT_TRUE(importGames(game(), *db, {"new", "", {}}));
  auto synced = syncGames(*db, {});
  ASSERT_TRUE(synced) << synced.error();
  ASSERT_EQ(synced->size(), 5u);
  int driftChecked = 0;
  for (const auto& r : *synced) {
    ASSERT_TRUE(r.result) << r.error;
    const nlohmann::json* truth = nullptr;
    for (const auto& t : truth_["robots"])
      if (t["number"] == r.playerNumber) truth = &t;
    ASSERT_NE(truth, nullptr);
    const double offset = (*truth)["offset_s"], drift = (*truth)["drift"];
    int whistles = 0;
    double first = 1e18, last = -1e18;
    for (const auto& a : r.result->anchors)
      if (a.used && a.kind == "whistle") {
        ++whistles;
        first = std::min(first, a.logTime);
        last = std::max(last, a.logTime);
      }
    EXPECT_GE(whistles, 1) << "robot " << r.playerNumber;
    // Drift is observable only between anchors a minute apart (a robot may miss a whistle).
    if (last - first >= 60.0) {
      ++driftChecked;
      EXPECT_NEAR(r.result->drift, drift, 20e-6) << "robot " << r.playerNumber;
    }
    // Offsets are judged over the logged span (an offset at log time 0 extrapolates the drift).
    auto logs = db->robotLogs(db->games()->front().id);
    ASSERT_TRUE(logs);
    for (const auto& l : *logs) {
      if (l.id != r.robotLogId) continue;
      for (double t : {l.beginMs / 1000.0, l.endMs / 1000.0})
        EXPECT_NEAR(r.result->toVideo(t), (1 + drift) * t + offset, 0.033)
            << "robot " << r.playerNumber << " at log time " << t;
    }
    EXPECT_EQ(r.result->method, "auto");
    auto stored = db->latestSync(r.robotLogId);
    ASSERT_TRUE(stored && stored->has_value());
    EXPECT_NEAR((*stored)->offsetMs, r.result->offset * 1000.0, 1e-6);
  }
  EXPECT_GE(driftChecked, 3);
}

// The 2015 style, as on the thesis' games: no WhistlePercept, states from GameController packets.
class DemoGame2015 : public DemoGame {
 protected:
  static void SetUpTestSuite() {
    dir_ = sharedDemoGame("2015");
    status_ = dir_.empty() ? "generation failed" : "";
    if (!status_.empty()) return;
    std::ifstream in(game() / "truth.json");
    truth_ = nlohmann::json::parse(in);
  }
};

// Issue 12: the robots' game-state changes against the GameController log, placed on the video
// by its whistles, recover every robot's clock over the logged span within what the operator's
// unknown reaction allows (the aim of 100 ms is met when the reactions average near the
// assumed 650 ms; bench/replay/sync_accuracy.sh), and the reported uncertainty covers the error.
TEST_F(DemoGame2015, SyncRecoversTheTrueClocksFromGameControllerStates) {
  ASSERT_EQ(status_, "");
  EXPECT_EQ(truth_["log_style"], "2015");
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db);
  ASSERT_TRUE(importGames(game(), *db, {"new", "", {}}));
  auto synced = syncGames(*db, {});
  ASSERT_TRUE(synced) << synced.error();
  ASSERT_EQ(synced->size(), 5u);
  auto logs = db->robotLogs(db->games()->front().id);
  ASSERT_TRUE(logs);
  for (const auto& r : *synced) {
    ASSERT_TRUE(r.result) << r.error;
    const nlohmann::json* truth = nullptr;
    for (const auto& t : truth_["robots"])
      if (t["number"] == r.playerNumber) truth = &t;
    ASSERT_NE(truth, nullptr);
    const double offset = (*truth)["offset_s"], drift = (*truth)["drift"];
    int states = 0;
    for (const auto& a : r.result->anchors) {
      EXPECT_NE(a.kind, "whistle");
      states += a.used && a.kind.rfind("gc:", 0) == 0;
    }
    EXPECT_GE(states, 3) << "robot " << r.playerNumber;
    EXPECT_EQ(r.result->method, "auto");
    EXPECT_NE(r.result->basis.find("game-state changes"), std::string::npos) << r.result->basis;
    EXPECT_NE(r.result->basis.find("whistles paired"), std::string::npos) << r.result->basis;
    EXPECT_GT(r.result->uncertainty, 0.0);
    EXPECT_LT(r.result->uncertainty, 0.3);
    for (const auto& l : *logs) {
      if (l.id != r.robotLogId) continue;
      for (double t : {l.beginMs / 1000.0, l.endMs / 1000.0}) {
        const double error = r.result->toVideo(t) - ((1 + drift) * t + offset);
        EXPECT_LT(std::abs(error), 0.25) << "robot " << r.playerNumber << " at log time " << t;
        EXPECT_LT(std::abs(error), 3 * r.result->uncertainty + 0.034)
            << "robot " << r.playerNumber << ": the reported uncertainty must cover the error";
      }
    }
  }
}

// Issue 12: the 2015 logs carry what the robot code wrote: qualified names, best_action as an
// input symbol, no WhistlePercept, no RobotPose; and import finds every truth kick in them.
TEST_F(DemoGame2015, LogsAreWrittenAsThe2015RobotCodeDid) {
  ASSERT_EQ(status_, "");
  for (const auto& r : truth_["robots"]) {
    auto reader = log::LogReader::open(game() / r["log"].get<std::string>());
    ASSERT_TRUE(reader) << reader.error();
    EXPECT_FALSE(reader->index().nameId("WhistlePercept"));
    EXPECT_FALSE(reader->index().nameId("RobotPose"));
    EXPECT_FALSE(reader->index().nameId("BallModel"));
    const auto a = log::analyzeLog(*reader, log::KickRules::naoth2015());
    ASSERT_TRUE(a.model);
    bool qualified = false;
    for (const auto& e : a.model->definition().enumerations)
      for (const auto& el : e.elements) qualified |= el.name == "game.state._initial_";
    EXPECT_TRUE(qualified);
    const auto best = a.model->findSymbol("attack.best_action");
    ASSERT_TRUE(best);
    EXPECT_FALSE(best->output);
    bool sawPlaying = false;
    for (const auto& st : a.states) sawPlaying |= st.gameState == "playing";
    EXPECT_TRUE(sawPlaying);
  }
  expectImportedEventsMatchTheTruthKicks(game(), truth_);
  expectReplayAgreesWithTheLoggedDecisions(game());
}

}  // namespace kicklab::replay
