#pragma once
// Frame-accurate random access to a video: exact frames by number or time, one-frame steps,
// and background prefetching around upcoming event times.
//
// Frames are numbered and timed as in frame_index.h. Every frame returned is exactly the frame
// `ffmpeg -fps_mode passthrough -pix_fmt rgb24` would produce for that number (same decoder,
// same YUV→RGB conversion: swscale bicubic, matrix and range from the frame's tags).
//
// Access works by seeking to the keyframe before the target and decoding forward; non-reference
// frames before the target are not decoded and frames before it are not converted. A cache of
// recently decoded frames around the cursor (`cacheFrames`) makes small steps cheap: a backward
// step that misses the cache decodes its GOP once and keeps the `backwardBatch` frames before
// the target, so the next steps back are cache hits; forward steps continue the running decoder.
//
// Thread-safety: every public member may be called from any thread; calls are serialized by an
// internal mutex (one caller decodes at a time). Prefetching runs on one background thread with
// its own demuxer and decoder, so it never blocks the caller except while handing over a frame.
// The reader is movable, not copyable; destroying it stops and joins the prefetch thread.
//
// Errors: open() fails for missing, unreadable, truncated-beyond-use or non-video files and for
// streams without a decoder; frame access fails with a message naming the file and the frame.
// Damaged packets in the middle are skipped; later frames still decode.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "kicklab/video/frame_index.h"
#include "kicklab/video/result.h"
#include "kicklab/video/video_frame.h"
#include "kicklab/video/video_info.h"

namespace kicklab::video {

struct ReaderOptions {
  int threads = 2;   ///< decoder threads per decoder (0 = libav chooses)
  int outWidth = 0;  ///< output size in pixels; 0,0 = the video's own size
  int outHeight = 0;
  int cacheFrames = 32;        ///< decoded frames kept around the cursor
  int backwardBatch = 12;      ///< frames kept when a backward step decodes a GOP
  int prefetchFrames = 4;      ///< per prefetch time: the frame at that time and the ones after it
  int prefetchCapacity = 64;   ///< prefetched frames kept (oldest request dropped first)
  std::string indexCachePath;  ///< frame index cache file; empty = build the index in memory
  /// Skip decoding non-reference frames before a target (identical output, faster seeks).
  /// false decodes every frame from the keyframe: only for measuring the gain.
  bool skipNonReference = true;
};

struct ReaderStats {
  std::int64_t cacheHits = 0, prefetchHits = 0, decodes = 0, seeks = 0, framesConverted = 0,
               badPackets = 0, packetsSent = 0;
};

class FrameReader {
 public:
  static Result<FrameReader> open(const std::string& path, const ReaderOptions& options = {});

  FrameReader(FrameReader&&) noexcept;
  FrameReader& operator=(FrameReader&&) noexcept;
  ~FrameReader();

  const VideoInfo& info() const;
  const FrameIndex& index() const;
  std::int64_t frameCount() const;

  /// Frame n (0-based presentation order); moves the cursor to n.
  Result<VideoFrame> frame(std::int64_t n);
  /// The frame shown at video time t (s from frame 0); moves the cursor to it.
  Result<VideoFrame> frameAtTime(double seconds);
  /// Cursor + 1 / cursor − 1 (errors at the ends or before any frame was read).
  Result<VideoFrame> next();
  Result<VideoFrame> previous();
  /// Frame number of the cursor, -1 before the first access.
  std::int64_t cursor() const;

  /// Changes the output size (0,0 = native); drops cached and prefetched frames.
  Status setOutputSize(int width, int height);

  /// Replaces the pending prefetch list: the background thread decodes, in the given order,
  /// the frame at each time and the `prefetchFrames`−1 after it. Returns at once. Times outside
  /// the video are ignored. A later frame()/frameAtTime() of a prefetched frame is a cache hit.
  void prefetch(const std::vector<double>& times);
  /// Blocks until the prefetch list is done (for tests and benchmarks).
  void waitForPrefetch();

  ReaderStats stats() const;

 private:
  struct Impl;
  explicit FrameReader(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace kicklab::video
