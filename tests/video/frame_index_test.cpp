// Frame index from packets, its cache file, and its invalidation.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "clips.h"
#include "kicklab/video/frame_index.h"
#include "kicklab/video/video_info.h"

namespace kicklab::video {
namespace {

using testing::makeClip;
using testing::scratchDir;

std::string bframeClip() {
  return makeClip("index_gop.mp4",
                  "-f lavfi -i testsrc2=s=320x180:r=25:d=4 -c:v libx264 -preset veryfast "
                  "-g 40 -bf 3 -pix_fmt yuv420p");
}

TEST(FrameIndex, MatchesFfmpegFrameCountAndKeyframes) {
  KICKLAB_REQUIRE_FFMPEG();
  const auto path = bframeClip();
  ASSERT_FALSE(path.empty());
  auto index = buildFrameIndex(path);
  ASSERT_TRUE(index) << index.error();
  EXPECT_EQ(index->frameCount(), 100);
  EXPECT_EQ(static_cast<size_t>(index->frameCount()), testing::ffmpegFrameHashes(path).size());
  for (std::int64_t n = 1; n < index->frameCount(); ++n) {
    EXPECT_LT(index->entry(n - 1).pts, index->entry(n).pts);
    EXPECT_EQ(index->entry(n).keyframe, n % 40 == 0) << n;
    EXPECT_GT(index->entry(n).pos, 0);
  }
  EXPECT_TRUE(index->entry(0).keyframe);
  EXPECT_EQ(index->keyframeAtOrBefore(79), 40);
  EXPECT_EQ(index->frameAt(0.0), 0);
  EXPECT_EQ(index->frameAt(index->timeOf(57)), 57);
  EXPECT_EQ(index->frameAt(index->timeOf(57) + 0.039), 57);
  EXPECT_EQ(index->frameAt(-0.01), -1);
  EXPECT_EQ(index->frameAt(4.0), -1);
  EXPECT_NEAR(index->durationSeconds(), 4.0, 1e-9);
}

TEST(FrameIndex, CacheIsReusedAndInvalidatedWhenTheVideoChanges) {
  KICKLAB_REQUIRE_FFMPEG();
  const auto src = bframeClip();
  ASSERT_FALSE(src.empty());
  const std::string video = scratchDir() + "/cached.mp4";
  const std::string cache = scratchDir() + "/cached.kvidx";
  std::filesystem::copy_file(src, video, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(cache);

  bool fromCache = true;
  auto first = loadOrBuildFrameIndex(video, cache, &fromCache);
  ASSERT_TRUE(first) << first.error();
  EXPECT_FALSE(fromCache);
  ASSERT_TRUE(std::filesystem::exists(cache));

  auto second = loadOrBuildFrameIndex(video, cache, &fromCache);
  ASSERT_TRUE(second) << second.error();
  EXPECT_TRUE(fromCache);
  ASSERT_EQ(second->frameCount(), first->frameCount());
  for (std::int64_t n = 0; n < first->frameCount(); ++n) {
    EXPECT_EQ(second->entry(n).pts, first->entry(n).pts);
    EXPECT_EQ(second->entry(n).pos, first->entry(n).pos);
    EXPECT_EQ(second->entry(n).keyframe, first->entry(n).keyframe);
  }

  // A different video under the same name (other size and mtime) must not use the old cache.
  const auto other = makeClip("index_other.mp4",
                              "-f lavfi -i testsrc2=s=320x180:r=30:d=2 -c:v libx264 -preset "
                              "ultrafast -g 10 -pix_fmt yuv420p");
  ASSERT_FALSE(other.empty());
  std::filesystem::copy_file(other, video, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::last_write_time(
      video, std::filesystem::last_write_time(cache) + std::chrono::seconds(5));
  auto third = loadOrBuildFrameIndex(video, cache, &fromCache);
  ASSERT_TRUE(third) << third.error();
  EXPECT_FALSE(fromCache);
  EXPECT_EQ(third->frameCount(), 60);

  // Only the mtime changes: rebuilt as well.
  std::filesystem::last_write_time(
      video, std::filesystem::last_write_time(video) + std::chrono::seconds(7));
  ASSERT_TRUE(loadOrBuildFrameIndex(video, cache, &fromCache));
  EXPECT_FALSE(fromCache);
  ASSERT_TRUE(loadOrBuildFrameIndex(video, cache, &fromCache));
  EXPECT_TRUE(fromCache);

  // A damaged cache is rebuilt, not trusted and not an error.
  {
    std::fstream f(cache, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(40);
    f.put('\x7f');
  }
  auto fourth = loadOrBuildFrameIndex(video, cache, &fromCache);
  ASSERT_TRUE(fourth) << fourth.error();
  EXPECT_FALSE(fromCache);
  EXPECT_EQ(fourth->frameCount(), 60);
}

TEST(FrameIndex, BadFilesGiveClearErrors) {
  auto missing = buildFrameIndex(scratchDir() + "/missing.mp4");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("missing.mp4: no such file"), std::string::npos);
  auto missingCached =
      loadOrBuildFrameIndex(scratchDir() + "/missing.mp4", scratchDir() + "/m.idx");
  ASSERT_FALSE(missingCached);

  const std::string garbage = scratchDir() + "/garbage.mp4";
  {
    std::ofstream f(garbage, std::ios::binary);
    for (int i = 0; i < 5000; ++i) f.put(static_cast<char>((i * 7919) & 0xff));
  }
  auto g = buildFrameIndex(garbage);
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().find("garbage.mp4"), std::string::npos) << g.error();
  auto gi = probeVideo(garbage);
  ASSERT_FALSE(gi);

  const std::string empty = scratchDir() + "/empty.mp4";
  { std::ofstream f(empty); }
  EXPECT_FALSE(buildFrameIndex(empty));
  EXPECT_FALSE(probeVideo(scratchDir()));  // a directory
}

TEST(FrameIndex, AudioOnlyFileHasNoVideoStream) {
  KICKLAB_REQUIRE_FFMPEG();
  const auto wav = makeClip("tone.wav", "-f lavfi -i sine=f=440:d=1");
  ASSERT_FALSE(wav.empty());
  auto index = buildFrameIndex(wav);
  ASSERT_FALSE(index);
  EXPECT_NE(index.error().find("no video stream"), std::string::npos) << index.error();
}

}  // namespace
}  // namespace kicklab::video
