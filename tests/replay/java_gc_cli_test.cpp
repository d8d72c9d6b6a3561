// Issue 25 through the real binary: the demo half of seed 3 (1 minute) replayed on the real Java
// GameController (tests/logparsing/data/java-gc, versions RoboCup2015 and RoboCup2022: every
// button pressed at the second the demo's GameController 3 log has it) gives `replay suggest`
// the same pushed / sideOut / oppOut / ownOut / oppgoal answers as the GameController 3 log,
// except where an entry's whole second reaches over a window's edge: there it says unknown,
// and why, never the opposite answer.

#include <gtest/gtest.h>

#include <unistd.h>

#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "kicklab/db/database.h"
#include "run_replay.h"

namespace kicklab {
namespace {

namespace fs = std::filesystem;
using cli_test::q;

const fs::path kJavaGc = fs::path(KICKLAB_SOURCE_DIR) / "tests" / "logparsing" / "data" / "java-gc";

// The Java GameController log `replay demo` writes for 2015-style logs by default.
const std::string kDemosOwn = "demo-own-java-log";

const char* valueName(db::SuggestedValue v) {
  return v == db::SuggestedValue::kYes ? "yes" : v == db::SuggestedValue::kNo ? "no" : "unknown";
}

// Per event and label: the suggested value and its evidence.
using Answers = std::map<std::pair<std::int64_t, std::string>, std::string>;

class JavaGcCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::path(KICKLAB_BINARY_DIR) / "cli-tests" / ("java-gc-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // The demo the fixtures were driven from (their README: `replay demo --minutes 1 --seed 3`);
    // a small video (the logs and the GameController log do not depend on its size) keeps the
    // generation well inside run_replay's 60 s on a slow machine.
    // The fixtures were driven from its GameController 3 log (`--gc-log gc3`); the same half
    // with the demo's own Java log (the default for 2015-style logs) is written beside it.
    const auto demo =
        cli_test::demo("--minutes 1 --seed 3 --size 320x180 --gc-log gc3", dir_ / "games", dir_);
    ASSERT_EQ(demo.exitCode, 0) << demo.err;
    const auto java =
        cli_test::demo("--minutes 1 --seed 3 --size 320x180", dir_ / "games-java", dir_);
    ASSERT_EQ(java.exitCode, 0) << java.err;
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // The game `game` with its GameController log replaced by `javaLog` (none: the demo's GC3 log;
  // kDemosOwn: the log of `replay demo` without --gc-log), imported into a database of its own
  // and suggested; the answers for `keys`.
  static Answers suggest(const std::string& game, const std::string& javaLog) {
    const std::string variant = javaLog.empty() ? "gc3" : javaLog;
    const fs::path copy = dir_ / variant / game;
    fs::remove_all(copy);
    fs::create_directories(copy.parent_path());
    fs::copy(dir_ / (javaLog == kDemosOwn ? "games-java" : "games") / game, copy,
             fs::copy_options::recursive);
    if (!javaLog.empty() && javaLog != kDemosOwn) {
      fs::remove_all(copy / "gc_logs");
      fs::create_directories(copy / "gc_logs");
      fs::copy_file(kJavaGc / javaLog, copy / "gc_logs" / javaLog);
    }
    const fs::path db = dir_ / variant / (game + ".db");
    fs::remove(db);
    const auto imported = cli_test::replay("import " + q(copy) + " --db " + q(db) + " -q", dir_);
    EXPECT_EQ(imported.exitCode, 0) << imported.err;
    const auto suggested = cli_test::replay("suggest --db " + q(db), dir_);
    EXPECT_EQ(suggested.exitCode, 0) << suggested.err;
    db::OpenOptions options;
    options.mode = db::OpenMode::kReadOnly;
    auto opened = db::Database::open(db.string(), options);
    EXPECT_TRUE(opened) << opened.error();
    Answers out;
    if (!opened) return out;
    auto all = opened->allSuggestions();
    EXPECT_TRUE(all) << all.error();
    if (!all) return out;
    for (const db::Suggestion& s : *all)
      for (const char* key : {"pushed", "sideOut", "oppOut", "ownOut", "oppgoal"})
        if (s.key == key)
          out[{s.eventId, s.key}] = std::string(valueName(s.value)) + " (" + s.evidence + ")";
    return out;
  }

  static void expectSameAnswers(const std::string& game, const std::string& javaLog) {
    SCOPED_TRACE(game + " with " + javaLog);
    const Answers gc3 = suggest(game, ""), java = suggest(game, javaLog);
    ASSERT_FALSE(gc3.empty());
    ASSERT_EQ(gc3.size(), java.size());
    int pushedYes = 0, atAnEdge = 0;
    for (const auto& [k, v] : gc3) {
      const std::string value = v.substr(0, v.find(' '));
      const std::string other = java.at(k).substr(0, java.at(k).find(' '));
      pushedYes += k.second == "pushed" && value == "yes";
      if (value == other) continue;
      // The Java log has whole seconds (truncated): an entry within its slack of a window's
      // edge cannot be told in or out, and the suggestion says so (unknown), never the
      // opposite of what the GameController 3 log tells.
      if (other == "unknown" && java.at(k).find("at the edge of the") != std::string::npos) {
        ++atAnEdge;
        std::cout << "at a window's edge (1 s resolution): event " << k.first << " " << k.second
                  << "\n  GC3:  " << v << "\n  Java: " << java.at(k) << "\n";
        continue;
      }
      ADD_FAILURE() << "event " << k.first << " " << k.second << ":\n  GC3:  " << v
                    << "\n  Java: " << java.at(k);
    }
    std::cout << game << " with " << javaLog << ": " << gc3.size() - atAnEdge << " of "
              << gc3.size() << " answers the same, " << atAnEdge << " unknown at an edge\n";
    if (game == "RC15-demo-half1") {
      EXPECT_GT(pushedYes, 0) << "the half's fouls name no kick";
    }
  }

  static inline fs::path dir_;
};

TEST_F(JavaGcCli, RoboCup2022LogGivesTheSameAnswersAsGameController3) {
  expectSameAnswers("RC15-demo-half1", "demo-seed3-1min-RC15-half1-RoboCup2022.txt");
  expectSameAnswers("GO15-demo-half1", "demo-seed3-1min-GO15-half1-RoboCup2022.txt");
}

TEST_F(JavaGcCli, RoboCup2015LogGivesTheSameAnswersAsGameController3) {
  expectSameAnswers("RC15-demo-half1", "demo-seed3-1min-RC15-half1-RoboCup2015.txt");
  expectSameAnswers("GO15-demo-half1", "demo-seed3-1min-GO15-half1-RoboCup2015.txt");
}

// Issue 25: `replay demo` writes a 2015-style half's GameController log as the 2015 Java program
// did (text, whole seconds, Out by, Player Pushing), and it tells suggest what the GC3 log does.
TEST_F(JavaGcCli, TheDemosOwnJavaLogGivesTheSameAnswersAsGameController3) {
  for (const char* game : {"RC15-demo-half1", "GO15-demo-half1"}) {
    const fs::path logs = dir_ / "games-java" / game / "gc_logs";
    ASSERT_EQ(std::distance(fs::directory_iterator(logs), fs::directory_iterator{}), 1);
    const std::string name = fs::directory_iterator(logs)->path().filename().string();
    EXPECT_EQ(name.rfind("log_2015-07-20_14-00-00-", 0), 0u) << name;  // Start, as the program
    EXPECT_EQ(name.substr(name.size() - 4), ".txt") << name;
    expectSameAnswers(game, kDemosOwn);
  }
}

// A game folder with two GameController logs (issue 25): each is paired with the robot logs,
// the one that fits is used by sync and suggest, and both say which.
TEST_F(JavaGcCli, OfTwoGameControllerLogsTheOneThatFitsTheRobotLogsIsUsedAndNamed) {
  const std::string game = "RC15-demo-half1";
  const Answers alone = suggest(game, "");
  struct Case {
    std::string name;
    std::vector<std::string> extra;  ///< Java logs put beside the half's GameController 3 log
    bool keepGc3;
    std::string want;  ///< in the output of both sync and suggest
  };
  const std::vector<Case> cases = {
      // Another game's log: the half's own fits, the other does not.
      {"unrelated", {"RoboCup2015-full.txt"}, true, ".yaml fits the robot logs ("},
      // The same half on the Java program: both fit, the GameController 3 log (milliseconds) wins.
      {"same-half",
       {"demo-seed3-1min-RC15-half1-RoboCup2015.txt"},
       true,
       ".yaml fits the robot logs ("},
      // Two logs of other games: none is used, and the line names the best and the other.
      {"none",
       {"RoboCup2015-full.txt", "RoboCup2022-full.txt"},
       false,
       "no GameController log fits the robot logs (best "},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path copy = dir_ / ("two-" + c.name) / game;
    fs::remove_all(copy);
    fs::create_directories(copy.parent_path());
    fs::copy(dir_ / "games" / game, copy, fs::copy_options::recursive);
    if (!c.keepGc3) {
      fs::remove_all(copy / "gc_logs");
      fs::create_directories(copy / "gc_logs");
    }
    for (const auto& extra : c.extra) fs::copy_file(kJavaGc / extra, copy / "gc_logs" / extra);
    const fs::path db = copy.parent_path() / "k.db";
    fs::remove(db);
    ASSERT_EQ(cli_test::replay("import " + q(copy) + " --db " + q(db) + " -q", dir_).exitCode, 0);
    const auto sync = cli_test::replay("sync --db " + q(db), dir_);
    EXPECT_NE((sync.out + sync.err).find(c.want), std::string::npos) << sync.out << sync.err;
    for (const auto& extra : c.extra)
      EXPECT_NE((sync.out + sync.err).find(extra + (c.keepGc3 ? " left out (" : "")),
                std::string::npos)
          << "the line does not name " << extra << ":\n"
          << sync.out << sync.err;
    const auto suggested = cli_test::replay("suggest --db " + q(db), dir_);
    // No log that fits is a log left out: exit 3, as for an unreadable one (docs/cli.md).
    EXPECT_EQ(suggested.exitCode, c.keepGc3 ? 0 : 3) << suggested.err;
    EXPECT_NE((suggested.out + suggested.err).find(c.want), std::string::npos)
        << suggested.out << suggested.err;
    if (!c.keepGc3) continue;
    // The answers are those of the half's own log alone.
    db::OpenOptions options;
    options.mode = db::OpenMode::kReadOnly;
    auto opened = db::Database::open(db.string(), options);
    ASSERT_TRUE(opened) << opened.error();
    auto all = opened->allSuggestions();
    ASSERT_TRUE(all) << all.error();
    Answers got;
    for (const db::Suggestion& s : *all)
      for (const char* key : {"pushed", "sideOut", "oppOut", "ownOut", "oppgoal"})
        if (s.key == key)
          got[{s.eventId, s.key}] = std::string(valueName(s.value)) + " (" + s.evidence + ")";
    EXPECT_EQ(got, alone);
  }
}

// Java entries have whole seconds (truncated): sync widens each state change's lag window by 1 s
// and says so, where a GameController 3 log gives 0–533 ms.
TEST_F(JavaGcCli, SyncOnAJavaLogUsesItsOneSecondResolution) {
  const std::string game = "RC15-demo-half1";
  for (const auto& [log, window] : std::vector<std::pair<std::string, std::string>>{
           {"", "(each 0–533 ms after its GameController entry)"},
           {"demo-seed3-1min-RC15-half1-RoboCup2015.txt",
            "(each 0–1533 ms after its GameController entry)"}}) {
    SCOPED_TRACE(log.empty() ? "GameController 3" : log);
    const fs::path copy = dir_ / ("resolution-" + std::to_string(log.size())) / game;
    fs::remove_all(copy);
    fs::create_directories(copy.parent_path());
    fs::copy(dir_ / "games" / game, copy, fs::copy_options::recursive);
    if (!log.empty()) {
      fs::remove_all(copy / "gc_logs");
      fs::create_directories(copy / "gc_logs");
      fs::copy_file(kJavaGc / log, copy / "gc_logs" / log);
    }
    const fs::path db = copy.parent_path() / "k.db";
    fs::remove(db);
    ASSERT_EQ(cli_test::replay("import " + q(copy) + " --db " + q(db) + " -q", dir_).exitCode, 0);
    const auto sync = cli_test::replay("sync --db " + q(db), dir_);
    EXPECT_EQ(sync.exitCode, 0) << sync.err;
    EXPECT_NE(sync.out.find(window), std::string::npos) << sync.out;
  }
}

// `replay inspect` lists what a GameController log holds, undos applied and marked, instead of
// reading it as a game.log ("frame 909258802: representation name has no '\0'").
TEST_F(JavaGcCli, InspectListsWhatEachLogHolds) {
  const fs::path java = kJavaGc / "RoboCup2015-full.txt";
  const auto text = cli_test::replay("inspect " + q(java), dir_);
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_EQ(text.err, "");
  EXPECT_NE(text.out.find("Java GameController text log, "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("team home: Berlin United (Red)\nteam away: Nao-Team HTWK (Blue)\n"),
            std::string::npos)
      << text.out;
  EXPECT_NE(
      text.out.find("penalty  home (Red)          3  pushing            Player Pushing Red 3"),
      std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("Out by Red  [undone]"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("problems: 0"), std::string::npos) << text.out;

  const auto json = cli_test::replay("inspect --json " + q(java), dir_);
  ASSERT_EQ(json.exitCode, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["format"], "java");
  ASSERT_EQ(j["teams"].size(), 2u);
  EXPECT_EQ(j["teams"][1]["side"], "away");
  int undone = 0, penalties = 0;
  for (const auto& e : j["events"]) {
    undone += e["undone"].get<bool>();
    penalties += e["kind"] == "penalty";
    for (const char* field :
         {"time", "line", "kind", "side", "colour", "player", "call", "set_play"})
      EXPECT_TRUE(e.contains(field)) << field;
  }
  EXPECT_EQ(undone, 4);
  EXPECT_GE(penalties, 10);

  // The demo's GameController 3 log too.
  const auto gc3 = cli_test::replay(
      "inspect --json " + q(dir_ / "games" / "RC15-demo-half1" / "gc_logs" / "gc_150720-1400.yaml"),
      dir_);
  ASSERT_EQ(gc3.exitCode, 0) << gc3.err;
  const auto g = nlohmann::json::parse(gc3.out);
  EXPECT_EQ(g["format"], "gc3");
  EXPECT_FALSE(g["events"].empty());
}

}  // namespace
}  // namespace kicklab
