// Encoder round trip: frames and audio written by VideoEncoder come back with the right count,
// size, rate, duration and streams.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "clips.h"
#include "kicklab/video/frame_index.h"
#include "kicklab/video/video_encoder.h"
#include "kicklab/video/video_info.h"

namespace kicklab::video {
namespace {

using testing::scratchDir;

std::vector<std::uint8_t> pattern(int w, int h, int k) {
  std::vector<std::uint8_t> rgb(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      auto* p = &rgb[(static_cast<size_t>(y) * w + x) * 3];
      p[0] = static_cast<std::uint8_t>(x + k * 4);
      p[1] = static_cast<std::uint8_t>(y * 2);
      p[2] = static_cast<std::uint8_t>((x / 16 + y / 16 + k) % 2 ? 220 : 30);
    }
  }
  return rgb;
}

TEST(VideoEncoder, RoundTripFramesAndAudio) {
  const std::string path = scratchDir() + "/roundtrip.mp4";
  EncoderSettings s;
  s.width = 320;
  s.height = 180;
  s.fps = 30;
  s.gop = 30;
  auto enc = VideoEncoder::open(path, s);
  ASSERT_TRUE(enc) << enc.error();
  const int frames = 75;
  for (int k = 0; k < frames; ++k) {
    const auto rgb = pattern(s.width, s.height, k);
    ASSERT_TRUE(enc->addFrame(rgb.data(), s.width * 3));
  }
  std::vector<float> audio(static_cast<size_t>(s.audioSampleRate) * frames / s.fps);
  for (size_t i = 0; i < audio.size(); ++i) {
    audio[i] = 0.3f * static_cast<float>(std::sin(2 * M_PI * 440.0 * i / s.audioSampleRate));
  }
  ASSERT_TRUE(enc->addAudio(audio.data(), audio.size() / 2));
  ASSERT_TRUE(enc->addAudio(audio.data() + audio.size() / 2, audio.size() - audio.size() / 2));
  EXPECT_EQ(enc->framesWritten(), frames);
  auto done = enc->finish();
  ASSERT_TRUE(done) << done.error();
  EXPECT_FALSE(enc->addFrame(pattern(s.width, s.height, 0).data(), s.width * 3));

  auto info = probeVideo(path);
  ASSERT_TRUE(info) << info.error();
  EXPECT_EQ(info->width, 320);
  EXPECT_EQ(info->height, 180);
  EXPECT_DOUBLE_EQ(info->frameRate, 30.0);
  EXPECT_FALSE(info->variableFrameRate);
  ASSERT_GE(info->audioStream, 0);
  EXPECT_EQ(info->streams[static_cast<size_t>(info->audioStream)].sampleRate, 48000);
  EXPECT_EQ(info->streams[static_cast<size_t>(info->audioStream)].codec, "aac");
  EXPECT_EQ(info->streams[static_cast<size_t>(info->videoStream)].codec, "h264");
  EXPECT_NEAR(info->durationSeconds, 2.5, 0.05);

  auto index = buildFrameIndex(path);
  ASSERT_TRUE(index) << index.error();
  EXPECT_EQ(index->frameCount(), frames);
  EXPECT_NEAR(index->durationSeconds(), 2.5, 1e-9);
  EXPECT_FALSE(index->isVariableFrameRate());
  int keys = 0;
  for (const auto& e : index->entries()) keys += e.keyframe ? 1 : 0;
  EXPECT_EQ(keys, 3);  // frames 0, 30, 60 with gop 30
  EXPECT_TRUE(index->entry(30).keyframe);
  if (testing::haveFfmpeg()) {
    EXPECT_EQ(testing::ffmpegFrameHashes(path).size(), static_cast<size_t>(frames));
  }
}

TEST(VideoEncoder, RejectsBadSettingsAndInput) {
  EncoderSettings s;
  s.width = 321;
  auto odd = VideoEncoder::open(scratchDir() + "/odd.mp4", s);
  ASSERT_FALSE(odd);
  EXPECT_NE(odd.error().find("even"), std::string::npos) << odd.error();

  auto noDir = VideoEncoder::open("/nonexistent-dir/x.mp4", EncoderSettings{});
  ASSERT_FALSE(noDir);
  EXPECT_NE(noDir.error().find("/nonexistent-dir/x.mp4"), std::string::npos) << noDir.error();

  s = EncoderSettings{};
  s.width = 64;
  s.height = 36;
  s.audioSampleRate = 0;
  auto enc = VideoEncoder::open(scratchDir() + "/noaudio.mp4", s);
  ASSERT_TRUE(enc) << enc.error();
  const float sample = 0.f;
  EXPECT_FALSE(enc->addAudio(&sample, 1));
  EXPECT_FALSE(enc->addFrame(nullptr, 64 * 3));  // the encoder is now unusable
}

}  // namespace
}  // namespace kicklab::video
