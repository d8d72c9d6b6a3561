#pragma once
// H.264 (libx264) + AAC encoding into an MP4 file, for the demo game generator.
//
// Frames are RGB24, top row first, all of the configured size; frame k is shown at k / fps s.
// Audio is mono float PCM in [-1, 1] at `audioSampleRate`; sample k plays at k / rate s.
// Thread-safety: one encoder per thread; calls on one encoder must not overlap.
// Errors: every call returns a Status naming the file and the failing step; after an error the
// encoder is unusable (further calls fail). Destroying an unfinished encoder closes the file,
// which then holds no valid MP4 (call finish() to get one).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "kicklab/video/result.h"

namespace kicklab::video {

struct EncoderSettings {
  int width = 1280;  ///< pixels, even
  int height = 720;  ///< pixels, even
  int fps = 30;      ///< frames per second (constant frame rate)
  int gop = 120;     ///< keyframe interval, frames
  int crf = 23;      ///< x264 constant rate factor (0 lossless .. 51)
  /// x264 preset (ultrafast .. placebo); superfast keeps B-frames and encodes 10 min of 720p30
  /// in about 110 s on 2 loaded cores (ultrafast: about 85 s, no B-frames).
  std::string preset = "superfast";
  int maxBFrames = 2;           ///< B-frames between references (0 = none)
  int threads = 2;              ///< encoder threads (0 = libav chooses)
  int audioSampleRate = 48000;  ///< Hz; 0 = no audio stream
  int audioBitRate = 96000;     ///< bit/s
};

class VideoEncoder {
 public:
  /// Creates `path` (overwritten) and opens both encoders.
  static Result<VideoEncoder> open(const std::string& path, const EncoderSettings& settings);

  VideoEncoder(VideoEncoder&&) noexcept;
  VideoEncoder& operator=(VideoEncoder&&) noexcept;
  ~VideoEncoder();

  /// Appends one frame; `rgb24` holds height rows of width*3 bytes, `strideBytes` apart.
  Status addFrame(const std::uint8_t* rgb24, int strideBytes);
  /// Appends `count` mono samples. Fails if the encoder was opened without audio.
  Status addAudio(const float* mono, std::size_t count);
  /// Flushes both encoders and writes the MP4 trailer. Afterwards only destruction is valid.
  Status finish();

  std::int64_t framesWritten() const;
  std::int64_t samplesWritten() const;

 private:
  struct Impl;
  explicit VideoEncoder(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace kicklab::video
