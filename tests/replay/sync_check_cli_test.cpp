// Issue 27 through the real binary: `replay sync --check-against truth.json` holds every
// robot log's fit against the demo's true clock, and the printed ± covers the true error in
// both robot-log styles; a truth file that cannot be used gets one line.

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "expect_one_line.h"
#include "kicklab/db/database.h"
#include "run_replay.h"

namespace kicklab {
namespace {

namespace fs = std::filesystem;
using cli_test::expectOneLine;
using cli_test::q;

class SyncCheckCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::path(KICKLAB_BINARY_DIR) / "cli-tests" / ("sync-check-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  // A 2-minute demo half of `style`, imported: its game folder.
  fs::path imported(const std::string& style) {
    const auto demo = cli_test::demo(
        "--minutes 2 --home rc15 --seed 4 --size 160x96 --log-style " + style, dir_ / style, dir_);
    EXPECT_EQ(demo.exitCode, 0) << demo.err;
    const fs::path game = dir_ / style / "rc15-demo-half1";
    const auto r = cli_test::replay("import " + q(game) + " --db " + q(db()) + " -q", dir_);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return game;
  }
  fs::path db() const { return dir_ / "k.db"; }
  fs::path dir_;
};

void expectEveryRobotCovered(const cli_test::Run& sync, double withinMs) {
  ASSERT_EQ(sync.exitCode, 0) << sync.err;
  const auto rows = nlohmann::json::parse(sync.out);
  ASSERT_EQ(rows.size(), 5u);
  for (const auto& r : rows) {
    ASSERT_TRUE(r.contains("true_error_ms")) << r.dump();
    EXPECT_TRUE(r.at("covered").get<bool>()) << r.dump();
    EXPECT_LE(r.at("true_error_ms").get<double>(), r.at("uncertainty_ms").get<double>());
    EXPECT_LT(r.at("true_error_ms").get<double>(), withinMs) << r.dump();
  }
}

TEST_F(SyncCheckCli, ThePrintedPlusMinusCoversTheTrueErrorInBothStyles) {
  const fs::path game2019 = imported("2019");
  const auto text = cli_test::replay(
      "sync --db " + q(db()) + " --check-against " + q(game2019 / "truth.json"), dir_);
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("game                   robot  true error ms    ± ms  covered"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("± covered the true error for 5 of 5 robot logs (100 %); worst error "),
            std::string::npos)
      << text.out;
  // Robots that hear the whistles: within one video frame (33 ms).
  expectEveryRobotCovered(
      cli_test::replay(
          "sync --json --db " + q(db()) + " --check-against " + q(game2019 / "truth.json"), dir_),
      33.4);
  fs::remove(db());
  // 2015: through the GameController log's whole seconds and the operator's reaction.
  const fs::path game2015 = imported("2015");
  expectEveryRobotCovered(
      cli_test::replay(
          "sync --json --db " + q(db()) + " --check-against " + q(game2015 / "truth.json"), dir_),
      600);
}

TEST_F(SyncCheckCli, AnUnusableTruthFileGetsOneLine) {
  const fs::path game = imported("2019");
  const std::string sync = "sync --db " + q(db()) + " --check-against ";
  expectOneLine(cli_test::replay(sync + q(dir_ / "none.json"), dir_), 1,
                "none.json: cannot open file");
  {
    auto d = db::Database::open(db().string());
    ASSERT_TRUE(d) << d.error();
    auto logs = d->robotLogs(1);
    ASSERT_TRUE(logs && !logs->empty());
    auto stored = d->latestSync(logs->front().id);
    ASSERT_TRUE(stored);
    EXPECT_FALSE(*stored) << "synchronised although the truth file was refused";
  }
  auto truth = nlohmann::json::parse(cli_test::slurp(game / "truth.json"));
  auto write = [&](const std::string& name, const nlohmann::json& j) {
    std::ofstream(dir_ / name) << j.dump();
    return q(dir_ / name);
  };
  auto drift = truth;
  drift["robots"][0]["drift"] = 40;  // ppm where a fraction belongs
  expectOneLine(cli_test::replay(sync + write("drift.json", drift), dir_), 1,
                "robots[0].drift: more than 1 % (it is a fraction)");
  auto missing = truth;
  missing["robots"][1].erase("offset_s");
  expectOneLine(cli_test::replay(sync + write("missing.json", missing), dir_), 1,
                "robots[1].offset_s: missing");
  std::ofstream(dir_ / "cut.json") << "{\"game\": ";
  expectOneLine(cli_test::replay(sync + q(dir_ / "cut.json"), dir_), 1, "cut.json: ");
  auto other = truth;
  other["game"] = "another-game";
  expectOneLine(cli_test::replay(sync + write("other.json", other), dir_), 1,
                "other.json: game 'another-game' is not in ");
  auto robots = truth;
  for (auto& r : robots["robots"]) r["log"] = "game_logs/elsewhere/game.log";
  const auto none = cli_test::replay(sync + write("robots.json", robots), dir_);
  EXPECT_EQ(none.exitCode, 1);
  EXPECT_NE(none.err.find("robots.json: no synchronised robot log of game 'rc15-demo-half1' is "
                          "one of its robots (the new sync results are stored)"),
            std::string::npos)
      << none.err;
}

}  // namespace
}  // namespace kicklab
