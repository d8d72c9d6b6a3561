// Issue 25 through the real binary: the team's merged label archive (labeledData.json as the
// labeling tool keeps it: per game half, intervals in seconds) imports on its own, without the
// logs, and gives the same Table 4.1; importing the logs later joins its events to the logs'
// own, so that no kick is stored twice and the table stays the same.

#include <gtest/gtest.h>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "kicklab/db/database.h"
#include "run_replay.h"

namespace kicklab {
namespace {

namespace fs = std::filesystem;
using cli_test::q;

class LabelArchiveCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::path(KICKLAB_BINARY_DIR) / "cli-tests" /
           ("label-archive-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const auto demo = cli_test::demo("--minutes 1 --seed 7 --size 320x180", dir_ / "games", dir_);
    ASSERT_EQ(demo.exitCode, 0) << demo.err;
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  static cli_test::Run run(const std::string& args) { return cli_test::replay(args, dir_); }
  static std::string groups() { return " --group 'GO15-*=old' --group 'RC15-*=new'"; }
  static void importGames(const fs::path& db) {
    for (const char* game : {"GO15-demo-half1", "RC15-demo-half1"}) {
      const auto r = run("import " + q(dir_ / "games" / game) + " --db " + q(db) + " --group " +
                         (std::string(game).starts_with("GO15") ? "old" : "new"));
      ASSERT_EQ(r.exitCode, 0) << r.err;
      lines_ += r.err;
    }
  }
  static nlohmann::json table(const fs::path& db) {
    const auto r = run("report --db " + q(db) + " --format json");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out, nullptr, false);
    if (j.is_discarded()) return {};
    return {{"groups", j["groups"]}, {"table41", j["table41"]}};
  }
  static std::size_t storedEvents(const fs::path& db, std::size_t& logs, std::size_t& standIns) {
    db::OpenOptions options;
    options.mode = db::OpenMode::kReadOnly;
    auto opened = db::Database::open(db.string(), options);
    EXPECT_TRUE(opened) << opened.error();
    std::size_t events = 0;
    logs = standIns = 0;
    if (!opened) return 0;
    auto games = opened->games();
    EXPECT_TRUE(games) << games.error();
    if (!games) return 0;
    for (const db::Game& g : games.value()) {
      auto robotLogs = opened->robotLogs(g.id);
      EXPECT_TRUE(robotLogs) << robotLogs.error();
      if (!robotLogs) continue;
      for (const db::RobotLog& l : robotLogs.value()) {
        ++logs;
        standIns += l.path.starts_with("labels-archive/");
        auto kicks = opened->kickEvents(l.id);
        EXPECT_TRUE(kicks) << kicks.error();
        if (kicks) events += kicks.value().size();
      }
    }
    return events;
  }

  static inline fs::path dir_;
  static inline std::string lines_;
};

TEST_F(LabelArchiveCli, TheArchiveAloneGivesTable41AndJoinsTheLogsImportedLater) {
  // With the logs: import, the truth labels, the table, and the archive as the tool keeps it.
  const fs::path full = dir_ / "full.db";
  importGames(full);
  for (const auto& f : fs::recursive_directory_iterator(dir_ / "games"))
    if (f.path().filename() == "labels-truth.json") {
      const auto r = run("labels import " + q(f.path()) + " --db " + q(full));
      ASSERT_EQ(r.exitCode, 0) << r.err;
    }
  const nlohmann::json expected = table(full);
  ASSERT_FALSE(expected["table41"].empty());
  const fs::path archive = dir_ / "labeledData.json";
  ASSERT_EQ(run("labels export --db " + q(full) + " --out " + q(archive)).exitCode, 0);
  std::size_t fullLogs = 0, none = 0;
  const std::size_t fullEvents = storedEvents(full, fullLogs, none);

  // The archive alone, into a new database: the same table.
  const fs::path alone = dir_ / "alone.db";
  const auto imported = run("labels import " + q(archive) + " --db " + q(alone) + groups());
  ASSERT_EQ(imported.exitCode, 0) << imported.err;
  EXPECT_EQ(table(alone), expected);
  std::size_t logs = 0, standIns = 0;
  storedEvents(alone, logs, standIns);
  EXPECT_EQ(logs, fullLogs);
  EXPECT_EQ(standIns, logs);
  // Importing it again changes nothing.
  ASSERT_EQ(run("labels import " + q(archive) + " --db " + q(alone) + groups()).exitCode, 0);
  EXPECT_EQ(table(alone), expected);

  // The logs imported later: every stand-in joined to its log, each kick once, the same table.
  lines_.clear();
  importGames(alone);
  EXPECT_NE(lines_.find("labels-archive/GO15-demo-half1-half1/"), std::string::npos) << lines_;
  EXPECT_NE(lines_.find(" annotations moved to its events)"), std::string::npos) << lines_;
  EXPECT_EQ(lines_.find(": kept;"), std::string::npos) << lines_;
  EXPECT_EQ(storedEvents(alone, logs, standIns), fullEvents);
  EXPECT_EQ(logs, fullLogs);
  EXPECT_EQ(standIns, 0u);
  EXPECT_EQ(table(alone), expected);
  // And the archive once more, now matched to the logs by time: still the same.
  ASSERT_EQ(run("labels import " + q(archive) + " --db " + q(alone)).exitCode, 0);
  EXPECT_EQ(table(alone), expected);
}

}  // namespace
}  // namespace kicklab
