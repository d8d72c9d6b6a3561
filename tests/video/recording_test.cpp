// Issue 12: a video recorded as several chapter files is one recording on one clock. The joined
// frame mapping, GoPro chapter names and the time rule, frames across a cut against
// `ffmpeg -f framehash` of the chapters, and the audio across a cut.

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "clips.h"
#include "kicklab/video/audio.h"
#include "kicklab/video/chapters.h"
#include "kicklab/video/frame_reader.h"
#include "kicklab/video/recording.h"
#include "kicklab/video/whistle_detector.h"

namespace kicklab::video {
namespace {

using testing::crc32Hex;
using testing::ffmpegFrameHashes;
using testing::makeClip;
using testing::scratchDir;

// A constant-rate index: `count` frames, `step` ticks apart from `firstPts`, keyframe every
// `gop`.
FrameIndex syntheticIndex(std::int64_t count, std::int64_t firstPts, std::int64_t step, int num,
                          int den, int gop = 10) {
  std::vector<FrameIndexEntry> e(static_cast<size_t>(count));
  for (std::int64_t i = 0; i < count; ++i) {
    auto& x = e[static_cast<size_t>(i)];
    x.pts = x.dts = firstPts + i * step;
    x.decodeOrder = static_cast<std::int32_t>(i);
    x.keyframe = i % gop == 0;
  }
  return FrameIndex(0, num, den, std::move(e));
}

TEST(Recording, JoinedFramesMapOntoTheRightChapterAndFrame) {
  // 29.97 fps in 1/30000; the second chapter's own pts start elsewhere, the third has another
  // time base (1/90000) and frame count.
  auto r = Recording::join({{"GH010042.MP4", syntheticIndex(100, 0, 1001, 1, 30000)},
                            {"GH020042.MP4", syntheticIndex(50, 512, 1001, 1, 30000)},
                            {"GH030042.MP4", syntheticIndex(7, 9000, 3003, 1, 90000)}});
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(r->frameCount(), 157);
  EXPECT_EQ(r->chapterCount(), 3);
  EXPECT_EQ(r->path(), "GH010042.MP4");
  const double frame = 1001.0 / 30000.0;
  EXPECT_EQ(r->chapters()[1].firstFrame, 100);
  EXPECT_EQ(r->chapters()[2].firstFrame, 150);
  EXPECT_DOUBLE_EQ(r->chapters()[1].startSeconds, 100 * frame);
  EXPECT_NEAR(r->chapters()[2].startSeconds, 150 * frame, 1e-12);
  EXPECT_NEAR(r->durationSeconds(), 157 * frame, 1e-12);

  EXPECT_EQ(r->locate(99).chapter, 0);
  EXPECT_EQ(r->locate(99).frame, 99);
  EXPECT_EQ(r->locate(100).chapter, 1);
  EXPECT_EQ(r->locate(100).frame, 0);
  EXPECT_EQ(r->locate(156).chapter, 2);
  EXPECT_EQ(r->locate(156).frame, 6);
  EXPECT_EQ(r->locate(157).chapter, -1);
  EXPECT_EQ(r->locate(-1).chapter, -1);
  EXPECT_EQ(r->joinedFrame(2, 3), 153);
  for (std::int64_t n = 0; n < r->frameCount(); ++n) {
    SCOPED_TRACE("joined frame " + std::to_string(n));
    EXPECT_NEAR(r->timeOf(n), n * frame, 1e-9);
    EXPECT_EQ(r->frameAt(r->timeOf(n)), n);
    EXPECT_EQ(r->frameAt(r->timeOf(n) + 0.5 * frame), n);  // the frame shown until the next
    const auto at = r->locate(n);
    EXPECT_EQ(r->joinedFrame(at.chapter, at.frame), n);
  }
  // At the cut: the time of the second chapter's first frame is that frame; a hair before it
  // is still the first chapter's last frame.
  EXPECT_EQ(r->frameAt(100 * frame), 100);
  EXPECT_EQ(r->frameAt(100 * frame - 1e-4), 99);
  EXPECT_EQ(r->chapterAt(100 * frame - 1e-4), 0);
  EXPECT_EQ(r->chapterAt(100 * frame), 1);
  EXPECT_EQ(r->frameAt(-0.01), -1);
  EXPECT_EQ(r->frameAt(r->durationSeconds()), -1);
  EXPECT_EQ(r->frameAt(r->durationSeconds() - 1e-4), 156);
}

TEST(Recording, JoinRefusesNoChapterOrAnEmptyOne) {
  EXPECT_FALSE(Recording::join({}));
  auto r = Recording::join({{"a.mp4", syntheticIndex(3, 0, 1, 1, 25)}, {"b.mp4", FrameIndex()}});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("b.mp4"), std::string::npos);
}

TEST(Recording, OneFileIsItsOwnClock) {
  auto r = Recording::join({{"a.mp4", syntheticIndex(20, 7, 40, 1, 1000)}});
  ASSERT_TRUE(r);
  const FrameIndex& index = r->chapters()[0].index;
  for (std::int64_t n = 0; n < 20; ++n) EXPECT_DOUBLE_EQ(r->timeOf(n), index.timeOf(n));
  EXPECT_DOUBLE_EQ(r->durationSeconds(), index.durationSeconds());
  EXPECT_EQ(chapterIndexCachePath("x.kvidx", 0), "x.kvidx");
  EXPECT_EQ(chapterIndexCachePath("x.kvidx", 1), "x.kvidx-2");
  EXPECT_EQ(chapterIndexCachePath("", 3), "");
}

std::vector<std::string> paths(const std::vector<ChapterCandidate>& c) {
  std::vector<std::string> out;
  for (const auto& x : c) out.push_back(x.path);
  return out;
}

TEST(Chapters, GoProNamesAreTakenApart) {
  auto a = goproName("videos/GH020042.MP4");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->take, "GH0042");
  EXPECT_EQ(a->chapter, 2);
  auto b = goproName("gx010007.mp4");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->take, "GX0007");
  EXPECT_EQ(b->chapter, 1);
  auto c = goproName("GOPR0042.MP4");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->take, "GOPR0042");
  EXPECT_EQ(c->chapter, 0);
  auto d = goproName("GP030042.MP4");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->take, "GOPR0042");
  EXPECT_EQ(d->chapter, 3);
  for (const char* none : {"RC15-demo-half1.mp4", "GH000042.MP4", "GH01004.MP4", "GHAA0001.MP4",
                           "GOPRO042.MP4", "GH0100420.MP4", "half1.mp4"})
    EXPECT_FALSE(goproName(none)) << none;
}

TEST(Chapters, GoProChaptersFormOneRecordingInChapterOrder) {
  std::vector<ChapterCandidate> files;
  for (const char* f : {"v/GH030042.MP4", "v/GH010043.MP4", "v/GH010042.MP4", "v/GP010017.MP4",
                        "v/GH020042.MP4", "v/GOPR0017.MP4", "v/other.mp4", "v/GX010042.MP4"})
    files.push_back({f, std::nullopt, 0.0, "", 0, 0, 0.0});
  const auto groups = groupChapters(files);
  const std::vector<std::vector<std::string>> expected = {
      {"v/GH010042.MP4", "v/GH020042.MP4", "v/GH030042.MP4"},
      {"v/GH010043.MP4"},
      {"v/GOPR0017.MP4", "v/GP010017.MP4"},
      {"v/other.mp4"},
      {"v/GX010042.MP4"}};
  EXPECT_EQ(groups, expected);
  EXPECT_EQ(paths(files).size(), 8u);
}

// Issue 26: a foreign file named like a chapter of the take, and one chapter under a second
// name, are videos of their own, and each says why (they were joined without a word).
TEST(Chapters, AFileNamedLikeAChapterJoinsOnlyWhenItIsOne) {
  const std::vector<ChapterCandidate> files = {
      {"v/GH010042.MP4", std::nullopt, 600.0, "h264", 1920, 1080, 29.97},
      {"v/GH020042.MP4", std::nullopt, 300.0, "h264", 1280, 720, 25.0},  // another camera's
      {"v/GH030042.MP4", std::nullopt, 200.0, "h264", 1920, 1080, 29.97},
      {"v/gh030042.mp4", std::nullopt, 200.0, "h264", 1920, 1080, 29.97},  // a second name
      {"v/GH040042.MP4", std::nullopt, 0.0, "", 0, 0, 0.0},  // unreadable: the name decides
  };
  std::vector<std::string> notes;
  const auto groups = groupChapters(files, &notes);
  const std::vector<std::vector<std::string>> expected = {
      {"v/GH010042.MP4", "v/GH030042.MP4", "v/GH040042.MP4"},
      {"v/GH020042.MP4"},
      {"v/gh030042.mp4"}};
  EXPECT_EQ(groups, expected);
  const std::vector<std::string> why = {
      "v/GH020042.MP4: named as GoPro chapter 2 of take GH0042, but h264 1280x720 at 25 fps, not "
      "h264 1920x1080 at 29.97 fps as v/GH010042.MP4; kept as a video of its own",
      "v/gh030042.mp4: GoPro chapter 3 of take GH0042 again (as v/GH030042.MP4); kept as a video "
      "of its own"};
  EXPECT_EQ(notes, why);
}

TEST(Chapters, OtherCamerasJoinByStartTimeAndDuration) {
  const double t0 = 1437400800.0;  // 2015-07-20T14:00:00Z
  std::vector<ChapterCandidate> files = {
      {"cam/MAH00002.MP4", t0 + 1200.0, 300.0, "h264", 1920, 1080, 29.97},  // continues 1
      {"cam/MAH00001.MP4", t0, 1200.4, "h264", 1920, 1080, 29.97},
      {"cam/MAH00003.MP4", t0 + 1505.0, 100.0, "h264", 1920, 1080, 29.97},  // 5 s gap: new take
      {"cam/MAH00004.MP4", t0 + 1605.0, 50.0, "h264", 1280, 720, 29.97},    // other size
      {"cam/clip.mts", std::nullopt, 30.0, "h264", 1920, 1080, 25.0},
  };
  const auto groups = groupChapters(files);
  const std::vector<std::vector<std::string>> expected = {{"cam/MAH00001.MP4", "cam/MAH00002.MP4"},
                                                          {"cam/MAH00003.MP4"},
                                                          {"cam/MAH00004.MP4"},
                                                          {"cam/clip.mts"}};
  EXPECT_EQ(groups, expected);
}

// Two chapters of one take: 8 s of testsrc2 at 25 fps cut at frame 100 (4 s), each file its own
// encode (a new GOP at the cut, as a camera writes it), with one audio track cut at the same
// place: white noise, a 3 kHz whistle over the cut (3.8–4.3 s) and one in the second chapter
// (6.0–6.4 s).
std::string chapterArgs(double from, double to) {
  const std::string expr =
      "0.4*sin(2*PI*3000*t)*(between(t,3.8,4.3)+between(t,6.0,6.4))+0.1*(2*random(0)-1)";
  const std::string trimmed = std::to_string(from) + ":end=" + std::to_string(to);
  return "-f lavfi -i \"testsrc2=s=320x180:r=25:d=8,trim=start=" + trimmed +
         ",setpts=PTS-STARTPTS\" -f lavfi -i \"aevalsrc='" + expr +
         "':s=48000:d=8,atrim=start=" + trimmed +
         ",asetpts=PTS-STARTPTS\" -c:v libx264 -preset veryfast -g 50 -keyint_min 50 "
         "-sc_threshold 0 -bf 3 -pix_fmt yuv420p -c:a aac -b:a 128k";
}

class ChapteredVideo : public ::testing::Test {
 protected:
  void SetUp() override {
    KICKLAB_REQUIRE_FFMPEG();
    first_ = makeClip("chapter1.mp4", chapterArgs(0.0, 4.0));
    second_ = makeClip("chapter2.mp4", chapterArgs(4.0, 8.0));
    ASSERT_FALSE(first_.empty() || second_.empty()) << "ffmpeg could not make the chapters";
    hashes_ = ffmpegFrameHashes(first_);
    ASSERT_EQ(hashes_.size(), 100u);
    const auto more = ffmpegFrameHashes(second_);
    ASSERT_EQ(more.size(), 100u);
    hashes_.insert(hashes_.end(), more.begin(), more.end());
  }
  std::string hashOf(const VideoFrame& f) const {
    return crc32Hex(f.data(), static_cast<size_t>(f.stride()) * static_cast<size_t>(f.height));
  }
  std::string first_, second_;
  std::vector<std::string> hashes_;
};

TEST_F(ChapteredVideo, FramesAcrossTheCutAreTheChaptersFrames) {
  auto reader = FrameReader::openChapters({first_, second_});
  ASSERT_TRUE(reader) << reader.error();
  EXPECT_EQ(reader->frameCount(), 200);
  EXPECT_EQ(reader->recording().chapterCount(), 2);
  EXPECT_NEAR(reader->info().durationSeconds, 8.0, 1e-9);
  // Random frames on the joined clock.
  std::mt19937 rng(12);
  std::uniform_int_distribution<std::int64_t> pick(0, 199);
  for (int i = 0; i < 30; ++i) {
    const std::int64_t n = pick(rng);
    auto f = reader->frame(n);
    ASSERT_TRUE(f) << f.error();
    EXPECT_EQ(f->number, n);
    EXPECT_NEAR(f->time, n * 0.04, 1e-9);
    EXPECT_EQ(hashOf(*f), hashes_[static_cast<size_t>(n)]) << "frame " << n;
  }
  // Steps forward over the cut, then back over it.
  auto f = reader->frame(93);
  ASSERT_TRUE(f);
  for (std::int64_t n = 94; n <= 108; ++n) {
    f = reader->next();
    ASSERT_TRUE(f) << f.error();
    EXPECT_EQ(f->number, n);
    EXPECT_EQ(hashOf(*f), hashes_[static_cast<size_t>(n)]) << "next to " << n;
  }
  for (std::int64_t n = 107; n >= 90; --n) {
    f = reader->previous();
    ASSERT_TRUE(f) << f.error();
    EXPECT_EQ(f->number, n);
    EXPECT_EQ(hashOf(*f), hashes_[static_cast<size_t>(n)]) << "previous to " << n;
  }
  // Straight onto the first frame after the cut, then one back (the first chapter's last).
  ASSERT_TRUE(reader->frame(150));
  f = reader->frame(100);
  ASSERT_TRUE(f);
  EXPECT_EQ(hashOf(*f), hashes_[100]);
  f = reader->previous();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->number, 99);
  EXPECT_EQ(hashOf(*f), hashes_[99]);
  // By time: the cut is at 4.0 s.
  f = reader->frameAtTime(4.0);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->number, 100);
  f = reader->frameAtTime(3.999);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->number, 99);
  EXPECT_EQ(hashOf(*f), hashes_[99]);
  EXPECT_FALSE(reader->frameAtTime(8.0));
  EXPECT_FALSE(reader->frame(200));
}

TEST_F(ChapteredVideo, PrefetchRunsOnOverTheCut) {
  ReaderOptions options;
  options.prefetchFrames = 4;
  auto reader = FrameReader::openChapters({first_, second_}, options);
  ASSERT_TRUE(reader) << reader.error();
  reader->prefetch({98 * 0.04, 150 * 0.04});
  reader->waitForPrefetch();
  for (std::int64_t n : {98, 99, 100, 101, 150, 153}) {
    const auto before = reader->stats().prefetchHits;
    auto f = reader->frame(n);
    ASSERT_TRUE(f) << f.error();
    EXPECT_EQ(hashOf(*f), hashes_[static_cast<size_t>(n)]);
    EXPECT_EQ(reader->stats().prefetchHits, before + 1) << "frame " << n << " not prefetched";
  }
}

TEST_F(ChapteredVideo, IndexCacheHasOneFilePerChapter) {
  const std::string cache = scratchDir() + "/chapters.kvidx";
  ReaderOptions options;
  options.indexCachePath = cache;
  {
    auto reader = FrameReader::openChapters({first_, second_}, options);
    ASSERT_TRUE(reader) << reader.error();
  }
  EXPECT_TRUE(std::filesystem::exists(cache));
  EXPECT_TRUE(std::filesystem::exists(cache + "-2"));
  auto reader = FrameReader::openChapters({first_, second_}, options);
  ASSERT_TRUE(reader) << reader.error();
  auto f = reader->frame(120);
  ASSERT_TRUE(f);
  EXPECT_EQ(hashOf(*f), hashes_[120]);
}

TEST_F(ChapteredVideo, AudioIsOneTrackAndAWhistleOverTheCutIsFoundOnce) {
  auto recording = openRecording({first_, second_});
  ASSERT_TRUE(recording) << recording.error();
  auto audio = decodeAudioMono(*recording, 16000);
  ASSERT_TRUE(audio) << audio.error();
  EXPECT_NEAR(audio->startTime, 0.0, 0.03);
  EXPECT_NEAR(audio->durationSeconds(), 8.0, 0.1);
  auto onsets = detectWhistles(*audio);
  ASSERT_TRUE(onsets) << onsets.error();
  ASSERT_EQ(onsets->size(), 2u);
  EXPECT_NEAR((*onsets)[0].time, 3.8, 0.05);
  EXPECT_NEAR((*onsets)[0].duration, 0.5, 0.08);  // not cut in two at 4.0 s
  EXPECT_NEAR((*onsets)[1].time, 6.0, 0.05);
  // The first chapter alone hears only the first part of the first whistle.
  auto alone = decodeAudioMono(first_, 16000);
  ASSERT_TRUE(alone);
  EXPECT_NEAR(alone->durationSeconds(), 4.0, 0.1);
}

TEST_F(ChapteredVideo, FilesWithGoProNamesAreFoundAsOneRecording) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(scratchDir()) / "gopro";
  fs::create_directories(dir);
  fs::copy_file(second_, dir / "GH020042.MP4", fs::copy_options::overwrite_existing);
  fs::copy_file(first_, dir / "GH010042.MP4", fs::copy_options::overwrite_existing);
  const auto groups =
      findRecordings({(dir / "GH020042.MP4").string(), (dir / "GH010042.MP4").string()});
  ASSERT_EQ(groups.size(), 1u);
  ASSERT_EQ(groups[0].size(), 2u);
  EXPECT_EQ(fs::path(groups[0][0]).filename(), "GH010042.MP4");
  auto reader = FrameReader::openChapters(groups[0]);
  ASSERT_TRUE(reader) << reader.error();
  auto f = reader->frame(100);
  ASSERT_TRUE(f);
  EXPECT_EQ(hashOf(*f), hashes_[100]);
}

}  // namespace
}  // namespace kicklab::video

namespace kicklab::video {
namespace {

// Rule 2 on real files: the creation_time tag is read, and two files back to back join.
TEST(Chapters, CreationTimeAndDurationJoinFilesOfOtherCameras) {
  KICKLAB_REQUIRE_FFMPEG();
  const std::string args =
      "-f lavfi -i testsrc2=s=160x90:r=25:d=2 -c:v libx264 -preset ultrafast -pix_fmt yuv420p "
      "-metadata creation_time=";
  const auto a = testing::makeClip("cam_a.mp4", args + "2015-07-20T14:00:00.000000Z");
  const auto b = testing::makeClip("cam_b.mp4", args + "2015-07-20T14:00:02.000000Z");
  const auto c = testing::makeClip("cam_c.mp4", args + "2015-07-20T14:00:09.000000Z");
  ASSERT_FALSE(a.empty() || b.empty() || c.empty());
  auto info = probeVideo(a);
  ASSERT_TRUE(info) << info.error();
  ASSERT_TRUE(info->creationTime.has_value());
  EXPECT_DOUBLE_EQ(*info->creationTime, 1437400800.0);
  const auto groups = findRecordings({c, b, a});
  const std::vector<std::vector<std::string>> expected = {{c}, {a, b}};
  EXPECT_EQ(groups, expected);
}

}  // namespace
}  // namespace kicklab::video
