// The report reproduces thesis Table 4.1 from a data set with the thesis' counts, and handles
// agreement, action agreement and the output formats.

#include "kicklab/report/report.h"

#include <gtest/gtest.h>

#include "db_fixture.h"
#include "thesis_dataset.h"

namespace kicklab::report {
namespace {

db::Database thesisDb() {
  auto db = db::Database::open(":memory:");
  EXPECT_TRUE(db) << db.error();
  EXPECT_EQ(labels::test::addThesisGroup(*db, labels::test::kThesisNew, "thesis"), 163);
  EXPECT_EQ(labels::test::addThesisGroup(*db, labels::test::kThesisOld, "thesis"), 196);
  return std::move(db).value();
}

struct Expected {
  const char* row;
  int newCount;
  const char* newPercent;
  int oldCount;
  const char* oldPercent;
};

TEST(Report, ReproducesThesisTable41) {
  db::Database db = thesisDb();
  auto report = buildReport(db, {});
  ASSERT_TRUE(report) << report.error();
  ASSERT_EQ(report->groups, (std::vector<std::string>{"new", "old"}));
  // DESIGN.md §6, thesis values new vs old.
  const Expected expected[] = {
      {"Total number of kicks", 163, nullptr, 196, nullptr},
      {"Robot was localized", 150, "92.02", 165, "84.18"},
      {"Successful execution", 93, "57.06", 153, "78.06"},
      {"Failed execution", 70, "42.94", 43, "21.94"},
      {"Failed: opponent interference", 33, "47.14", 14, "32.56"},
      {"Failed: technical failure", 37, "52.86", 29, "67.44"},
      {"Successful execution + localized", 86, "52.76", 131, "66.84"},
      {"+1 (ball towards opponent goal or goal)", 67, "77.91", 88, "67.18"},
      {"0 (no improvement)", 15, "17.44", 39, "29.77"},
      {"-1 (ball towards own goal)", 4, "4.65", 4, "3.05"},
      {"Out at opponent goal line", 1, "1.16", 8, "6.11"},
  };
  ASSERT_EQ(report->rows.size(), std::size(expected));
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    const ReportRow& row = report->rows[i];
    const Expected& e = expected[i];
    SCOPED_TRACE(row.name);
    EXPECT_EQ(row.name, e.row);
    EXPECT_EQ(row.cells[0].count, e.newCount);
    EXPECT_EQ(row.cells[1].count, e.oldCount);
    if (e.newPercent != nullptr) {
      EXPECT_EQ(formatPercent(row.cells[0].percent()), e.newPercent);
      EXPECT_EQ(formatPercent(row.cells[1].percent()), e.oldPercent);
      ASSERT_TRUE(row.fisherP);
    }
  }
  // The last row: 1 of 86 vs 8 of 131.
  const ReportRow& out = report->rows.back();
  EXPECT_EQ(out.cells[0].base, 86);
  EXPECT_EQ(out.cells[1].base, 131);
  EXPECT_NEAR(*out.fisherP, 0.09076371851112965, 1e-12);
  EXPECT_NEAR(out.cells[0].ci.low, 0.0020555686652495644, 1e-12);

  const std::string md = formatReportMarkdown(*report);
  EXPECT_NE(md.find("| Robot was localized | share of N | 150 (92.02 %) [86.83, 95.28] | "
                    "165 (84.18 %) [78.42, 88.63] | 0.02461 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| Total number of kicks | N | 163 | 196 |"), std::string::npos);
  EXPECT_TRUE(report->agreement.empty());  // one annotator per event
}

TEST(Report, GroupByEventAndAnnotatorAndCompare) {
  db::Database db = thesisDb();
  auto byEvent = buildReport(db, {GroupBy::kEvent, "", "", "", ""});
  ASSERT_TRUE(byEvent);
  EXPECT_EQ(byEvent->groups, (std::vector<std::string>{"GO15", "RC15"}));
  EXPECT_EQ(byEvent->rows[0].cells[0].count, 196);
  auto swapped = buildReport(db, {GroupBy::kTag, "", "old", "new", ""});
  ASSERT_TRUE(swapped);
  EXPECT_EQ(swapped->compareA, "old");
  EXPECT_NEAR(*swapped->rows.back().fisherP, 0.09076371851112965, 1e-12);
  EXPECT_FALSE(buildReport(db, {GroupBy::kTag, "", "old", "nope", ""}));
  auto byAnnotator = buildReport(db, {GroupBy::kAnnotator, "", "", "", ""});
  ASSERT_TRUE(byAnnotator);
  EXPECT_EQ(byAnnotator->groups, std::vector<std::string>{"thesis"});
  EXPECT_EQ(byAnnotator->rows[0].cells[0].count, 359);
  EXPECT_FALSE(byAnnotator->rows[1].fisherP);  // one group: no test
}

TEST(Report, UnlabeledEventsDoNotCount) {
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db);
  auto s = db::test::seed(*db, 4);  // "test" scheme, group "new"
  ASSERT_TRUE(db->setLabel({s.events[0], "anna", "test"}, "moved", true));
  ASSERT_TRUE(db->setComment({s.events[1], "anna", "test"}, "can't see"));
  ASSERT_TRUE(db->setLabel({s.events[2], "anna", "test"}, "moved", true));
  ASSERT_TRUE(db->setLabel({s.events[2], "anna", "test"}, "moved", false));  // cleared again
  auto report = buildReport(*db, {});
  ASSERT_TRUE(report);
  EXPECT_EQ(report->rows[0].cells[0].count, 2);
}

// Issue 24: a labeled turn is not a kick of Table 4.1, whatever was stored on it.
TEST(Report, LabeledTurnsAreLeftOutAndCounted) {
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db);
  auto s = db::test::seed(*db, 3);
  db::KickEvent e;
  e.robotLogId = s.log;
  e.beginFrame = 900;
  e.endFrame = 920;
  e.action = "turn";
  auto id = db->upsertKickEvent(e);
  ASSERT_TRUE(id);
  ASSERT_TRUE(db->setLabel({s.events[0], "anna", "test"}, "moved", true));
  ASSERT_TRUE(db->setLabel({*id, "anna", "test"}, "moved", true));
  auto report = buildReport(*db, {});
  ASSERT_TRUE(report);
  EXPECT_EQ(report->rows[0].cells[0].count, 1) << "the turn was counted as a kick";
  EXPECT_EQ(report->turnsLeftOut, 1);
  auto md = formatReport(*report, ReportFormat::kMarkdown);
  ASSERT_TRUE(md);
  EXPECT_NE(md->find("1 labeled turn event(s) left out"), std::string::npos) << *md;
  auto json = formatReport(*report, ReportFormat::kJson);
  ASSERT_TRUE(json);
  EXPECT_NE(json->find("\"turns_left_out\": 1"), std::string::npos);
}

TEST(Report, AnnotatorAgreementAndDisagreements) {
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db);
  auto s = db::test::seed(*db, 4);
  // anna and bob: moved agrees on 3 of 4 events.
  const bool anna[] = {true, true, false, false};
  const bool bob[] = {true, false, false, false};
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(db->putAnnotation(
        {s.events[i], "anna", "test"},
        anna[i] ? std::vector<std::string>{"moved"} : std::vector<std::string>{"oppgoal"}, ""));
    ASSERT_TRUE(db->putAnnotation(
        {s.events[i], "bob", "test"},
        bob[i] ? std::vector<std::string>{"moved"} : std::vector<std::string>{"oppgoal"}, ""));
  }
  auto report = buildReport(*db, {});
  ASSERT_TRUE(report);
  EXPECT_EQ(report->rows[0].cells[0].count, 4);  // each event once
  const LabelAgreement* moved = nullptr;
  for (const auto& a : report->agreement) {
    if (a.key == "moved") moved = &a;
  }
  ASSERT_NE(moved, nullptr);
  EXPECT_EQ(moved->method, "cohen");
  EXPECT_EQ(moved->events, 4);
  EXPECT_EQ(moved->agreeing, 3);
  // po = 0.75; pe = 0.5*0.25 + 0.5*0.75 = 0.5; kappa = 0.5.
  ASSERT_TRUE(moved->kappa);
  EXPECT_NEAR(*moved->kappa, 0.5, 1e-12);
  int movedDisagreements = 0;
  for (const auto& d : report->disagreements) {
    if (d.key != "moved") continue;
    ++movedDisagreements;
    EXPECT_EQ(d.beginFrame, 200);
    EXPECT_EQ(d.yes, std::vector<std::string>{"anna"});
    EXPECT_EQ(d.no, std::vector<std::string>{"bob"});
  }
  EXPECT_EQ(movedDisagreements, 1);
  // A third annotator on one event switches to Fleiss' kappa.
  ASSERT_TRUE(db->putAnnotation({s.events[0], "carl", "test"}, {"moved"}, ""));
  auto three = buildReport(*db, {});
  ASSERT_TRUE(three);
  EXPECT_EQ(three->agreement.front().method, "fleiss");
}

TEST(Report, LoggedVersusReplayedAction) {
  auto db = db::Database::open(":memory:");
  ASSERT_TRUE(db);
  auto s = db::test::seed(*db, 3);  // logged action kick_short
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(db->setLabel({s.events[i], "anna", "test"}, "moved", true));
    ASSERT_TRUE(db->upsertReplayedDecision(
        {0, s.events[i], "rc15", i == 0 ? "kick_long" : "kick_short", "{}", 1}));
  }
  auto report = buildReport(*db, {});
  ASSERT_TRUE(report);
  ASSERT_EQ(report->actions.size(), 1u);
  EXPECT_EQ(report->actions[0].parameterSet, "rc15");
  EXPECT_EQ(report->actions[0].agree.count, 2);
  EXPECT_EQ(report->actions[0].agree.base, 3);
  EXPECT_NE(formatReportMarkdown(*report).find("| new | rc15 | 2 | 3 | 66.67 ["),
            std::string::npos);
}

TEST(Report, CsvJsonAndHtml) {
  db::Database db = thesisDb();
  auto report = buildReport(db, {});
  ASSERT_TRUE(report);
  const std::string csv = formatReportCsv(*report);
  EXPECT_NE(csv.find("table41,Robot was localized,N,new,150,163,92.02,86.83,95.28,0.02461"),
            std::string::npos)
      << csv;
  const std::string json = formatReportJson(*report);
  EXPECT_NE(json.find("\"group_by\": \"tag\""), std::string::npos);
  EXPECT_NE(json.find("\"fisher_p\""), std::string::npos);
  auto html = formatReportHtml(*report);
  ASSERT_TRUE(html) << html.error();
  EXPECT_EQ(html->rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html->find("150 (92.02 %)"), std::string::npos);
  // Bar chart plus one field map per group, each an embedded PNG.
  std::size_t images = 0;
  for (auto p = html->find("data:image/png;base64,iVBORw0KGgo"); p != std::string::npos;
       p = html->find("data:image/png;base64,iVBORw0KGgo", p + 1)) {
    ++images;
  }
  EXPECT_EQ(images, 3u);
  EXPECT_EQ(html->find("<svg"), std::string::npos);
  EXPECT_EQ(html->find("src=\"http"), std::string::npos);  // self-contained
}

}  // namespace
}  // namespace kicklab::report

namespace kicklab::report {
namespace {

// Issue 27: the reliability table's bins and the expected calibration error, by hand.
TEST(Report, ReliabilityBinsAndCalibrationError) {
  auto bins = reliabilityBins();
  ASSERT_EQ(bins.size(), 6u);
  EXPECT_DOUBLE_EQ(bins[0].from, 0.0);
  EXPECT_DOUBLE_EQ(bins[0].to, 0.5);
  EXPECT_DOUBLE_EQ(bins[5].from, 0.9);
  EXPECT_DOUBLE_EQ(bins[5].to, 1.0);
  EXPECT_FALSE(calibrationError(bins));
  // 10 suggestions at 0.95, 8 agreeing: |0.8 - 0.95| = 0.15; 30 at 0.7, 21 agreeing: 0.
  bins[5] = {0.9, 1.0, 10, 8, 9.5};
  bins[3] = {0.7, 0.8, 30, 21, 21.0};
  EXPECT_DOUBLE_EQ(*bins[5].meanConfidence(), 0.95);
  EXPECT_DOUBLE_EQ(*bins[5].share(), 0.8);
  EXPECT_NEAR(*calibrationError(bins), (10 * 0.15 + 30 * 0.0) / 40, 1e-12);
}

}  // namespace
}  // namespace kicklab::report
