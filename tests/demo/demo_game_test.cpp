// Issue 4: the generated game imports, its events match truth.json, its video decodes with the
// ffmpeg CLI and its whistles are where truth.json says.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <tuple>

#include "kicklab/config/presets.h"
#include "kicklab/db/database.h"
#include "kicklab/demo/demo_game.h"
#include "kicklab/labels/io.h"
#include "kicklab/log/gc_log.h"
#include "kicklab/log/log_analysis.h"
#include "kicklab/log/log_reader.h"
#include "kicklab/pipeline/import.h"
#include "kicklab/pipeline/replay_run.h"
#include "kicklab/pipeline/sync.h"
#include "kicklab/render/offscreen_gui.h"
#include "kicklab/video/audio.h"
#include "kicklab/video/frame_index.h"
#include "kicklab/video/recording.h"
#include "kicklab/video/whistle_detector.h"

namespace kicklab::demo {
namespace fs = std::filesystem;

namespace {

// One short game (seed 7, 1.5 min, 320x180) per log style and chapter count, made once:
// ctest runs every test in its own process, so it is generated into a private folder, renamed
// into place and reused by the others. `chapters` > 1 writes its video as GoPro chapters.
// Bump the "-v4" when the generator changes what it writes. Returns the folder that holds
// RC15-test-half1/, or "" when generation failed.
fs::path sharedDemoGame(const std::string& style, int chapters = 1) {
  render::ensureOffscreenGui();  // rendering needs Qt's fonts
  const fs::path shared = fs::path(KICKLAB_BINARY_DIR) / "test-data" /
                          ("demo-rc15-seed7-v5-" + style +
                           (chapters > 1 ? "-chapters" + std::to_string(chapters) : ""));
  if (!fs::exists(shared / "RC15-test-half1" / "truth.json")) {
    const fs::path mine = shared.string() + ".tmp" + std::to_string(getpid());
    fs::remove_all(mine);
    auto rc15 = config::loadPreset("rc15");
    auto legacy = config::loadPreset("legacy");
    if (!rc15 || !legacy) return {};
    DemoGameSpec spec{"RC15-test-half1", "new", *rc15, *legacy, 7, 1.5, style};
    DemoVideoSettings video;
    video.width = 320;
    video.height = 180;
    video.chapters = chapters;
    if (!generateDemoGame(spec, video, mine, {})) return {};
    std::error_code ec;
    fs::rename(mine, shared, ec);  // fails harmlessly when another process was first
    if (ec) fs::remove_all(mine);
  }
  return fs::exists(shared / "RC15-test-half1" / "truth.json") ? shared : fs::path();
}

// The truth.json entry of robot `number`, or nullptr.
const nlohmann::json* truthRobot(const nlohmann::json& truth, int number) {
  for (const auto& t : truth["robots"])
    if (t["number"] == number) return &t;
  return nullptr;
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
  auto summary = pipeline::importGames(game, *db, {"new", "", {}, 0, {}});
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
  ASSERT_TRUE(pipeline::importGames(game(), *db, {"new", "", {}, 0, {}}));
  int annotations = 0;
  std::map<std::string, std::string> files;  // robot folder → labels-truth.json text
  for (const auto& r : truth_["robots"]) {
    const fs::path log = game() / r["log"].get<std::string>();
    const fs::path labels = log.parent_path() / "labels-truth.json";
    std::ifstream in(labels);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto list = labels::parseIntervals(text, labels.string());
    ASSERT_TRUE(list) << list.error();
    EXPECT_EQ(list->unit, labels::IntervalUnit::kSeconds);
    ASSERT_FALSE(list->intervals.empty());
    EXPECT_EQ(list->intervals.front().type, "none");
    for (const auto& i : list->intervals) EXPECT_LE(std::abs(i.poseR), 3.1415927);
    auto s = labels::importLabels(*db, labels, {});
    ASSERT_TRUE(s) << s.error();
    annotations += s->annotations;
    files[log.parent_path().filename().string()] = text;
  }
  EXPECT_EQ(annotations, static_cast<int>(truth_["kicks"].size()));
  auto exported = labels::exportLabels(*db, labels::LabelExportFormat::kVideoLogLabeling);
  ASSERT_TRUE(exported) << exported.error();
  auto archive = labels::parseLabelArchive(*exported, "export");
  ASSERT_TRUE(archive) << archive.error();
  const auto& entries = archive->at("RC15-test-half1-half1");
  auto games = db->games();
  auto logs = db->robotLogs(games->front().id);
  ASSERT_EQ(entries.size(), logs->size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const std::string folder = fs::path((*logs)[k].path).parent_path().filename().string();
    if (!entries[k].count("truth")) continue;  // a robot that never kicked
    EXPECT_EQ(labels::intervalsToJson(entries[k].at("truth").intervals), files.at(folder))
        << folder;
  }
}

// Replaying with the team's own preset agrees with the logged attack.best_action (both styles).
void expectReplayAgreesWithTheLoggedDecisions(const fs::path& game) {
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db);
  ASSERT_TRUE(pipeline::importGames(game, *db, {"new", "", {}, 0, {}}));
  pipeline::RunOptions o;
  o.params = *config::loadPreset("rc15");
  pipeline::RunSummary same, other;
  ASSERT_TRUE(pipeline::replayRun(*db, o, same));
  EXPECT_GT(same.withLogged, 0u);
  EXPECT_GE(same.agreements, same.withLogged * 8 / 10);  // the logs record the same decision
  o.params = *config::loadPreset("legacy");
  ASSERT_TRUE(pipeline::replayRun(*db, o, other));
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
  ASSERT_TRUE(pipeline::importGames(game(), *db, {"new", "", {}, 0, {}}));
  pipeline::RunOptions o;
  o.params = *config::loadPreset("rc15");
  o.events = pipeline::EventSelection::Decisions;
  pipeline::RunSummary s1, s2;
  o.threads = 1;
  auto a = pipeline::replayRun(*db, o, s1);
  o.threads = 2;
  auto b = pipeline::replayRun(*db, o, s2);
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

// Issue 27: the refined onset is the whistle's start (docs/formats.md: where its amplitude,
// extrapolated back from its rise, is zero), not a point on its rise: within 2 ms of truth.
TEST_F(DemoGame, RefinedWhistleOnsetsAreTheWhistlesStart) {
  ASSERT_EQ(status_, "");
  auto audio = video::decodeAudioMono((game() / "videos" / "RC15-test-half1.mp4").string(), 16000);
  ASSERT_TRUE(audio) << audio.error();
  auto coarse = video::detectWhistles(*audio);
  ASSERT_TRUE(coarse) << coarse.error();
  const auto onsets = video::refineWhistleOnsets(*audio, *coarse);
  const auto truth = truth_["whistles_video_s"];
  ASSERT_EQ(onsets.size(), truth.size());
  for (size_t i = 0; i < truth.size(); ++i) {
    const double error = onsets[i].time - truth[i].get<double>();
    std::printf("whistle %zu: onset error %+.2f ms\n", i, error * 1000.0);
    EXPECT_NEAR(error, 0.0, 0.002) << "whistle " << i;
  }
}

}  // namespace kicklab::demo

namespace kicklab::demo {

// Issue 5: automatic anchors alone recover every robot's clock within one video frame and 20 ppm.
TEST_F(DemoGame, SyncRecoversTheTrueClocksFromAutomaticAnchors) {
  ASSERT_EQ(status_, "");
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db);
  ASSERT_TRUE(pipeline::importGames(game(), *db, {"new", "", {}, 0, {}}));
  auto synced = pipeline::syncGames(*db, {});
  ASSERT_TRUE(synced) << synced.error();
  ASSERT_EQ(synced->size(), 5u);
  int driftChecked = 0;
  for (const auto& r : *synced) {
    ASSERT_TRUE(r.result) << r.error;
    const nlohmann::json* truth = truthRobot(truth_, r.playerNumber);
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

// Issue 16: the body evidence, read back through the real reader, against truth.json: every
// kick runs as the walk's step-control kick, a kick that fell shows lying_* and a stand-up
// motion within 5 s, no other kick shows a fall; arm collisions (2019 only) last 100 ms.
void expectBodyEvidenceMatchesTheTruth(const fs::path& game, const nlohmann::json& truth,
                                       bool armCollisions) {
  int falls = 0, fallsSeen = 0;
  for (const auto& r : truth["robots"]) {
    auto reader = log::LogReader::open(game / r["log"].get<std::string>());
    ASSERT_TRUE(reader) << reader.error();
    const auto a = log::analyzeLog(*reader, log::KickRules::naoth2015());
    std::map<std::uint32_t, const log::LoggedState*> at;
    int run = 0;
    for (const auto& st : a.states) {
      at[st.frame] = &st;
      EXPECT_NE(st.fallDownState, "") << st.frame;
      EXPECT_NE(st.executedMotion, "") << st.frame;
      EXPECT_EQ(st.armCollision.has_value(), armCollisions) << st.frame;
      run = st.armCollision.value_or(false) ? run + 1 : 0;
      EXPECT_LE(run, 3) << "arm collision longer than 100 ms at frame " << st.frame;
    }
    for (const auto& k : truth["kicks"]) {
      if (k["robot"] != r["number"]) continue;
      const std::uint32_t begin = k["begin_frame"], end = k["end_frame"];
      ASSERT_TRUE(at.count(begin)) << begin;
      EXPECT_EQ(at[begin]->executedMotion, "walk") << "kick at frame " << begin;
      bool lying = false, standingUp = false;
      for (std::uint32_t f = begin; f <= begin + 150; ++f) {
        if (!at.count(f)) continue;
        lying |= at[f]->fallDownState.rfind("lying_", 0) == 0;
        standingUp |= at[f]->executedMotion.rfind("stand_up_from_", 0) == 0;
      }
      if (k["fell"].get<bool>()) {
        ++falls;
        fallsSeen += lying;
        EXPECT_TRUE(lying && standingUp) << "fall after the kick at frame " << begin;
      } else {
        for (std::uint32_t f = begin; f <= end; ++f)
          if (at.count(f)) {
            EXPECT_EQ(at[f]->fallDownState, "upright") << f;
          }
      }
    }
  }
  EXPECT_GE(falls, 1) << "the test game should hold a fall";
  EXPECT_EQ(fallsSeen, falls);
}

// Issue 16: what the operator entered is in the GameController log as GC3 writes it, read back
// with parseGc3Log: every entered set play after an out, every entered pushing foul (with the
// pushing free kick GC3 starts from it), nothing the operator missed. Issue 25: a 2015 game's
// log is the Java program's text log: an out as `Out by <colour>` (set play "out", the side
// that gets the ball), a foul as `Player Pushing` without a free kick, each at the whole second
// of its entry (cut off).
void expectGcLogHoldsTheEnteredCalls(const fs::path& game, const nlohmann::json& truth) {
  const auto dir = game / "gc_logs";
  ASSERT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  auto gc = log::readGcLog(fs::directory_iterator(dir)->path());
  ASSERT_TRUE(gc) << gc.error();
  EXPECT_TRUE(gc->problems.empty()) << gc->problems.front();
  std::vector<const log::GcEvent*> setPlays, penalties, freeKicks;
  for (const auto& e : gc->events) {
    if (e.kind == log::GcEventKind::Penalty) penalties.push_back(&e);
    if (e.kind == log::GcEventKind::SetPlay)
      (e.setPlay == "pushingFreeKick" ? freeKicks : setPlays).push_back(&e);
  }
  std::vector<nlohmann::json> entered, fouls;
  for (const auto& c : truth["set_plays"])
    if (c["entered"].get<bool>()) entered.push_back(c);
  for (const auto& f : truth["pushing_fouls"])
    if (f["entered"].get<bool>()) fouls.push_back(f);
  // The 2019 test game has three outs and two fouls, the 2015 one four fouls and an out.
  EXPECT_GE(truth["set_plays"].size() + truth["pushing_fouls"].size(), 1u)
      << "the test game should hold a call";
  EXPECT_EQ(truth["set_plays"].size(), truth["outs"].get<std::size_t>());
  const bool java = gc->format == log::GcLogFormat::JavaText;
  EXPECT_EQ(java, truth["log_style"] == "2015");
  // The entry's time as the log holds it: GC3 exactly, Java its whole second.
  const auto expectEntryTime = [&](double logged, double gcS, std::size_t i) {
    if (java)
      EXPECT_DOUBLE_EQ(logged, std::floor(gcS + 1e-9)) << i;
    else
      EXPECT_NEAR(logged, gcS, 1e-6) << i;
  };
  ASSERT_EQ(setPlays.size(), entered.size());
  for (std::size_t i = 0; i < entered.size(); ++i) {
    EXPECT_EQ(setPlays[i]->setPlay,
              java ? std::string("out") : entered[i]["set_play"].get<std::string>())
        << i;
    EXPECT_EQ(setPlays[i]->side, entered[i]["side"]) << i;
    expectEntryTime(setPlays[i]->time, entered[i]["gc_s"].get<double>(), i);
    const double delay = entered[i]["gc_s"].get<double>() +
                         truth["gc_log"]["video_offset_s"].get<double>() -
                         entered[i]["video_s"].get<double>();
    EXPECT_GE(delay, 0.3 - 1e-6) << i;
    EXPECT_LE(delay, 1.0 + 1e-6) << i;
  }
  ASSERT_EQ(penalties.size(), fouls.size());
  ASSERT_EQ(freeKicks.size(), java ? 0u : fouls.size());
  for (std::size_t i = 0; i < fouls.size(); ++i) {
    EXPECT_EQ(penalties[i]->call, java ? "pushing" : "foul");
    EXPECT_EQ(penalties[i]->side, fouls[i]["side"]);
    EXPECT_EQ(penalties[i]->player, fouls[i]["player"].get<int>());
    expectEntryTime(penalties[i]->time, fouls[i]["gc_s"].get<double>(), i);
    if (java) continue;
    EXPECT_EQ(freeKicks[i]->side, "home");  // the fouled team
    EXPECT_DOUBLE_EQ(freeKicks[i]->time, penalties[i]->time);
  }
}

TEST_F(DemoGame, BodyEvidenceMatchesTheTruth) {
  ASSERT_EQ(status_, "");
  expectBodyEvidenceMatchesTheTruth(game(), truth_, true);
}

TEST_F(DemoGame, GameControllerLogHoldsTheEnteredSetPlaysAndFouls) {
  ASSERT_EQ(status_, "");
  expectGcLogHoldsTheEnteredCalls(game(), truth_);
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
// assumed 650 ms; bench/pipeline/sync_accuracy.sh), and the reported uncertainty covers the error.
TEST_F(DemoGame2015, SyncRecoversTheTrueClocksFromGameControllerStates) {
  ASSERT_EQ(status_, "");
  EXPECT_EQ(truth_["log_style"], "2015");
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db);
  ASSERT_TRUE(pipeline::importGames(game(), *db, {"new", "", {}, 0, {}}));
  auto synced = pipeline::syncGames(*db, {});
  ASSERT_TRUE(synced) << synced.error();
  ASSERT_EQ(synced->size(), 5u);
  auto logs = db->robotLogs(db->games()->front().id);
  ASSERT_TRUE(logs);
  // The 2015 program's log has whole seconds (issue 25): every entry may be up to 1 s before
  // it was made, which widens what one half's few state changes can pin down (issue 27 narrows
  // it with the packet phase); the bounds are those of the GC3 log plus that.
  const bool java = truth_["gc_log"]["format"] == "java-2015";
  const double maxUncertainty = java ? 0.8 : 0.3, maxError = java ? 0.5 : 0.25;
  for (const auto& r : *synced) {
    ASSERT_TRUE(r.result) << r.error;
    if (java) {
      EXPECT_NE(r.result->basis.find("(each 0–1533 ms after its GameController entry)"),
                std::string::npos)
          << r.result->basis;
    }
    const nlohmann::json* truth = truthRobot(truth_, r.playerNumber);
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
    EXPECT_LT(r.result->uncertainty, maxUncertainty);
    for (const auto& l : *logs) {
      if (l.id != r.robotLogId) continue;
      for (double t : {l.beginMs / 1000.0, l.endMs / 1000.0}) {
        const double error = r.result->toVideo(t) - ((1 + drift) * t + offset);
        EXPECT_LT(std::abs(error), maxError) << "robot " << r.playerNumber << " at log time " << t;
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

TEST_F(DemoGame2015, BodyEvidenceMatchesTheTruth) {
  ASSERT_EQ(status_, "");
  expectBodyEvidenceMatchesTheTruth(game(), truth_, false);  // collision.colliding is not read
}

TEST_F(DemoGame2015, GameControllerLogHoldsTheEnteredSetPlaysAndFouls) {
  ASSERT_EQ(status_, "");
  expectGcLogHoldsTheEnteredCalls(game(), truth_);
}

}  // namespace kicklab::demo

namespace kicklab::demo {
namespace {

// Issue 12: the same half with its video written as two GoPro chapters (GH010042.MP4,
// GH020042.MP4, cut at a frame boundary): one video, one clock, every whistle, the same sync.
class ChapteredDemo : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    render::ensureOffscreenGui();
    // The 2019 style: robots hear whistles, so sync compares whistle fits frame for frame.
    oneFile_ = sharedDemoGame("2019") / "RC15-test-half1";
    chaptered_ = sharedDemoGame("2019", 2) / "RC15-test-half1";
    std::ifstream in(chaptered_ / "truth.json");
    truth_ = nlohmann::json::parse(in, nullptr, false);
  }
  static fs::path chapter(int c) { return chaptered_ / "videos" / demoChapterName(c); }
  static std::vector<fs::path> chapters() { return {chapter(1), chapter(2)}; }
  static std::int64_t cut() { return truth_["video"]["chapters"][1]["first_frame"]; }

  static inline fs::path oneFile_, chaptered_;
  static inline nlohmann::json truth_;
};

TEST_F(ChapteredDemo, WritesGoProChaptersCutAtAFrameBoundary) {
  ASSERT_TRUE(truth_.is_object()) << "generation failed";
  EXPECT_EQ(demoChapterName(1), "GH010042.MP4");
  ASSERT_TRUE(fs::exists(chapter(1)));
  ASSERT_TRUE(fs::exists(chapter(2)));
  EXPECT_FALSE(fs::exists(chaptered_ / "videos" / "RC15-test-half1.mp4"));
  const auto& listed = truth_["video"]["chapters"];
  ASSERT_EQ(listed.size(), 2u);
  auto one = video::buildFrameIndex((oneFile_ / "videos" / "RC15-test-half1.mp4").string());
  auto a = video::buildFrameIndex(chapter(1).string());
  auto b = video::buildFrameIndex(chapter(2).string());
  ASSERT_TRUE(one && a && b);
  EXPECT_EQ(a->frameCount() + b->frameCount(), one->frameCount());
  EXPECT_EQ(a->frameCount(), listed[0]["frames"].get<std::int64_t>());
  EXPECT_EQ(cut(), a->frameCount());
  EXPECT_TRUE(b->entry(0).keyframe);
  // The joined clock is the one file's clock, frame for frame.
  auto recording = video::openRecording({chapter(1).string(), chapter(2).string()});
  ASSERT_TRUE(recording) << recording.error();
  ASSERT_EQ(recording->frameCount(), one->frameCount());
  for (std::int64_t n = 0; n < one->frameCount(); ++n)
    ASSERT_NEAR(recording->timeOf(n), one->timeOf(n), 1e-9) << "frame " << n;
  EXPECT_NEAR(recording->durationSeconds(), one->durationSeconds(), 1e-9);
}

TEST_F(ChapteredDemo, ImportRegistersOneVideoWithBothChapters) {
  ASSERT_TRUE(truth_.is_object());
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db);
  std::vector<std::string> lines;
  auto summary = pipeline::importGames(
      chaptered_, *db, {"new", "", [&](const std::string& l) { lines.push_back(l); }, 0, {}});
  ASSERT_TRUE(summary) << summary.error();
  EXPECT_EQ(summary->videos, 1);
  EXPECT_EQ(summary->skipped, 0);
  auto videos = db->videos(db->games()->front().id);
  ASSERT_TRUE(videos);
  ASSERT_EQ(videos->size(), 1u);
  ASSERT_EQ((*videos)[0].chapters.size(), 2u);
  EXPECT_EQ(fs::path((*videos)[0].path).filename(), "GH010042.MP4");
  EXPECT_EQ(fs::path((*videos)[0].chapters[1].path).filename(), "GH020042.MP4");
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.front().find("1 videos, GH010042.MP4 in 2 chapters"), std::string::npos)
      << lines.front();
  // Re-importing changes nothing.
  auto again = pipeline::importGames(chaptered_, *db, {"new", "", {}, 0, {}});
  ASSERT_TRUE(again);
  EXPECT_EQ(db->videos(db->games()->front().id)->size(), 1u);
}

TEST_F(ChapteredDemo, WhistlesOfEveryChapterAreFoundOnTheJoinedClock) {
  ASSERT_TRUE(truth_.is_object());
  auto whistles = pipeline::detectVideoWhistles(chapters());
  ASSERT_TRUE(whistles) << whistles.error();
  const auto& truth = truth_["whistles_video_s"];
  ASSERT_EQ(whistles->size(), truth.size());
  for (size_t i = 0; i < truth.size(); ++i)
    EXPECT_NEAR((*whistles)[i].time, truth[i].get<double>(), 0.05) << "whistle " << i;
  // What the issue saw: the first chapter alone has only the first whistles.
  auto first = pipeline::detectVideoWhistles(chapter(1));
  ASSERT_TRUE(first);
  EXPECT_LT(first->size(), whistles->size());
}

std::map<int, pipeline::SyncResult> syncedClocks(const fs::path& game) {
  std::map<int, pipeline::SyncResult> out;
  auto db = db::Database::open(":memory:");
  EXPECT_TRUE(db);
  if (!db) return out;
  EXPECT_TRUE(pipeline::importGames(game, *db, {"new", "", {}, 0, {}}));
  auto synced = pipeline::syncGames(*db, {});
  EXPECT_TRUE(synced) << synced.error();
  if (!synced) return out;
  for (const auto& r : *synced) {
    EXPECT_TRUE(r.result) << r.error;
    if (r.result) out[r.playerNumber] = *r.result;
  }
  return out;
}

TEST_F(ChapteredDemo, SyncGivesTheOneFileClocksWithinAFrame) {
  ASSERT_TRUE(truth_.is_object());
  const auto one = syncedClocks(oneFile_);
  const auto joined = syncedClocks(chaptered_);
  ASSERT_EQ(one.size(), 5u);
  ASSERT_EQ(joined.size(), 5u);
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db);
  ASSERT_TRUE(pipeline::importGames(chaptered_, *db, {"new", "", {}, 0, {}}));
  auto logs = db->robotLogs(db->games()->front().id);
  ASSERT_TRUE(logs);
  std::printf(
      "robot  truth offset s  drift ppm | one file offset s  drift ppm | chapters offset s"
      "  drift ppm\n");
  for (const auto& t : truth_["robots"]) {
    const int robot = t["number"];
    const double offset = t["offset_s"], drift = t["drift"];
    const pipeline::SyncResult& a = one.at(robot);
    const pipeline::SyncResult& b = joined.at(robot);
    std::printf("%5d  %14.3f  %9.1f | %17.3f  %9.1f | %17.3f  %9.1f\n", robot, offset, drift * 1e6,
                a.offset, a.drift * 1e6, b.offset, b.drift * 1e6);
    for (const auto& l : *logs) {
      if (l.playerNumber != robot) continue;
      // Judged over the logged span, as DemoGame.SyncRecoversTheTrueClocksFromAutomaticAnchors.
      for (double s : {l.beginMs / 1000.0, l.endMs / 1000.0}) {
        EXPECT_NEAR(b.toVideo(s), a.toVideo(s), 1.0 / 30) << "robot " << robot << " at " << s;
        EXPECT_NEAR(b.toVideo(s), (1 + drift) * s + offset, 1.0 / 30)
            << "robot " << robot << " at " << s;
      }
    }
    EXPECT_NEAR(b.drift, a.drift, 5e-6) << "robot " << robot;
  }
}

#ifdef KICKLAB_REPLAY_EXE
// The RGB bytes of a binary PPM.
std::string ppmPixels(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::string magic;
  int w = 0, h = 0, max = 0;
  in >> magic >> w >> h >> max;
  in.get();
  std::string px(static_cast<size_t>(w) * h * 3, '\0');
  in.read(px.data(), static_cast<std::streamsize>(px.size()));
  return in ? px : "";
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(ChapteredDemo, ReplayFrameCountsFramesAcrossTheCut) {
  ASSERT_TRUE(truth_.is_object());
  if (std::system("ffmpeg -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg CLI";
  const fs::path tmp = fs::temp_directory_path() / ("kicklab_frame_" + std::to_string(getpid()));
  fs::create_directories(tmp);
  struct Remove {
    fs::path p;
    ~Remove() { fs::remove_all(p); }
  } cleanup{tmp};
  const std::int64_t cut = ChapteredDemo::cut();
  // Joined frame → (file, its frame) as ffmpeg numbers them.
  const std::vector<std::tuple<std::int64_t, int, std::int64_t>> cases = {
      {cut - 1, 1, cut - 1}, {cut, 2, 0}, {cut + 7, 2, 7}};
  for (const auto& [joined, file, local] : cases) {
    SCOPED_TRACE("joined frame " + std::to_string(joined));
    const fs::path out = tmp / ("f" + std::to_string(joined) + ".ppm");
    const fs::path expected = tmp / ("e" + std::to_string(joined) + ".rgb");
    const fs::path said = tmp / "stdout.txt";
    // Chapters given in any order.
    const std::string cmd = std::string(KICKLAB_REPLAY_EXE) + " frame '" + chapter(2).string() +
                            "' '" + chapter(1).string() + "' --frame " + std::to_string(joined) +
                            " --out '" + out.string() + "' > '" + said.string() + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    EXPECT_NE(readAll(said).find("chapter " + std::to_string(file) + " of 2: " +
                                 demoChapterName(file) + " frame " + std::to_string(local)),
              std::string::npos)
        << readAll(said);
    const std::string ff = "ffmpeg -nostdin -v error -i '" + chapter(file).string() +
                           "' -vf 'select=eq(n\\," + std::to_string(local) +
                           ")' -fps_mode passthrough -frames:v 1 -pix_fmt rgb24 -f rawvideo '" +
                           expected.string() + "'";
    ASSERT_EQ(std::system(ff.c_str()), 0) << ff;
    const std::string got = ppmPixels(out);
    ASSERT_FALSE(got.empty());
    EXPECT_TRUE(got == readAll(expected)) << "pixels differ from ffmpeg's frame";
  }
  // By time: the cut's time is the second chapter's first frame.
  const std::string t = std::to_string(cut / 30.0);
  const fs::path said = tmp / "time.txt";
  const std::string cmd = std::string(KICKLAB_REPLAY_EXE) + " frame '" + chapter(1).string() +
                          "' '" + chapter(2).string() + "' --time " + t + " --out '" +
                          (tmp / "t.ppm").string() + "' > '" + said.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  EXPECT_EQ(readAll(said).rfind("frame " + std::to_string(cut) + " of ", 0), 0u) << readAll(said);
  // Files of two recordings are refused (usage error).
  const std::string two = std::string(KICKLAB_REPLAY_EXE) + " frame '" + chapter(1).string() +
                          "' '" + (oneFile_ / "videos" / "RC15-test-half1.mp4").string() +
                          "' --frame 1 --out '" + (tmp / "x.ppm").string() + "' 2> /dev/null";
  EXPECT_EQ(WEXITSTATUS(std::system(two.c_str())), 2);
}
#endif

}  // namespace
}  // namespace kicklab::demo

namespace kicklab::demo {
namespace {

// A chapter left on the camera's card: the take is still one video, and the gap is reported.
TEST(ChapterImport, AMissingGoProChapterIsReported) {
  const fs::path dir = fs::temp_directory_path() / ("kicklab_gap_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "game" / "game_logs");
  fs::create_directories(dir / "game" / "videos");
  // Import stores only videos that decode (video_check.h): two real, tiny chapters.
  if (std::system("ffmpeg -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg CLI";
  const fs::path first = dir / "game" / "videos" / "GH010042.MP4";
  const std::string make =
      "ffmpeg -y -loglevel error -f lavfi -i testsrc=size=64x48:rate=10 -t 1 "
      "-c:v libx264 -preset ultrafast -pix_fmt yuv420p -f mp4 '" +
      first.string() + "' < /dev/null";
  ASSERT_EQ(std::system(make.c_str()), 0);
  fs::copy_file(first, dir / "game" / "videos" / "GH030042.MP4");
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db);
  auto summary = pipeline::importGames(dir / "game", *db, {"", "", {}, 0, {}});
  ASSERT_TRUE(summary) << summary.error();
  EXPECT_EQ(summary->videos, 1);
  ASSERT_EQ(summary->problems.size(), 1u);
  EXPECT_NE(summary->problems[0].find("GH030042.MP4: GoPro chapter 2 of this take is missing"),
            std::string::npos)
      << summary->problems[0];
  fs::remove_all(dir);
}

}  // namespace
}  // namespace kicklab::demo
