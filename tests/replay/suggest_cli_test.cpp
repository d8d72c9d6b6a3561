// Issue 16: `replay suggest` and `replay report --compare auto,ANNOTATOR` through the real
// binary on a demo game: every event gets its 15 suggestions, a rerun changes nothing, people's
// labels stay as they were, the report compares with a person, and bad input gets one line.

#include <gtest/gtest.h>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "expect_one_line.h"
#include "kicklab/db/database.h"
#include "run_replay.h"

namespace kicklab {
namespace {

using cli_test::expectOneLine;
namespace fs = std::filesystem;

using cli_test::q;

// One 2-minute demo game with its truth labels imported, shared by the tests (made once).
class SuggestCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each test as its own process, two at a time: one folder per process.
    dir_ = fs::path(KICKLAB_BINARY_DIR) / "cli-tests" / ("suggest-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const auto demo = cli_test::demo("--minutes 2 --home rc15 --size 160x96", dir_ / "games", dir_);
    ASSERT_EQ(demo.exitCode, 0) << demo.err;
    game_ = dir_ / "games" / "rc15-demo-half1";
    db_ = dir_ / "k.db";
    const auto imported = cli_test::replay("import " + q(game_) + " --db " + q(db_) + " -q", dir_);
    ASSERT_EQ(imported.exitCode, 0) << imported.err;
    for (const auto& robot : fs::directory_iterator(game_ / "game_logs")) {
      const auto labels = cli_test::replay(
          "labels import " + q(robot.path() / "labels-truth.json") + " --db " + q(db_), dir_);
      ASSERT_EQ(labels.exitCode, 0) << labels.err;
    }
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  static db::Database open() {
    db::OpenOptions options;
    options.mode = db::OpenMode::kExisting;
    auto db = db::Database::open(db_.string(), options);
    EXPECT_TRUE(db) << db.error();
    return std::move(*db);
  }
  static inline fs::path dir_, game_, db_;
};

std::vector<db::Suggestion> stored(db::Database& db) {
  auto s = db.allSuggestions();
  EXPECT_TRUE(s) << s.error();
  return s ? *s : std::vector<db::Suggestion>{};
}

std::size_t events(db::Database& db) {
  std::size_t n = 0;
  auto games = db.games();
  EXPECT_TRUE(games);
  for (const auto& g : *games) {
    auto logs = db.robotLogs(g.id);
    if (!logs) continue;
    for (const auto& l : *logs) {
      auto e = db.kickEvents(l.id);
      if (e) n += e->size();
    }
  }
  return n;
}

TEST_F(SuggestCli, EveryEventGetsItsSuggestionsAndARerunChangesNothing) {
  const auto first = cli_test::replay("suggest --db " + q(db_), dir_);
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_NE(first.out.find("suggested "), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("oppgoal"), std::string::npos) << first.out;
  std::vector<db::Suggestion> before;
  std::size_t auditBefore = 0;
  {
    auto db = open();
    before = stored(db);
    EXPECT_EQ(before.size(), 15 * events(db));
    auditBefore = db.audit()->size();
    std::size_t decided = 0;
    for (const auto& g : before) decided += g.value != db::SuggestedValue::kUnknown;
    EXPECT_GT(decided, before.size() / 2);  // most labels are decided by the evidence
  }
  const auto again = cli_test::replay("suggest --db " + q(db_) + " --quiet", dir_);
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(std::count(again.out.begin(), again.out.end(), '\n'), 1) << again.out;
  auto db = open();
  const auto after = stored(db);
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_EQ(after[i].key, before[i].key);
    EXPECT_EQ(after[i].value, before[i].value);
    EXPECT_EQ(after[i].evidence, before[i].evidence);
  }
  EXPECT_EQ(db.audit()->size(), auditBefore);
}

TEST_F(SuggestCli, PeoplesLabelsStayAsTheyWere) {
  std::vector<db::EventAnnotation> before;
  {
    auto db = open();
    before = *db.eventAnnotations();
  }
  ASSERT_FALSE(before.empty());
  ASSERT_EQ(cli_test::replay("suggest --db " + q(db_), dir_).exitCode, 0);
  auto db = open();
  const auto after = *db.eventAnnotations();
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_EQ(after[i].annotation.annotator, before[i].annotation.annotator);
    EXPECT_EQ(after[i].annotation.labels, before[i].annotation.labels);
    EXPECT_EQ(after[i].annotation.updatedMs, before[i].annotation.updatedMs);
  }
  for (const auto& a : after) EXPECT_NE(a.annotation.annotator, db::kSuggestionAnnotator);
}

TEST_F(SuggestCli, TheReportComparesTheSuggestionsWithAPerson) {
  ASSERT_EQ(cli_test::replay("suggest --db " + q(db_), dir_).exitCode, 0);
  const auto md = cli_test::replay("report --db " + q(db_) + " --compare auto,truth", dir_);
  ASSERT_EQ(md.exitCode, 0) << md.err;
  EXPECT_NE(md.out.find("## Suggestions (auto) against truth"), std::string::npos) << md.out;
  EXPECT_NE(
      md.out.find("| Label | Events | Unknown | Agreement % | Precision % | Recall % | Kappa |"),
      std::string::npos);
  const auto js =
      cli_test::replay("report --db " + q(db_) + " --compare truth,auto --format json", dir_);
  ASSERT_EQ(js.exitCode, 0) << js.err;
  const auto j = nlohmann::json::parse(js.out);
  const auto& s = j.at("suggestions");
  EXPECT_EQ(s.at("annotator"), "truth");
  EXPECT_GT(s.at("events").get<int>(), 10);
  EXPECT_LT(s.at("changes_after_accept").get<int>(), s.at("labels_set").get<int>());
  std::map<std::string, nlohmann::json> byLabel;
  for (const auto& l : s.at("labels")) byLabel[l.at("label")] = l;
  ASSERT_EQ(byLabel.size(), 15u);
  EXPECT_EQ(byLabel.at("badView").at("unknown"), byLabel.at("badView").at("events"));
  EXPECT_EQ(byLabel.at("oppgoal").at("unknown"), 0);
  const auto html = cli_test::replay(
      "report --db " + q(db_) + " --compare auto,truth --format html --out " + q(dir_ / "r.html"),
      dir_);
  ASSERT_EQ(html.exitCode, 0) << html.err;
  EXPECT_NE(cli_test::slurp(dir_ / "r.html").find("Suggestions (auto) against truth"),
            std::string::npos);
  expectOneLine(cli_test::replay("report --db " + q(db_) + " --compare auto,auto", dir_), 2,
                "compare the suggestions with a person");
  expectOneLine(cli_test::replay("report --db " + q(db_) + " --compare auto,nobody", dir_), 1,
                "no event both suggested (replay suggest) and labeled by 'nobody'");
}

TEST_F(SuggestCli, BadInputGetsOneLineAndChangesNothing) {
  ASSERT_EQ(cli_test::replay("suggest --db " + q(db_), dir_).exitCode, 0);
  std::vector<db::Suggestion> before;
  {
    auto db = open();
    before = stored(db);
  }
  expectOneLine(cli_test::replay("suggest --db " + q(db_) + " --rules /nonexistent.json", dir_), 1,
                "/nonexistent.json: cannot open file");
  std::ofstream(dir_ / "typo.json")
      << R"({"format": "kicklab-suggestion-rules", "version": 1, "fall": {"afterS": 3}})";
  expectOneLine(
      cli_test::replay("suggest --db " + q(db_) + " --rules " + q(dir_ / "typo.json"), dir_), 1,
      "unknown key 'afterS'");
  expectOneLine(cli_test::replay("suggest --db " + q(db_) + " --game nosuch", dir_), 1,
                "no game named 'nosuch'");
  expectOneLine(cli_test::replay("suggest --db " + q(dir_ / "missing.db"), dir_), 1,
                "no such database");
  EXPECT_FALSE(fs::exists(dir_ / "missing.db"));
  auto db = open();
  const auto after = stored(db);
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < after.size(); ++i) EXPECT_EQ(after[i].evidence, before[i].evidence);
  // Nobody labels as the suggestions.
  auto r =
      db.setLabel({before.front().eventId, db::kSuggestionAnnotator, "default15"}, "moved", true);
  EXPECT_FALSE(r);
}

}  // namespace
}  // namespace kicklab
