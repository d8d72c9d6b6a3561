// Issue 12: `replay inspect --json` on hand-written NaoTH logs of both styles (naoth_fixtures.h)
// reports every game-state change, every kick with its logged best action, and the whistles.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "naoth_fixtures.h"
#include "run_replay.h"

namespace kicklab {
namespace {
namespace fs = std::filesystem;
using namespace log::naothfixture;

nlohmann::json inspect(const std::string& bytes, const std::string& name) {
  const fs::path dir = fs::path(KICKLAB_BINARY_DIR) / "cli-tests" / name;
  fs::create_directories(dir);
  std::ofstream(dir / "game.log", std::ios::binary) << bytes;
  const auto r = cli_test::replay("inspect '" + (dir / "game.log").string() + "' --json", dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return nlohmann::json::parse(r.out, nullptr, false);
}

void expectTheSameGame(const nlohmann::json& j) {
  ASSERT_TRUE(j.is_object());
  std::vector<std::pair<std::uint32_t, std::string>> states;
  for (const auto& g : j["game_states"])
    states.emplace_back(g["frame"].get<std::uint32_t>() - kNaothFirstFrame, g["state"]);
  EXPECT_EQ(states, (std::vector<std::pair<std::uint32_t, std::string>>{{0, "initial"},
                                                                        {300, "ready"},
                                                                        {600, "set"},
                                                                        {720, "playing"},
                                                                        {950, "penalized"},
                                                                        {1000, "finished"}}));
  std::vector<std::tuple<std::string, std::uint32_t, std::string>> kicks;
  for (const auto& e : j["kick_events"])
    kicks.emplace_back(e["action"], e["begin_frame"].get<std::uint32_t>() - kNaothFirstFrame,
                       e["best_action"].is_string() ? e["best_action"].get<std::string>() : "?");
  EXPECT_EQ(kicks, (std::vector<std::tuple<std::string, std::uint32_t, std::string>>{
                       {"kick_long", 800, "kick_long"},
                       {"turn", 803, "none"},
                       {"sidekick_left", 900, "sidekick_left"}}));
  EXPECT_TRUE(j["problems"].empty()) << j["problems"].dump();
}

TEST(InspectConformance, Naoth2015Log) {
  const auto j = inspect(naothGameLog(Naoth2015{}), "naoth2015");
  expectTheSameGame(j);
  EXPECT_TRUE(j["whistles_ms"].empty());
}

TEST(InspectConformance, Naoth2016Log) {
  const auto j = inspect(naothGameLog(Naoth2016{}), "naoth2016");
  expectTheSameGame(j);
  EXPECT_EQ(j["whistles_ms"], (nlohmann::json{at(720).timeMs, at(1000).timeMs}));
}

}  // namespace
}  // namespace kicklab

namespace kicklab {
namespace {

// Issue 14: what stands in a game folder where a game.log should be — a folder, a dangling
// symbolic link, a named pipe — is named as a problem (exit 3), not skipped without a word;
// the readable log beside them is imported.
TEST(ImportConformance, WhatIsNotAReadableGameLogIsNamedNotSkipped) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(KICKLAB_BINARY_DIR) / "cli-tests" / "not-a-log";
  fs::remove_all(dir);
  const fs::path logs = dir / "RC15-test-half1" / "game_logs";
  for (const char* robot : {"Anna_1_Nao0221_150720-1400", "Bert_2_Nao0222_150720-1400",
                            "Carl_3_Nao0223_150720-1400", "Dora_4_Nao0224_150720-1400"})
    fs::create_directories(logs / robot);
  std::ofstream(logs / "Anna_1_Nao0221_150720-1400" / "game.log", std::ios::binary)
      << log::naothfixture::naothGameLog(log::naothfixture::Naoth2015{});
  fs::create_directories(logs / "Bert_2_Nao0222_150720-1400" / "game.log");
  fs::create_symlink(dir / "nowhere.log", logs / "Carl_3_Nao0223_150720-1400" / "game.log");
  ASSERT_EQ(::mkfifo((logs / "Dora_4_Nao0224_150720-1400" / "game.log").c_str(), 0644), 0);
  fs::create_directories(dir / "RC15-test-half1" / "gc_logs");
  ASSERT_EQ(::mkfifo((dir / "RC15-test-half1" / "gc_logs" / "gc.yaml").c_str(), 0644), 0);

  const auto r = cli_test::replay(
      "import '" + (dir / "RC15-test-half1").string() + "' --db '" + (dir / "k.db").string() + "'",
      dir);
  EXPECT_EQ(r.exitCode, 3) << r.err;
  for (const char* robot : {"Bert_2", "Carl_3", "Dora_4"})
    EXPECT_NE(r.err.find(std::string(robot) + "_Nao022"), std::string::npos) << robot << r.err;
  EXPECT_NE(r.err.find("gc.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("1 robot logs"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("terminate"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace kicklab
