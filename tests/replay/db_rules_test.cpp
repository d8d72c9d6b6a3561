// Issue 14: the database rules through the real `replay` binary. Only `import` creates a
// database; readers open it read-only and write nothing; a sync never replaces a better stored
// result unasked; contradictory sync points and unknown log ids are refused by name; a preset
// file reusing a stored preset's name does not overwrite its results; videos.mtime_ns is Unix
// time. Every refused input leaves the stored bytes as they were.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "expect_one_line.h"
#include "kicklab/db/database.h"
#include "run_replay.h"

namespace kicklab {
namespace {

using cli_test::expectOneLine;
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(KICKLAB_BINARY_DIR) / "cli-tests" / "db-rules" / name;
  std::error_code ec;
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ec);  // an earlier run's 555
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  return dir;
}

using cli_test::q;

// Exactly one line on stderr containing `text`, the exit code, no crash text.
void expectNoDatabaseFiles(const fs::path& db) {
  for (const char* suffix : {"", "-wal", "-shm", "-journal"})
    EXPECT_FALSE(fs::exists(db.string() + suffix)) << db.string() + suffix;
}

// A short one-game demo (2015-style: its sync rests on 2 video whistles placing the
// GameController log), imported into `db`. Returns the game folder.
fs::path importDemo(const fs::path& dir, const fs::path& db) {
  const auto demo = cli_test::demo("--minutes 0.3 --home rc15 --size 320x240", dir / "games", dir);
  EXPECT_EQ(demo.exitCode, 0) << demo.err;
  const fs::path game = dir / "games" / "rc15-demo-half1";
  const auto imported = cli_test::replay("import " + q(game) + " --db " + q(db) + " -q", dir);
  EXPECT_EQ(imported.exitCode, 0) << imported.err;
  return game;
}

fs::path demoVideo(const fs::path& game) {
  for (const auto& e : fs::directory_iterator(game / "videos"))
    if (e.path().extension() == ".mp4") return e.path();
  ADD_FAILURE() << "no video in " << game;
  return {};
}

db::Database openReadOnly(const fs::path& path) {
  db::OpenOptions options;
  options.mode = db::OpenMode::kReadOnly;
  auto db = db::Database::open(path.string(), options);
  if (!db) throw std::runtime_error(db.error());  // gtest reports it as the test's failure
  return std::move(*db);
}

// The newest sync result of every robot log, by log id.
std::map<std::int64_t, db::SyncResult> latestSyncs(const fs::path& path) {
  auto db = openReadOnly(path);
  std::map<std::int64_t, db::SyncResult> out;
  const auto games = db.games();
  if (!games) throw std::runtime_error(games.error());
  for (const auto& g : *games) {
    const auto logs = db.robotLogs(g.id);
    if (!logs) throw std::runtime_error(logs.error());
    for (const auto& l : *logs)
      if (auto s = db.latestSync(l.id); s && *s) out[l.id] = **s;
  }
  return out;
}

TEST(DbRules, ReadersAndAddersNeedAnExistingDatabase) {
  const fs::path dir = scratch("missing");
  const fs::path missing = dir / "missing.db", empty = dir / "empty.db";
  std::ofstream(empty).close();
  std::ofstream(dir / "labels.csv") << "game\n";
  const std::vector<std::string> commands = {
      "report --db ", "labels export --format csv --db ",
      "sync --db ",   "sync --log 1 --point 5=1 --db ",
      "run --db ",
  };
  for (const auto& c : commands) {
    SCOPED_TRACE(c);
    expectOneLine(cli_test::replay(c + q(missing), dir), 1,
                  missing.string() + ": no such database (create it with replay import)");
    expectNoDatabaseFiles(missing);
    expectOneLine(cli_test::replay(c + q(empty), dir), 1,
                  empty.string() + ": empty file (0 bytes), not a KickLab database");
    EXPECT_EQ(fs::file_size(empty), 0u);
    EXPECT_FALSE(fs::exists(empty.string() + "-wal"));
  }
}

TEST(DbRules, FailedImportLeavesNoNewDatabase) {
  const fs::path dir = scratch("failed-import");
  const fs::path db = dir / "new.db";
  expectOneLine(cli_test::replay("import " + q(dir / "nosuchdir") + " --db " + q(db), dir), 1,
                "nosuchdir");
  expectNoDatabaseFiles(db);
  fs::create_directories(dir / "nothing-here");
  const auto none = cli_test::replay("import " + q(dir / "nothing-here") + " --db " + q(db), dir);
  EXPECT_EQ(none.exitCode, 1) << none.err;
  expectNoDatabaseFiles(db);

  // A database that exists is left as it was (never removed) by a failed import.
  importDemo(dir, db);
  const std::string before = cli_test::slurp(db);
  EXPECT_EQ(cli_test::replay("import " + q(dir / "nosuchdir") + " --db " + q(db), dir).exitCode, 1);
  EXPECT_EQ(cli_test::slurp(db), before);
}

// `labels import` fills a database (games, logs and events named in the file), so it may create
// one; a failed one leaves no new database behind and an existing one as it was.
TEST(DbRules, FailedLabelImportLeavesNoNewDatabase) {
  const fs::path dir = scratch("failed-label-import");
  const fs::path db = dir / "new.db";
  std::ofstream(dir / "bad.csv") << "game\n";
  const auto bad = cli_test::replay("labels import " + q(dir / "bad.csv") + " --db " + q(db), dir);
  EXPECT_EQ(bad.exitCode, 1) << bad.err;
  EXPECT_NE(bad.err.find("bad.csv"), std::string::npos) << bad.err;
  expectNoDatabaseFiles(db);

  importDemo(dir, db);
  const std::string before = cli_test::slurp(db);
  EXPECT_EQ(
      cli_test::replay("labels import " + q(dir / "bad.csv") + " --db " + q(db), dir).exitCode, 1);
  EXPECT_EQ(cli_test::slurp(db), before);
}

// Decided and documented: `import` initialises a 0-byte file it is named (it holds nothing).
TEST(DbRules, ImportInitialisesAnEmptyFileItIsNamed) {
  const fs::path dir = scratch("empty-import");
  const fs::path db = dir / "empty.db";
  std::ofstream(db).close();
  importDemo(dir, db);
  auto opened = openReadOnly(db);
  ASSERT_TRUE(opened.games());
  EXPECT_EQ(opened.games()->size(), 1u);
}

// Root (as the tests run) ignores chmod, so a 555 folder alone proves nothing. What holds for
// root too: the readers open read-only (SQLITE_OPEN_READONLY: any write would fail), create no
// -wal/-shm, and the file's bytes and mtime stay as they were. Where setpriv can drop to
// `nobody`, the same commands also run with the permissions really enforced.
TEST(DbRules, ReadersWriteNothingAndWorkInAReadOnlyFolder) {
  // A folder `nobody` can reach whatever the build folder's (a clone in a mode-700 mktemp -d
  // folder is not: issue 23): under /tmp, itself 755, removed at the end.
  std::string made = "/tmp/kicklab-db-rules-XXXXXX";
  ASSERT_NE(::mkdtemp(made.data()), nullptr);
  const fs::path dir = made;
  fs::permissions(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                           fs::perms::others_read | fs::perms::others_exec);
  struct Remove {
    fs::path dir;
    ~Remove() {
      std::error_code ec;
      fs::permissions(dir / "ro", fs::perms::owner_all, fs::perm_options::add, ec);
      fs::remove_all(dir, ec);
    }
  } remove{dir};
  const fs::path work = dir / "work", ro = dir / "ro", db = ro / "k.db";
  fs::create_directories(ro);
  importDemo(work, db);
  ASSERT_FALSE(fs::exists(db.string() + "-wal"));
  const std::string before = cli_test::slurp(db);
  const auto mtime = fs::last_write_time(db);
  fs::permissions(db, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                          fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  // Each reader with the start of its output (a CSV header: the data are read, not made up).
  const std::vector<std::pair<std::string, std::string>> readers = {
      {"report --format csv --db ", "section,row,base"},
      {"labels export --format csv --db ", "game,half,event"}};
  for (const auto& [c, expected] : readers) {
    SCOPED_TRACE(c);
    const auto r = cli_test::replay(c + q(db), work);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find("corrupt"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.rfind(expected, 0), 0u) << r.out;
    EXPECT_FALSE(fs::exists(db.string() + "-wal"));
    EXPECT_FALSE(fs::exists(db.string() + "-shm"));
    EXPECT_EQ(cli_test::slurp(db), before);
    EXPECT_EQ(fs::last_write_time(db), mtime);
  }
  if (::geteuid() == 0 && std::system("setpriv --version > /dev/null 2>&1") == 0) {
    for (const auto& [c, expected] : readers) {
      SCOPED_TRACE("as nobody: " + c);
      const fs::path out = work / "nobody-out.txt", err = work / "nobody-err.txt";
      const std::string cmd =
          "timeout -s KILL 60 setpriv --reuid=65534 --regid=65534 --clear-groups '" +
          std::string(KICKLAB_REPLAY) + "' " + c + q(db) + " > " + q(out) + " 2> " + q(err) +
          " < /dev/null";
      const int status = std::system(cmd.c_str());
      ASSERT_TRUE(WIFEXITED(status));
      EXPECT_EQ(WEXITSTATUS(status), 0) << cli_test::slurp(err);
      EXPECT_EQ(cli_test::slurp(err).find("corrupt"), std::string::npos) << cli_test::slurp(err);
      EXPECT_EQ(cli_test::slurp(out).rfind(expected, 0), 0u) << cli_test::slurp(out);
      EXPECT_FALSE(fs::exists(db.string() + "-wal"));
    }
    // A database behind a folder nobody may search is "permission denied", not "no such
    // database" (issue 23).
    const fs::path hidden = dir / "private", inside = hidden / "k.db";
    fs::create_directories(hidden);
    fs::copy_file(db, inside);
    fs::permissions(hidden, fs::perms::owner_all);
    const fs::path err = dir / "nobody-err.txt";
    const std::string cmd =
        "timeout -s KILL 60 setpriv --reuid=65534 --regid=65534 --clear-groups '" +
        std::string(KICKLAB_REPLAY) + "' report --db " + q(inside) + " > /dev/null 2> " + q(err) +
        " < /dev/null";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1);
    const std::string said = cli_test::slurp(err);
    EXPECT_NE(said.find(inside.string() + ": cannot reach the file: Permission denied"),
              std::string::npos)
        << said;
    EXPECT_EQ(said.find('\n'), said.size() - 1) << said;
  }
  fs::permissions(ro, fs::perms::owner_all, fs::perm_options::add);
}

TEST(DbRules, SyncKeepsABetterStoredResult) {
  const fs::path dir = scratch("sync-keeps");
  const fs::path db = dir / "k.db";
  const fs::path game = importDemo(dir, db);
  const auto first = cli_test::replay("sync --db " + q(db), dir);
  ASSERT_EQ(first.exitCode, 0) << first.err;
  const auto good = latestSyncs(db);
  ASSERT_EQ(good.size(), 5u);
  for (const auto& [id, s] : good) EXPECT_EQ(s.videoWhistles, 2) << s.basis;

  // The video replaced by a text file: the new results rest on no whistle at all.
  const fs::path video = demoVideo(game);
  fs::copy_file(video, dir / "video.keep");
  std::ofstream(video, std::ios::trunc) << "not a video\n";
  const auto damaged = cli_test::replay("sync --db " + q(db), dir);
  EXPECT_EQ(damaged.exitCode, 3) << damaged.err;
  EXPECT_NE(damaged.err.find("kept the stored sync, on more video whistles"), std::string::npos)
      << damaged.err;
  EXPECT_NE(damaged.err.find("2 video whistles against"), std::string::npos) << damaged.err;
  EXPECT_NE(damaged.err.find("--replace-better"), std::string::npos) << damaged.err;
  const auto kept = latestSyncs(db);
  for (const auto& [id, s] : good) {
    EXPECT_EQ(kept.at(id).id, s.id);
    EXPECT_EQ(kept.at(id).offsetMs, s.offsetMs);
  }

  // Asked for: stored.
  const auto forced = cli_test::replay("sync --replace-better --db " + q(db), dir);
  EXPECT_EQ(forced.exitCode, 0) << forced.err;
  for (const auto& [id, s] : latestSyncs(db)) {
    EXPECT_GT(s.id, good.at(id).id);
    EXPECT_EQ(s.videoWhistles, 0);
  }

  // A manual sync is not replaced by an automatic one, even from the good video.
  fs::remove(video);
  fs::copy_file(dir / "video.keep", video);
  const std::int64_t logId = good.begin()->first;
  const auto manual = cli_test::replay(
      "sync --db " + q(db) + " --log " + std::to_string(logId) + " --point 200=3", dir);
  ASSERT_EQ(manual.exitCode, 0) << manual.err;
  const auto manualRow = latestSyncs(db).at(logId);
  EXPECT_EQ(manualRow.method, "manual");
  const auto again = cli_test::replay("sync --db " + q(db), dir);
  EXPECT_EQ(again.exitCode, 3) << again.err;
  EXPECT_NE(again.err.find("kept the stored manual sync"), std::string::npos) << again.err;
  EXPECT_EQ(latestSyncs(db).at(logId).id, manualRow.id);
}

TEST(DbRules, ContradictoryManualPointsAreAUsageError) {
  const fs::path dir = scratch("points");
  const fs::path db = dir / "k.db";
  importDemo(dir, db);
  const std::string before = cli_test::slurp(db);
  struct Case {
    std::string points, expected;
  };
  const std::vector<Case> cases = {
      {"--point 5=1 --point 5=2", "sync points 5=1 and 5=2 contradict: one log time"},
      {"--point 5=1 --point 5=1", "sync point 5=1 is given twice"},
      {"--point 5=1 --point 6=1", "sync points 5=1 and 6=1 contradict: two log times"},
      {"--point nan=1", "sync point nan=1: times must be finite seconds"},
      {"--point 5=-1", "sync point 5=-1: times must be finite seconds in [0, 1000000]"},
      {"--point 5=1e300", "times must be finite seconds"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.points);
    expectOneLine(cli_test::replay("sync --db " + q(db) + " --log 1 " + c.points, dir), 2,
                  c.expected);
    EXPECT_EQ(cli_test::slurp(db), before);
  }
  expectOneLine(cli_test::replay("sync --db " + q(db) + " --log 1", dir), 2,
                "--log needs at least one --point");
}

TEST(DbRules, UnknownLogIdIsNamed) {
  const fs::path dir = scratch("log-id");
  const fs::path db = dir / "k.db";
  importDemo(dir, db);
  const std::string before = cli_test::slurp(db);
  for (const char* id : {"42", "0", "-5"}) {
    SCOPED_TRACE(id);
    const auto r = cli_test::replay("sync --db " + q(db) + " --log " + id + " --point 5=1", dir);
    expectOneLine(r, 1, db.string() + ": no robot log with id " + id);
    EXPECT_EQ(r.err.find("FOREIGN KEY"), std::string::npos) << r.err;
    EXPECT_EQ(cli_test::slurp(db), before);
  }
}

// The README suggests copying a preset to write one's own; a copy that still says "rc15" must not
// silently replace the stored rc15 results.
TEST(DbRules, RunDoesNotOverwriteAStoredPresetsResultsWithOtherValues) {
  const fs::path dir = scratch("run-name");
  const fs::path db = dir / "k.db";
  importDemo(dir, db);
  ASSERT_EQ(cli_test::replay("run --db " + q(db) + " --preset rc15", dir).exitCode, 0);
  // The stored decisions of one parameter set: event id → per-action figures.
  const auto decisions = [&](const std::string& set) {
    auto d = openReadOnly(db);
    std::map<std::int64_t, std::string> out;
    const auto all = d.allReplayedDecisions();
    if (!all) throw std::runtime_error(all.error());
    for (const auto& r : *all)
      if (r.parameterSet == set) out[r.eventId] = r.chosenAction + " " + r.perActionJson;
    return out;
  };
  const auto rc15 = decisions("rc15");
  ASSERT_FALSE(rc15.empty());

  auto preset =
      nlohmann::json::parse(cli_test::slurp(fs::path(KICKLAB_DATA_DIR) / "presets" / "rc15.json"));
  const fs::path same = dir / "same.json", other = dir / "other.json";
  std::ofstream(same) << preset.dump(2);
  preset["samples"] = 7;
  preset["rolling_resistance"] = 0.2;
  std::ofstream(other) << preset.dump(2);

  // Identical values: an idempotent re-run.
  const auto again = cli_test::replay("run --db " + q(db) + " --params " + q(same), dir);
  EXPECT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(decisions("rc15"), rc15);
  // Other values under the stored name: refused, nothing stored.
  const std::string before = cli_test::slurp(db);
  expectOneLine(
      cli_test::replay("run --db " + q(db) + " --params " + q(other), dir), 1,
      "parameter set 'rc15': " + std::to_string(rc15.size()) + " stored results would change");
  EXPECT_EQ(cli_test::slurp(db), before);
  EXPECT_EQ(decisions("rc15"), rc15);
  // Another name, or asked to overwrite: stored.
  const auto named =
      cli_test::replay("run --db " + q(db) + " --params " + q(other) + " --name mine", dir);
  EXPECT_EQ(named.exitCode, 0) << named.err;
  EXPECT_EQ(decisions("mine").size(), rc15.size());
  EXPECT_EQ(decisions("rc15"), rc15);
  const auto forced =
      cli_test::replay("run --db " + q(db) + " --params " + q(other) + " --overwrite", dir);
  EXPECT_EQ(forced.exitCode, 0) << forced.err;
  EXPECT_EQ(decisions("rc15"), decisions("mine"));
  EXPECT_NE(decisions("rc15"), rc15);
}

TEST(DbRules, VideoMtimeIsUnixNanoseconds) {
  const fs::path dir = scratch("mtime");
  const fs::path db = dir / "k.db";
  const fs::path game = importDemo(dir, db);
  const fs::path video = demoVideo(game);
  ASSERT_EQ(std::system(("touch -d @1700000000 " + q(video)).c_str()), 0);
  ASSERT_EQ(cli_test::replay("import " + q(game) + " --db " + q(db) + " -q", dir).exitCode, 0);
  auto d = openReadOnly(db);
  const auto games = d.games();
  ASSERT_TRUE(games && games->size() == 1u);
  const auto videos = d.videos(games->front().id);
  ASSERT_TRUE(videos && videos->size() == 1u);
  EXPECT_EQ(videos->front().mtimeNs, 1700000000000000000);
  ASSERT_EQ(videos->front().chapters.size(), 1u);
  EXPECT_EQ(videos->front().chapters.front().mtimeNs, 1700000000000000000);
}

}  // namespace
}  // namespace kicklab
