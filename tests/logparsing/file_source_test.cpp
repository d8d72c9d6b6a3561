// The index of a log read through pread (buildIndexFromFile: logs over LogReader::kInMemoryLimit)
// is the index of the same bytes in memory (buildIndex), entry for entry and problem for problem,
// for a log of several of the file reader's 1 MiB windows, whole and damaged near the window
// ends, where looking ahead moves the window.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "kicklab/log/log_index.h"
#include "test_behavior.h"

namespace kicklab::log {
namespace {

namespace fs = std::filesystem;

// About 4 MB: 24000 frames, each with its behavior, symbols and a ball.
std::string severalWindows() {
  return testing::playingLog(1, 24000);
}

void expectSameIndex(const LogIndex& a, const LogIndex& b, const std::string& what) {
  ASSERT_EQ(a.frames().size(), b.frames().size()) << what;
  ASSERT_EQ(a.entryCount(), b.entryCount()) << what;
  EXPECT_EQ(a.names(), b.names()) << what;
  for (std::size_t f = 0; f < a.frames().size(); ++f) {
    const FrameRef& x = a.frames()[f];
    const FrameRef& y = b.frames()[f];
    ASSERT_EQ(x.number, y.number) << what << ", frame " << f;
    ASSERT_EQ(x.begin, y.begin) << what << ", frame " << x.number;
    ASSERT_EQ(x.end, y.end) << what << ", frame " << x.number;
    const auto ex = a.entries(x), ey = b.entries(y);
    ASSERT_EQ(ex.size(), ey.size()) << what << ", frame " << x.number;
    for (std::size_t e = 0; e < ex.size(); ++e) {
      ASSERT_EQ(ex[e].payloadOffset, ey[e].payloadOffset) << what << ", frame " << x.number;
      ASSERT_EQ(ex[e].size, ey[e].size) << what << ", frame " << x.number;
      ASSERT_EQ(a.name(ex[e]), b.name(ey[e])) << what << ", frame " << x.number;
    }
  }
  ASSERT_EQ(a.problems().size(), b.problems().size()) << what;
  for (std::size_t p = 0; p < a.problems().size(); ++p)
    EXPECT_EQ(a.problems()[p].message, b.problems()[p].message) << what;
}

LogIndex throughFile(const std::string& bytes, const fs::path& file) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  EXPECT_GE(fd, 0);
  LogIndex index = buildIndexFromFile(fd, bytes.size(), "x.log", {});
  ::close(fd);
  return index;
}

TEST(FileSource, IndexesAsInMemoryAcrossItsWindows) {
  const std::string full = severalWindows();
  ASSERT_GT(full.size(), std::size_t{3} << 20);
  const fs::path file = fs::temp_directory_path() / ("windows-" + std::to_string(::getpid()));
  const LogIndex memory = buildIndex(full, "x.log", {});
  ASSERT_EQ(memory.frames().size(), 24000u);
  EXPECT_TRUE(memory.problems().empty());
  expectSameIndex(throughFile(full, file), memory, "whole log");

  // Damage near each window end (1 MiB and its multiples): a byte of a frame number, a size or
  // a name within 64 bytes of the boundary, where the reader looks ahead into the next window.
  std::mt19937 rng(2812);
  for (int k = 0; k < 40; ++k) {
    std::string damaged = full;
    const std::size_t boundary = (std::size_t{1} + static_cast<std::size_t>(k % 3)) << 20;
    const std::size_t at = boundary - 64 + rng() % 128;
    damaged[at] = static_cast<char>(damaged[at] ^ (1 << (rng() % 8)));
    const std::string what = "flip at byte " + std::to_string(at);
    expectSameIndex(throughFile(damaged, file), buildIndex(damaged, "x.log", {}), what);
  }
  fs::remove(file);
}

}  // namespace
}  // namespace kicklab::log
