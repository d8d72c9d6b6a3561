#include "kicklab/log/log_reader.h"

#include <gtest/gtest.h>

#include "wire.h"

namespace kicklab::log {
namespace {

// Three frames written by hand: 10 (FrameInfo), 11 (BallModel, an unknown one, FrameInfo),
// 13 (RobotPose, FrameInfo).
std::string threeFrames() {
  using namespace wire;
  return entry(10, "FrameInfo", frameInfo(10, 1000)) +
         entry(11, "BallModel", vint(1, 1) + vint(2, 1) + len(3, vec2(500, -250))) +
         entry(11, "CameraMatrix", "\x01\x02\x03") + entry(11, "FrameInfo", frameInfo(11, 1033)) +
         entry(13, "RobotPose",
               len(1, len(1, vec2(-1200, 300)) + f64(2, 1.5)) + vint(2, 1) + vint(99, 7)) +
         entry(13, "FrameInfo", frameInfo(13, 1100));
}

std::vector<std::string> messages(const LogIndex& index) {
  std::vector<std::string> out;
  for (const auto& p : index.problems()) out.push_back(p.message);
  return out;
}

TEST(LogReader, EmptyBufferHasNoFramesAndNoProblems) {
  const auto r = LogReader::fromBuffer("empty.log", "");
  EXPECT_TRUE(r.index().frames().empty());
  EXPECT_TRUE(r.index().problems().empty());
}

TEST(LogReader, IndexesHandWrittenFrames) {
  const std::string bytes = threeFrames();
  const auto r = LogReader::fromBuffer("hand.log", bytes);
  const auto& idx = r.index();
  ASSERT_EQ(idx.frames().size(), 3u);
  EXPECT_TRUE(idx.problems().empty());
  EXPECT_EQ(idx.frames()[0].number, 10u);
  EXPECT_EQ(idx.frames()[1].number, 11u);
  EXPECT_EQ(idx.frames()[2].number, 13u);
  EXPECT_EQ(idx.frames()[0].begin, 0u);
  EXPECT_EQ(idx.frames()[2].end, bytes.size());
  EXPECT_EQ(idx.frames()[1].begin, idx.frames()[0].end);
  EXPECT_EQ(idx.entries(idx.frames()[1]).size(), 3u);
  EXPECT_EQ(idx.names().size(), 4u);
  EXPECT_NE(idx.findEntry(idx.frames()[1], "CameraMatrix"), nullptr);
  EXPECT_EQ(idx.findEntry(idx.frames()[0], "CameraMatrix"), nullptr);
  EXPECT_EQ(idx.findFrame(12), nullptr);
  ASSERT_NE(idx.findFrame(13), nullptr);
  EXPECT_EQ(r.payload(*idx.findEntry(idx.frames()[1], "CameraMatrix")), "\x01\x02\x03");
}

TEST(LogReader, DecodesRepresentationsOnDemand) {
  const auto r = LogReader::fromBuffer("hand.log", threeFrames());
  const auto& frames = r.index().frames();
  const auto info = r.decode<FrameInfo>(frames[1]);
  ASSERT_TRUE(info.ok()) << info.error();
  EXPECT_EQ(info->frameNumber, 11u);
  EXPECT_EQ(info->timeMs, 1033u);
  const auto ball = r.decode<BallModel>(frames[1]);
  ASSERT_TRUE(ball.ok()) << ball.error();
  EXPECT_TRUE(ball->valid);
  EXPECT_TRUE(ball->knows);
  EXPECT_DOUBLE_EQ(ball->position.x, 500);
  EXPECT_DOUBLE_EQ(ball->position.y, -250);
  const auto pose = r.decode<RobotPose>(frames[2]);  // carries an unknown field 99
  ASSERT_TRUE(pose.ok()) << pose.error();
  EXPECT_DOUBLE_EQ(pose->translation.x, -1200);
  EXPECT_DOUBLE_EQ(pose->translation.y, 300);
  EXPECT_DOUBLE_EQ(pose->rotation, 1.5);
  EXPECT_TRUE(pose->valid);
  const auto missing = r.decode<BallModel>(frames[0]);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error(), "hand.log: byte 0, frame 10: no BallModel in this frame");
}

TEST(LogReader, UndecodablePayloadNamesFileOffsetAndFrame) {
  using namespace wire;
  const std::string first = entry(5, "FrameInfo", frameInfo(5, 50));
  // A length-delimited field claiming 100 bytes in a 3-byte payload.
  const std::string bad = entry(6, "BallModel", key(3, 2) + varint(100) + "x");
  const auto r =
      LogReader::fromBuffer("bad.log", first + bad + entry(6, "FrameInfo", frameInfo(6, 83)));
  ASSERT_EQ(r.index().frames().size(), 2u);
  const auto ball = r.decode<BallModel>(r.index().frames()[1]);
  ASSERT_FALSE(ball.ok());
  EXPECT_EQ(ball.error(), "bad.log: byte " + std::to_string(first.size()) +
                              ", frame 6: cannot decode BallModel payload (3 bytes)");
  EXPECT_TRUE(r.decode<FrameInfo>(r.index().frames()[1]).ok());
}

TEST(LogReader, TruncatedLastEntryKeepsCompleteFramesAndReportsOnce) {
  const std::string bytes = threeFrames();
  const auto r = LogReader::fromBuffer("cut.log", bytes.substr(0, bytes.size() - 3));
  ASSERT_EQ(r.index().frames().size(), 2u);
  const auto& last = r.index().frames().back();
  const std::uint64_t cutEntry = r.index().frames()[1].end +
                                 wire::entry(13, "RobotPose", "").size() +
                                 (wire::len(1, wire::len(1, wire::vec2(0, 0)) + wire::f64(2, 0)) +
                                  wire::vint(2, 1) + wire::vint(99, 7))
                                     .size();
  EXPECT_EQ(last.number, 11u);
  ASSERT_EQ(messages(r.index()).size(), 1u);
  EXPECT_EQ(messages(r.index())[0],
            "cut.log: byte " + std::to_string(cutEntry) + ", frame 13: truncated at byte " +
                std::to_string(cutEntry) + ": cut-off entry (file ends at byte " +
                std::to_string(bytes.size() - 3) + "); frame 13 dropped");
}

// Issue 14: a damaged entry no longer ends the reading; the next good entry of a later frame
// is found and reading goes on from there.
TEST(LogReader, ReportsStructuralProblemsAndResynchronises) {
  using namespace wire;
  const std::string good =
      entry(1, "FrameInfo", frameInfo(1, 10)) + entry(2, "FrameInfo", frameInfo(2, 20));
  const std::string off = std::to_string(good.size());
  struct Case {
    std::string tail;
    std::string cause;
  };
  const std::vector<Case> cases = {
      {entry(1, "FrameInfo", frameInfo(1, 30)),
       "frame 1: frame number 1 is smaller than the previous 2"},
      {u32(3) + "Frame\x01Info" + '\0' + u32(0),
       "frame 3: representation name is not printable (byte 1)"},
      {u32(3) + std::string(300, 'A') + '\0' + u32(0),
       "frame 3: representation name has no '\\0' within 255 bytes"},
      {u32(3) + '\0' + u32(0), "frame 3: empty representation name"},
      {u32(3) + "FrameInfo" + '\0' + u32(0xfffffff0u) + "abcd",
       "frame 3: corrupt size 4294967280 of 'FrameInfo' (limit 268435456)"},
  };
  const std::string after = entry(9, "FrameInfo", frameInfo(9, 90));
  for (const auto& c : cases) {
    const auto r = LogReader::fromBuffer("x.log", good + c.tail + after);
    ASSERT_EQ(r.index().frames().size(), 3u) << c.cause;
    EXPECT_EQ(r.index().frames()[1].number, 2u);
    EXPECT_EQ(r.index().frames()[2].number, 9u);
    ASSERT_EQ(messages(r.index()).size(), 1u);
    EXPECT_EQ(messages(r.index())[0], "x.log: byte " + off + ", " + c.cause + "; skipped " +
                                          std::to_string(c.tail.size()) +
                                          " bytes to the next good entry at byte " +
                                          std::to_string(good.size() + c.tail.size()))
        << c.cause;
  }
}

// Issue 26: a size damaged so that it reaches past the end of the file no longer reads as a
// cut-off file when good entries follow: reading goes on at the next good entry.
TEST(LogReader, SizePastTheEndWithGoodEntriesAfterItIsADamagedSize) {
  using namespace wire;
  const std::string good =
      entry(1, "FrameInfo", frameInfo(1, 10)) + entry(2, "FrameInfo", frameInfo(2, 20));
  const std::string damaged = u32(3) + "FrameInfo" + '\0' + u32(1u << 20) + "abcd";
  const std::string after = entry(4, "BallModel", "") + entry(4, "FrameInfo", frameInfo(4, 40));
  const std::string bytes = good + damaged + after;
  const auto r = LogReader::fromBuffer("d.log", bytes);
  ASSERT_EQ(r.index().frames().size(), 3u);
  EXPECT_EQ(r.index().frames()[2].number, 4u);
  EXPECT_EQ(r.index().frames()[2].entryCount, 2u);
  ASSERT_EQ(messages(r.index()).size(), 1u);
  EXPECT_EQ(messages(r.index())[0],
            "d.log: byte " + std::to_string(good.size()) +
                ", frame 3: damaged size 1048576 of 'FrameInfo' (it reaches past the end of the "
                "file at byte " +
                std::to_string(bytes.size()) + ", but good entries follow); skipped " +
                std::to_string(damaged.size()) + " bytes to the next good entry at byte " +
                std::to_string(good.size() + damaged.size()));
  // The same entry at the end, with nothing good after it, is a cut-off file.
  const auto cut = LogReader::fromBuffer("d.log", good + damaged);
  ASSERT_EQ(cut.index().frames().size(), 2u);
  ASSERT_EQ(messages(cut.index()).size(), 1u);
  EXPECT_NE(messages(cut.index())[0].find("truncated at byte " + std::to_string(good.size()) +
                                          ": cut-off entry"),
            std::string::npos)
      << messages(cut.index())[0];
}

// A size grown by a flipped bit that lands on an entry boundary further on (no bad header at
// all) is mended from where the next entry begins: every frame is kept.
TEST(LogReader, GrownSizeInsideTheFileIsMended) {
  using namespace wire;
  const std::string first = entry(1, "FrameInfo", frameInfo(1, 10));
  const std::string ball = u32(2) + "BallModel" + '\0';
  const std::string rest = entry(2, "FrameInfo", frameInfo(2, 20)) + entry(3, "BallModel", "") +
                           entry(3, "FrameInfo", frameInfo(3, 30));
  // BallModel's 4 payload bytes "abcd" claim FrameInfo 2 and BallModel 3 as well.
  const std::uint32_t grown = static_cast<std::uint32_t>(
      4 + entry(2, "FrameInfo", frameInfo(2, 20)).size() + entry(3, "BallModel", "").size());
  const std::string bytes = first + ball + u32(grown) + "abcd" + rest;
  const auto r = LogReader::fromBuffer("g.log", bytes);
  ASSERT_EQ(r.index().frames().size(), 3u);
  EXPECT_EQ(r.index().frames()[1].entryCount, 2u);
  EXPECT_EQ(r.index().frames()[2].entryCount, 2u);
  EXPECT_EQ(r.index().entries(r.index().frames()[1])[0].size, 4u);
  ASSERT_EQ(messages(r.index()).size(), 1u);
  EXPECT_EQ(messages(r.index())[0],
            "g.log: byte " + std::to_string(first.size()) + ", frame 2: damaged size " +
                std::to_string(grown) + " of 'BallModel' (the next entry begins inside it, at " +
                "byte " + std::to_string(first.size() + ball.size() + 8) + "); size taken as 4");
}

// A flipped bit that raises one frame's number drops that frame only.
TEST(LogReader, OutOfSequenceFrameIsDroppedAlone) {
  using namespace wire;
  const std::string bytes = entry(1, "FrameInfo", frameInfo(1, 10)) + entry(2, "BallModel", "") +
                            entry(2 | (1u << 20), "FrameInfo", "") +
                            entry(2, "FrameInfo", frameInfo(2, 20)) +
                            entry(3, "FrameInfo", frameInfo(3, 30));
  const auto r = LogReader::fromBuffer("o.log", bytes);
  ASSERT_EQ(r.index().frames().size(), 3u);
  EXPECT_EQ(r.index().frames()[1].number, 2u);
  EXPECT_EQ(r.index().frames()[1].entryCount, 2u);  // BallModel and the real FrameInfo
  EXPECT_EQ(r.index().frames()[2].number, 3u);
  ASSERT_EQ(messages(r.index()).size(), 1u);
  EXPECT_NE(
      messages(r.index())[0].find("frame number 1048578 is out of sequence (between 2 and 2)"),
      std::string::npos)
      << messages(r.index())[0];
}

TEST(LogReader, ProblemInsideAFrameDropsThatFrame) {
  using namespace wire;
  const std::string bytes = entry(1, "FrameInfo", frameInfo(1, 10)) + entry(2, "BallModel", "") +
                            u32(2) + "Bad\x7f" + '\0' + u32(0);
  std::vector<LogProblem> seen;
  const auto r =
      LogReader::fromBuffer("y.log", bytes, [&](const LogProblem& p) { seen.push_back(p); });
  ASSERT_EQ(r.index().frames().size(), 1u);
  EXPECT_EQ(r.index().entryCount(), 1u);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].frame, 2u);
  EXPECT_EQ(seen[0].message, "y.log: byte " +
                                 std::to_string(entry(1, "FrameInfo", frameInfo(1, 10)).size() +
                                                entry(2, "BallModel", "").size()) +
                                 ", frame 2: representation name is not printable (byte 127); "
                                 "reading stopped (no good entry after it), frame 2 dropped");
}

TEST(LogReader, LastFrameWithoutFrameInfoCountsAsCutOff) {
  using namespace wire;
  const std::string bytes = entry(1, "BallModel", "") + entry(1, "FrameInfo", frameInfo(1, 10)) +
                            entry(2, "BallModel", "");
  const auto r = LogReader::fromBuffer("z.log", bytes);
  ASSERT_EQ(r.index().frames().size(), 1u);
  ASSERT_EQ(messages(r.index()).size(), 1u);
  EXPECT_EQ(messages(r.index())[0],
            "z.log: byte " + std::to_string(bytes.size()) + ", frame 2: truncated at byte " +
                std::to_string(bytes.size()) + ": last frame 2 has no FrameInfo; frame dropped");
}

TEST(LogReader, OpenReportsMissingFile) {
  const auto r = LogReader::open("/nonexistent/game.log");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "/nonexistent/game.log: cannot open: No such file or directory");
}

}  // namespace
}  // namespace kicklab::log
