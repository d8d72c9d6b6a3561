// checkVideo(): frames counted from an MP4's sample table agree with reading every packet
// (buildFrameIndex), and whatever the table cannot vouch for is read packet by packet.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "clips.h"
#include "kicklab/video/frame_index.h"
#include "kicklab/video/video_check.h"

namespace kicklab::video {
namespace {

using testing::makeClip;

struct Clip {
  const char* name;
  const char* args;
  bool fromTable;  ///< whether the sample table may stand for the packets
};

const Clip kClips[] = {
    {"check_bframes.mp4",
     "-f lavfi -i testsrc2=s=320x180:r=25:d=6 -c:v libx264 -preset veryfast -g 50 -bf 3 "
     "-pix_fmt yuv420p",
     true},
    {"check_intra_audio.mp4",
     "-f lavfi -i testsrc2=s=320x180:r=30:d=5 -f lavfi -i sine=f=440:d=5 -c:v libx264 "
     "-preset veryfast -bf 0 -pix_fmt yuv420p -c:a aac -shortest",
     true},
    {"check_ntsc_faststart.mp4",
     "-f lavfi -i testsrc2=s=320x180:r=30000/1001:d=5 -c:v libx264 -preset veryfast -g 60 "
     "-bf 2 -pix_fmt yuv420p -movflags +faststart",
     true},
    // Fragmented: libav reads every fragment's table on opening a seekable file.
    {"check_fragmented.mp4",
     "-f lavfi -i testsrc2=s=320x180:r=25:d=6 -c:v libx264 -preset veryfast -g 25 -bf 2 "
     "-pix_fmt yuv420p -movflags frag_keyframe+empty_moov",
     true},
    // A variable frame rate (as phones record): decode times that do not step evenly.
    {"check_vfr.mp4",
     "-f lavfi -i testsrc2=s=320x180:r=50:d=6 -vf select='not(mod(n\\,3))+not(mod(n\\,5))' "
     "-fps_mode vfr -c:v libx264 -preset veryfast -g 50 -bf 3 -pix_fmt yuv420p",
     false},
    // Another codec: only H.264 and HEVC packets are known to be the table's samples.
    {"check_mpeg4.mp4", "-f lavfi -i testsrc2=s=320x180:r=25:d=4 -c:v mpeg4 -bf 2 -pix_fmt yuv420p",
     false},
    // MPEG-TS has no sample table.
    {"check_avchd.ts",
     "-f lavfi -i testsrc2=s=320x180:r=25:d=6 -c:v libx264 -preset veryfast -g 50 -bf 3 "
     "-pix_fmt yuv420p",
     false},
};

void expectAsEveryPacketTells(const std::string& path, const VideoCheck& check) {
  auto index = buildFrameIndex(path);
  ASSERT_TRUE(index) << index.error();
  EXPECT_EQ(check.frameCount, index->frameCount()) << path;
  EXPECT_NEAR(check.durationSeconds, index->durationSeconds(), 1e-6) << path;
}

TEST(VideoCheck, TheSampleTableTellsWhatReadingEveryPacketTells) {
  KICKLAB_REQUIRE_FFMPEG();
  for (const Clip& c : kClips) {
    const auto path = makeClip(c.name, c.args);
    ASSERT_FALSE(path.empty()) << c.name;
    const auto check = checkVideo(path);
    ASSERT_TRUE(check) << check.error();
    EXPECT_EQ(check->fromSampleTable, c.fromTable) << c.name;
    EXPECT_EQ(check->warning, "") << c.name;
    expectAsEveryPacketTells(path, *check);
  }
}

TEST(VideoCheck, ACutFileIsReadPacketByPacketAndWarned) {
  KICKLAB_REQUIRE_FFMPEG();
  // The header comes first: the cut loses frames, not the table, whose last entries now point
  // past the end of the file.
  const auto whole = makeClip("check_cut_source.mp4",
                              "-f lavfi -i testsrc2=s=320x180:r=25:d=8 -c:v libx264 -preset "
                              "veryfast -g 25 -bf 2 -pix_fmt yuv420p -movflags +faststart");
  ASSERT_FALSE(whole.empty());
  std::ifstream in(whole, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto cut = std::filesystem::path(testing::scratchDir()) / "check_cut.mp4";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() * 6 / 10);
  const auto check = checkVideo(cut.string());
  ASSERT_TRUE(check) << check.error();
  EXPECT_FALSE(check->fromSampleTable);
  EXPECT_NE(check->warning.find(": truncated video: "), std::string::npos) << check->warning;
  EXPECT_LT(check->frameCount, 200);
  expectAsEveryPacketTells(cut.string(), *check);
}

}  // namespace
}  // namespace kicklab::video
