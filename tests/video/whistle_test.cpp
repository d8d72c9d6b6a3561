// Audio decoding and whistle detection on ffmpeg-made clips: 3 kHz bursts in white noise are
// found within ±50 ms on the video clock; noise alone gives nothing.

#include <gtest/gtest.h>

#include <cmath>

#include "clips.h"
#include "kicklab/video/audio.h"
#include "kicklab/video/whistle_detector.h"

namespace kicklab::video {
namespace {

using testing::makeClip;

// Bursts at 2.0–2.5 s and 6.3–7.1 s (audio time), white noise throughout, 320x180 video.
std::string whistleArgs(const std::string& audioOffset) {
  return "-f lavfi -i testsrc2=s=320x180:r=25:d=10 " + audioOffset +
         " -f lavfi -i \"aevalsrc='0.4*sin(2*PI*3000*t)*(between(t,2,2.5)+between(t,6.3,7.1))'"
         ":s=48000:d=10[a];anoisesrc=d=10:c=white:a=0.15:r=48000[n];[a][n]amix=inputs=2:"
         "normalize=0\" -c:v libx264 -preset ultrafast -c:a aac -b:a 128k -shortest";
}

void expectWhistlesAt(const std::vector<WhistleOnset>& onsets, std::vector<double> expected) {
  ASSERT_EQ(onsets.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(onsets[i].time, expected[i], 0.05) << "whistle " << i;
    EXPECT_GT(onsets[i].strength, 6.0);
  }
}

TEST(Whistle, BurstsInNoiseAreFoundWithin50ms) {
  KICKLAB_REQUIRE_FFMPEG();
  const auto path = makeClip("whistles.mp4", whistleArgs(""));
  ASSERT_FALSE(path.empty());
  auto audio = decodeAudioMono(path, 16000);
  ASSERT_TRUE(audio) << audio.error();
  EXPECT_EQ(audio->sampleRate, 16000);
  EXPECT_NEAR(audio->durationSeconds(), 10.0, 0.1);
  EXPECT_NEAR(audio->startTime, 0.0, 0.03);
  auto onsets = detectWhistles(*audio);
  ASSERT_TRUE(onsets) << onsets.error();
  expectWhistlesAt(*onsets, {2.0, 6.3});
  EXPECT_NEAR((*onsets)[0].duration, 0.5, 0.08);
  EXPECT_NEAR((*onsets)[1].duration, 0.8, 0.08);
}

TEST(Whistle, OnsetsAreOnTheVideoClock) {
  KICKLAB_REQUIRE_FFMPEG();
  // The audio starts 0.5 s after the first video frame.
  const auto path = makeClip("whistles_offset.mp4", whistleArgs("-itsoffset 0.5"));
  ASSERT_FALSE(path.empty());
  auto audio = decodeAudioMono(path, 48000);
  ASSERT_TRUE(audio) << audio.error();
  EXPECT_NEAR(audio->startTime, 0.5, 0.03);
  auto onsets = detectWhistles(*audio);
  ASSERT_TRUE(onsets) << onsets.error();
  expectWhistlesAt(*onsets, {2.5, 6.8});
}

TEST(Whistle, NoiseOnlyGivesNoDetections) {
  KICKLAB_REQUIRE_FFMPEG();
  for (const char* colour : {"white", "pink", "brown"}) {
    const std::string name = std::string("noise_") + colour + ".mp4";
    const auto path =
        makeClip(name, std::string("-f lavfi -i anoisesrc=d=12:c=") + colour +
                           ":a=0.3:r=48000 -f lavfi -i testsrc2=s=320x180:r=25:d=12 -c:a aac "
                           "-b:a 128k -c:v libx264 -preset ultrafast -shortest");
    ASSERT_FALSE(path.empty());
    auto audio = decodeAudioMono(path, 32000);
    ASSERT_TRUE(audio) << audio.error();
    auto onsets = detectWhistles(*audio);
    ASSERT_TRUE(onsets) << onsets.error();
    EXPECT_TRUE(onsets->empty()) << colour << ": " << onsets->size() << " detections, first at "
                                 << (onsets->empty() ? 0.0 : onsets->front().time);
  }
}

TEST(Whistle, SilenceAndOutOfBandTonesGiveNoDetections) {
  AudioTrack silence;
  silence.sampleRate = 16000;
  silence.samples.assign(16000 * 5, 0.0f);
  auto none = detectWhistles(silence);
  ASSERT_TRUE(none) << none.error();
  EXPECT_TRUE(none->empty());

  AudioTrack hum = silence;  // a 1 kHz tone switching on at 2 s is outside the band
  for (size_t i = 16000 * 2; i < hum.samples.size(); ++i) {
    hum.samples[i] = 0.5f * static_cast<float>(std::sin(2 * M_PI * 1000.0 * i / 16000.0));
  }
  auto humOnsets = detectWhistles(hum);
  ASSERT_TRUE(humOnsets);
  EXPECT_TRUE(humOnsets->empty());

  AudioTrack tone = silence;  // a 3 kHz tone at 1.5 s in (synthetic) silence
  for (size_t i = 24000; i < 24000 + 8000; ++i) {
    tone.samples[i] = 0.5f * static_cast<float>(std::sin(2 * M_PI * 3000.0 * i / 16000.0));
  }
  tone.startTime = 10.0;
  auto toneOnsets = detectWhistles(tone);
  ASSERT_TRUE(toneOnsets);
  ASSERT_EQ(toneOnsets->size(), 1u);
  EXPECT_NEAR(toneOnsets->front().time, 11.5, 0.02);
}

TEST(Whistle, BadInputGivesErrors) {
  AudioTrack a;
  EXPECT_FALSE(detectWhistles(a));
  a.sampleRate = 6000;  // Nyquist 3 kHz is below the band's top
  EXPECT_FALSE(detectWhistles(a));
  a.sampleRate = 16000;
  WhistleParams p;
  p.minWindows = 0;
  EXPECT_FALSE(detectWhistles(a, p));
  auto empty = detectWhistles(a);
  ASSERT_TRUE(empty);
  EXPECT_TRUE(empty->empty());

  EXPECT_FALSE(decodeAudioMono("/no/such/file.mp4", 16000));
  EXPECT_FALSE(decodeAudioMono("/no/such/file.mp4", 10));
  KICKLAB_REQUIRE_FFMPEG();
  const auto silentVideo = makeClip("video_only.mp4",
                                    "-f lavfi -i testsrc2=s=320x180:r=25:d=1 -c:v libx264 "
                                    "-preset ultrafast");
  ASSERT_FALSE(silentVideo.empty());
  auto noAudio = decodeAudioMono(silentVideo, 16000);
  ASSERT_FALSE(noAudio);
  EXPECT_NE(noAudio.error().find("no audio stream"), std::string::npos) << noAudio.error();
}

}  // namespace
}  // namespace kicklab::video
