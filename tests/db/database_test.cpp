#include "kicklab/db/database.h"

#include <gtest/gtest.h>

#include <cctype>

#include "backends.h"
#include "db_fixture.h"
#include "kicklab/db/transaction.h"

namespace kicklab::db {
namespace {

using test::seed;

class DatabaseTest : public test::OnBothBackends {};
INSTANTIATE_TEST_SUITE_P(Both, DatabaseTest,
                         ::testing::Values(test::Backend::kSqlite, test::Backend::kPostgres),
                         test::backendName);

TEST_P(DatabaseTest, CreatesLatestSchema) {
  Database db = openStore();
  auto v = db.schemaVersion();
  ASSERT_TRUE(v);
  EXPECT_EQ(*v, kSchemaVersion);
  EXPECT_TRUE(db.integrityCheck());
}

TEST_P(DatabaseTest, UpsertsAreIdempotentAndKeepLabels) {
  Database db = openStore();
  const auto s = seed(db);
  const AnnotationRef ref{s.events[1], "anna", "test"};
  ASSERT_TRUE(db.setLabel(ref, "moved", true));
  ASSERT_TRUE(db.setComment(ref, "nice kick"));

  const auto again = seed(db);  // re-import of the same game
  EXPECT_EQ(again.game, s.game);
  EXPECT_EQ(again.log, s.log);
  EXPECT_EQ(again.events, s.events);
  auto events = db.kickEvents(s.log);
  ASSERT_TRUE(events);
  EXPECT_EQ(events->size(), 3u);
  auto a = db.annotation(s.events[1], "anna");
  ASSERT_TRUE(a && a->has_value());
  EXPECT_EQ((*a)->labels, std::vector<std::string>{"moved"});
  EXPECT_EQ((*a)->comment, "nice kick");
}

TEST_P(DatabaseTest, UpsertUpdatesChangedFieldsAndKeepsGroupTag) {
  Database db = openStore();
  const auto s = seed(db);
  Game g;
  g.name = "2015-07-22_RC15_NaoDevils";
  g.half = 1;
  g.teamA = "NaoTH";  // group tag left empty: keeps "new"
  auto id = db.upsertGame(g);
  ASSERT_TRUE(id);
  EXPECT_EQ(*id, s.game);
  auto stored = db.findGame(g.name, 1);
  ASSERT_TRUE(stored && stored->has_value());
  EXPECT_EQ((*stored)->groupTag, "new");
  EXPECT_EQ((*stored)->teamA, "NaoTH");
  EXPECT_EQ((*stored)->event, "RC15");

  KickEvent e;
  e.robotLogId = s.log;
  e.beginFrame = 200;
  e.endFrame = 230;
  e.action = "kick_long";
  e.loggedBestAction = "kick_long";
  auto eid = db.upsertKickEvent(e);
  ASSERT_TRUE(eid);
  EXPECT_EQ(*eid, s.events[1]);
  auto found = db.findKickEvent(s.log, 200);
  ASSERT_TRUE(found && found->has_value());
  EXPECT_EQ((*found)->endFrame, 230);
  EXPECT_EQ((*found)->action, "kick_long");
}

TEST_P(DatabaseTest, UnchangedUpsertWritesNoAudit) {
  Database db = openStore();
  seed(db);
  auto before = db.audit();
  ASSERT_TRUE(before);
  seed(db);
  auto after = db.audit();
  ASSERT_TRUE(after);
  EXPECT_EQ(after->size(), before->size());
}

TEST_P(DatabaseTest, LabelChangesAreAudited) {
  Database db = openStore();
  const auto s = seed(db);
  auto start = db.audit();
  ASSERT_TRUE(start);
  const std::int64_t last = start->back().id;
  const AnnotationRef ref{s.events[0], "bob", "test"};
  ASSERT_TRUE(db.setLabel(ref, "moved", true));
  ASSERT_TRUE(db.setLabel(ref, "moved", true));  // no-op, no audit row
  ASSERT_TRUE(db.setLabel(ref, "oppgoal", true));
  ASSERT_TRUE(db.setLabel(ref, "moved", false));
  ASSERT_TRUE(db.setComment(ref, "pushed?"));
  auto rows = db.audit(last);
  ASSERT_TRUE(rows);
  ASSERT_EQ(rows->size(), 4u);
  EXPECT_EQ((*rows)[0].action, "set_label");
  EXPECT_EQ((*rows)[0].detail, "moved");
  EXPECT_EQ((*rows)[0].actor, "bob");
  EXPECT_EQ((*rows)[1].detail, "oppgoal");
  EXPECT_EQ((*rows)[2].action, "clear_label");
  EXPECT_EQ((*rows)[3].action, "set_comment");
  EXPECT_EQ((*rows)[3].detail, "pushed?");
  auto a = db.annotation(s.events[0], "bob");
  ASSERT_TRUE(a && a->has_value());
  EXPECT_EQ((*a)->labels, std::vector<std::string>{"oppgoal"});
}

TEST_P(DatabaseTest, RemovingAnAnnotationLeavesTheEventUnlabeledAndIsAudited) {
  Database db = openStore();
  const auto s = seed(db);
  const AnnotationRef ref{s.events[0], "bob", "test"};
  ASSERT_TRUE(db.putAnnotation(ref, {"moved", "oppgoal"}, "look"));
  ASSERT_TRUE(db.putAnnotation({s.events[0], "eve", "test"}, {"moved"}, ""));
  auto start = db.audit();
  ASSERT_TRUE(start);
  ASSERT_TRUE(db.removeAnnotation(ref));
  auto a = db.annotation(s.events[0], "bob");
  ASSERT_TRUE(a);
  EXPECT_FALSE(a->has_value());
  auto other = db.annotation(s.events[0], "eve");
  ASSERT_TRUE(other && other->has_value()) << "another annotator's annotation went too";
  auto rows = db.audit(start->back().id);
  ASSERT_TRUE(rows);
  ASSERT_EQ(rows->size(), 1u);
  EXPECT_EQ((*rows)[0].action, "remove_annotation");
  EXPECT_EQ((*rows)[0].actor, "bob");
  // None there: nothing changes, no audit row.
  ASSERT_TRUE(db.removeAnnotation(ref));
  rows = db.audit(start->back().id);
  ASSERT_TRUE(rows);
  EXPECT_EQ(rows->size(), 1u);
}

// Issue 25: a label archive's stand-in events hand their annotations to the log's own events
// (an annotator who has one there already keeps both apart), then the stand-in log goes with
// everything on it; each step audited.
TEST_P(DatabaseTest, AnnotationsMoveToAnotherEventAndARobotLogIsRemovedWhole) {
  Database db = openStore();
  const auto s = seed(db);
  ASSERT_TRUE(db.putAnnotation({s.events[0], "anna", "test"}, {"moved"}, "archive"));
  ASSERT_TRUE(db.putAnnotation({s.events[0], "bob", "test"}, {"oppgoal"}, ""));
  ASSERT_TRUE(db.putAnnotation({s.events[1], "bob", "test"}, {"delocalized"}, ""));
  auto start = db.audit();
  ASSERT_TRUE(start);
  auto moved = db.moveAnnotations(s.events[0], s.events[1], "import");
  ASSERT_TRUE(moved) << moved.error();
  EXPECT_EQ(*moved, 1);  // anna's; bob's stays, he has one on the other event
  auto anna = db.annotation(s.events[1], "anna");
  ASSERT_TRUE(anna && anna->has_value());
  EXPECT_EQ((*anna)->labels, std::vector<std::string>{"moved"});
  EXPECT_EQ((*anna)->comment, "archive");
  auto bob = db.annotation(s.events[0], "bob");
  ASSERT_TRUE(bob && bob->has_value());
  EXPECT_EQ((*bob)->labels, std::vector<std::string>{"oppgoal"});
  auto rows = db.audit(start->back().id);
  ASSERT_TRUE(rows);
  ASSERT_EQ(rows->size(), 1u);
  EXPECT_EQ((*rows)[0].action, "move_annotation");
  EXPECT_EQ((*rows)[0].actor, "import");

  ASSERT_TRUE(db.putSuggestions(
      s.events[0], {{s.events[0], "fall", SuggestedValue::kYes, 0.9, "fell", "default v1"}}));
  ASSERT_TRUE(db.removeRobotLog(s.log, "import"));
  auto logs = db.robotLogs(s.game);
  ASSERT_TRUE(logs);
  EXPECT_TRUE(logs->empty());
  auto events = db.kickEvents(s.log);
  ASSERT_TRUE(events);
  EXPECT_TRUE(events->empty());
  auto all = db.eventAnnotations();
  ASSERT_TRUE(all);
  EXPECT_TRUE(all->empty());
  auto suggestions = db.allSuggestions();
  ASSERT_TRUE(suggestions);
  EXPECT_TRUE(suggestions->empty());
  rows = db.audit(start->back().id);
  ASSERT_TRUE(rows);
  ASSERT_FALSE(rows->empty());
  const std::size_t audited = rows->size();
  EXPECT_EQ(rows->back().action, "remove_robot_log");
  EXPECT_NE(rows->back().detail.find("3 events, 3 annotations"), std::string::npos)
      << rows->back().detail;
  EXPECT_TRUE(db.integrityCheck());
  ASSERT_TRUE(db.removeRobotLog(s.log, "import"));  // gone already: nothing changes
  rows = db.audit(start->back().id);
  ASSERT_TRUE(rows);
  EXPECT_EQ(rows->size(), audited);
}

TEST_P(DatabaseTest, BadLabelChangesAreRejectedWithoutChange) {
  Database db = openStore();
  const auto s = seed(db);
  auto start = db.audit();
  ASSERT_TRUE(start);
  auto unknownKey = db.setLabel({s.events[0], "bob", "test"}, "nokick", true);
  ASSERT_FALSE(unknownKey);
  EXPECT_NE(unknownKey.error().find("unknown label 'nokick'"), std::string::npos);
  auto unknownEvent = db.setLabel({99999, "bob", "test"}, "moved", true);
  ASSERT_FALSE(unknownEvent);
  EXPECT_NE(unknownEvent.error().find("unknown kick event 99999"), std::string::npos);
  auto unknownScheme = db.setLabel({s.events[0], "bob", "nope"}, "moved", true);
  EXPECT_FALSE(unknownScheme);
  EXPECT_FALSE(db.setLabel({s.events[0], "", "test"}, "moved", true));
  auto badPut = db.putAnnotation({s.events[0], "bob", "test"}, {"moved", "bogus"}, "x");
  EXPECT_FALSE(badPut);
  // Issue 26: a comment that is not well-formed UTF-8 is refused on both backends.
  for (const std::string bad : {"caf\xE9", "\xC0\xAF", "\xED\xA0\x80", "ok\xF0\x9F"}) {
    auto put = db.putAnnotation({s.events[0], "bob", "test"}, {"moved"}, bad);
    ASSERT_FALSE(put);
    EXPECT_NE(put.error().find("not valid UTF-8"), std::string::npos) << put.error();
    EXPECT_FALSE(db.setComment({s.events[0], "bob", "test"}, bad));
  }
  auto after = db.audit();
  ASSERT_TRUE(after);
  EXPECT_EQ(after->size(), start->size());
  auto a = db.annotations(s.events[0]);
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->empty());
}

TEST_P(DatabaseTest, PutAnnotationReplacesTheLabelSet) {
  Database db = openStore();
  const auto s = seed(db);
  const AnnotationRef ref{s.events[2], "carl", "test"};
  ASSERT_TRUE(db.putAnnotation(ref, {"moved", "oppgoal"}, "first"));
  ASSERT_TRUE(db.putAnnotation(ref, {"delocalized", "oppgoal"}, "second"));
  auto a = db.annotation(s.events[2], "carl");
  ASSERT_TRUE(a && a->has_value());
  // Scheme order: delocalized (0), moved (1), oppgoal (2).
  EXPECT_EQ((*a)->labels, (std::vector<std::string>{"delocalized", "oppgoal"}));
  EXPECT_EQ((*a)->comment, "second");
}

TEST_P(DatabaseTest, SchemeMismatchIsRejected) {
  Database db = openStore();
  const auto s = seed(db);
  LabelScheme other = test::smallScheme();
  other.name = "other";
  ASSERT_TRUE(db.upsertLabelScheme(other));
  ASSERT_TRUE(db.setLabel({s.events[0], "bob", "test"}, "moved", true));
  auto r = db.setLabel({s.events[0], "bob", "other"}, "moved", true);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("uses scheme 'test'"), std::string::npos);
}

TEST_P(DatabaseTest, LabelSchemeRoundTrip) {
  Database db = openStore();
  ASSERT_TRUE(db.upsertLabelScheme(test::smallScheme()));
  auto s = db.labelScheme("test");
  ASSERT_TRUE(s && s->has_value());
  ASSERT_EQ((*s)->labels.size(), 3u);
  EXPECT_EQ((*s)->labels[0].key, "delocalized");
  EXPECT_EQ((*s)->labels[0].group, LabelGroup::kBasis);
  EXPECT_EQ((*s)->labels[0].hotkey, "d");
  EXPECT_EQ((*s)->labels[2].group, LabelGroup::kResult);
  auto missing = db.labelScheme("none");
  ASSERT_TRUE(missing);
  EXPECT_FALSE(missing->has_value());
}

TEST_P(DatabaseTest, TransactionGuardRollsBackUnlessCommitted) {
  Database db = openStore();
  const auto s = seed(db);
  {
    auto tx = db.begin();
    ASSERT_TRUE(tx) << tx.error();
    ASSERT_TRUE(db.setLabel({s.events[0], "dora", "test"}, "moved", true));
  }  // destroyed without commit
  auto a = db.annotations(s.events[0]);
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->empty());
  {
    auto tx = db.begin();
    ASSERT_TRUE(tx);
    ASSERT_TRUE(db.setLabel({s.events[0], "dora", "test"}, "moved", true));
    ASSERT_TRUE(tx->commit());
  }
  a = db.annotations(s.events[0]);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->size(), 1u);
}

TEST_P(DatabaseTest, SyncHistoryAndReplayedDecisions) {
  Database db = openStore();
  const auto s = seed(db);
  SyncResult a;
  a.robotLogId = s.log;
  a.offsetMs = 1200.5;
  a.method = "whistle";
  ASSERT_TRUE(db.addSyncResult(a));
  a.offsetMs = 1190.0;
  a.method = "manual";
  a.anchorsJson = R"([{"kind":"manual","residual_ms":0}])";
  ASSERT_TRUE(db.addSyncResult(a));
  auto latest = db.latestSync(s.log);
  ASSERT_TRUE(latest && latest->has_value());
  EXPECT_EQ((*latest)->method, "manual");
  EXPECT_DOUBLE_EQ((*latest)->offsetMs, 1190.0);
  EXPECT_GT((*latest)->createdMs, 0);

  ReplayedDecision d{0, s.events[0], "rc15", "kick_long", R"({"kick_long":0.9})", 7};
  auto id1 = db.upsertReplayedDecision(d);
  ASSERT_TRUE(id1);
  d.chosenAction = "kick_short";
  auto id2 = db.upsertReplayedDecision(d);
  ASSERT_TRUE(id2);
  EXPECT_EQ(*id1, *id2);
  auto all = db.replayedDecisions(s.events[0]);
  ASSERT_TRUE(all);
  ASSERT_EQ(all->size(), 1u);
  EXPECT_EQ((*all)[0].chosenAction, "kick_short");
  EXPECT_EQ((*all)[0].seed, 7u);
}

TEST_P(DatabaseTest, ForeignKeysAreEnforced) {
  Database db = openStore();
  RobotLog r;
  r.gameId = 4242;
  r.path = "x/game.log";
  auto id = db.upsertRobotLog(r);
  ASSERT_FALSE(id);
  // SQLite: "FOREIGN KEY constraint failed"; PostgreSQL: "violates foreign key constraint".
  std::string message = id.error();
  for (char& c : message) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  EXPECT_NE(message.find("foreign key"), std::string::npos) << id.error();
}

TEST_P(DatabaseTest, EventAnnotationsJoinContext) {
  Database db = openStore();
  const auto s = seed(db);
  ASSERT_TRUE(db.setLabel({s.events[0], "anna", "test"}, "moved", true));
  ASSERT_TRUE(db.setLabel({s.events[0], "bob", "test"}, "oppgoal", true));
  ASSERT_TRUE(db.setComment({s.events[2], "anna", "test"}, "unclear"));
  auto rows = db.eventAnnotations();
  ASSERT_TRUE(rows);
  ASSERT_EQ(rows->size(), 3u);
  EXPECT_EQ((*rows)[0].game.groupTag, "new");
  EXPECT_EQ((*rows)[0].robotLog.robotName, "Nao0225");
  EXPECT_EQ((*rows)[0].annotation.annotator, "anna");
  EXPECT_EQ((*rows)[1].annotation.labels, std::vector<std::string>{"oppgoal"});
  EXPECT_EQ((*rows)[2].event.beginFrame, 300);
  EXPECT_EQ((*rows)[2].annotation.comment, "unclear");
}

}  // namespace
}  // namespace kicklab::db

namespace kicklab::db {
namespace {

// Issue 12: a video recorded in chapters is one video with its files in order; chapters an
// earlier import stored as videos of their own are folded into it.
TEST_P(DatabaseTest, ChapteredVideoKeepsItsFilesInOrderAndReplacesSeparateRows) {
  auto db = Database::open(store_.spec());
  ASSERT_TRUE(db);
  const auto s = test::seed(*db, 1);
  for (const char* path : {"videos/GH010042.MP4", "videos/GH020042.MP4", "videos/GH030042.MP4"}) {
    Video single;
    single.gameId = s.game;
    single.path = path;
    ASSERT_TRUE(db->upsertVideo(single));  // as an import before v4 registered them
  }
  Video v;
  v.gameId = s.game;
  v.path = "videos/GH010042.MP4";
  v.sizeBytes = 10;
  v.chapters = {{"videos/GH010042.MP4", 10, 1},
                {"videos/GH020042.MP4", 20, 2},
                {"videos/GH030042.MP4", 30, 3}};
  auto id = db->upsertVideo(v);
  ASSERT_TRUE(id) << id.error();
  auto videos = db->videos(s.game);
  ASSERT_TRUE(videos) << videos.error();
  ASSERT_EQ(videos->size(), 1u);
  EXPECT_EQ((*videos)[0].id, *id);
  ASSERT_EQ((*videos)[0].chapters.size(), 3u);
  for (size_t c = 0; c < 3; ++c) {
    EXPECT_EQ((*videos)[0].chapters[c].path, v.chapters[c].path);
    EXPECT_EQ((*videos)[0].chapters[c].sizeBytes, v.chapters[c].sizeBytes);
  }
  // The same again changes nothing and writes no audit row.
  const auto before = db->audit();
  ASSERT_TRUE(before);
  ASSERT_TRUE(db->upsertVideo(v));
  EXPECT_EQ(db->audit()->size(), before->size());
  // A chapter fewer: the surplus row goes.
  v.chapters.pop_back();
  ASSERT_TRUE(db->upsertVideo(v));
  EXPECT_EQ(db->videos(s.game)->front().chapters.size(), 2u);
  // A first chapter other than the video's path is refused.
  Video bad = v;
  bad.chapters[0].path = "videos/other.mp4";
  EXPECT_FALSE(db->upsertVideo(bad));
  EXPECT_TRUE(db->integrityCheck());
}

TEST_P(DatabaseTest, ChaptersNeedSchemaVersion4) {
  OpenOptions v3;
  v3.schemaVersion = 3;
  auto db = Database::open(store_.spec(), v3);
  ASSERT_TRUE(db);
  const auto s = test::seed(*db, 1);
  Video v;
  v.gameId = s.game;
  v.path = "a.mp4";
  v.chapters = {{"a.mp4", 1, 1}, {"b.mp4", 2, 2}};
  auto id = db->upsertVideo(v);
  ASSERT_FALSE(id);
  EXPECT_NE(id.error().find("schema version 4"), std::string::npos) << id.error();
  v.chapters.clear();
  ASSERT_TRUE(db->upsertVideo(v));
  auto videos = db->videos(s.game);
  ASSERT_TRUE(videos);
  ASSERT_EQ(videos->front().chapters.size(), 1u);
}

}  // namespace
}  // namespace kicklab::db
