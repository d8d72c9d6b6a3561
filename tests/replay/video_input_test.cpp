// Issue 14: bad video input through the real `replay` binary. The frame index cache given to
// `replay frame --index-cache` is a FILE: a directory is a usage error, a device, pipe, foreign,
// damaged or truncated cache is never trusted and never hangs; `replay import` stores only
// usable videos (an unusable one is named, skipped, exit 3; a truncated one that plays in part is
// stored with a problem naming how much); libav's own log never reaches stderr, only KickLab's
// lines naming the file. Clips are made with the ffmpeg CLI.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <sstream>
#include <vector>

#include "naoth_fixtures.h"
#include "run_replay.h"

namespace kicklab {
namespace {
namespace fs = std::filesystem;

bool haveFfmpeg() {
  static const bool have = std::system("ffmpeg -version > /dev/null 2>&1") == 0;
  return have;
}

#define REQUIRE_FFMPEG()                                               \
  do {                                                                 \
    if (!haveFfmpeg()) GTEST_SKIP() << "ffmpeg CLI not found on PATH"; \
  } while (0)

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(KICKLAB_BINARY_DIR) / "cli-tests" / "video" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

using cli_test::q;

// 4 s of 320x240 at 25 fps (100 frames), a keyframe every second. By default the header
// ("moov") comes first, so that a file cut short still opens and plays up to the cut; with
// `headerLast` it comes after the frames, as cameras write it, and a cut loses it.
fs::path makeClip(const fs::path& path, bool headerLast = false) {
  const std::string cmd =
      "ffmpeg -y -loglevel error -f lavfi -i testsrc=size=320x240:rate=25 -t 4 -c:v libx264 "
      "-preset ultrafast -g 25 -pix_fmt yuv420p " +
      std::string(headerLast ? "" : "-movflags +faststart ") + q(path) + " < /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return path;
}

void cutTo(const fs::path& from, const fs::path& to, std::uintmax_t bytes) {
  const std::string all = cli_test::slurp(from);
  std::ofstream(to, std::ios::binary) << all.substr(0, std::min<std::size_t>(bytes, all.size()));
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// Nothing libav printed itself ("[mov,mp4,... @ 0x55...] moov atom not found"): every stderr line
// is KickLab's, and there are at most `maxLines`.
void expectOnlyKickLabLines(const cli_test::Run& r, std::size_t maxLines) {
  const auto ls = lines(r.err);
  EXPECT_LE(ls.size(), maxLines) << r.err;
  for (const auto& l : ls) {
    EXPECT_EQ(l.find(" @ 0x"), std::string::npos) << "libav's own line: " << l;
    EXPECT_NE(l.rfind("[", 0), 0u) << "libav's own line: " << l;
  }
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

std::string frameArgs(const fs::path& video, int n, const fs::path& out) {
  return "frame " + q(video) + " --frame " + std::to_string(n) + " --out " + q(out);
}

TEST(VideoInput, IndexCacheDirectoryIsAUsageErrorNotACrash) {
  REQUIRE_FFMPEG();
  const fs::path dir = scratch("cache-dir");
  const fs::path clip = makeClip(dir / "clip.mp4");
  fs::create_directories(dir / "caches");
  const auto r = cli_test::replay(
      frameArgs(clip, 3, dir / "x.ppm") + " --index-cache " + q(dir / "caches"), dir);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("--index-cache " + (dir / "caches").string() + ": is a directory"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "x.ppm"));
  EXPECT_TRUE(fs::is_empty(dir / "caches"));
}

TEST(VideoInput, IndexCacheThatIsADeviceOrPipeIsNeitherReadNorWritten) {
  REQUIRE_FFMPEG();
  const fs::path dir = scratch("cache-special");
  const fs::path clip = makeClip(dir / "clip.mp4");
  // /dev/zero would be read without end, a pipe without a writer would block the open.
  const fs::path fifo = dir / "cache.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  for (const fs::path& cache : {fs::path("/dev/zero"), fifo}) {
    const auto r =
        cli_test::replay(frameArgs(clip, 3, dir / "x.ppm") + " --index-cache " + q(cache), dir);
    EXPECT_EQ(r.exitCode, 0) << cache << ": " << r.err;
    EXPECT_NE(r.out.find("frame 3 of 100"), std::string::npos) << r.out;
    ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find(cache.string() + ": frame index cache: a "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("not used, not overwritten"), std::string::npos) << r.err;
  }
  EXPECT_TRUE(fs::is_character_file("/dev/zero"));
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_FALSE(fs::exists(dir / "cache.fifo.tmp"));
}

TEST(VideoInput, DamagedTruncatedOrForeignIndexCacheIsNeverTrusted) {
  REQUIRE_FFMPEG();
  const fs::path dir = scratch("cache-damaged");
  const fs::path clip = makeClip(dir / "clip.mp4");
  const fs::path cache = dir / "clip.kvidx";
  const std::string withCache = " --index-cache " + q(cache);
  const auto plain = cli_test::replay(frameArgs(clip, 57, dir / "plain.ppm"), dir);
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  const std::string expected = cli_test::slurp(dir / "plain.ppm");

  const auto first = cli_test::replay(frameArgs(clip, 57, dir / "a.ppm") + withCache, dir);
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_EQ(first.err, "");  // no cache yet: built and written without a word
  const std::string good = cli_test::slurp(cache);
  ASSERT_EQ(good.size(), 44u + 100u * 33u + 8u);  // the documented size for 100 frames

  struct Case {
    std::string name, bytes, said;
  };
  std::string flipped = good;
  flipped[44 + 33 * 57] ^= 0x40;  // frame 57's pts
  std::string hugeCount = good;
  for (int i = 36; i < 44; ++i) hugeCount[static_cast<std::size_t>(i)] = '\x7f';
  const std::vector<Case> damaged = {
      {"flipped", flipped, "damaged (checksum mismatch); ignored and rebuilt"},
      {"cut", good.substr(0, good.size() / 2), "truncated ("},
      {"header only", good.substr(0, 20), "truncated (20 bytes)"},
      {"huge count", hugeCount, "damaged (frame count "},
      {"longer", good + "x", "damaged ("},
  };
  for (const Case& c : damaged) {
    std::ofstream(cache, std::ios::binary | std::ios::trunc) << c.bytes;
    const fs::path out = dir / "out.ppm";
    const auto r = cli_test::replay(frameArgs(clip, 57, out) + withCache, dir);
    EXPECT_EQ(r.exitCode, 0) << c.name << ": " << r.err;
    ASSERT_EQ(lines(r.err).size(), 1u) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(cache.string() + ": frame index cache: " + c.said), std::string::npos)
        << c.name << ": " << r.err;
    EXPECT_EQ(cli_test::slurp(out), expected) << c.name;  // the right frame, not the cache's
    EXPECT_EQ(cli_test::slurp(cache), good) << c.name;    // rewritten as it must be
    const auto again = cli_test::replay(frameArgs(clip, 57, out) + withCache, dir);
    EXPECT_EQ(again.exitCode, 0) << again.err;
    EXPECT_EQ(again.err, "") << c.name;  // the rebuilt cache is used silently
  }

  // Someone else's file under the cache's name is not read as a cache and not overwritten.
  const std::string foreign = "my notes, not a cache\n";
  std::ofstream(cache, std::ios::binary | std::ios::trunc) << foreign;
  const auto r = cli_test::replay(frameArgs(clip, 57, dir / "out.ppm") + withCache, dir);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("not a KickLab frame index cache; not used, not overwritten"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(cli_test::slurp(dir / "out.ppm"), expected);
  EXPECT_EQ(cli_test::slurp(cache), foreign);
}

TEST(VideoInput, UnusableVideoGivesOneKickLabLineNotLibavsLog) {
  REQUIRE_FFMPEG();
  const fs::path dir = scratch("frame-bad");
  const fs::path clip = makeClip(dir / "clip.mp4");
  std::ofstream(dir / "text.mp4") << "this is not a video\n";
  std::ofstream(dir / "empty.mp4").flush();
  cutTo(makeClip(dir / "camera.mp4", true), dir / "nomoov.mp4", 20000);  // header lost
  ASSERT_EQ(::mkfifo((dir / "pipe.mp4").c_str(), 0644), 0);
  struct Case {
    std::string file, said;
  };
  const std::vector<Case> cases = {
      {"text.mp4", "cannot open as video"},   {"empty.mp4", "empty file (0 bytes)"},
      {"nomoov.mp4", "cannot open as video"}, {"pipe.mp4", "not a regular file"},
      {"missing.mp4", "no such file"},
  };
  for (const Case& c : cases) {
    const auto r = cli_test::replay(frameArgs(dir / c.file, 3, dir / "x.ppm"), dir);
    EXPECT_EQ(r.exitCode, 1) << c.file << ": " << r.err;
    expectOnlyKickLabLines(r, 1);
    EXPECT_NE(r.err.find("replay frame: " + (dir / c.file).string() + ": " + c.said),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "x.ppm"));
  }
}

TEST(VideoInput, TruncatedVideoPlaysUpToTheCutWithOneSummarisedWarning) {
  REQUIRE_FFMPEG();
  const fs::path dir = scratch("frame-truncated");
  const fs::path clip = makeClip(dir / "clip.mp4");
  cutTo(clip, dir / "half.mp4", fs::file_size(clip) / 2);
  const auto early = cli_test::replay(frameArgs(dir / "half.mp4", 3, dir / "x.ppm"), dir);
  EXPECT_EQ(early.exitCode, 0) << early.err;
  expectOnlyKickLabLines(early, 1);
  for (const auto& l : lines(early.err)) EXPECT_NE(l.find("half.mp4: "), std::string::npos) << l;
  EXPECT_TRUE(fs::exists(dir / "x.ppm"));
  // After the cut: one line with the libav messages summarised, not one line per message.
  const auto late = cli_test::replay(frameArgs(dir / "half.mp4", 99, dir / "y.ppm"), dir);
  EXPECT_EQ(late.exitCode, 1) << late.err;
  expectOnlyKickLabLines(late, 1);
  EXPECT_NE(late.err.find("replay frame: " + (dir / "half.mp4").string() + ": frame 99"),
            std::string::npos)
      << late.err;
}

// A game folder in the archive layout with one robot log and the given videos.
fs::path gameWithVideos(const fs::path& root) {
  const fs::path game = root / "RC15-videos-half1";
  fs::create_directories(game / "game_logs" / "Emil_5_Nao0225_150720-1400");
  fs::create_directories(game / "videos");
  std::ofstream(game / "game_logs" / "Emil_5_Nao0225_150720-1400" / "game.log", std::ios::binary)
      << log::naothfixture::naothGameLog(log::naothfixture::Naoth2016{});
  return game;
}

TEST(VideoInput, ImportStoresOnlyUsableVideosAndNamesTheRest) {
  REQUIRE_FFMPEG();
  const fs::path dir = scratch("import");
  const fs::path game = gameWithVideos(dir);
  const fs::path videos = game / "videos";
  const fs::path clip = makeClip(videos / "good.mp4");
  std::ofstream(videos / "notes.mp4") << "camera 2 was off\n";
  std::ofstream(videos / "empty.mov").flush();
  cutTo(makeClip(dir / "camera.mp4", true), videos / "nomoov.mp4", 20000);  // header lost
  cutTo(clip, videos / "noframes.mp4", 1500);  // the header only: no frame decodes
  cutTo(clip, videos / "half.mp4", fs::file_size(clip) / 2);
  const fs::path db = dir / "k.db";

  const auto r = cli_test::replay("import " + q(game) + " --db " + q(db), dir);
  EXPECT_EQ(r.exitCode, 3) << r.err;  // input problems reported
  // good.mp4 and half.mp4 are stored; the four others are named and skipped.
  EXPECT_NE(r.out.find("1 robot logs, 2 videos"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("skipped 4 file(s)"), std::string::npos) << r.out;
  // 4 skipped, 1 truncated, the game, the robot log, the progress line at the end of reading
  expectOnlyKickLabLines(r, 8);
  const std::vector<std::pair<std::string, std::string>> said = {
      {"notes.mp4", ": cannot open as video: "},
      {"empty.mov", ": empty file (0 bytes) (skipped)"},
      {"nomoov.mp4",
       ": cannot open as video: Invalid data found when processing input (libav: "
       "'moov atom not found') (skipped)"},
      {"noframes.mp4", ": frame 0 could not be decoded"},
      {"half.mp4", ": truncated video: "},
  };
  for (const auto& [file, text] : said)
    EXPECT_NE(r.err.find((videos / file).string() + text), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" usable of 4.00 s announced"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("good.mp4"), std::string::npos) << r.err;

  // Re-importing gives the same answer and stores nothing more.
  const auto again = cli_test::replay("import " + q(game) + " --db " + q(db) + " -q", dir);
  EXPECT_EQ(again.exitCode, 3) << again.err;
  EXPECT_NE(again.out.find("1 robot logs, 2 videos"), std::string::npos) << again.out;
  EXPECT_EQ(again.err, "");
}

}  // namespace
}  // namespace kicklab
