// Migrations and bad files: a v1 database upgrades keeping its data; corrupt, foreign and newer
// files are refused with one line and left byte-for-byte unchanged. Raw SQLite is used only to
// build and tamper with files.

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <fstream>
#include <iterator>

#include "db_fixture.h"
#include "kicklab/db/database.h"

namespace kicklab::db {
namespace {

std::string readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void rawExec(const std::filesystem::path& p, const std::string& sql) {
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(p.string().c_str(), &raw), SQLITE_OK);
  char* err = nullptr;
  const int rc = sqlite3_exec(raw, sql.c_str(), nullptr, nullptr, &err);
  const std::string message = err != nullptr ? err : "";
  sqlite3_free(err);
  sqlite3_close(raw);
  ASSERT_EQ(rc, SQLITE_OK) << message;
}

TEST(Migration, V1DatabaseUpgradesKeepingData) {
  test::TempDir dir;
  const auto file = dir.file("v1.db");
  test::Seeded s;
  {
    OpenOptions v1;
    v1.schemaVersion = 1;
    auto db = Database::open(file.string(), v1);
    ASSERT_TRUE(db) << db.error();
    auto v = db->schemaVersion();
    ASSERT_TRUE(v);
    EXPECT_EQ(*v, 1);
    s = test::seed(*db);
    ASSERT_TRUE(db->putAnnotation({s.events[0], "anna", "test"}, {"moved", "oppgoal"}, "v1"));
    // Version 1 has no replayed decisions yet.
    EXPECT_FALSE(db->upsertReplayedDecision({0, s.events[0], "rc15", "kick_long", "{}", 1}));
  }
  auto db = Database::open(file.string());
  ASSERT_TRUE(db) << db.error();
  auto v = db->schemaVersion();
  ASSERT_TRUE(v);
  EXPECT_EQ(*v, kSchemaVersion);
  auto a = db->annotation(s.events[0], "anna");
  ASSERT_TRUE(a && a->has_value());
  EXPECT_EQ((*a)->labels, (std::vector<std::string>{"moved", "oppgoal"}));
  EXPECT_EQ((*a)->comment, "v1");
  auto events = db->kickEvents(s.log);
  ASSERT_TRUE(events);
  EXPECT_EQ(events->size(), 3u);
  EXPECT_TRUE(db->upsertReplayedDecision({0, s.events[0], "rc15", "kick_long", "{}", 1}));
  auto audit = db->audit();
  ASSERT_TRUE(audit);
  int migrations = 0;
  for (const auto& row : *audit) migrations += row.action == "migrate" ? 1 : 0;
  EXPECT_EQ(migrations, kSchemaVersion);  // one audit row per schema step
  EXPECT_TRUE(db->integrityCheck());
}

// Every older schema version, the previous one above all, upgrades to the current one keeping
// what it could hold; what the current version adds works afterwards.
TEST(Migration, EveryOlderVersionUpgradesKeepingData) {
  for (int version = 1; version < kSchemaVersion; ++version) {
    SCOPED_TRACE("from schema version " + std::to_string(version));
    test::TempDir dir;
    const auto file = dir.file("old.db");
    test::Seeded s;
    {
      OpenOptions old;
      old.schemaVersion = version;
      auto db = Database::open(file.string(), old);
      ASSERT_TRUE(db) << db.error();
      s = test::seed(*db);
      ASSERT_TRUE(db->putAnnotation({s.events[1], "ben", "test"}, {"moved"}, "old"));
      if (version >= 2) {
        ASSERT_TRUE(db->upsertReplayedDecision({0, s.events[1], "rc15", "kick_short", "{}", 7}));
      }
      Video v;
      v.gameId = s.game;
      v.path = "videos/half1.mp4";
      v.sizeBytes = 1234;
      v.mtimeNs = 99;
      ASSERT_TRUE(db->upsertVideo(v));
    }
    auto db = Database::open(file.string());
    ASSERT_TRUE(db) << db.error();
    EXPECT_EQ(*db->schemaVersion(), kSchemaVersion);
    auto a = db->annotation(s.events[1], "ben");
    ASSERT_TRUE(a && a->has_value());
    EXPECT_EQ((*a)->labels, std::vector<std::string>{"moved"});
    EXPECT_EQ((*a)->comment, "old");
    auto replayed = db->replayedDecisions(s.events[1]);
    ASSERT_TRUE(replayed) << replayed.error();
    EXPECT_EQ(replayed->size(), version >= 2 ? 1u : 0u);
    // v7 (issue 17): rows stored before know no sizes of logs and no hashes of GameController
    // logs and chapters (0 / ""); what import stores now is kept, and re-read.
    auto log = db->robotLog(s.log);
    ASSERT_TRUE(log && log->has_value()) << (log ? "" : log.error());
    EXPECT_EQ((**log).sizeBytes, 0);
    EXPECT_EQ((**log).path, "game_logs/1_93_Nao0225_150722-1201/game.log");
    RobotLog sized = **log;
    sized.sizeBytes = 1152280;
    sized.contentHash = "ab54e923c2401a17";
    ASSERT_TRUE(db->upsertRobotLog(sized));
    log = db->robotLog(s.log);
    EXPECT_EQ((**log).sizeBytes, 1152280);
    EXPECT_EQ((**log).contentHash, "ab54e923c2401a17");
    sized.sizeBytes = 0;  // unknown on upsert keeps the stored size
    ASSERT_TRUE(db->upsertRobotLog(sized));
    EXPECT_EQ((**db->robotLog(s.log)).sizeBytes, 1152280);
    ASSERT_TRUE(db->upsertGameFile({0, s.game, "gamecontroller", "gc/game.yaml", 0, ""}));
    auto files = db->gameFiles(s.game);
    ASSERT_TRUE(files);
    ASSERT_EQ(files->size(), 1u);
    EXPECT_EQ((*files)[0].sizeBytes, 0);
    ASSERT_TRUE(db->upsertGameFile(
        {0, s.game, "gamecontroller", "gc/game.yaml", 3862, "bf6bddcde7b796cf"}));
    files = db->gameFiles(s.game);
    ASSERT_TRUE(files);
    ASSERT_EQ(files->size(), 1u);
    EXPECT_EQ((*files)[0].sizeBytes, 3862);
    EXPECT_EQ((*files)[0].contentHash, "bf6bddcde7b796cf");
    // v4 (issue 12): a video stored before is one file, its own first chapter.
    auto videos = db->videos(s.game);
    ASSERT_TRUE(videos) << videos.error();
    ASSERT_EQ(videos->size(), 1u);
    ASSERT_EQ((*videos)[0].chapters.size(), 1u);
    EXPECT_EQ((*videos)[0].chapters[0].path, "videos/half1.mp4");
    EXPECT_EQ((*videos)[0].chapters[0].sizeBytes, 1234);
    EXPECT_EQ((*videos)[0].chapters[0].mtimeNs, 99);
    EXPECT_EQ((*videos)[0].chapters[0].hash, "");
    Video two = (*videos)[0];
    two.chapters.push_back({"videos/half1-2.mp4", 5, 6, "00112233aabbccdd"});
    ASSERT_TRUE(db->upsertVideo(two));
    videos = db->videos(s.game);
    ASSERT_TRUE(videos);
    ASSERT_EQ(videos->size(), 1u);
    ASSERT_EQ((*videos)[0].chapters.size(), 2u);
    EXPECT_EQ((*videos)[0].chapters[1].hash, "00112233aabbccdd");
    EXPECT_TRUE(db->integrityCheck());
  }
}

TEST(Migration, AuditIsAppendOnlyFromVersion2) {
  test::TempDir dir;
  const auto file = dir.file("a.db");
  {
    auto db = Database::open(file.string());
    ASSERT_TRUE(db);
    test::seed(*db);
  }
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(file.string().c_str(), &raw), SQLITE_OK);
  EXPECT_NE(sqlite3_exec(raw, "UPDATE audit SET actor = 'x'", nullptr, nullptr, nullptr),
            SQLITE_OK);
  EXPECT_NE(sqlite3_exec(raw, "DELETE FROM audit", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
}

TEST(BadFile, NewerSchemaIsRefusedUnchanged) {
  test::TempDir dir;
  const auto file = dir.file("new.db");
  {
    auto db = Database::open(file.string());
    ASSERT_TRUE(db);
    test::seed(*db);
  }
  const int newer = kSchemaVersion + 1;
  rawExec(file, "PRAGMA user_version = " + std::to_string(newer));
  const std::string before = readBytes(file);
  auto db = Database::open(file.string());
  ASSERT_FALSE(db);
  EXPECT_NE(db.error().find("schema version " + std::to_string(newer) + " is newer"),
            std::string::npos)
      << db.error();
  EXPECT_EQ(db.error().find('\n'), std::string::npos);
  EXPECT_EQ(readBytes(file), before);
}

TEST(BadFile, ForeignSqliteDatabaseIsRefusedUnchanged) {
  test::TempDir dir;
  const auto file = dir.file("foreign.db");
  rawExec(file,
          "CREATE TABLE photos(id INTEGER PRIMARY KEY, name TEXT); INSERT INTO photos "
          "VALUES(1, 'a')");
  const std::string before = readBytes(file);
  auto db = Database::open(file.string());
  ASSERT_FALSE(db);
  EXPECT_NE(db.error().find("not a KickLab database"), std::string::npos) << db.error();
  EXPECT_EQ(readBytes(file), before);
  EXPECT_FALSE(std::filesystem::exists(file.string() + "-wal"));
}

TEST(BadFile, NonSqliteFileIsRefusedUnchanged) {
  test::TempDir dir;
  const auto file = dir.file("notes.db");
  {
    std::ofstream out(file, std::ios::binary);
    out << "these are my notes, not a database\n";
  }
  const std::string before = readBytes(file);
  auto db = Database::open(file.string());
  ASSERT_FALSE(db);
  EXPECT_NE(db.error().find("not a SQLite database"), std::string::npos) << db.error();
  EXPECT_EQ(readBytes(file), before);
}

TEST(BadFile, CorruptPagesAreRefusedUnchanged) {
  test::TempDir dir;
  const auto file = dir.file("corrupt.db");
  {
    auto db = Database::open(file.string());
    ASSERT_TRUE(db);
    test::seed(*db, 50);
  }
  std::string bytes = readBytes(file);
  ASSERT_GT(bytes.size(), 8192u);
  // Keep the 100-byte header, trash the rest of page 1 (the schema) and page 2.
  for (std::size_t i = 100; i < 8192; ++i) bytes[i] = static_cast<char>(0xA5 ^ (i * 31));
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << bytes;
  }
  auto db = Database::open(file.string());
  ASSERT_FALSE(db);
  EXPECT_NE(db.error().find("corrupt"), std::string::npos) << db.error();
  EXPECT_EQ(db.error().find('\n'), std::string::npos);
  EXPECT_EQ(readBytes(file), bytes);
}

TEST(BadFile, TruncatedHeaderIsRefused) {
  test::TempDir dir;
  const auto file = dir.file("cut.db");
  {
    std::ofstream out(file, std::ios::binary);
    out << "SQLite fo";
  }
  auto db = Database::open(file.string());
  ASSERT_FALSE(db);
  EXPECT_NE(db.error().find("cut.db"), std::string::npos);
}

}  // namespace
}  // namespace kicklab::db
