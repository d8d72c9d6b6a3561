// Import discovery on folder layouts built from DESIGN.md §3: the log archive layout (one game or
// a folder of games) and the older labeling-tool layout (from its root, log/ or one game).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "kicklab/pipeline/import.h"

namespace kicklab::pipeline {
namespace {

namespace fs = std::filesystem;

class Discover : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ =
        fs::temp_directory_path() /
        ("kicklab-discover-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path touch(const fs::path& relative) {
    const fs::path p = root_ / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "x";
    return p;
  }

  fs::path root_;
};

std::vector<std::string> names(const std::vector<fs::path>& paths) {
  std::vector<std::string> out;
  for (const auto& p : paths) out.push_back(p.filename().string());
  return out;
}

TEST_F(Discover, ArchiveGameWithEveryKindOfFile) {
  touch("RC15-A-half1/game_logs/Alice_3_Nao0123_150719-1044/game.log");
  touch("RC15-A-half1/game_logs/Bob_5_Nao0456_150719-1044/game.log");
  touch("RC15-A-half1/videos/cam.mp4");
  touch("RC15-A-half1/videos/cam2.MTS");
  touch("RC15-A-half1/videos/notes.txt");
  touch("RC15-A-half1/gc_logs/gc.yaml");
  touch("RC15-A-half1/gc_logs/teamcomm.pcap");
  auto games = discoverGames(root_ / "RC15-A-half1");
  ASSERT_TRUE(games) << games.error();
  ASSERT_EQ(games->size(), 1u);
  const auto& g = games->front();
  EXPECT_EQ(g.name, "RC15-A-half1");
  EXPECT_EQ(g.half, 1);
  EXPECT_EQ(g.robotLogs.size(), 2u);
  EXPECT_EQ(names(g.videos), (std::vector<std::string>{"cam.mp4", "cam2.MTS"}));
  EXPECT_EQ(names(g.gcLogs), std::vector<std::string>{"gc.yaml"});
}

TEST_F(Discover, FolderOfArchiveGames) {
  touch("games/GO15-B-half2/game_logs/r1/game.log");
  touch("games/GO15-B-half1/game_logs/r1/game.log");
  touch("games/empty/readme.txt");
  auto games = discoverGames(root_ / "games");
  ASSERT_TRUE(games) << games.error();
  ASSERT_EQ(games->size(), 2u);
  EXPECT_EQ((*games)[0].name, "GO15-B-half1");
  EXPECT_EQ((*games)[1].name, "GO15-B-half2");
  EXPECT_EQ((*games)[1].half, 2);
}

// A shell's tab completion ends a folder with '/', and "." names the folder one is in: the game
// is still named for its folder.
TEST_F(Discover, TrailingSlashAndDotNameTheFolder) {
  touch("RC15-C-half1/game_logs/r1/game.log");
  for (const fs::path& given : {root_ / "RC15-C-half1/", root_ / "RC15-C-half1" / "."}) {
    auto games = discoverGames(given);
    ASSERT_TRUE(games) << games.error();
    ASSERT_EQ(games->size(), 1u) << given;
    EXPECT_EQ((*games)[0].name, "RC15-C-half1") << given;
    EXPECT_EQ((*games)[0].half, 1) << given;
  }
}

TEST_F(Discover, LabelingToolLayoutFromItsRootLogFolderOrOneGame) {
  touch("tool/log/RC17-X/half1.mp4");
  touch("tool/log/RC17-X/half1/Nao0123_150719/game.log");
  touch("tool/log/RC17-X/half1/Nao0456_150719/game.log");
  touch("tool/log/RC17-X/half1/labels-anna.json");
  touch("tool/log/RC17-X/half2.mts");
  touch("tool/log/RC17-X/half2/Nao0123_150719/game.log");
  touch("tool/log/GO17-Y/h1/Nao0789/game.log");
  for (const fs::path& from : {root_ / "tool", root_ / "tool" / "log"}) {
    SCOPED_TRACE(from.string());
    auto games = discoverGames(from);
    ASSERT_TRUE(games) << games.error();
    ASSERT_EQ(games->size(), 3u);
    EXPECT_EQ((*games)[0].name, "GO17-Y");
    EXPECT_EQ((*games)[0].half, 1);
    EXPECT_TRUE((*games)[0].videos.empty());
    EXPECT_EQ((*games)[1].name, "RC17-X");
    EXPECT_EQ((*games)[1].half, 1);
    EXPECT_EQ((*games)[1].robotLogs.size(), 2u);
    EXPECT_EQ(names((*games)[1].videos), std::vector<std::string>{"half1.mp4"});
    EXPECT_EQ((*games)[2].half, 2);
    EXPECT_EQ(names((*games)[2].videos), std::vector<std::string>{"half2.mts"});
  }
  // One game's folder: its halves, not its robot folders taken for halves.
  auto one = discoverGames(root_ / "tool" / "log" / "RC17-X");
  ASSERT_TRUE(one) << one.error();
  ASSERT_EQ(one->size(), 2u);
  EXPECT_EQ((*one)[0].robotLogs.size(), 2u);
  EXPECT_EQ((*one)[1].robotLogs.size(), 1u);
}

TEST_F(Discover, HalfFolderWithoutHalfNameNeedsItsVideo) {
  touch("log/G/kickoff/r1/game.log");  // neither a half name nor a video: not a half
  touch("log/G/second/r1/game.log");
  touch("log/G/second.mp4");
  auto games = discoverGames(root_ / "log");
  ASSERT_TRUE(games) << games.error();
  ASSERT_EQ(games->size(), 1u);
  EXPECT_EQ(games->front().name, "G_second");
  EXPECT_EQ(games->front().half, 0);
}

TEST_F(Discover, NothingToFindIsAnError) {
  touch("empty/videos/a.mp4");
  auto games = discoverGames(root_ / "empty");
  ASSERT_FALSE(games);
  EXPECT_NE(games.error().find("no game found"), std::string::npos) << games.error();
  auto missing = discoverGames(root_ / "missing");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("not a folder"), std::string::npos) << missing.error();
}

}  // namespace
}  // namespace kicklab::pipeline
