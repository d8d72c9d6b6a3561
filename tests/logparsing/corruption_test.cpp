// Cut a small log at every byte offset and flip bytes at random (fixed seeds); assert what is
// kept and what is reported (in the manner of leveldb's log_test).

#include <gtest/gtest.h>

#include <random>

#include "kicklab/log/behavior_writer.h"
#include "kicklab/log/log_analysis.h"
#include "test_behavior.h"

namespace kicklab::log {
namespace {

std::string smallLog() {
  std::string bytes;
  LogWriter out(bytes);
  auto writer = BehaviorLogWriter::create(out, testing::kickBehavior());
  for (std::uint32_t n = 1; n <= 6; ++n) {
    FrameRecord r;
    r.frameNumber = n;
    r.timeMs = 33 * n;
    r.activeOptions = {
        {"play_soccer", "playing", {{"sidekick", "sidekick_left_foot", {}, 0, 0}}, 0, 0}};
    r.symbols["robot_pose.x"] = 100.0 * n;
    if (n % 2 == 0) r.ball = BallModel{true, true, {10, 20}, {}, {}};
    if (!writer->writeFrame(r).ok()) return {};
  }
  return bytes;
}

// 200 frames numbered 1001..1200, each with its behavior, a pose symbol and a ball.
std::string longLog() {
  return testing::playingLog(1001, 200);
}

TEST(Corruption, CutAtEveryByteOffset) {
  const std::string full = smallLog();
  ASSERT_FALSE(full.empty());
  const auto whole = LogReader::fromBuffer("full.log", full);
  const auto& frames = whole.index().frames();
  ASSERT_EQ(frames.size(), 6u);
  for (std::size_t cut = 0; cut <= full.size(); ++cut) {
    const auto r = LogReader::fromBuffer("cut.log", full.substr(0, cut));
    std::size_t complete = 0;
    while (complete < frames.size() && frames[complete].end <= cut) ++complete;
    const bool atBoundary = cut == 0 || (complete > 0 && frames[complete - 1].end == cut);
    // A cut between entries of the very first frame is undetectable (no earlier frame shows
    // that frames end with FrameInfo): that partial frame is kept, without a problem.
    bool partialFirst = false;
    for (const EntryRef& e : whole.index().entries(frames[0])) {
      partialFirst = partialFirst || (complete == 0 && e.payloadOffset + e.size == cut);
    }
    if (partialFirst) {
      ASSERT_EQ(r.index().frames().size(), 1u) << "cut " << cut;
      EXPECT_TRUE(r.index().problems().empty());
      EXPECT_EQ(r.index().findEntry(r.index().frames()[0], "FrameInfo"), nullptr);
      continue;
    }
    ASSERT_EQ(r.index().frames().size(), complete) << "cut " << cut;
    for (std::size_t i = 0; i < complete; ++i) {
      EXPECT_EQ(r.index().frames()[i].number, frames[i].number);
      EXPECT_EQ(r.index().frames()[i].end, frames[i].end);
    }
    if (atBoundary) {
      EXPECT_TRUE(r.index().problems().empty()) << "cut " << cut;
    } else {
      ASSERT_EQ(r.index().problems().size(), 1u) << "cut " << cut;
      EXPECT_NE(r.index().problems()[0].message.find("truncated at byte"), std::string::npos)
          << r.index().problems()[0].message;
    }
    const auto a = analyzeLog(r, KickRules::naoth2015());
    EXPECT_EQ(a.states.size(), complete);
    EXPECT_EQ(a.events.size(), complete > 0 ? 1u : 0u);
    if (complete > 0) {
      EXPECT_EQ(a.events[0].endFrame, complete);
    }
  }
}

TEST(Corruption, RandomByteFlipsNeverCrashAndKeepWhatCameBefore) {
  const std::string full = smallLog();
  const auto whole = LogReader::fromBuffer("full.log", full);
  const auto& frames = whole.index().frames();
  for (std::uint32_t seed = 1; seed <= 300; ++seed) {
    std::mt19937 rng(seed);
    std::string bytes = full;
    const int flips = 1 + static_cast<int>(rng() % 3);
    std::size_t first = bytes.size();
    for (int i = 0; i < flips; ++i) {
      const std::size_t at = rng() % bytes.size();
      bytes[at] = static_cast<char>(bytes[at] ^ static_cast<char>(1 + rng() % 255));
      first = std::min(first, at);
    }
    std::vector<LogProblem> sunk;
    const auto r =
        LogReader::fromBuffer("flip.log", bytes, [&](const LogProblem& p) { sunk.push_back(p); });
    const auto& got = r.index().frames();
    // Every frame followed by an untouched frame header is read exactly as before.
    for (std::size_t i = 0; i + 1 < frames.size() && frames[i + 1].begin + 4 <= first; ++i) {
      ASSERT_GT(got.size(), i) << "seed " << seed;
      EXPECT_EQ(got[i].number, frames[i].number) << "seed " << seed;
      EXPECT_EQ(got[i].begin, frames[i].begin) << "seed " << seed;
      EXPECT_EQ(got[i].end, frames[i].end) << "seed " << seed;
    }
    EXPECT_LE(r.index().problems().size(), 2u * static_cast<std::size_t>(flips));
    EXPECT_EQ(sunk.size(), r.index().problems().size());
    for (const auto& p : r.index().problems()) {
      EXPECT_EQ(p.message.rfind("flip.log: byte " + std::to_string(p.offset), 0), 0u) << p.message;
      EXPECT_GE(p.offset + 4 + kMaxNameLength + 5, first)
          << p.message;  // found at or after the flip
    }
    for (std::size_t i = 1; i < got.size(); ++i) EXPECT_GT(got[i].number, got[i - 1].number);
    const auto a = analyzeLog(r, KickRules::naoth2015());
    EXPECT_LE(a.states.size(), got.size());
    for (const auto& p : a.problems) EXPECT_EQ(p.message.rfind("flip.log: ", 0), 0u);
  }
}

// Issue 14: one flipped bit in any frame-number field of a long log loses at most two frames
// (it lost the rest of the log: 6 of 6842 frames kept).
TEST(Corruption, FlippedFrameNumberBitLosesAtMostTwoFrames) {
  const std::string bytes = longLog();
  ASSERT_FALSE(bytes.empty());
  const auto whole = LogReader::fromBuffer("full.log", bytes);
  ASSERT_EQ(whole.index().frames().size(), 200u);
  std::vector<std::uint64_t> frameFields;  // offsets of every entry's frame number
  for (const auto& f : whole.index().frames())
    for (const auto& e : whole.index().entries(f))
      frameFields.push_back(e.payloadOffset - e.headerSize);
  std::mt19937 rng(3);
  for (int round = 0; round < 200; ++round) {
    std::string flipped = bytes;
    const std::uint64_t at = frameFields[rng() % frameFields.size()] + rng() % 4;
    flipped[at] = static_cast<char>(flipped[at] ^ (1 << (rng() % 8)));
    const auto r = LogReader::fromBuffer("flip.log", flipped);
    EXPECT_GE(r.index().frames().size(), 198u) << "byte " << at;
    EXPECT_FALSE(r.index().problems().empty()) << "byte " << at;
    for (std::size_t i = 1; i < r.index().frames().size(); ++i)
      EXPECT_GT(r.index().frames()[i].number, r.index().frames()[i - 1].number);
  }
}

// Issue 26: a flipped bit that makes one entry's size reach past the end of a long log loses
// that entry's frame only (it lost the rest of the log, reported as a cut-off file).
TEST(Corruption, SizeFlippedPastTheEndLosesOneFrame) {
  const std::string bytes = longLog();
  ASSERT_FALSE(bytes.empty());
  const auto whole = LogReader::fromBuffer("full.log", bytes);
  ASSERT_EQ(whole.index().frames().size(), 200u);
  std::vector<std::uint64_t> sizeFields;  // offsets of every entry's size, but the last frame's
  for (std::size_t i = 0; i + 1 < whole.index().frames().size(); ++i)
    for (const auto& e : whole.index().entries(whole.index().frames()[i]))
      sizeFields.push_back(e.payloadOffset - 4);
  std::mt19937 rng(5);
  for (int round = 0; round < 200; ++round) {
    std::string flipped = bytes;
    // Bits 20..27: the size grows by 1 to 128 MiB, past this log's end and under the limit.
    const std::uint64_t byte = 2 + rng() % 2;  // the size is little-endian
    const std::uint64_t at = sizeFields[rng() % sizeFields.size()] + byte;
    const int bit = (byte == 2 ? 4 : 0) + static_cast<int>(rng() % 4);
    flipped[at] = static_cast<char>(flipped[at] ^ (1 << bit));
    const auto r = LogReader::fromBuffer("flip.log", flipped);
    EXPECT_GE(r.index().frames().size(), 199u) << "byte " << at;
    ASSERT_EQ(r.index().problems().size(), 1u) << "byte " << at;
    EXPECT_NE(r.index().problems()[0].message.find("damaged size"), std::string::npos)
        << r.index().problems()[0].message;
  }
}

// Issue 26: a flipped bit that makes one entry's size grow but stay inside the log mends that
// size from where the next entry begins, and keeps every frame (it lost every entry up to where
// the grown size landed); a size that shrinks loses that entry's frame only.
TEST(Corruption, SizeFlippedInsideTheLogIsMended) {
  const std::string bytes = longLog();
  ASSERT_FALSE(bytes.empty());
  const auto whole = LogReader::fromBuffer("full.log", bytes);
  ASSERT_EQ(whole.index().frames().size(), 200u);
  std::vector<const EntryRef*> entries;  // every entry but the last frame's
  for (std::size_t i = 0; i + 1 < whole.index().frames().size(); ++i)
    for (const auto& e : whole.index().entries(whole.index().frames()[i])) entries.push_back(&e);
  std::mt19937 rng(11);
  int grown = 0;
  for (int round = 0; round < 300; ++round) {
    std::string flipped = bytes;
    const EntryRef& e = *entries[rng() % entries.size()];
    const int bit = 4 + static_cast<int>(rng() % 12);  // by 16 B to 32 KiB
    const std::uint64_t at = e.payloadOffset - 4 + static_cast<std::uint64_t>(bit / 8);
    flipped[at] = static_cast<char>(flipped[at] ^ (1 << (bit % 8)));
    const std::uint64_t size = e.size ^ (1u << bit);
    if (size < e.size || e.payloadOffset + size > bytes.size()) continue;  // shrunk, past the end
    ++grown;
    const auto r = LogReader::fromBuffer("flip.log", flipped);
    ASSERT_EQ(r.index().problems().size(), 1u) << "bit " << bit << " at byte " << at;
    EXPECT_NE(r.index().problems()[0].message.find("damaged size " + std::to_string(size) +
                                                   " of '" + whole.index().names()[e.name] +
                                                   "' (the next entry begins inside it, at byte " +
                                                   std::to_string(e.payloadOffset + e.size) +
                                                   "); size taken as " + std::to_string(e.size)),
              std::string::npos)
        << r.index().problems()[0].message;
    ASSERT_EQ(r.index().frames().size(), 200u) << "bit " << bit << " at byte " << at;
    for (std::size_t i = 0; i < 200; ++i) {
      const auto a = r.index().entries(r.index().frames()[i]);
      const auto b = whole.index().entries(whole.index().frames()[i]);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].payloadOffset, b[k].payloadOffset);
        EXPECT_EQ(a[k].size, b[k].size);
      }
    }
  }
  EXPECT_GT(grown, 100);
  // Shrunk: the entry's frame is lost, the rest kept.
  for (int round = 0; round < 100; ++round) {
    std::string flipped = bytes;
    const EntryRef& e = *entries[rng() % entries.size()];
    if (e.size < 2) continue;
    int bit = 0;
    while (((e.size >> bit) & 1u) == 0) ++bit;
    const std::uint64_t at = e.payloadOffset - 4 + static_cast<std::uint64_t>(bit / 8);
    flipped[at] = static_cast<char>(flipped[at] ^ (1 << (bit % 8)));
    const auto r = LogReader::fromBuffer("flip.log", flipped);
    EXPECT_GE(r.index().frames().size(), 199u) << "bit " << bit << " at byte " << at;
    EXPECT_FALSE(r.index().problems().empty());
  }
}

TEST(Corruption, GarbageInputsNeverCrash) {
  std::mt19937 rng(7);
  for (int round = 0; round < 200; ++round) {
    std::string bytes(rng() % 300, '\0');
    for (auto& c : bytes) c = static_cast<char>(rng() % 4 == 0 ? 0 : rng());
    const auto r = LogReader::fromBuffer("garbage.log", bytes);
    EXPECT_LE(r.index().validBytes(), bytes.size());
    const auto a = analyzeLog(r, KickRules::naoth2015());
    EXPECT_LE(a.states.size(), r.index().frames().size());
  }
}

}  // namespace
}  // namespace kicklab::log
