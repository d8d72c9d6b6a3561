// Frame accuracy against `ffmpeg -f framehash`: random frames, steps both ways, seeks, times,
// on long-GOP B-frame, 29.97 fps and variable-frame-rate clips; damaged and bad files.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "clips.h"
#include "kicklab/video/frame_reader.h"

namespace kicklab::video {
namespace {

using testing::crc32Hex;
using testing::ffmpegFrameHashes;
using testing::makeClip;
using testing::scratchDir;

std::string hashOf(const VideoFrame& f) {
  return crc32Hex(f.data(), static_cast<size_t>(f.stride()) * static_cast<size_t>(f.height));
}

struct ClipSpec {
  const char* name;
  const char* args;
  std::int64_t frames;
  bool vfr;
};

const ClipSpec kClips[] = {
    {"gop_bframes.mp4",
     "-f lavfi -i testsrc2=s=320x180:r=25:d=8 -c:v libx264 -preset veryfast -g 100 "
     "-keyint_min 100 -sc_threshold 0 -bf 3 -pix_fmt yuv420p",
     200, false},
    {"ntsc_2997.mp4",
     "-f lavfi -i testsrc2=s=320x180:r=30000/1001:d=5 -c:v libx264 -preset veryfast -g 60 -bf 2 "
     "-pix_fmt yuv420p",
     150, false},
    {"vfr.mp4",
     "-f lavfi -i testsrc2=s=320x180:r=50:d=6 -vf select='not(mod(n\\,3))+not(mod(n\\,5))' "
     "-fps_mode vfr -c:v libx264 -preset veryfast -g 50 -bf 3 -pix_fmt yuv420p",
     -1, true},
    // AVCHD camcorders write MPEG-TS (.mts): no index, the demuxer seeks by searching timestamps.
    {"avchd.ts",
     "-f lavfi -i testsrc2=s=320x180:r=25:d=8 -c:v libx264 -preset veryfast -g 50 "
     "-keyint_min 50 -sc_threshold 0 -bf 3 -pix_fmt yuv420p",
     200, false},
};

class FrameAccuracy : public ::testing::TestWithParam<ClipSpec> {
 protected:
  void SetUp() override {
    KICKLAB_REQUIRE_FFMPEG();
    path_ = makeClip(GetParam().name, GetParam().args);
    ASSERT_FALSE(path_.empty()) << "ffmpeg could not make " << GetParam().name;
    hashes_ = ffmpegFrameHashes(path_);
    ASSERT_FALSE(hashes_.empty());
    auto reader = FrameReader::open(path_);
    ASSERT_TRUE(reader) << reader.error();
    reader_ = std::make_unique<FrameReader>(std::move(*reader));
    ASSERT_EQ(reader_->frameCount(), static_cast<std::int64_t>(hashes_.size()));
    if (GetParam().frames > 0) {
      ASSERT_EQ(reader_->frameCount(), GetParam().frames);
    }
  }

  void expectFrame(const Result<VideoFrame>& f, std::int64_t n) {
    ASSERT_TRUE(f) << f.error();
    EXPECT_EQ(f->number, n);
    EXPECT_EQ(f->width, 320);
    EXPECT_EQ(f->height, 180);
    EXPECT_EQ(hashOf(*f), hashes_[static_cast<size_t>(n)]) << GetParam().name << " frame " << n;
    EXPECT_EQ(reader_->cursor(), n);
  }

  std::string path_;
  std::vector<std::string> hashes_;
  std::unique_ptr<FrameReader> reader_;
};

TEST_P(FrameAccuracy, RandomFramesMatchFfmpeg) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::int64_t> pick(0, reader_->frameCount() - 1);
  for (int i = 0; i < 30; ++i) {
    const auto n = pick(rng);
    expectFrame(reader_->frame(n), n);
  }
  const auto last = reader_->frameCount() - 1;
  expectFrame(reader_->frame(last), last);
  expectFrame(reader_->frame(0), 0);
}

TEST_P(FrameAccuracy, ForwardAndBackwardStepsMatchFfmpeg) {
  const auto count = reader_->frameCount();
  const std::int64_t start = count / 3;
  expectFrame(reader_->frame(start), start);
  for (std::int64_t n = start + 1; n < std::min(count, start + 45); ++n) {
    expectFrame(reader_->next(), n);
  }
  const auto forward = reader_->stats();
  EXPECT_EQ(forward.seeks, 1);  // forward steps continue the running decoder
  const std::int64_t from = reader_->cursor();
  for (std::int64_t n = from - 1; n >= std::max<std::int64_t>(0, from - 70); --n) {
    expectFrame(reader_->previous(), n);
  }
  // 70 backward steps must not decode the GOP each time: one decode per batch of 12 frames.
  const auto backward = reader_->stats();
  EXPECT_LE(backward.decodes - forward.decodes, 7) << backward.decodes - forward.decodes;
  EXPECT_LE(backward.seeks - forward.seeks, 7);
  EXPECT_GE(backward.cacheHits - forward.cacheHits, 60);
}

// A seek lands on the keyframe before the target, not a GOP earlier: it reads no more packets
// than lie between that keyframe and the target, plus the decoder's reordering delay.
TEST_P(FrameAccuracy, SeeksReadFromTheKeyframeBeforeTheTarget) {
  const auto& index = reader_->index();
  int checked = 0;
  // Backwards, so that every request needs a seek rather than continuing the decoder.
  for (std::int64_t n = reader_->frameCount() - 2; n > 0; n -= 37) {
    const std::int64_t key = index.keyframeAtOrBefore(n);
    if (key == 0) continue;
    const auto before = reader_->stats();
    expectFrame(reader_->frame(n), n);
    const auto after = reader_->stats();
    EXPECT_EQ(after.seeks - before.seeks, 1) << "frame " << n;
    EXPECT_LE(after.packetsSent - before.packetsSent, n - key + 1 + 8)
        << "frame " << n << " after keyframe " << key;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST_P(FrameAccuracy, StepsAfterSeeksMatchFfmpeg) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::int64_t> pick(1, reader_->frameCount() - 2);
  for (int i = 0; i < 8; ++i) {
    const auto n = pick(rng);
    expectFrame(reader_->frame(n), n);
    expectFrame(reader_->next(), n + 1);
    expectFrame(reader_->previous(), n);
    expectFrame(reader_->previous(), n - 1);
  }
}

TEST_P(FrameAccuracy, FramesByTimeMatchFfmpeg) {
  const auto& index = reader_->index();
  EXPECT_EQ(reader_->info().variableFrameRate, GetParam().vfr);
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::int64_t> pick(0, reader_->frameCount() - 1);
  for (int i = 0; i < 12; ++i) {
    const auto n = pick(rng);
    expectFrame(reader_->frameAtTime(index.timeOf(n)), n);
    if (n + 1 < reader_->frameCount()) {
      // Just before the next frame's time, frame n is still shown.
      const double t = index.timeOf(n + 1) - 1e-4;
      expectFrame(reader_->frameAtTime(t), n);
    }
  }
  EXPECT_FALSE(reader_->frameAtTime(-0.5));
  EXPECT_FALSE(reader_->frameAtTime(index.durationSeconds() + 1.0));
}

TEST_P(FrameAccuracy, PrefetchedFramesAreExactAndServedFromCache) {
  const auto& index = reader_->index();
  const std::vector<std::int64_t> events = {reader_->frameCount() / 2, 7,
                                            reader_->frameCount() - 3};
  std::vector<double> times;
  for (auto n : events) times.push_back(index.timeOf(n));
  reader_->prefetch(times);
  reader_->waitForPrefetch();
  for (auto n : events) expectFrame(reader_->frame(n), n);
  EXPECT_EQ(reader_->stats().prefetchHits, 3);
  EXPECT_EQ(reader_->stats().decodes, 0);
}

INSTANTIATE_TEST_SUITE_P(Clips, FrameAccuracy, ::testing::ValuesIn(kClips), [](const auto& p) {
  std::string n = p.param.name;
  return n.substr(0, n.find('.'));
});

TEST(FrameReader, ScaledOutputMatchesFfmpegScale) {
  KICKLAB_REQUIRE_FFMPEG();
  const auto path = makeClip(kClips[0].name, kClips[0].args);
  ASSERT_FALSE(path.empty());
  const std::string scaled = scratchDir() + "/scaled_hashes.txt";
  ASSERT_EQ(std::system(("ffmpeg -nostdin -loglevel error -y -i " + path +
                         " -fps_mode passthrough -vf scale=160:90:flags=bicubic -pix_fmt rgb24 "
                         "-f framehash -hash CRC32 " +
                         scaled)
                            .c_str()),
            0);
  std::vector<std::string> hashes;
  std::ifstream in(scaled);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    auto h = line.substr(line.rfind(',') + 1);
    hashes.push_back(h.substr(h.find_first_not_of(' ')));
  }
  ReaderOptions options;
  options.outWidth = 160;
  options.outHeight = 90;
  auto reader = FrameReader::open(path, options);
  ASSERT_TRUE(reader) << reader.error();
  ASSERT_EQ(static_cast<size_t>(reader->frameCount()), hashes.size());
  for (std::int64_t n : {0, 57, 143, 199}) {
    auto f = reader->frame(n);
    ASSERT_TRUE(f) << f.error();
    EXPECT_EQ(f->width, 160);
    EXPECT_EQ(hashOf(*f), hashes[static_cast<size_t>(n)]) << n;
  }
  ASSERT_TRUE(reader->setOutputSize(0, 0));
  auto full = reader->frame(57);
  ASSERT_TRUE(full) << full.error();
  EXPECT_EQ(full->width, 320);
  EXPECT_FALSE(reader->setOutputSize(100, 0));
}

TEST(FrameReader, CorruptPacketInTheMiddleDoesNotStopTheRest) {
  KICKLAB_REQUIRE_FFMPEG();
  const auto path = makeClip(kClips[0].name, kClips[0].args);
  ASSERT_FALSE(path.empty());
  const auto good = ffmpegFrameHashes(path);
  auto index = buildFrameIndex(path);
  ASSERT_TRUE(index) << index.error();
  // Damage frame 60's packet (inside the first GOP of 100): fill it with junk bytes.
  const std::string damaged = scratchDir() + "/damaged.mp4";
  std::filesystem::copy_file(path, damaged, std::filesystem::copy_options::overwrite_existing);
  {
    const auto& e = index->entry(60);
    std::fstream f(damaged, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(e.pos + 4);
    std::mt19937 rng(1);
    for (int i = 4; i < e.size; ++i) f.put(static_cast<char>(rng() & 0xff));
  }
  auto reader = FrameReader::open(damaged);
  ASSERT_TRUE(reader) << reader.error();
  ASSERT_EQ(reader->frameCount(), 200);
  // Every frame can be asked for without a crash; the GOP after the damage is exact again.
  for (std::int64_t n = 0; n < 200; n += 7) (void)reader->frame(n);
  for (std::int64_t n : {100, 101, 150, 199}) {
    auto f = reader->frame(n);
    ASSERT_TRUE(f) << f.error();
    EXPECT_EQ(hashOf(*f), good[static_cast<size_t>(n)]) << n;
  }
  auto before = reader->frame(10);
  ASSERT_TRUE(before) << before.error();
  EXPECT_EQ(hashOf(*before), good[10]);
}

TEST(FrameReader, TruncatedFiles) {
  KICKLAB_REQUIRE_FFMPEG();
  // Index at the end (ffmpeg's default MP4 layout): a cut file has no index at all.
  const auto path = makeClip(kClips[0].name, kClips[0].args);
  ASSERT_FALSE(path.empty());
  const std::string cut = scratchDir() + "/cut.mp4";
  std::filesystem::copy_file(path, cut, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(cut, std::filesystem::file_size(path) / 2);
  auto r = FrameReader::open(cut);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("cut.mp4"), std::string::npos) << r.error();

  // Index at the front (faststart): the frames before the cut are still there.
  const auto fast = makeClip("faststart.mp4",
                             "-f lavfi -i testsrc2=s=320x180:r=25:d=4 -c:v libx264 -preset "
                             "veryfast -g 25 -bf 2 -pix_fmt yuv420p -movflags +faststart");
  ASSERT_FALSE(fast.empty());
  const auto good = ffmpegFrameHashes(fast);
  const std::string cutFast = scratchDir() + "/cut_fast.mp4";
  std::filesystem::copy_file(fast, cutFast, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(cutFast, std::filesystem::file_size(fast) * 6 / 10);
  auto rf = FrameReader::open(cutFast);
  ASSERT_TRUE(rf) << rf.error();
  EXPECT_GT(rf->frameCount(), 10);
  EXPECT_LT(rf->frameCount(), 100);
  for (std::int64_t n : {std::int64_t{0}, std::int64_t{5}, rf->frameCount() / 2}) {
    auto f = rf->frame(n);
    ASSERT_TRUE(f) << f.error();
    EXPECT_EQ(hashOf(*f), good[static_cast<size_t>(n)]) << n;
  }
  (void)rf->frame(rf->frameCount() - 1);  // may be damaged; must not crash
}

TEST(FrameReader, BadFilesAndArguments) {
  auto missing = FrameReader::open(scratchDir() + "/nope.mp4");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("nope.mp4: no such file"), std::string::npos) << missing.error();

  const std::string garbage = scratchDir() + "/junk.mp4";
  {
    std::ofstream f(garbage, std::ios::binary);
    std::mt19937 rng(9);
    for (int i = 0; i < 20000; ++i) f.put(static_cast<char>(rng() & 0xff));
  }
  auto junk = FrameReader::open(garbage);
  ASSERT_FALSE(junk);
  EXPECT_NE(junk.error().find("junk.mp4"), std::string::npos) << junk.error();

  ReaderOptions bad;
  bad.outWidth = 10;
  EXPECT_FALSE(FrameReader::open(garbage, bad));

  KICKLAB_REQUIRE_FFMPEG();
  const auto path = makeClip(kClips[1].name, kClips[1].args);
  ASSERT_FALSE(path.empty());
  auto reader = FrameReader::open(path);
  ASSERT_TRUE(reader) << reader.error();
  EXPECT_FALSE(reader->next());  // no cursor yet
  EXPECT_FALSE(reader->previous());
  EXPECT_FALSE(reader->frame(-1));
  EXPECT_FALSE(reader->frame(reader->frameCount()));
  ASSERT_TRUE(reader->frame(0));
  EXPECT_FALSE(reader->previous());
  ASSERT_TRUE(reader->frame(reader->frameCount() - 1));
  EXPECT_FALSE(reader->next());
}

}  // namespace
}  // namespace kicklab::video
