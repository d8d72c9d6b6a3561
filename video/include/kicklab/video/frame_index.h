#pragma once
// The frame index of a video's best video stream, built from packets without decoding.
//
// Frame numbers count frames in presentation order from 0 (the order `ffmpeg -f framehash
// -fps_mode passthrough` lists them). Video time ("video clock", s) is measured from the first
// frame: time(n) = (pts(n) − pts(0)) · timeBase, so frame 0 is at 0 s.
// Packets libavformat flags as "discard" (e.g. before an MP4 edit list start) are not frames.
// A FrameIndex is an immutable value; share it freely between threads.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "kicklab/video/result.h"

namespace kicklab::video {

struct FrameIndexEntry {
  std::int64_t pts = 0;          ///< presentation timestamp, stream time base
  std::int64_t dts = 0;          ///< decode timestamp, stream time base (= pts when unknown)
  std::int64_t pos = -1;         ///< byte position of the packet in the file, -1 if unknown
  std::int32_t size = 0;         ///< packet size, bytes
  std::int32_t decodeOrder = 0;  ///< packet's position in decode order among video packets
  bool keyframe = false;         ///< packet starts a point where decoding can begin
};

class FrameIndex {
 public:
  FrameIndex() = default;
  FrameIndex(int streamIndex, int timeBaseNum, int timeBaseDen, std::vector<FrameIndexEntry> e);

  int streamIndex() const { return stream_; }
  int timeBaseNum() const { return tbNum_; }
  int timeBaseDen() const { return tbDen_; }
  std::int64_t frameCount() const { return static_cast<std::int64_t>(entries_.size()); }
  /// In presentation order. Precondition for operator-style access: 0 <= n < frameCount().
  const std::vector<FrameIndexEntry>& entries() const { return entries_; }
  const FrameIndexEntry& entry(std::int64_t n) const { return entries_[static_cast<size_t>(n)]; }

  /// Video time of frame n (s from frame 0). Precondition: 0 <= n < frameCount().
  double timeOf(std::int64_t n) const;
  /// The frame shown at video time `t` (s): the last frame with time <= t (1 µs tolerance);
  /// -1 when t is before frame 0 or at/after the end of the last frame.
  std::int64_t frameAt(double t) const;
  /// Duration from frame 0 to the end of the last frame (its duration = the previous delta), s.
  double durationSeconds() const;
  /// True when the frame-to-frame pts deltas differ by more than one time-base tick.
  bool isVariableFrameRate() const;
  /// Presentation index of the last keyframe at or before frame n (0 if none).
  std::int64_t keyframeAtOrBefore(std::int64_t n) const;

 private:
  int stream_ = -1, tbNum_ = 1, tbDen_ = 1;
  std::vector<FrameIndexEntry> entries_;
};

/// Reads every packet of the best video stream of `path` (no decoding) and builds the index.
/// Errors: missing/unreadable file, no video stream, packets without timestamps.
Result<FrameIndex> buildFrameIndex(const std::string& path);

/// Receives one line per recoverable problem (naming the file and the cause); reading goes on.
using ProblemCallback = std::function<void(const std::string&)>;

/// Loads the index for `videoPath` from the cache FILE `cachePath` when that cache was written
/// for a file of the same size and modification time; otherwise builds it and (re)writes the
/// cache atomically ("<cachePath>.tmp", then renamed). Never an error because of the cache:
/// - absent, empty, or stale (the video changed): rebuilt and rewritten silently;
/// - truncated or damaged (size, count, checksum): never trusted, rebuilt, rewritten, and one
///   line to `onProblem`;
/// - not a regular file (directory, pipe, device), unreadable, or not a KickLab cache: not read
///   (a pipe is never waited on), not overwritten, the index built, one line to `onProblem`;
/// - failing to write the cache: the built index is returned, one line to `onProblem`.
/// The reader reads at most the size a cache of its frame count has (frames <= video bytes).
/// `fromCache`, when given, says whether the cache was used.
Result<FrameIndex> loadOrBuildFrameIndex(const std::string& videoPath, const std::string& cachePath,
                                         bool* fromCache = nullptr,
                                         const ProblemCallback& onProblem = {});

}  // namespace kicklab::video
