// Issue 28, start-up: a command maps only what it uses. FFmpeg and Qt Gui live in the media
// module (media/include/kicklab/media/media.h), loaded by the commands that decode video or draw
// charts; what every run loads is read from the dynamic loader itself (LD_DEBUG=files lists each
// shared object a process maps, at start and by dlopen).

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "expect_one_line.h"
#include "run_replay.h"

namespace kicklab {
namespace {

namespace fs = std::filesystem;
using cli_test::expectOneLine;
using cli_test::q;

// The file names of every shared object `replay ARGS` mapped (the loader's "file=" lines).
std::string mapped(const std::string& args, const fs::path& dir, int expectExit = 0) {
  static int run = 0;
  const fs::path trace = dir / ("ld-" + std::to_string(++run));
  fs::create_directories(trace);
  const auto r = cli_test::replay(args, dir, "LD_DEBUG=files LD_DEBUG_OUTPUT=" + q(trace / "ld"));
  EXPECT_EQ(r.exitCode, expectExit) << args << "\n" << r.err;
  std::string files;
  for (const auto& e : fs::directory_iterator(trace)) {
    std::ifstream in(e.path());
    std::string line;
    while (std::getline(in, line))
      if (const auto at = line.find("file="); at != std::string::npos)
        files += line.substr(at + 5, line.find(' ', at) - at - 5) + "\n";
  }
  EXPECT_NE(files.find("libc.so"), std::string::npos) << "no loader trace for " << args;
  return files;
}

bool hasVideoOrGui(const std::string& files) {
  for (const char* lib : {"libQt5Gui", "libQt5Core", "libavcodec", "libavformat", "libswscale",
                          "libavutil", "kicklab-media.so"})
    if (files.find(lib) != std::string::npos) return true;
  return false;
}

// A short demo game (two halves with videos) imported into a database of its own, in a fresh
// folder of this test; `db` is empty when that failed (said by the failed expectation).
struct ImportedDemo {
  fs::path dir, db, log, video;  ///< the folder, the database, a robot log and a video in it
};

ImportedDemo importedDemo(const std::string& name, int seed) {
  ImportedDemo g;
  g.dir = fs::path(KICKLAB_BINARY_DIR) / "cli-tests" / (name + "-" + std::to_string(::getpid()));
  fs::remove_all(g.dir);
  fs::create_directories(g.dir);
  const auto demo = cli_test::demo(
      "--minutes 0.3 --seed " + std::to_string(seed) + " --size 160x96", g.dir / "games", g.dir);
  EXPECT_EQ(demo.exitCode, 0) << demo.err;
  const auto import = cli_test::replay(
      "import " + q(g.dir / "games") + " --db " + q(g.dir / "k.db") + " -q", g.dir);
  EXPECT_EQ(import.exitCode, 0) << import.err;
  for (const auto& e : fs::recursive_directory_iterator(g.dir / "games")) {
    if (e.path().filename() == "game.log" && g.log.empty()) g.log = e.path();
    if (e.path().extension() == ".mp4" && g.video.empty()) g.video = e.path();
  }
  EXPECT_FALSE(g.log.empty());
  EXPECT_FALSE(g.video.empty());
  if (demo.exitCode == 0 && import.exitCode == 0 && !g.log.empty() && !g.video.empty())
    g.db = g.dir / "k.db";
  return g;
}

TEST(Startup, OnlyTheVideoAndChartCommandsMapFfmpegAndQt) {
  const ImportedDemo g = importedDemo("startup", 3);
  ASSERT_FALSE(g.db.empty());
  const fs::path &dir = g.dir, &db = g.db, &log = g.log, &video = g.video;

  for (const std::string& args :
       {std::string("--help"), "inspect " + q(log), "run --db " + q(db) + " --events decisions -q",
        "report --db " + q(db), "report --db " + q(db) + " --format json",
        "db dump --db " + q(db)}) {
    const std::string files = mapped(args, dir);
    EXPECT_FALSE(hasVideoOrGui(files)) << "replay " << args << " mapped:\n" << files;
  }
  // The commands that need them do load them (and so the check above can fail).
  const std::string html =
      mapped("report --db " + q(db) + " --format html --out " + q(dir / "r.html"), dir);
  EXPECT_NE(html.find("kicklab-media.so"), std::string::npos) << html;
  EXPECT_NE(html.find("libQt5Gui"), std::string::npos) << html;
  const std::string frame =
      mapped("frame " + q(video) + " --frame 3 --out " + q(dir / "f.png"), dir);
  EXPECT_NE(frame.find("libavcodec"), std::string::npos) << frame;
  EXPECT_TRUE(fs::exists(dir / "f.png"));
  std::error_code ec;
  fs::remove_all(dir, ec);
}

// Without its module a command that needs it says so in one line naming the file it looked
// for, writes nothing and stores nothing; every other command works as before.
TEST(Startup, AMissingModuleIsOneLineAndOnlyItsCommandsNeedIt) {
  const ImportedDemo g = importedDemo("no-module", 4);
  ASSERT_FALSE(g.db.empty());
  const fs::path &dir = g.dir, &db = g.db, &log = g.log, &video = g.video;
  const std::string missing = (dir / "nowhere" / "kicklab-media.so").string();
  const std::string env = "KICKLAB_MEDIA_MODULE=" + q(missing);
  const auto frame =
      cli_test::replay("frame " + q(video) + " --frame 0 --out " + q(dir / "f.png"), dir, env);
  expectOneLine(frame, 1, "replay frame: cannot load the video and chart module " + missing);
  EXPECT_FALSE(fs::exists(dir / "f.png"));
  const auto html = cli_test::replay(
      "report --db " + q(db) + " --format html --out " + q(dir / "r.html"), dir, env);
  expectOneLine(html, 1, "cannot load the video and chart module " + missing);
  EXPECT_FALSE(fs::exists(dir / "r.html"));
  const auto demoWithout =
      cli_test::replay("demo --minutes 0.1 --size 160x96 --out " + q(dir / "more"), dir, env);
  expectOneLine(demoWithout, 1, "replay demo: cannot load the video and chart module " + missing);
  EXPECT_FALSE(fs::exists(dir / "more"));
  // Import and sync of games with videos stop before anything is stored, rather than store games
  // that look as if they had no video.
  const auto import = cli_test::replay(
      "import " + q(dir / "games") + " --db " + q(dir / "new.db") + " -q", dir, env);
  expectOneLine(import, 1, "cannot load the video and chart module " + missing);
  EXPECT_NE(import.err.find("(needed for the 2 videos of "), std::string::npos) << import.err;
  EXPECT_FALSE(fs::exists(dir / "new.db"));
  const auto dumped = cli_test::replay("db dump --db " + q(db), dir);
  ASSERT_EQ(dumped.exitCode, 0) << dumped.err;
  const auto sync = cli_test::replay("sync --db " + q(db), dir, env);
  expectOneLine(sync, 1, "cannot load the video and chart module " + missing);
  EXPECT_EQ(cli_test::replay("db dump --db " + q(db), dir).out, dumped.out);
  const auto experiment =
      cli_test::replay("experiment field --quick --out " + q(dir / "figures"), dir, env);
  expectOneLine(experiment, 1, "cannot load the video and chart module " + missing);
  EXPECT_FALSE(fs::exists(dir / "figures"));
  // A file that is not the module is refused as such.
  std::ofstream(dir / "fake.so") << "not a shared object\n";
  expectOneLine(cli_test::replay("frame " + q(video) + " --frame 0 --out " + q(dir / "f.png"), dir,
                                 "KICKLAB_MEDIA_MODULE=" + q(dir / "fake.so")),
                1, "cannot load the video and chart module " + (dir / "fake.so").string());
  // Import finds it out while its first logs are read, and stops before anything is stored or
  // said of a game (without -q too), also when its first game has no video.
  fs::copy(dir / "games", dir / "mixed", fs::copy_options::recursive);
  std::vector<fs::path> games;
  for (const auto& e : fs::directory_iterator(dir / "mixed")) games.push_back(e.path());
  ASSERT_EQ(games.size(), 2u);
  ASSERT_GT(fs::remove_all(std::min(games[0], games[1]) / "videos"), 0u);
  const auto fakeImport =
      cli_test::replay("import " + q(dir / "mixed") + " --db " + q(dir / "fake.db"), dir,
                       "KICKLAB_MEDIA_MODULE=" + q(dir / "fake.so"));
  expectOneLine(
      fakeImport, 1,
      "replay import: cannot load the video and chart module " + (dir / "fake.so").string());
  EXPECT_FALSE(fs::exists(dir / "fake.db"));
  // What needs no video or chart is unaffected.
  EXPECT_EQ(cli_test::replay("inspect " + q(log), dir, env).exitCode, 0);
  const auto md = cli_test::replay("report --db " + q(db), dir, env);
  EXPECT_EQ(md.exitCode, 0) << md.err;
  EXPECT_NE(md.out.find("|"), std::string::npos);
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace
}  // namespace kicklab
