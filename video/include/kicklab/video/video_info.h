#pragma once
// Open and probe a video file: container, streams, size, frame rate, duration, start time.
// Reads only the container header and the first packets (libavformat stream-info probing).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kicklab/video/result.h"

namespace kicklab::video {

enum class StreamKind { kVideo, kAudio, kSubtitle, kData, kOther };

struct StreamInfo {
  int index = 0;
  StreamKind kind = StreamKind::kOther;
  std::string codec;             ///< libavcodec codec name, e.g. "h264", "aac"
  int width = 0, height = 0;     ///< video only, pixels
  int sampleRate = 0;            ///< audio only, Hz
  int channels = 0;              ///< audio only
  double startSeconds = 0.0;     ///< stream start time, s (container clock)
  double durationSeconds = 0.0;  ///< 0 when the container does not say
};

struct VideoInfo {
  std::string path;
  std::string container;         ///< e.g. "mov,mp4,m4a,3gp,3g2,mj2"
  double durationSeconds = 0.0;  ///< container duration, s
  double startSeconds = 0.0;     ///< container start time, s
  /// The container's `creation_time` tag (ISO 8601, as the camera wrote it; many write local
  /// time marked as UTC), s since the Unix epoch; nullopt when absent or unreadable.
  std::optional<double> creationTime;
  int width = 0, height = 0;               ///< best video stream, pixels
  int frameRateNum = 0, frameRateDen = 1;  ///< guessed frame rate of the best video stream
  double frameRate = 0.0;                  ///< frameRateNum / frameRateDen, frames/s
  /// Heuristic from the header: the average and the base frame rate differ by more than 0.1 %.
  /// FrameIndex::isVariableFrameRate() gives the exact answer from every timestamp.
  bool variableFrameRate = false;
  int videoStream = -1;  ///< index into `streams` of the best video stream, -1 if none
  int audioStream = -1;  ///< index of the best audio stream, -1 if none
  std::vector<StreamInfo> streams;
};

/// Probes `path`. Errors: missing file, not a media file, no video stream.
Result<VideoInfo> probeVideo(const std::string& path);

}  // namespace kicklab::video
