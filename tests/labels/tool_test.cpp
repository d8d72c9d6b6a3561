// Issue 12: the labeling tool's JSON exactly as its sources write and read it (times in seconds
// of the robot clock, kick_left/kick_right, none intervals, r in rad), against a real robot log;
// issue 14: bad label files fail with one line through the real `replay` binary and change
// nothing, also with --replace.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "kicklab/labels/io.h"
#include "kicklab/log/behavior_writer.h"
#include "kicklab/pipeline/import.h"
#include "test_behavior.h"

namespace kicklab::labels {
namespace {

namespace fs = std::filesystem;
using log::ActiveOptionRecord;

const std::string kGame = "2015-07-21-RC-Devils";
constexpr std::uint32_t kFirstFrame = 7450;

std::uint32_t timeOf(int k) {
  return 248000 + 33 * static_cast<std::uint32_t>(k);
}

ActiveOptionRecord under(ActiveOptionRecord child) {
  return {"play_soccer", "playing", {{"attack", "kick", {std::move(child)}, 0, 0}}, 0, 0};
}

// The robot log the hand-written fixture labels (tests/labels/data/videologlabeling/README.md):
// 30 frames from 7450, FrameInfo.time 248000 + 33 k; sidekick_left_foot on k = 14..18,
// fast_forward_kick on k = 23..26.
void writeLog(const fs::path& path) {
  fs::create_directories(path.parent_path());
  auto out = log::LogWriter::create(path);
  ASSERT_TRUE(out) << out.error();
  auto writer = log::BehaviorLogWriter::create(*out, log::testing::kickBehavior());
  ASSERT_TRUE(writer) << writer.error();
  const ActiveOptionRecord approach{
      "play_soccer", "playing", {{"attack", "approach", {}, 0, 0}}, 0, 0};
  for (int k = 0; k < 30; ++k) {
    log::FrameRecord r;
    r.frameNumber = kFirstFrame + static_cast<std::uint32_t>(k);
    r.timeMs = timeOf(k);
    r.activeOptions = {approach};
    if (k >= 14 && k <= 18) r.activeOptions = {under({"sidekick", "sidekick_left_foot", {}, 0, 0})};
    if (k >= 23 && k <= 26) r.activeOptions = {under({"fast_forward_kick", "kick", {}, 0, 0})};
    r.symbols["robot_pose.x"] = 1200.5;
    r.symbols["robot_pose.y"] = -300.0;
    r.symbols["robot_pose.rotation"] = 90.0;
    r.symbols["robot_pose.is_valid"] = true;
    r.symbols["ball.position.field.x"] = 1400.0;
    r.symbols["ball.position.field.y"] = -280.0;
    ASSERT_TRUE(writer->writeFrame(r)) << "frame " << k;
  }
  ASSERT_TRUE(out->close());
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

const fs::path kFixture = fs::path(KICKLAB_TEST_DATA_DIR) / "videologlabeling" / "labels-anna.json";

// A game in the labeling tool's layout, log/<game>/half1/<robot>/game.log, imported into `db`.
class ToolFormat : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("kicklab_labels_tool_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    logDir_ = root_ / "log" / kGame / "half1" / "1_93_Nao0225_150721-0952";
    writeLog(logDir_ / "game.log");
    dbPath_ = root_ / "k.db";
    db_ = open();
  }
  void TearDown() override {
    db_.reset();
    fs::remove_all(root_);
  }

  std::unique_ptr<db::Database> open() {
    auto db = db::Database::open(dbPath_.string());
    EXPECT_TRUE(db) << db.error();
    auto out = std::make_unique<db::Database>(std::move(*db));
    auto s = pipeline::importGames(root_ / "log", *out, {});
    EXPECT_TRUE(s) << s.error();
    return out;
  }

  std::int64_t logId() {
    auto g = db_->findGame(kGame, 1);
    EXPECT_TRUE(g && g->has_value());
    auto logs = db_->robotLogs((*g)->id);
    EXPECT_EQ(logs->size(), 1u);
    return (*logs)[0].id;
  }

  fs::path root_, logDir_, dbPath_;
  std::unique_ptr<db::Database> db_;
};

TEST_F(ToolFormat, HandWrittenFileLandsOnTheEventsItNames) {
  fs::copy_file(kFixture, logDir_ / "labels-anna.json");
  auto s = labels::importLabels(*db_, logDir_ / "labels-anna.json", {});
  ASSERT_TRUE(s) << s.error();
  EXPECT_EQ(s->annotations, 2);
  EXPECT_EQ(s->eventsCreated, 0);

  auto events = db_->kickEvents(logId());
  ASSERT_TRUE(events);
  ASSERT_EQ(events->size(), 2u);
  const db::KickEvent& side = (*events)[0];
  EXPECT_EQ(side.beginFrame, kFirstFrame + 14);
  EXPECT_EQ(side.beginMs, 248462);
  EXPECT_EQ(side.action, "sidekick_right");  // the tool's kick_right
  auto a = db_->annotation(side.id, "anna");
  ASSERT_TRUE(a && a->has_value());
  EXPECT_EQ((*a)->labels, (std::vector<std::string>{"moved", "balldirection", "ballToOppGoal"}));
  EXPECT_EQ((*a)->comment, "clean sidekick, ball goes right");
  const db::KickEvent& shortKick = (*events)[1];
  EXPECT_EQ(shortKick.action, "kick_short");
  auto b = db_->annotation(shortKick.id, "anna");
  ASSERT_TRUE(b && b->has_value());
  EXPECT_EQ((*b)->labels, std::vector<std::string>{"delocalized"});
  EXPECT_EQ((*b)->comment, "");
  auto rows = db_->eventAnnotations();
  EXPECT_EQ(rows->size(), 2u);  // the none intervals store nothing
}

// The issue's case: begin 248.462 s (not 248.46200000000002), within a frame of 248462 ms.
TEST_F(ToolFormat, TimesMatchWithinOneFrame) {
  const std::string file = R"({"intervals": [
    {"type": "kick_right", "begin": 248.462, "end": 248.627, "labels": {"basisLabels": ["noBall"]}},
    {"type": "kick_short", "begin": 248.78, "end": 248.9, "labels": {"comment": "late"}}]})";
  auto s = labels::importLabelsText(*db_, file, logDir_ / "labels-bob.json", {});
  ASSERT_TRUE(s) << s.error();
  EXPECT_EQ(s->annotations, 2);

  const std::string beyond = R"({"intervals": [
    {"type": "kick_right", "begin": 248.5, "end": 248.627, "labels": {"basisLabels": ["noBall"]}}]})";
  auto r = labels::importLabelsText(*db_, beyond, logDir_ / "labels-bob.json", {});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("labels-bob.json.intervals[0]: no kick event of this robot log begins "
                           "at 248.5 s"),
            std::string::npos)
      << r.error();
  const std::string wrongType = R"({"intervals": [
    {"type": "kick_left", "begin": 248.462, "end": 248.627, "labels": {"basisLabels": ["noBall"]}}]})";
  auto t = labels::importLabelsText(*db_, wrongType, logDir_ / "labels-bob.json", {});
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().find("is a sidekick_right (kick_right)"), std::string::npos) << t.error();
  const std::string labeledNone = R"({"intervals": [
    {"type": "none", "begin": 248.0, "end": 248.462, "labels": {"basisLabels": ["noBall"]}}]})";
  auto n = labels::importLabelsText(*db_, labeledNone, logDir_ / "labels-bob.json", {});
  ASSERT_FALSE(n);
  EXPECT_NE(n.error().find("labels on a 'none' interval"), std::string::npos) << n.error();
}

// KickLab's writer gives the intervals the tool's mainExportKicks.py gives (the fixture), and
// what it writes imports back to the same annotations.
TEST_F(ToolFormat, ExportWritesTheToolsIntervalsAndImportsBack) {
  fs::copy_file(kFixture, logDir_ / "labels-anna.json");
  ASSERT_TRUE(labels::importLabels(*db_, logDir_ / "labels-anna.json", {}));
  auto text = labels::exportLabels(*db_, labels::LabelExportFormat::kVideoLogLabeling);
  ASSERT_TRUE(text) << text.error();
  const auto j = nlohmann::json::parse(*text);
  ASSERT_TRUE(j.contains(kGame + "-half1")) << *text;
  const auto& exported = j.at(kGame + "-half1").at(0).at("anna").at("intervals");
  const auto fixture = nlohmann::json::parse(readText(kFixture)).at("intervals");
  ASSERT_EQ(exported.size(), fixture.size()) << *text;
  for (std::size_t k = 0; k < fixture.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(exported[k].at("type"), fixture[k].at("type"));
    // The same doubles (the tool's time / (1000.0 * 60) * 60), so the same text.
    EXPECT_EQ(exported[k].at("begin").get<double>(), fixture[k].at("begin").get<double>());
    EXPECT_EQ(exported[k].at("end").get<double>(), fixture[k].at("end").get<double>());
    EXPECT_EQ(exported[k].at("begin").dump(), fixture[k].at("begin").dump());
    for (const char* c : {"x", "y", "r"}) {
      EXPECT_NEAR(exported[k].at("pose").at(c).get<double>(),
                  fixture[k].at("pose").at(c).get<double>(), 1e-9);
    }
    EXPECT_NEAR(exported[k].at("ball").at("x").get<double>(), 1400.0, 1e-9);
    // Empty lists are not written, every interval has "labels" (evaluateKickLabels.py reads
    // event["labels"] of each and counts a "comment" key as a label).
    nlohmann::json labels = nlohmann::json::object();
    for (const auto& [key, value] : fixture[k].at("labels").items())
      if (!value.empty()) labels[key] = value;
    EXPECT_EQ(exported[k].at("labels"), labels);
  }

  // Into a fresh database holding the same game: the same annotations.
  db_.reset();
  fs::remove(dbPath_);
  db_ = open();
  auto s = labels::importLabelsText(*db_, *text, root_ / "archive.json", {});
  ASSERT_TRUE(s) << s.error();
  EXPECT_EQ(s->annotations, 2);
  auto again = labels::exportLabels(*db_, labels::LabelExportFormat::kVideoLogLabeling);
  ASSERT_TRUE(again);
  EXPECT_EQ(*again, *text);
  // The per-log file written by the writer (one list) imports as well.
  const std::string perLog = labels::intervalsToJson(labels::parseLabelArchive(*text, "a")
                                                         .value()
                                                         .at(kGame + "-half1")
                                                         .at(0)
                                                         .at("anna")
                                                         .intervals);
  auto p = labels::importLabelsText(*db_, perLog, logDir_ / "labels-carl.json", {});
  ASSERT_TRUE(p) << p.error();
  EXPECT_EQ(p->annotations, 2);

  // The tool's per-log files, for its web front end: labels.json and labels-<annotator>.json.
  auto files = labels::exportLabelFiles(*db_);
  ASSERT_TRUE(files) << files.error();
  const fs::path folder = fs::path(kGame) / "half1" / logDir_.filename();
  ASSERT_EQ(files->size(), 3u);  // labels.json, labels-anna.json, labels-carl.json
  EXPECT_EQ(files->at(folder / "labels-anna.json"), perLog);
  auto plain = labels::parseIntervals(files->at(folder / "labels.json"), "labels.json");
  ASSERT_TRUE(plain) << plain.error();
  ASSERT_EQ(plain->intervals.size(), 5u);
  for (const auto& i : plain->intervals) {
    EXPECT_TRUE(i.hasLabels);  // "labels": {} (evaluateKickLabels.py reads every interval's)
    EXPECT_TRUE(i.basis.empty() && i.situation.empty() && i.result.empty() && i.comment.empty());
  }
}

// Issue 25: an archive in seconds of a half that is not stored creates it: a stand-in robot log
// per entry with the labeled kicks (times as the tool wrote them, its types as KickLab's
// actions, none runs left out), labels on them; twice is the same.
TEST_F(ToolFormat, ArchiveInSecondsOfAHalfNotStoredCreatesIt) {
  const std::string archive = R"({"2016-06-30-RC-Other-half2": [{"anna": {"intervals": [
    {"type": "none", "begin": 10.0, "end": 12.5},
    {"type": "kick_left", "begin": 12.5, "end": 13.0, "pose": {"x": 1000, "y": -500, "r": 0.5},
     "ball": {"x": 1200, "y": -450}, "labels": {"basisLabels": ["noBall"]}},
    {"type": "kick_short", "begin": 20.25, "end": 21.0}]}}]})";
  for (int pass = 0; pass < 2; ++pass) {
    auto r = labels::importLabelsText(*db_, archive, "labels_all.json", {});
    ASSERT_TRUE(r) << r.error();
    EXPECT_EQ(r->annotations, 1);
    EXPECT_EQ(r->annotationsChanged, pass == 0 ? 1 : 0);
    auto game = db_->findGame("2016-06-30-RC-Other", 2);
    ASSERT_TRUE(game && game->has_value());
    auto logs = db_->robotLogs((*game)->id);
    ASSERT_EQ(logs->size(), 1u);
    EXPECT_EQ(logs->front().path, "labels-archive/2016-06-30-RC-Other-half2/00");
    auto events = db_->kickEvents(logs->front().id);
    ASSERT_EQ(events->size(), 2u);
    const db::KickEvent& e = events->front();
    EXPECT_EQ(e.action, "sidekick_left");
    EXPECT_EQ(e.beginMs, 12500);
    EXPECT_EQ(e.endMs, 13000);
    EXPECT_EQ(e.beginFrame, 375);  // 12.5 s x 30 cycles/s
    EXPECT_NEAR(e.poseX, 1.0, 1e-12);
    EXPECT_NEAR(e.ballY, -0.45, 1e-12);
    auto a = db_->annotation(e.id, "anna");
    ASSERT_TRUE(a && a->has_value());
    EXPECT_EQ((*a)->labels, std::vector<std::string>{"noBall"});
    EXPECT_EQ((*events)[1].beginMs, 20250);
  }
}

// KickLab's older files (frame numbers, its own action names) stay importable.
TEST_F(ToolFormat, OlderFrameNumberFilesStayImportable) {
  const std::string old = R"({"intervals": [
    {"type": "sidekick_right", "begin": 7464, "end": 7468, "pose": {"x": 1200.5, "y": -300, "r": 1.57},
     "labels": {"basisLabels": [], "situationLabels": ["fall"], "resultLabels": [], "comment": ""}}]})";
  auto s = labels::importLabelsText(*db_, old, logDir_ / "labels-old.json", {});
  ASSERT_TRUE(s) << s.error();
  EXPECT_EQ(s->annotations, 1);
  // Integers and only kick_short: frames when every labeled begin is an event's first frame.
  const std::string plain = R"({"intervals": [
    {"type": "kick_short", "begin": 7473, "end": 7476, "labels": {"situationLabels": ["touch"]}}]})";
  auto p = labels::importLabelsText(*db_, plain, logDir_ / "labels-old.json", {});
  ASSERT_TRUE(p) << p.error();
  auto events = db_->kickEvents(logId());
  auto a = db_->annotation((*events)[1].id, "old");
  ASSERT_TRUE(a && a->has_value());
  EXPECT_EQ((*a)->labels, std::vector<std::string>{"touch"});
  // Mixed formats are refused.
  const std::string mixed = R"({"intervals": [
    {"type": "sidekick_right", "begin": 7464, "end": 7468},
    {"type": "none", "begin": 248.0, "end": 248.462}]})";
  auto m = labels::importLabelsText(*db_, mixed, logDir_ / "labels-old.json", {});
  ASSERT_FALSE(m);
  EXPECT_NE(m.error().find("mixes the labeling tool's format"), std::string::npos) << m.error();
}

int run(const std::string& command, std::string& err) {
  const fs::path errFile = fs::temp_directory_path() /
                           ("kicklab_labels_tool_err_" + std::to_string(::getpid()) + ".txt");
  const int status = std::system((command + " 2>" + errFile.string()).c_str());
  err = readText(errFile);
  fs::remove(errFile);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Issue 14: every bad input fails through the real binary with one line naming the file and the
// place, and (with --replace too) nothing stored changes.
TEST_F(ToolFormat, BadFilesFailThroughTheBinaryAndChangeNothing) {
  fs::copy_file(kFixture, logDir_ / "labels-anna.json");
  ASSERT_TRUE(labels::importLabels(*db_, logDir_ / "labels-anna.json", {}));
  auto csv = labels::exportLabels(*db_, labels::LabelExportFormat::kCsv);
  ASSERT_TRUE(csv);
  db_.reset();  // the binary opens the file

  const std::string replay = KICKLAB_REPLAY_EXE;
  const std::string db = dbPath_.string();
  std::string err;
  ASSERT_EQ(
      run(replay + " labels export --db " + db + " --out " + (root_ / "before.json").string(), err),
      0)
      << err;
  const std::string before = readText(root_ / "before.json");

  const std::string good = readText(kFixture);
  const auto edit = [&](const std::string& from, const std::string& to, int nth = 1) {
    std::string s = good;
    std::size_t at = std::string::npos;
    for (int n = 0; n < nth; ++n) at = s.find(from, at == std::string::npos ? 0 : at + 1);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  struct Case {
    const char* name;
    std::string text;
    const char* expect;  // in the one error line
  };
  const std::vector<Case> cases = {
      {"negative begin", edit("\"begin\": 248.46200000000002", "\"begin\": -1.5"),
       "labels-anna.json.intervals[1]: begin -1.5 is not a time or frame"},
      {"end before begin", edit("\"end\": 248.627", "\"end\": 248.1"),
       "labels-anna.json.intervals[1]: end before begin"},
      {"unknown type", edit("\"kick_short\"", "\"banana\""),
       "labels-anna.json.intervals[3]: unknown type 'banana'"},
      {"absurd begin", edit("\"begin\": 248.75900000000001", "\"begin\": 1e300"),
       "labels-anna.json.intervals[3]: begin 1e+300 is not a time or frame"},
      {"labels null", edit("\"labels\": {}", "\"labels\": null", 2),
       "labels-anna.json.intervals[2].labels: null is not an object"},
      {"unknown key", edit("\"comment\": \"clean", "\"coment\": \"clean"),
       "labels-anna.json.intervals[1].labels: unknown key 'coment'"},
      {"unknown label", edit("\"delocalized\"", "\"ballToMars\""),
       "labels-anna.json.intervals[3]: unknown label 'ballToMars'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    writeText(logDir_ / "labels-anna.json", c.text);
    for (const char* mode : {"", " --replace"}) {
      EXPECT_EQ(run(replay + " labels import " + (logDir_ / "labels-anna.json").string() +
                        " --db " + db + mode,
                    err),
                1)
          << err;
      EXPECT_NE(err.find(c.expect), std::string::npos) << err;
      EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    }
  }

  // CSV: each row's numbers, action and label columns are checked.
  const auto csvEdit = [&](std::size_t column, const std::string& value) {
    std::string text = *csv;
    const std::size_t rowStart = text.find('\n') + 1;
    std::size_t at = rowStart;
    for (std::size_t k = 0; k < column; ++k) at = text.find(',', at) + 1;
    const std::size_t end = text.find(',', at);
    return text.replace(at, end - at, value);
  };
  std::string noColumn = *csv;
  noColumn.replace(noColumn.find(",fall,"), 6, ",fell,");
  const std::vector<Case> csvCases = {
      {"csv negative begin", csvEdit(10, "-5"), "bad.csv:2: begin_frame '-5' is out of range"},
      {"csv end before begin", csvEdit(11, "7000"), "bad.csv:2: end_frame '7000' is before"},
      {"csv unknown action", csvEdit(14, "banana"), "bad.csv:2: unknown action 'banana'"},
      {"csv absurd pose", csvEdit(16, "1e300"), "bad.csv:2: pose_x '1e300' is not a number"},
      {"csv non-finite pose", csvEdit(17, "nan"), "bad.csv:2: pose_y 'nan' is not a number"},
      {"csv missing label column", noColumn,
       "bad.csv:2: the header has no column for label 'fall'"},
  };
  for (const Case& c : csvCases) {
    SCOPED_TRACE(c.name);
    writeText(root_ / "bad.csv", c.text);
    for (const char* mode : {"", " --replace"}) {
      EXPECT_EQ(
          run(replay + " labels import " + (root_ / "bad.csv").string() + " --db " + db + mode,
              err),
          1)
          << err;
      EXPECT_NE(err.find(c.expect), std::string::npos) << err;
      EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    }
  }

  ASSERT_EQ(
      run(replay + " labels export --db " + db + " --out " + (root_ / "after.json").string(), err),
      0)
      << err;
  EXPECT_EQ(readText(root_ / "after.json"), before);
  ASSERT_EQ(
      run(replay + " labels export --db " + db + " --out-dir " + (root_ / "tree").string(), err), 0)
      << err;
  EXPECT_TRUE(fs::exists(root_ / "tree" / kGame / "half1" / logDir_.filename() / "labels.json"));
  EXPECT_NE(readText(root_ / "tree" / kGame / "half1" / logDir_.filename() / "labels-anna.json")
                .find("\"kick_right\""),
            std::string::npos);
  EXPECT_NE(before.find("ballToOppGoal"), std::string::npos);
}

}  // namespace
}  // namespace kicklab::labels
