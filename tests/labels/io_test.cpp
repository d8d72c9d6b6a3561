// Label import/export: the labeling tool's per-log JSON, the merged archive, CSV; lossless round
// trips, idempotent re-import, and bad files that change nothing.

#include "kicklab/labels/io.h"

#include <gtest/gtest.h>

#include "kicklab/labels/scheme.h"
#include "thesis_dataset.h"

namespace kicklab::labels {
namespace {

db::Database memoryDb() {
  auto db = db::Database::open(":memory:");
  EXPECT_TRUE(db) << db.error();
  return std::move(db).value();
}

// An imported game in the older labeling-tool layout: game "rc15_devils", half 1, two logs.
struct Imported {
  std::int64_t game = 0, log1 = 0, log2 = 0;
};
Imported importGame(db::Database& db) {
  Imported out;
  db::Game g;
  g.name = "rc15_devils";
  g.half = 1;
  g.event = "RC15";
  out.game = *db.upsertGame(g);
  db::RobotLog a;
  a.gameId = out.game;
  a.path = "log/rc15_devils/half1/1_93_Nao0225/game.log";
  a.playerNumber = 1;
  out.log1 = *db.upsertRobotLog(a);
  db::RobotLog b = a;
  b.path = "log/rc15_devils/half1/3_95_Nao0222/game.log";
  b.playerNumber = 3;
  out.log2 = *db.upsertRobotLog(b);
  for (std::int64_t log : {out.log1, out.log2}) {
    for (int f : {1000, 2000, 3000}) {
      db::KickEvent e;
      e.robotLogId = log;
      e.beginFrame = f + (log == out.log2 ? 7 : 0);
      e.endFrame = e.beginFrame + 40;
      e.action = "kick_short";
      EXPECT_TRUE(db.upsertKickEvent(e));
    }
  }
  return out;
}

const char* const kPerLog = R"({"intervals": [
  {"type": "kick_short", "begin": 1000, "end": 1040, "pose": {"x": 1200, "y": -300, "r": 0.5},
   "ball": {"x": 1400, "y": -280},
   "labels": {"basisLabels": [], "situationLabels": ["moved", "balldirection"],
              "resultLabels": ["ballToOppGoal"], "comment": "clean"}},
  {"type": "kick_short", "begin": 3000, "end": 3040,
   "labels": {"basisLabels": ["delocalized"], "situationLabels": [], "resultLabels": [],
              "comment": ""}}]})";

const std::filesystem::path kPerLogPath = "log/rc15_devils/half1/1_93_Nao0225/labels-anna.json";

std::size_t auditSize(db::Database& db) {
  auto a = db.audit();
  EXPECT_TRUE(a);
  return a ? a->size() : 0;
}

TEST(LabelsImport, PerLogFileIntoImportedGame) {
  db::Database db = memoryDb();
  const Imported g = importGame(db);
  auto summary = labels::importLabelsText(db, kPerLog, kPerLogPath, {});
  ASSERT_TRUE(summary) << summary.error();
  EXPECT_EQ(summary->annotations, 2);
  EXPECT_EQ(summary->eventsCreated, 0);
  auto e = db.findKickEvent(g.log1, 1000);
  ASSERT_TRUE(e && e->has_value());
  auto a = db.annotation((*e)->id, "anna");
  ASSERT_TRUE(a && a->has_value());
  EXPECT_EQ((*a)->labels, (std::vector<std::string>{"moved", "balldirection", "ballToOppGoal"}));
  EXPECT_EQ((*a)->comment, "clean");
  EXPECT_EQ((*a)->scheme, "default15");
}

TEST(LabelsImport, ReimportIsIdempotent) {
  db::Database db = memoryDb();
  importGame(db);
  ASSERT_TRUE(labels::importLabelsText(db, kPerLog, kPerLogPath, {}));
  const std::size_t before = auditSize(db);
  auto again = labels::importLabelsText(db, kPerLog, kPerLogPath, {});
  ASSERT_TRUE(again);
  EXPECT_EQ(again->annotationsChanged, 0);
  EXPECT_EQ(auditSize(db), before);
  auto rows = db.eventAnnotations();
  ASSERT_TRUE(rows);
  EXPECT_EQ(rows->size(), 2u);
}

TEST(LabelsImport, MergeKeepsLabelsAndReplaceIsExplicit) {
  db::Database db = memoryDb();
  const Imported g = importGame(db);
  ASSERT_TRUE(labels::importLabelsText(db, kPerLog, kPerLogPath, {}));
  auto e = db.findKickEvent(g.log1, 1000);
  const db::AnnotationRef ref{(*e)->id, "anna", "default15"};
  ASSERT_TRUE(db.setLabel(ref, "pushed", true));  // labeled later in the app
  ASSERT_TRUE(labels::importLabelsText(db, kPerLog, kPerLogPath, {}));
  auto a = db.annotation((*e)->id, "anna");
  EXPECT_EQ((*a)->labels.size(), 4u);  // pushed kept
  labels::LabelImportOptions replace;
  replace.replace = true;
  ASSERT_TRUE(labels::importLabelsText(db, kPerLog, kPerLogPath, replace));
  a = db.annotation((*e)->id, "anna");
  EXPECT_EQ((*a)->labels.size(), 3u);
}

TEST(LabelsImport, BadFilesChangeNothing) {
  db::Database db = memoryDb();
  importGame(db);
  ASSERT_TRUE(labels::ensureLabelScheme(db, "default15"));
  const std::size_t before = auditSize(db);

  std::string unknownKey = kPerLog;
  unknownKey.replace(unknownKey.find("\"ballToOppGoal\""), 15, "\"ballToMars\"");
  auto r1 = labels::importLabelsText(db, unknownKey, kPerLogPath, {});
  ASSERT_FALSE(r1);
  EXPECT_NE(r1.error().find("unknown label 'ballToMars'"), std::string::npos) << r1.error();
  EXPECT_NE(r1.error().find("intervals[0]"), std::string::npos) << r1.error();

  std::string wrongGroup = kPerLog;
  wrongGroup.replace(wrongGroup.find("[\"delocalized\"]"), 15, "[\"moved\"]");
  auto r2 = labels::importLabelsText(db, wrongGroup, kPerLogPath, {});
  ASSERT_FALSE(r2);
  EXPECT_NE(r2.error().find("belongs to the situation labels"), std::string::npos) << r2.error();
  EXPECT_NE(r2.error().find("intervals[1]"), std::string::npos);

  auto r3 = labels::importLabelsText(db, kPerLog,
                                     "log/rc15_devils/half1/9_99_Nao0000/labels-anna.json", {});
  ASSERT_FALSE(r3);
  EXPECT_NE(r3.error().find("robot log '9_99_Nao0000'"), std::string::npos) << r3.error();
  EXPECT_NE(r3.error().find("is not imported"), std::string::npos);

  auto r4 = labels::importLabelsText(db, kPerLog,
                                     "log/other_game/half2/1_93_Nao0225/labels-anna.json", {});
  ASSERT_FALSE(r4);
  EXPECT_NE(r4.error().find("game 'other_game' half 2 is not imported"), std::string::npos);

  std::string noEvent = kPerLog;
  noEvent.replace(noEvent.find("3000, \"end\": 3040"), 17, "3333, \"end\": 3373");
  auto r5 = labels::importLabelsText(db, noEvent, kPerLogPath, {});
  ASSERT_FALSE(r5);
  EXPECT_NE(r5.error().find("begins at frame 3333"), std::string::npos) << r5.error();

  auto r6 =
      labels::importLabelsText(db, kPerLog, "log/rc15_devils/half1/1_93_Nao0225/labels.json", {});
  ASSERT_FALSE(r6);
  EXPECT_NE(r6.error().find("--annotator"), std::string::npos);

  auto r7 = labels::importLabelsText(db, "{\"intervals\": [{\"begin\": ", kPerLogPath, {});
  ASSERT_FALSE(r7);
  auto r8 = labels::importLabelsText(db, "just text", kPerLogPath, {});
  ASSERT_FALSE(r8);
  EXPECT_NE(r8.error().find("not a label file"), std::string::npos);

  EXPECT_EQ(auditSize(db), before);
  auto rows = db.eventAnnotations();
  ASSERT_TRUE(rows);
  EXPECT_TRUE(rows->empty());
}

const char* const kArchive = R"({
  "2015-04-24_GO15_NaoDevils-1": [
    {"anna": {"intervals": [
       {"type": "kick_long", "begin": 500, "end": 530, "pose": {"x": -1000.5, "y": 200, "r": 3.1},
        "ball": {"x": -900, "y": 210},
        "labels": {"basisLabels": ["badView"], "situationLabels": ["moved"],
                   "resultLabels": ["sideOut"], "comment": "near the \"line\", maybe"}}]},
     "bob": {"intervals": [
       {"type": "kick_long", "begin": 500, "end": 530, "pose": {"x": -1000.5, "y": 200, "r": 3.1},
        "ball": {"x": -900, "y": 210},
        "labels": {"basisLabels": [], "situationLabels": ["moved"], "resultLabels": [],
                   "comment": ""}}]}},
    {},
    {"anna": {"intervals": [
       {"type": "sidekick_left", "begin": 900, "end": 920, "pose": {"x": 10, "y": 20, "r": 0},
        "ball": {"x": 30, "y": 40},
        "labels": {"basisLabels": [], "situationLabels": [], "resultLabels": ["oppgoal"],
                   "comment": ""}}]}}],
  "2015-07-22_RC15_HTWK-2": [
    {"anna": {"intervals": [
       {"type": "kick_short", "begin": 77, "end": 99, "pose": {"x": 0.001, "y": 0, "r": -1},
        "ball": {"x": 0, "y": 0},
        "labels": {"basisLabels": [], "situationLabels": ["touch"], "resultLabels": [],
                   "comment": "x,y\nsecond line"}}]}}]
})";

TEST(LabelsImport, ArchiveCreatesGamesAndMapsGroups) {
  db::Database db = memoryDb();
  labels::LabelImportOptions o;
  o.groups = {{"*_GO15_*", "old"}, {"*_RC15_*", "new"}};
  auto s = labels::importLabelsText(db, kArchive, "labels.json.archive", o);
  ASSERT_TRUE(s) << s.error();
  EXPECT_EQ(s->gamesCreated, 2);
  EXPECT_EQ(s->robotLogsCreated, 4);
  EXPECT_EQ(s->eventsCreated, 3);
  EXPECT_EQ(s->annotations, 4);
  auto go = db.findGame("2015-04-24_GO15_NaoDevils", 1);
  ASSERT_TRUE(go && go->has_value());
  EXPECT_EQ((*go)->groupTag, "old");
  auto rc = db.findGame("2015-07-22_RC15_HTWK", 2);
  ASSERT_TRUE(rc && rc->has_value());
  EXPECT_EQ((*rc)->groupTag, "new");
  auto logs = db.robotLogs((*go)->id);
  ASSERT_EQ(logs->size(), 3u);
  auto events = db.kickEvents((*logs)[0].id);
  ASSERT_EQ(events->size(), 1u);
  EXPECT_DOUBLE_EQ((*events)[0].poseX, -1.0005);
  EXPECT_DOUBLE_EQ((*events)[0].poseRot, 3.1);
  EXPECT_EQ((*events)[0].action, "kick_long");
  auto a = db.annotations((*events)[0].id);
  ASSERT_EQ(a->size(), 2u);
  EXPECT_EQ((*a)[0].comment, "near the \"line\", maybe");

  // Again: nothing new, nothing changed.
  const std::size_t before = auditSize(db);
  auto again = labels::importLabelsText(db, kArchive, "labels.json.archive", o);
  ASSERT_TRUE(again) << again.error();
  EXPECT_EQ(again->gamesCreated + again->eventsCreated + again->annotationsChanged, 0);
  EXPECT_EQ(auditSize(db), before);
}

TEST(LabelsImport, ArchiveMatchesImportedRobotLogsByEvents) {
  db::Database db = memoryDb();
  const Imported g = importGame(db);
  // Entry 0 names frames of log 2 (1007, 3007), entry 1 frames of log 1.
  const std::string archive = R"({"rc15_devils-1": [
    {"anna": {"intervals": [{"type": "kick_short", "begin": 1007, "end": 1047,
                             "labels": {"basisLabels": ["noBall"]}},
                            {"type": "kick_short", "begin": 3007, "end": 3047}]}},
    {"anna": {"intervals": [{"type": "kick_short", "begin": 2000, "end": 2040,
                             "labels": {"situationLabels": ["fall"]}}]}}]})";
  auto s = labels::importLabelsText(db, archive, "a.json", {});
  ASSERT_TRUE(s) << s.error();
  EXPECT_EQ(s->eventsCreated, 0);
  auto e = db.findKickEvent(g.log1, 2000);
  auto a = db.annotation((*e)->id, "anna");
  ASSERT_TRUE(a && a->has_value());
  EXPECT_EQ((*a)->labels, std::vector<std::string>{"fall"});
  auto e2 = db.findKickEvent(g.log2, 1007);
  auto a2 = db.annotation((*e2)->id, "anna");
  EXPECT_TRUE(a2 && a2->has_value());
  // An unlabeled interval stores nothing (issue 12: the tool writes every run of the log).
  auto e3 = db.findKickEvent(g.log2, 3007);
  auto a3 = db.annotation((*e3)->id, "anna");
  EXPECT_TRUE(a3 && !a3->has_value());

  const std::string noMatch = R"({"rc15_devils-1": [
    {"anna": {"intervals": [{"type": "kick_short", "begin": 1234, "end": 1250,
                             "labels": {"comment": "no such kick"}}]}}]})";
  auto bad = labels::importLabelsText(db, noMatch, "b.json", {});
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().find("b.json: rc15_devils-1[0]"), std::string::npos) << bad.error();
}

// Issue 12: the tool's format gives log times (seconds); games created from a frame-number
// archive have none, so export says so instead of writing wrong times (CSV still works). The
// round trip through the tool's format is ToolFormat.ExportWritesTheToolsIntervalsAndImportsBack.
TEST(LabelsExport, FrameNumberArchiveGamesNeedTheirLogsForTheToolsFormat) {
  db::Database a = memoryDb();
  ASSERT_TRUE(labels::importLabelsText(a, kArchive, "in.json", {}));
  auto exported = labels::exportLabels(a, labels::LabelExportFormat::kVideoLogLabeling);
  ASSERT_FALSE(exported);
  EXPECT_NE(exported.error().find("labels-archive/2015-04-24_GO15_NaoDevils-1/00: the robot log "
                                  "has no log times"),
            std::string::npos)
      << exported.error();
  EXPECT_TRUE(labels::exportLabels(a, labels::LabelExportFormat::kCsv));
}

// Issue 26: a CSV row is checked against what is stored, as a JSON interval is; duplicates and
// changes to a stored game or log are refused, with the line; nothing stored changes.
TEST(LabelsImport, CsvRowsAreCheckedAgainstWhatIsStored) {
  db::Database db = memoryDb();
  importGame(db);
  ASSERT_TRUE(labels::importLabelsText(db, kPerLog, kPerLogPath, {}));
  auto csv = labels::exportLabels(db, labels::LabelExportFormat::kCsv);
  ASSERT_TRUE(csv) << csv.error();
  std::vector<std::string> lines;
  for (std::size_t at = 0, next; at < csv->size(); at = next + 1) {
    next = csv->find('\n', at);
    lines.push_back(csv->substr(at, next - at));
  }
  ASSERT_EQ(lines.size(), 3u);  // the header and the two annotated events
  // Column k of a line (no quoted fields in these lines) replaced by `value`.
  const auto with = [](std::string line, std::size_t k, const std::string& value) {
    std::size_t begin = 0;
    for (std::size_t i = 0; i < k; ++i) begin = line.find(',', begin) + 1;
    const std::size_t end = line.find(',', begin);
    return line.replace(begin, end - begin, value);
  };
  const auto text = [](const std::vector<std::string>& rows) {
    std::string out;
    for (const auto& r : rows) out += r + "\n";
    return out;
  };
  const std::string& header = lines[0];
  const std::string& row = lines[1];
  struct Case {
    std::string file, error;
  };
  const std::vector<Case> cases = {
      {text({header, row, lines[2], row}),
       "x.csv:4: the same event and annotator as line 2 (robot_log "
       "log/rc15_devils/half1/1_93_Nao0225/game.log, begin_frame 1000, annotator anna)"},
      {text({header.substr(0, header.rfind(',')) + ",moved,comment",
             row.substr(0, row.rfind(',')) + ",0" + row.substr(row.rfind(','))}),
       "x.csv:1: column 'moved' appears twice"},
      {text({header, with(row, 7, "")}), "x.csv:2: robot_log is empty"},
      {text({header, with(with(row, 0, "other"), 1, "0")}), "x.csv:2: half '0' is not 1 or 2"},
      {text({header, with(with(row, 0, "other"), 1, "99999")}),
       "x.csv:2: half '99999' is not 1 or 2"},
      {text({header, with(row, 3, "2019-07-04")}),
       "x.csv:2: date '2019-07-04' differs from the stored game's '' (game rc15_devils half 1; "
       "a label import does not change a game)"},
      {text({header, with(row, 4, "HTWK")}), "x.csv:2: team_a 'HTWK' differs"},
      {text({header, with(row, 8, "3")}),
       "x.csv:2: player 3 robot '', but the stored log/rc15_devils/half1/1_93_Nao0225/game.log "
       "is player 1 robot ''"},
      {text({header, with(row, 14, "kick_long")}),
       "x.csv:2: kick_long at frames 1000-1040, but the stored event of "
       "log/rc15_devils/half1/1_93_Nao0225/game.log there is a kick_short at frames 1000-1040"},
      {text({header, with(row, 11, "99999")}), "but the stored event of"},
      {text({header, with(with(row, 10, "5000"), 11, "5040")}),
       "x.csv:2: no kick event of log/rc15_devils/half1/1_93_Nao0225/game.log begins at frame "
       "5000"},
      // A game this import creates: its later rows must describe it alike.
      {text({header, with(row, 0, "new"), with(with(lines[2], 0, "new"), 5, "B-Human")}),
       "x.csv:3: team_b 'B-Human' differs from line 2's ''"},
  };
  const std::size_t before = auditSize(db);
  for (const auto& c : cases) {
    auto r = labels::importLabelsText(db, c.file, "x.csv", {});
    ASSERT_FALSE(r) << c.error;
    EXPECT_NE(r.error().find(c.error), std::string::npos) << r.error();
    EXPECT_EQ(auditSize(db), before) << c.error;
  }
  // The file as exported still imports, and changes nothing.
  auto same = labels::importLabelsText(db, *csv, "x.csv", {});
  ASSERT_TRUE(same) << same.error();
  EXPECT_EQ(auditSize(db), before);
}

TEST(LabelsRoundTrip, CsvExportImportIsLossless) {
  db::Database a = memoryDb();
  ASSERT_TRUE(labels::test::addThesisGroup(a, labels::test::kThesisNew, "thesis"));
  labels::LabelImportOptions o;
  o.groups = {{"*GO15*", "old"}};
  ASSERT_TRUE(labels::importLabelsText(a, kArchive, "in.json", o));
  auto csv = labels::exportLabels(a, labels::LabelExportFormat::kCsv);
  ASSERT_TRUE(csv) << csv.error();
  EXPECT_NE(csv->find("\"x,y\nsecond line\""), std::string::npos);
  db::Database b = memoryDb();
  auto s = labels::importLabelsText(b, *csv, "labels.csv", {});
  ASSERT_TRUE(s) << s.error();
  EXPECT_EQ(s->annotations, 163 + 4);
  auto again = labels::exportLabels(b, labels::LabelExportFormat::kCsv);
  ASSERT_TRUE(again);
  EXPECT_EQ(*again, *csv);
  // Re-import into the same database changes nothing.
  const std::size_t before = auditSize(b);
  ASSERT_TRUE(labels::importLabelsText(b, *csv, "labels.csv", {}));
  EXPECT_EQ(auditSize(b), before);
}

TEST(LabelsImport, BadCsvChangesNothing) {
  db::Database a = memoryDb();
  ASSERT_TRUE(labels::importLabelsText(a, kArchive, "in.json", {}));
  auto csv = labels::exportLabels(a, labels::LabelExportFormat::kCsv);
  ASSERT_TRUE(csv);
  db::Database b = memoryDb();
  std::string badValue = *csv;
  const auto lastRow = badValue.rfind(",1,");
  ASSERT_NE(lastRow, std::string::npos);
  badValue.replace(lastRow, 3, ",7,");
  auto r = labels::importLabelsText(b, badValue, "bad.csv", {});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("bad.csv:"), std::string::npos) << r.error();
  auto games = b.games();
  EXPECT_TRUE(games->empty());
  auto r2 = labels::importLabelsText(b, "game,half\nx,1\n", "short.csv", {});
  ASSERT_FALSE(r2);
  EXPECT_NE(r2.error().find("short.csv:1: header"), std::string::npos);
}

TEST(LabelsFormat, GameKeysAndGroupMappings) {
  EXPECT_EQ(labels::splitGameKey("2015-07-22_RC15_HTWK-2"),
            (std::pair<std::string, int>{"2015-07-22_RC15_HTWK", 2}));
  EXPECT_EQ(labels::splitGameKey("game-half1"), (std::pair<std::string, int>{"game", 1}));
  EXPECT_EQ(labels::splitGameKey("2015-07-22"), (std::pair<std::string, int>{"2015-07-22", 0}));
  EXPECT_EQ(labels::splitGameKey("x-9"), (std::pair<std::string, int>{"x-9", 0}));
  EXPECT_EQ(labels::gameKey("g", 2), "g-2");
  auto m = labels::parseGroupMapping("*-GO-*=old");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->pattern, "*-GO-*");
  EXPECT_EQ(m->tag, "old");
  EXPECT_FALSE(labels::parseGroupMapping("nope"));
  EXPECT_FALSE(labels::parseGroupMapping("=x"));
}

TEST(LabelScheme, ShippedSchemesLoad) {
  auto s15 = labels::loadLabelScheme("default15");
  ASSERT_TRUE(s15) << s15.error();
  EXPECT_EQ(s15->labels.size(), 15u);
  auto s17 = labels::loadLabelScheme("labels2018");
  ASSERT_TRUE(s17) << s17.error();
  EXPECT_EQ(s17->labels.size(), 17u);
  int basis = 0, situation = 0, result = 0;
  for (const auto& l : s15->labels) {
    basis += l.group == db::LabelGroup::kBasis;
    situation += l.group == db::LabelGroup::kSituation;
    result += l.group == db::LabelGroup::kResult;
  }
  EXPECT_EQ(basis, 4);
  EXPECT_EQ(situation, 5);
  EXPECT_EQ(result, 6);
  EXPECT_FALSE(labels::parseLabelScheme(
      R"({"name": "x", "labels": [{"key": "a", "group": "bogus"}]})", "x.json"));
  EXPECT_FALSE(labels::parseLabelScheme(
      R"({"name": "x", "labels": [{"key": "a", "group": "basis"}, {"key": "a", "group": "basis"}]})",
      "x.json"));
}

TEST(LabelScheme, BadFilesNameThePlace) {
  EXPECT_FALSE(labels::parseLabelScheme("", "x.json"));
  EXPECT_FALSE(labels::parseLabelScheme("[1]", "x.json"));
  EXPECT_FALSE(labels::parseLabelScheme(R"({"labels": []})", "x.json"));
  EXPECT_FALSE(labels::parseLabelScheme(R"({"name": "s", "labels": []})", "x.json"));
  auto e = labels::parseLabelScheme(R"({"name": "s", "labels": [{"key": "a", "group": "nope"}]})",
                                    "x.json");
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().find("x.json: labels[0]"), std::string::npos) << e.error();
  EXPECT_FALSE(
      labels::parseLabelScheme(R"({"name": "s", "labels": [{"group": "basis"}]})", "x.json"));
  auto sorted = labels::parseLabelScheme(
      R"({"name": "s", "labels": [{"key": "b", "group": "basis", "order": 2},
                                  {"key": "a", "group": "basis", "order": 1}]})",
      "x.json");
  ASSERT_TRUE(sorted) << sorted.error();
  EXPECT_EQ(sorted->labels.front().key, "a");
}

// Issue 8: a database that stored default15 while ballToOppGoal was on N gets the shipped M, so
// N is "next event" in the app there too; a scheme the data folder does not have stays as stored.
TEST(LabelScheme, ShippedSchemesBringStoredHotkeysUpToDate) {
  db::Database db = memoryDb();
  auto old = labels::loadLabelScheme("default15");
  ASSERT_TRUE(old) << old.error();
  for (auto& l : old->labels)
    if (l.key == "ballToOppGoal") l.hotkey = "n";
  ASSERT_TRUE(db.upsertLabelScheme(*old));
  db::LabelScheme mine = *old;
  mine.name = "mine";
  ASSERT_TRUE(db.upsertLabelScheme(mine));
  const auto hotkeyOf = [](const db::LabelScheme& s, const std::string& key) {
    for (const auto& l : s.labels)
      if (l.key == key) return l.hotkey;
    return std::string("(none)");
  };
  auto fresh = labels::ensureLabelScheme(db, "default15");
  ASSERT_TRUE(fresh) << fresh.error();
  EXPECT_EQ(hotkeyOf(*fresh, "ballToOppGoal"), "m");
  EXPECT_EQ(fresh->labels.size(), 15u);
  auto stored = db.labelScheme("default15");
  ASSERT_TRUE(stored && stored->has_value());
  EXPECT_EQ(hotkeyOf(**stored, "ballToOppGoal"), "m");
  auto own = labels::ensureLabelScheme(db, "mine");
  ASSERT_TRUE(own) << own.error();
  EXPECT_EQ(hotkeyOf(*own, "ballToOppGoal"), "n");
  EXPECT_FALSE(labels::ensureLabelScheme(db, "nosuchscheme"));
}

}  // namespace
}  // namespace kicklab::labels
