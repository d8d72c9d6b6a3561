// Issue 17: `--media DIR` through the real binary. A demo game is imported, synced, suggested
// and replayed; then its folder is moved elsewhere. Without --media each command names the
// missing file in one line (sync and suggest exit 3, run 1); with --media the new place gives
// the same results as before the move (labels import and export too); a file of the same size but
// other content is not taken; rows stored before schema v7 (no sizes) still resolve by their paths;
// a
// --media that is not a folder is a usage error (exit 2) that changes nothing.

#include <gtest/gtest.h>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "kicklab/db/database.h"
#include "run_replay.h"

namespace kicklab {
namespace {
namespace fs = std::filesystem;

using cli_test::q;

// Per robot: what a sync found (offset, drift, anchors, method), as `replay sync --json` says.
std::map<int, std::string> syncByRobot(const std::string& json) {
  std::map<int, std::string> out;
  for (const auto& r : nlohmann::json::parse(json)) {
    if (r.contains("error")) {
      out[r["robot"].get<int>()] = "error";
      continue;
    }
    out[r["robot"].get<int>()] = r["method"].dump() + " " + r["offset_s"].dump() + " " +
                                 r["drift_ppm"].dump() + " " + r["anchors_used"].dump() + " " +
                                 r["basis"].dump();
  }
  return out;
}

class MediaCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // ctest runs each test as its own process, two at a time: one folder per process.
    dir_ = fs::path(KICKLAB_BINARY_DIR) / "cli-tests" / ("media-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const auto demo = cli_test::demo("--minutes 2 --home rc15 --size 160x96", dir_ / "games", dir_);
    ASSERT_EQ(demo.exitCode, 0) << demo.err;
    db_ = dir_ / "k.db";
    const auto imported =
        cli_test::replay("import " + q(dir_ / "games") + " --db " + q(db_) + " -q", dir_);
    ASSERT_EQ(imported.exitCode, 0) << imported.err;
    const auto sync = cli_test::replay("sync --json --db " + q(db_), dir_);
    ASSERT_EQ(sync.exitCode, 0) << sync.err;
    syncBefore_ = sync.out;
    const auto suggest = cli_test::replay("suggest --db " + q(db_), dir_);
    ASSERT_EQ(suggest.exitCode, 0) << suggest.err;
    suggestBefore_ = suggest.out;
    const auto run = cli_test::replay("run --db " + q(db_) + " --events decisions --name frames " +
                                          "--out " + q(dir_ / "before.json"),
                                      dir_);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    // The team's copy on this machine lives elsewhere: the stored paths are gone.
    media_ = dir_ / "media";
    fs::create_directories(media_ / "copy");
    fs::rename(dir_ / "games", media_ / "copy" / "games");
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  static db::Database open(const fs::path& file) {
    db::OpenOptions options;
    options.mode = db::OpenMode::kExisting;
    auto db = db::Database::open(file.string(), options);
    EXPECT_TRUE(db) << db.error();
    return std::move(*db);
  }
  // `stored` under the folder the games were moved to.
  static std::string moved(const std::string& stored) {
    const std::string from = (dir_ / "games").string();
    return stored.rfind(from, 0) == 0
               ? (media_ / "copy" / "games").string() + stored.substr(from.size())
               : stored;
  }
  static inline fs::path dir_, db_, media_;
  static inline std::string syncBefore_, suggestBefore_;
};

TEST_F(MediaCli, WithoutMediaEachCommandNamesTheMissingFile) {
  const auto sync = cli_test::replay("sync --db " + q(db_), dir_);
  EXPECT_EQ(sync.exitCode, 3) << sync.err;
  EXPECT_NE(sync.err.find("game.log ("), std::string::npos) << sync.err;
  EXPECT_NE(sync.err.find(" bytes, hash "), std::string::npos) << sync.err;
  EXPECT_NE(sync.err.find("and no media folder given; copy the game folder to this machine and "
                          "give --media DIR"),
            std::string::npos)
      << sync.err;
  EXPECT_NE(sync.err.find("rc15-demo-half1.mp4 ("), std::string::npos) << sync.err;
  const auto suggest = cli_test::replay("suggest --db " + q(db_), dir_);
  EXPECT_EQ(suggest.exitCode, 3) << suggest.err;
  EXPECT_NE(suggest.err.find("(left out of the suggestions)"), std::string::npos) << suggest.err;
  EXPECT_NE(suggest.err.find("gc_"), std::string::npos) << suggest.err;
  const auto run = cli_test::replay("run --db " + q(db_) + " --events decisions --name frames " +
                                        "--out " + q(dir_ / "miss.json"),
                                    dir_);
  EXPECT_EQ(run.exitCode, 1) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_NE(run.err.find("replay run: game.log ("), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir_ / "miss.json"));
  // Kick events are replayed from the database: they need no media.
  EXPECT_EQ(cli_test::replay("run --db " + q(db_), dir_).exitCode, 0);
}

TEST_F(MediaCli, WithMediaTheNewPlaceGivesTheSameResults) {
  const auto sync = cli_test::replay("sync --json --db " + q(db_) + " --media " + q(media_), dir_);
  ASSERT_EQ(sync.exitCode, 0) << sync.err;
  const auto before = syncByRobot(syncBefore_), after = syncByRobot(sync.out);
  ASSERT_EQ(before.size(), 5u);
  EXPECT_EQ(after, before);
  for (const auto& [robot, text] : after) EXPECT_NE(text, "error") << robot;
  // The messages name the files used, not the stored paths (issue 26).
  const auto again =
      cli_test::replay("sync --replace-better --db " + q(db_) + " --media " + q(media_), dir_);
  EXPECT_EQ(again.exitCode, 0) << again.err;
  EXPECT_NE(again.err.find("whistles in " + media_.string()), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("on the video clock from " + media_.string()), std::string::npos)
      << again.err;

  const auto suggest = cli_test::replay("suggest --db " + q(db_) + " --media " + q(media_), dir_);
  ASSERT_EQ(suggest.exitCode, 0) << suggest.err;
  EXPECT_EQ(suggest.out, suggestBefore_);

  const auto run =
      cli_test::replay("run --db " + q(db_) + " --events decisions --name frames --media " +
                           q(media_) + " --out " + q(dir_ / "after.json"),
                       dir_);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const std::string replayedBefore = cli_test::slurp(dir_ / "before.json");
  EXPECT_GT(replayedBefore.size(), 1000u);
  EXPECT_EQ(cli_test::slurp(dir_ / "after.json"), replayedBefore);
}

TEST_F(MediaCli, AFileOfTheSameSizeButOtherContentIsNotTaken) {
  // Another media folder holding only impostors: every file of the game with its first byte
  // changed (so its fingerprint differs), same names, same sizes.
  const fs::path impostors = dir_ / "impostors";
  fs::copy(media_, impostors, fs::copy_options::recursive);
  int changed = 0;
  for (const auto& e : fs::recursive_directory_iterator(impostors)) {
    if (!e.is_regular_file()) continue;
    std::fstream f(e.path(), std::ios::in | std::ios::out | std::ios::binary);
    char c = 0;
    f.get(c);
    f.seekp(0);
    f.put(static_cast<char>(c ^ 0x55));
    ++changed;
  }
  ASSERT_GE(changed, 7);
  const auto sync =
      cli_test::replay("sync --json --db " + q(db_) + " --media " + q(impostors), dir_);
  EXPECT_EQ(sync.exitCode, 3) << sync.err;
  for (const auto& [robot, text] : syncByRobot(sync.out)) EXPECT_EQ(text, "error") << robot;
  EXPECT_NE(sync.out.find("and not found under " + impostors.string() +
                          " (1 file(s) of that size but other content); copy the game folder "
                          "there or give --media"),
            std::string::npos)
      << sync.out;
  const auto suggest =
      cli_test::replay("suggest --db " + q(db_) + " --media " + q(impostors), dir_);
  EXPECT_EQ(suggest.exitCode, 3) << suggest.err;
  EXPECT_NE(suggest.err.find("of that size but other content"), std::string::npos) << suggest.err;
}

TEST_F(MediaCli, RowsStoredBeforeVersion7ResolveByTheirPath) {
  // The same game in a v6 database, as an older KickLab stored it: no sizes of robot logs and
  // GameController logs, no chapter hashes. Once with the paths of the copy on this machine,
  // once with the paths that are gone.
  auto current = open(db_);
  const auto games = current.games();
  ASSERT_TRUE(games && games->size() == 1);
  const db::Game game = games->front();
  for (const bool here : {true, false}) {
    SCOPED_TRACE(here ? "stored paths exist" : "stored paths gone");
    const fs::path file = dir_ / (here ? "v6-here.db" : "v6-gone.db");
    {
      db::OpenOptions v6;
      v6.schemaVersion = 6;
      auto old = db::Database::open(file.string(), v6);
      ASSERT_TRUE(old) << old.error();
      const auto path = [here](const std::string& p) { return here ? moved(p) : p; };
      db::Game g = game;
      g.id = 0;
      const auto gameId = *old->upsertGame(g);
      const auto videos = current.videos(game.id);
      const auto files = current.gameFiles(game.id);
      const auto logs = current.robotLogs(game.id);
      ASSERT_TRUE(videos && files && logs);
      for (db::Video v : *videos) {
        v.gameId = gameId;
        v.path = path(v.path);
        v.hash.clear();
        for (auto& c : v.chapters) {
          c.path = path(c.path);
          c.hash.clear();
        }
        ASSERT_TRUE(old->upsertVideo(v));
      }
      for (const auto& f : *files)
        ASSERT_TRUE(old->upsertGameFile({0, gameId, f.kind, path(f.path), 0, ""}));
      for (db::RobotLog l : *logs) {
        l.gameId = gameId;
        l.path = path(l.path);
        l.sizeBytes = 0;
        ASSERT_TRUE(old->upsertRobotLog(l));
      }
    }
    const auto sync =
        cli_test::replay("sync --json --db " + q(file) + " --media " + q(media_), dir_);
    if (here) {
      ASSERT_EQ(sync.exitCode, 0) << sync.err << sync.out;
      EXPECT_EQ(syncByRobot(sync.out), syncByRobot(syncBefore_));
    } else {
      EXPECT_EQ(sync.exitCode, 3) << sync.err;
      EXPECT_NE(sync.out.find("game.log (size unknown"), std::string::npos) << sync.out;
      EXPECT_NE(sync.out.find("stored before schema v7 without its size"), std::string::npos)
          << sync.out;
    }
    auto migrated = open(file);
    EXPECT_EQ(*migrated.schemaVersion(), db::kSchemaVersion);
  }
}

TEST_F(MediaCli, LabelsImportAndExportFindTheLogsInTheCopy) {
  // A per-log labels file names its robot log by the game.log beside it: in the copy, by that
  // file's size and content hash.
  const fs::path game = media_ / "copy" / "games" / "rc15-demo-half1";
  int imported = 0;
  for (const auto& robot : fs::directory_iterator(game / "game_logs")) {
    const auto labels = cli_test::replay(
        "labels import " + q(robot.path() / "labels-truth.json") + " --db " + q(db_), dir_);
    ASSERT_EQ(labels.exitCode, 0) << labels.err;
    ++imported;
  }
  EXPECT_EQ(imported, 5);
  // The archive as exported with the logs at their stored paths...
  fs::rename(media_ / "copy" / "games", dir_ / "games");
  const auto inPlace = cli_test::replay("labels export --db " + q(db_), dir_);
  fs::rename(dir_ / "games", media_ / "copy" / "games");
  ASSERT_EQ(inPlace.exitCode, 0) << inPlace.err;
  // ...is the one exported from the copy; without it only the stored events are known.
  const auto viaMedia =
      cli_test::replay("labels export --db " + q(db_) + " --media " + q(media_), dir_);
  ASSERT_EQ(viaMedia.exitCode, 0) << viaMedia.err;
  EXPECT_EQ(viaMedia.out, inPlace.out);
  const auto eventsOnly = cli_test::replay("labels export --db " + q(db_), dir_);
  ASSERT_EQ(eventsOnly.exitCode, 0) << eventsOnly.err;
  EXPECT_NE(eventsOnly.out, inPlace.out);
  const auto bad =
      cli_test::replay("labels export --db " + q(db_) + " --media " + q(dir_ / "nothing"), dir_);
  EXPECT_EQ(bad.exitCode, 2) << bad.err;
}

TEST_F(MediaCli, AMediaFolderThatIsNoFolderIsAUsageErrorThatChangesNothing) {
  const auto auditBefore = open(db_).audit()->size();
  const std::string kinds[][2] = {{"nothing-here", "no such folder"}, {"k.db", "not a folder"}};
  for (const auto& [name, why] : kinds) {
    for (const std::string command : {"sync", "suggest", "run --events decisions --name frames"}) {
      SCOPED_TRACE(command + " --media " + name);
      const auto r =
          cli_test::replay(command + " --db " + q(db_) + " --media " + q(dir_ / name), dir_);
      EXPECT_EQ(r.exitCode, 2) << r.err;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      EXPECT_NE(r.err.find("--media " + (dir_ / name).string() + ": " + why), std::string::npos)
          << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
    }
  }
  EXPECT_EQ(open(db_).audit()->size(), auditBefore);
}

}  // namespace
}  // namespace kicklab
