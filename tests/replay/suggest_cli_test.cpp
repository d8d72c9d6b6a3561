// Issue 16: `replay suggest` and `replay report --compare auto,ANNOTATOR` through the real
// binary on a demo game: every event gets its 15 suggestions, a rerun changes nothing, people's
// labels stay as they were, the report compares with a person, and bad input gets one line.

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <map>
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

// The rules without their calibration: each suggestion at the rule's own confidence.
fs::path rawRules(const fs::path& dir) {
  auto j = nlohmann::ordered_json::parse(
      cli_test::slurp(fs::path(KICKLAB_SOURCE_DIR) / "data" / "suggestion_rules.json"));
  j.erase("calibration");
  const fs::path path = dir / "raw-rules.json";
  std::ofstream(path) << j.dump(2);
  return path;
}

std::map<std::string, nlohmann::json> labelsOf(const cli_test::Run& report) {
  std::map<std::string, nlohmann::json> out;
  const auto j = nlohmann::json::parse(report.out);
  for (const auto& l : j.at("suggestions").at("labels")) out[l.at("label")] = l;
  return out;
}

// Issue 27: `replay calibrate` counts each kind of suggestion against a person's labels exactly
// as the report does, writes the shares as confidences with where they came from, and the
// suggestions made with that file are calibrated (on the same labels) and say which kinds are
// too unreliable to suggest; the report's reliability table shows it.
TEST_F(SuggestCli, CalibrateMeasuresEachKindAndTheCalibratedSuggestionsAgreeAsOftenAsTheySay) {
  const fs::path raw = rawRules(dir_);
  const std::string before = cli_test::slurp(db_);
  const fs::path cal = dir_ / "calibrated.json";
  const auto made = cli_test::replay("calibrate --db " + q(db_) + " --annotator truth --rules " +
                                         q(raw) + " --out " + q(cal) + " --note 'a test note'",
                                     dir_);
  ASSERT_EQ(made.exitCode, 0) << made.err;
  EXPECT_NE(made.out.find(" labeled by truth; wrote " + cal.string()), std::string::npos)
      << made.out;
  EXPECT_EQ(cli_test::slurp(db_), before);  // read only
  const auto file = nlohmann::json::parse(cli_test::slurp(cal));
  const auto& c = file.at("calibration");
  ASSERT_GE(c.at("source").size(), 3u);
  EXPECT_NE(c.at("source")[0].get<std::string>().find("against the labels of 'truth' in "),
            std::string::npos);
  EXPECT_NE(c.at("source")[1].get<std::string>().find("rc15-demo-half1 half 1"), std::string::npos);
  EXPECT_EQ(c.at("source").back(), "a test note");
  // Every kind's counts add up to the report's counts of the same suggestions.
  ASSERT_EQ(cli_test::replay("suggest --db " + q(db_) + " --rules " + q(raw), dir_).exitCode, 0);
  const auto rawReport = labelsOf(
      cli_test::replay("report --db " + q(db_) + " --compare auto,truth --format json", dir_));
  std::map<std::string, std::pair<int, int>> summed;  // label -> (events, agreed), own kinds
  std::map<std::string, int> unreliable;              // label -> events of kinds below 0.6
  for (const auto& e : c.at("entries")) {
    const int events = e.at("events"), agreed = e.at("agreed");
    if (e.at("raw").is_string()) continue;
    summed[e.at("label")].first += events;
    summed[e.at("label")].second += agreed;
    if (!e.contains("pooled")) {
      EXPECT_NEAR(e.at("confidence").get<double>(), (agreed + 0.5) / (events + 1), 1e-4);
    }
    if (e.at("confidence").get<double>() < 0.6) unreliable[e.at("label")] += events;
  }
  ASSERT_FALSE(summed.empty());
  for (const auto& [label, n] : summed) {
    const auto& l = rawReport.at(label);
    const int decided = l.at("true_positive").get<int>() + l.at("false_positive").get<int>() +
                        l.at("false_negative").get<int>() + l.at("true_negative").get<int>();
    EXPECT_EQ(n.first, decided) << label;
    EXPECT_EQ(n.second, l.at("true_positive").get<int>() + l.at("true_negative").get<int>())
        << label;
  }
  // With the calibrated file: every label's suggestions agree as often as they say (on the
  // labels they were calibrated on), and the unreliable kinds are left unknown.
  ASSERT_EQ(cli_test::replay("suggest --db " + q(db_) + " --rules " + q(cal), dir_).exitCode, 0);
  const auto report =
      cli_test::replay("report --db " + q(db_) + " --compare auto,truth --format json", dir_);
  const auto after = labelsOf(report);
  EXPECT_LE(nlohmann::json::parse(report.out).at("suggestions").at("calibration_error"), 0.03);
  for (const auto& [label, n] : summed) {
    const auto& l = after.at(label);
    EXPECT_EQ(l.at("unknown").get<int>(), rawReport.at(label).at("unknown").get<int>() +
                                              (unreliable.count(label) ? unreliable[label] : 0))
        << label;
    int binned = 0;
    for (const auto& b : l.at("reliability")) binned += b.at("suggestions").get<int>();
    EXPECT_EQ(binned, n.first - (unreliable.count(label) ? unreliable[label] : 0)) << label;
  }
  const auto md = cli_test::replay("report --db " + q(db_) + " --compare auto,truth", dir_);
  EXPECT_NE(md.out.find("| Label | Confidence | Suggestions | Mean confidence | Agreeing % |"),
            std::string::npos);
  EXPECT_NE(md.out.find("Expected calibration error (ECE) over all labels: "), std::string::npos);
  const auto csv =
      cli_test::replay("report --db " + q(db_) + " --compare auto,truth --format csv", dir_);
  EXPECT_NE(csv.out.find("\ncalibration_error,all,,truth,"), std::string::npos);
  EXPECT_NE(csv.out.find("\nreliability,fall,0.90-1.00,truth,"), std::string::npos);
}

TEST_F(SuggestCli, CalibrateRefusesBadInputWithOneLineAndWritesNothing) {
  const fs::path out = dir_ / "never.json";
  const std::string db = " --db " + q(db_);
  expectOneLine(cli_test::replay("calibrate" + db + " --annotator auto --out " + q(out), dir_), 2,
                "are the suggestions themselves");
  expectOneLine(cli_test::replay("calibrate" + db + " --annotator nobody --out " + q(out), dir_), 1,
                "no kick event labeled by 'nobody'");
  expectOneLine(
      cli_test::replay("calibrate" + db + " --annotator truth --game nosuch --out " + q(out), dir_),
      1, "no game named 'nosuch'");
  expectOneLine(
      cli_test::replay("calibrate" + db + " --annotator truth --unknown-below 2 --out " + q(out),
                       dir_),
      2, "--unknown-below");
  expectOneLine(cli_test::replay(
                    "calibrate" + db + " --annotator truth --min-events 0 --out " + q(out), dir_),
                2, "--min-events");
  expectOneLine(
      cli_test::replay(
          "calibrate --db " + q(dir_ / "missing.db") + " --annotator truth --out " + q(out), dir_),
      1, "no such database");
  EXPECT_FALSE(fs::exists(dir_ / "missing.db"));
  std::ofstream(dir_ / "bad-cal.json") << R"({"format": "kicklab-suggestion-rules", "version": 1,
      "calibration": {"entries": [{"label": "pushd", "value": "yes", "raw": 0.9, "events": 1,
      "agreed": 1, "confidence": 0.75}]}})";
  expectOneLine(cli_test::replay("calibrate" + db + " --annotator truth --rules " +
                                     q(dir_ / "bad-cal.json") + " --out " + q(out),
                                 dir_),
                1, "calibration.entries[0].label: unknown label 'pushd'");
  expectOneLine(cli_test::replay("suggest" + db + " --rules " + q(dir_ / "bad-cal.json"), dir_), 1,
                "calibration.entries[0].label: unknown label 'pushd'");
  EXPECT_FALSE(fs::exists(out));
  expectOneLine(cli_test::replay("calibrate" + db + " --annotator truth --out " +
                                     q(dir_ / "no-such-dir" / "x.json"),
                                 dir_),
                1, "no-such-dir");
}

}  // namespace
}  // namespace kicklab
