// Issue 12: `replay inspect --json` on hand-written NaoTH logs of both styles (naoth_fixtures.h)
// reports every game-state change, every kick with its logged best action, and the whistles.

#include <gtest/gtest.h>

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
