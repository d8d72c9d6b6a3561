// Issue 17: what is particular to the PostgreSQL backend (credentials, refusals, migrations,
// the append-only audit on the server, reconnecting after a server restart), change watching on
// both backends, and `copyDatabase` between the two, compared by their canonical dumps.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "backends.h"
#include "db_fixture.h"
#include "kicklab/db/copy.h"
#include "kicklab/db/database.h"

namespace kicklab::db {
namespace {

using test::Backend;

std::string dumpOf(const std::string& spec) {
  OpenOptions ro;
  ro.mode = OpenMode::kReadOnly;
  auto db = Database::open(spec, ro);
  EXPECT_TRUE(db) << db.error();
  if (!db) return {};
  std::ostringstream out;
  EXPECT_TRUE(dumpDatabase(*db, out));
  return out.str();
}

// A database with one of everything: labels, comments, suggestions, sync results, replayed
// decisions, a chaptered video, a GameController file, and text that sorts differently under
// locale collations ("Zoe" < "anna" bytewise).
void fill(Database& db) {
  const auto s = test::seed(db, 4);
  ASSERT_TRUE(db.setLabel({s.events[0], "anna", "test"}, "moved", true));
  ASSERT_TRUE(db.setLabel({s.events[0], "Zoe", "test"}, "oppgoal", true));
  ASSERT_TRUE(db.setComment({s.events[1], "anna", "test"}, "ball \"rolling\" — über"));
  ASSERT_TRUE(db.putAnnotation({s.events[2], "_b", "test"}, {"moved", "delocalized"}, ""));
  ASSERT_TRUE(db.setLabel({s.events[0], "anna", "test"}, "moved", false));
  ASSERT_TRUE(db.putSuggestions(
      s.events[0], {{s.events[0], "oppgoal", SuggestedValue::kYes, 0.1 + 0.2, "goal 2.4 s", "r"},
                    {s.events[0], "moved", SuggestedValue::kUnknown, 1.0 / 3.0, "", "r"}}));
  SyncResult sync;
  sync.robotLogId = s.log;
  sync.offsetMs = -524.1139999999999;
  sync.drift = 1e-5;
  sync.method = "auto";
  sync.residualMs = 158.3;
  sync.basis = "7 game-state changes";
  ASSERT_TRUE(db.addSyncResult(sync));
  ASSERT_TRUE(db.upsertReplayedDecision({0, s.events[1], "rc15", "kick_short", "{\"a\":1}", 7}));
  Video v;
  v.gameId = s.game;
  v.path = "videos/GH010042.MP4";
  v.sizeBytes = 4000000000;
  v.hash = "abc";
  v.chapters = {{"videos/GH010042.MP4", 4000000000, 1}, {"videos/GH020042.MP4", 5, 2}};
  ASSERT_TRUE(db.upsertVideo(v));
  ASSERT_TRUE(db.upsertGameFile({0, s.game, "gc_log", "gc/game.yaml"}));
}

// --- Both backends ---

class ChangeWatch : public test::OnBothBackends {};
INSTANTIATE_TEST_SUITE_P(Both, ChangeWatch, ::testing::Values(Backend::kSqlite, Backend::kPostgres),
                         test::backendName);

// What the app relies on for live updates: another connection's label change is seen within a
// second, and nothing is reported when nothing changed.
TEST_P(ChangeWatch, AnotherConnectionsLabelChangeIsSeenWithinASecond) {
  Database writer = openStore();
  const auto s = test::seed(writer);
  auto watcher = Database::open(store_.spec());
  ASSERT_TRUE(watcher) << watcher.error();
  ASSERT_TRUE(watcher->watchChanges());
  EXPECT_EQ(watcher->changeSocket() >= 0, store_.isServer());
  auto quiet = watcher->othersChanged();
  ASSERT_TRUE(quiet) << quiet.error();
  EXPECT_FALSE(*quiet);

  ASSERT_TRUE(writer.setLabel({s.events[0], "ben", "test"}, "moved", true));
  bool seen = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  while (!seen && std::chrono::steady_clock::now() < deadline) {
    auto changed = watcher->othersChanged();
    ASSERT_TRUE(changed) << changed.error();
    seen = *changed;
    if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(seen);
  auto a = watcher->annotation(s.events[0], "ben");
  ASSERT_TRUE(a && *a);
  EXPECT_EQ((*a)->labels, std::vector<std::string>{"moved"});
}

// Two annotators change the same annotation at once: it ends as the later change, and the audit
// has both.
TEST_P(ChangeWatch, TheLaterOfTwoChangesWinsAndBothAreAudited) {
  Database a = openStore();
  const auto s = test::seed(a);
  auto b = Database::open(store_.spec());
  ASSERT_TRUE(b) << b.error();
  const AnnotationRef ref{s.events[0], "team", "test"};
  ASSERT_TRUE(a.setComment(ref, "from a"));
  ASSERT_TRUE(b->setComment(ref, "from b"));
  auto stored = a.annotation(s.events[0], "team");
  ASSERT_TRUE(stored && *stored);
  EXPECT_EQ((*stored)->comment, "from b");
  auto audit = a.audit();
  ASSERT_TRUE(audit);
  int comments = 0;
  for (const auto& row : *audit) comments += row.action == "set_comment" ? 1 : 0;
  EXPECT_EQ(comments, 2);
}

// --- PostgreSQL only ---

TEST(Server, APasswordInTheUriIsRefusedAndNeverEchoed) {
  const std::string uri = "postgresql://kicklab:s3cr3tpw@localhost/kicklab";
  auto db = Database::open(uri);
  ASSERT_FALSE(db);
  EXPECT_EQ(db.error().find("s3cr3tpw"), std::string::npos) << db.error();
  EXPECT_NE(db.error().find("~/.pgpass"), std::string::npos) << db.error();
  EXPECT_EQ(db.error().find('\n'), std::string::npos);
}

TEST(Server, AnUnreachableServerIsOneClearLine) {
  auto db = Database::open("postgresql:///kicklab?host=/nonexistent-kicklab-socket&user=kicklab");
  ASSERT_FALSE(db);
  EXPECT_NE(db.error().find("db: postgresql:///kicklab?host=/nonexistent"), std::string::npos)
      << db.error();
  EXPECT_NE(db.error().find("connect"), std::string::npos) << db.error();
  EXPECT_EQ(db.error().find('\n'), std::string::npos) << db.error();
}

TEST(Server, OnlyCreateInitialisesAnEmptyDatabase) {
  kicklab::test::TestServerDatabase server;
  for (OpenMode mode : {OpenMode::kExisting, OpenMode::kReadOnly}) {
    OpenOptions o;
    o.mode = mode;
    auto db = Database::open(server.uri(), o);
    ASSERT_FALSE(db);
    EXPECT_NE(db.error().find("not a KickLab database"), std::string::npos) << db.error();
  }
  EXPECT_NE(server.exec("SELECT * FROM games"), "");  // still empty: nothing was created
  auto db = Database::open(server.uri());
  ASSERT_TRUE(db) << db.error();
  EXPECT_EQ(*db->schemaVersion(), kSchemaVersion);
}

TEST(Server, ANewerSchemaAndAForeignDatabaseAreRefusedUnchanged) {
  kicklab::test::TestServerDatabase newer;
  {
    auto db = Database::open(newer.uri());
    ASSERT_TRUE(db) << db.error();
  }
  ASSERT_EQ(newer.exec("UPDATE kicklab_schema SET version = 99"), "");
  auto refused = Database::open(newer.uri());
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().find("schema version 99 is newer"), std::string::npos)
      << refused.error();
  EXPECT_EQ(newer.exec("DO $$ BEGIN IF (SELECT version FROM kicklab_schema) <> 99 THEN RAISE "
                       "EXCEPTION 'changed'; END IF; END $$"),
            "");

  kicklab::test::TestServerDatabase foreign;
  ASSERT_EQ(foreign.exec("CREATE TABLE customers(id int)"), "");
  auto other = Database::open(foreign.uri());
  ASSERT_FALSE(other);
  EXPECT_NE(other.error().find("not a KickLab database"), std::string::npos) << other.error();
  EXPECT_NE(foreign.exec("SELECT * FROM games"), "");  // nothing was created
}

TEST(Server, EveryOlderVersionMigratesKeepingData) {
  for (int version = 1; version < kSchemaVersion; ++version) {
    SCOPED_TRACE("from schema version " + std::to_string(version));
    kicklab::test::TestServerDatabase server;
    test::Seeded s;
    {
      OpenOptions old;
      old.schemaVersion = version;
      auto db = Database::open(server.uri(), old);
      ASSERT_TRUE(db) << db.error();
      EXPECT_EQ(*db->schemaVersion(), version);
      s = test::seed(*db);
      ASSERT_TRUE(db->putAnnotation({s.events[1], "ben", "test"}, {"moved"}, "old"));
    }
    OpenOptions ro;
    ro.mode = OpenMode::kReadOnly;
    EXPECT_FALSE(Database::open(server.uri(), ro));  // an older schema is not read, not migrated
    auto db = Database::open(server.uri());
    ASSERT_TRUE(db) << db.error();
    EXPECT_EQ(*db->schemaVersion(), kSchemaVersion);
    auto a = db->annotation(s.events[1], "ben");
    ASSERT_TRUE(a && a->has_value());
    EXPECT_EQ((*a)->labels, std::vector<std::string>{"moved"});
    EXPECT_EQ((*a)->comment, "old");
  }
}

TEST(Server, TheAuditIsAppendOnlyOnTheServer) {
  kicklab::test::TestServerDatabase server;
  {
    auto db = Database::open(server.uri());
    ASSERT_TRUE(db) << db.error();
    test::seed(*db);
  }
  EXPECT_NE(server.exec("UPDATE audit SET actor = 'x'"), "");
  EXPECT_NE(server.exec("DELETE FROM audit"), "");
  EXPECT_NE(server.exec("TRUNCATE audit"), "");
  EXPECT_EQ(server.exec("INSERT INTO audit(at_ms, actor, action, entity, entity_id) VALUES(1, "
                        "'a', 'b', 'c', 1)"),
            "");
}

TEST(Server, ReadOnlyNeverWrites) {
  kicklab::test::TestServerDatabase server;
  std::int64_t event = 0;
  {
    auto db = Database::open(server.uri());
    ASSERT_TRUE(db) << db.error();
    event = test::seed(*db).events[0];
  }
  OpenOptions ro;
  ro.mode = OpenMode::kReadOnly;
  auto db = Database::open(server.uri(), ro);
  ASSERT_TRUE(db) << db.error();
  auto s = db->setLabel({event, "anna", "test"}, "moved", true);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().find("read-only"), std::string::npos) << s.error();
  auto a = db->annotations(event);
  ASSERT_TRUE(a);
  EXPECT_TRUE(a->empty());
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The documented set-up (data/postgres/annotator_roles.sql, docs/team-server.md): an annotator's
// role labels through KickLab but cannot delete games or audit rows, nor import.
TEST(Server, TheDocumentedAnnotatorRoleLabelsButCannotDeleteGamesOrAudit) {
  kicklab::test::TestServerDatabase server;
  test::Seeded s;
  {
    auto db = Database::open(server.uri());
    ASSERT_TRUE(db) << db.error();
    s = test::seed(*db);
  }
  const std::string roles =
      readText(std::string(KICKLAB_DATA_DIR) + "/postgres/annotator_roles.sql");
  ASSERT_NE(roles.find("kicklab_annotators"), std::string::npos);
  ASSERT_EQ(server.exec(roles), "");
  const std::string anna = "anna_" + std::to_string(::getpid());
  ASSERT_EQ(server.exec("DROP ROLE IF EXISTS " + anna + "; CREATE ROLE " + anna +
                        " LOGIN IN ROLE kicklab_annotators"),
            "");
  {
    auto db = Database::open(server.uriAs(anna));
    ASSERT_TRUE(db) << db.error();
    ASSERT_TRUE(db->setLabel({s.events[0], "anna", "test"}, "moved", true));
    ASSERT_TRUE(db->setComment({s.events[0], "anna", "test"}, "seen from the corner"));
    ASSERT_TRUE(db->setLabel({s.events[0], "anna", "test"}, "moved", false));
    auto a = db->annotation(s.events[0], "anna");
    ASSERT_TRUE(a && *a);
    EXPECT_EQ((*a)->comment, "seen from the corner");
    Game g;
    g.name = "not allowed";
    auto imported = db->upsertGame(g);
    ASSERT_FALSE(imported);
    EXPECT_NE(imported.error().find("permission denied"), std::string::npos) << imported.error();
  }
  EXPECT_NE(server.exec("DELETE FROM games", anna), "");
  EXPECT_NE(server.exec("DELETE FROM audit", anna), "");
  EXPECT_NE(server.exec("UPDATE audit SET actor = 'x'", anna), "");
  EXPECT_NE(server.exec("DELETE FROM kick_events", anna), "");
  EXPECT_NE(server.exec("UPDATE annotations SET annotator = 'someone else'", anna), "");
  // The owner can label too; its audit rows are there with the annotator's.
  auto db = Database::open(server.uri());
  ASSERT_TRUE(db) << db.error();
  auto audit = db->audit();
  ASSERT_TRUE(audit);
  int byAnna = 0;
  for (const auto& row : *audit) byAnna += row.actor == "anna" ? 1 : 0;
  EXPECT_EQ(byAnna, 3);
  EXPECT_EQ(server.exec("DROP OWNED BY " + anna + "; DROP ROLE " + anna), "");
}

// The server restarts while a client holds its connection: the next label change reconnects
// and is stored. A private server, since the suite's is shared by tests running in parallel.
TEST(Server, AfterAServerRestartTheNextChangeIsSaved) {
  const std::string dir = "/tmp/kicklab-pg-restart-" + std::to_string(::getpid());
  const std::string script = KICKLAB_PG_TEST_SERVER;
  ASSERT_EQ(std::system((script + " start " + dir).c_str()), 0);
  const std::string uri = "postgresql:///kicklab?host=" + dir + "&user=kicklab";
  {
    auto db = Database::open(uri);
    ASSERT_TRUE(db) << db.error();
    const auto s = test::seed(*db, 4);
    ASSERT_TRUE(db->setLabel({s.events[0], "anna", "test"}, "moved", true));
    ASSERT_EQ(std::system((script + " restart " + dir).c_str()), 0);
    auto after = db->setLabel({s.events[1], "anna", "test"}, "moved", true);
    EXPECT_TRUE(after) << after.error();
    auto a = db->annotation(s.events[1], "anna");
    ASSERT_TRUE(a && *a) << (a ? "" : a.error());
    EXPECT_EQ((*a)->labels, std::vector<std::string>{"moved"});

    // While the server is away a change fails with one line (and is not saved), also a second
    // attempt whose reconnect fails; once the server is back the next change is saved.
    ASSERT_EQ(std::system((script + " halt " + dir).c_str()), 0);
    for (int attempt = 0; attempt < 2; ++attempt) {
      auto down = db->setLabel({s.events[2], "anna", "test"}, "moved", true);
      ASSERT_FALSE(down);
      EXPECT_NE(down.error().find("connection to the server lost"), std::string::npos)
          << down.error();
      EXPECT_EQ(down.error().find('\n'), std::string::npos) << down.error();
    }
    ASSERT_EQ(std::system((script + " resume " + dir).c_str()), 0);
    auto back = db->setLabel({s.events[3], "anna", "test"}, "moved", true);
    EXPECT_TRUE(back) << back.error();
    auto stored = db->annotation(s.events[2], "anna");
    ASSERT_TRUE(stored);
    EXPECT_FALSE(stored->has_value());  // the change made while the server was away is not there
  }
  EXPECT_EQ(std::system((script + " stop " + dir).c_str()), 0);
}

// replay db copy: SQLite -> PostgreSQL -> SQLite keeps every row; the three dumps are equal byte
// for byte, and the server continues the copied ids.
TEST(Copy, SqliteToServerAndBackIsLossless) {
  test::TempDir dir;
  const std::string first = dir.file("first.db").string();
  const std::string back = dir.file("back.db").string();
  {
    auto db = Database::open(first);
    ASSERT_TRUE(db) << db.error();
    fill(*db);
  }
  kicklab::test::TestServerDatabase server;
  auto there = copyDatabase(first, server.uri());
  ASSERT_TRUE(there) << there.error();
  EXPECT_EQ(there->tables, 14);
  auto home = copyDatabase(server.uri(), back);
  ASSERT_TRUE(home) << home.error();
  EXPECT_EQ(home->rows, there->rows);

  const std::string a = dumpOf(first), b = dumpOf(server.uri()), c = dumpOf(back);
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  EXPECT_NE(a.find("\"table\":\"suggestions\""), std::string::npos);
  EXPECT_NE(a.find("0.30000000000000004"), std::string::npos);  // reals exactly

  auto db = Database::open(server.uri());
  ASSERT_TRUE(db) << db.error();
  Game g;
  g.name = "another";
  auto id = db->upsertGame(g);
  ASSERT_TRUE(id) << id.error();
  EXPECT_EQ(*id, 2);
}

TEST(Copy, IntoADatabaseThatHoldsDataIsRefusedUnchanged) {
  test::TempDir dir;
  const std::string src = dir.file("src.db").string();
  const std::string dst = dir.file("dst.db").string();
  for (const auto& path : {src, dst}) {
    auto db = Database::open(path);
    ASSERT_TRUE(db) << db.error();
    fill(*db);
  }
  const std::string before = dumpOf(dst);
  auto r = copyDatabase(src, dst);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("already exists"), std::string::npos) << r.error();
  EXPECT_EQ(dumpOf(dst), before);

  kicklab::test::TestServerDatabase server;
  ASSERT_TRUE(copyDatabase(src, server.uri()));
  const std::string serverBefore = dumpOf(server.uri());
  auto again = copyDatabase(src, server.uri());
  ASSERT_FALSE(again);
  EXPECT_NE(again.error().find("already holds a KickLab database"), std::string::npos)
      << again.error();
  EXPECT_EQ(dumpOf(server.uri()), serverBefore);
}

}  // namespace
}  // namespace kicklab::db
