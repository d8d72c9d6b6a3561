// Issue 12: the timeline's game-state bands and whistle ticks of logs named as the NaoTH robot
// code names things (hand-written bytes of both styles, tests/logparsing/naoth_fixtures.h).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "log_track.h"
#include "naoth_fixtures.h"

namespace kicklab::app::test {
namespace {
namespace fs = std::filesystem;
using namespace log::naothfixture;

LogTrack track(const std::string& bytes, const std::string& name) {
  const fs::path dir = fs::path(KICKLAB_BINARY_DIR) / "tests" / "app" / name;
  fs::create_directories(dir);
  std::ofstream(dir / "game.log", std::ios::binary) << bytes;
  auto t = loadLogTrack(dir / "game.log");
  EXPECT_TRUE(t) << t.error();
  return t ? *t : LogTrack{};
}

std::vector<std::string> states(const LogTrack& t) {
  std::vector<std::string> out;
  for (const auto& b : t.bands) out.push_back(b.state);
  return out;
}

const std::vector<std::string> kStates{"initial", "ready",     "set",
                                       "playing", "penalized", "finished"};

TEST(NaothLogTrack, Bands2015) {
  const LogTrack t = track(naothGameLog(Naoth2015{}), "naoth2015-track");
  EXPECT_EQ(states(t), kStates);
  EXPECT_EQ(t.firstReadyMs, static_cast<std::int64_t>(at(300).timeMs));
  EXPECT_TRUE(t.whistlesMs.empty());
}

TEST(NaothLogTrack, BandsAndWhistles2016) {
  const LogTrack t = track(naothGameLog(Naoth2016{}), "naoth2016-track");
  EXPECT_EQ(states(t), kStates);
  EXPECT_EQ(t.firstReadyMs, static_cast<std::int64_t>(at(300).timeMs));
  EXPECT_EQ(t.whistlesMs, (std::vector<std::int64_t>{at(720).timeMs, at(1000).timeMs}));
}

}  // namespace
}  // namespace kicklab::app::test
