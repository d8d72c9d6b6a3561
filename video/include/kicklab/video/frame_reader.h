#pragma once
// Frame-accurate random access to a video: exact frames by number or time, one-frame steps,
// and background prefetching around upcoming event times.
//
// A reader reads one file or one recording of several chapter files (recording.h). Frames are
// numbered and timed on the recording's joined clock: for one file as in frame_index.h, for
// chapters across them (frame n is frame n − firstFrame(c) of chapter c). Every frame returned is
// exactly the frame `ffmpeg -fps_mode passthrough -pix_fmt rgb24` would produce for that number
// of that file (same decoder, same YUV→RGB conversion: swscale bicubic, matrix and range from the
// frame's tags). Steps and prefetching cross chapter cuts like any other frame.
//
// Access works by seeking to the keyframe before the target and decoding forward; non-reference
// frames before the target are not decoded and frames before it are not converted. A cache of
// recently decoded frames around the cursor (`cacheFrames`) makes small steps cheap: a backward
// step that misses the cache decodes its GOP once and keeps the `backwardBatch` frames before
// the target, so the next steps back are cache hits; forward steps continue the running decoder.
//
// Thread-safety: every public member may be called from any thread; calls are serialized by an
// internal mutex (one caller decodes at a time). Prefetching runs on one background thread with
// its own demuxers and decoders, so it never blocks the caller except while handing over a frame.
// Each side opens a chapter's file when it first needs a frame of it and keeps at most two
// chapters open (the least recently used is closed). The reader is movable, not copyable;
// destroying it stops and joins the prefetch thread.
//
// Errors: open() fails for missing, unreadable, truncated-beyond-use or non-video files and for
// streams without a decoder; frame access fails with a message naming the file and the frame.
// Damaged packets in the middle are skipped; later frames still decode.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "kicklab/video/frame_index.h"
#include "kicklab/video/recording.h"
#include "kicklab/video/result.h"
#include "kicklab/video/video_frame.h"
#include "kicklab/video/video_info.h"

namespace kicklab::video {

struct ReaderOptions {
  int threads = 2;   ///< decoder threads per decoder (0 = libav chooses)
  int outWidth = 0;  ///< output size in pixels; 0,0 = the video's own size
  int outHeight = 0;
  int cacheFrames = 32;       ///< decoded frames kept around the cursor
  int backwardBatch = 12;     ///< frames kept when a backward step decodes a GOP
  int prefetchFrames = 4;     ///< per prefetch time: the frame at that time and the ones after it
  int prefetchCapacity = 64;  ///< prefetched frames kept (oldest request dropped first)
  /// Frame index cache file; empty = build the index in memory. For chapters, one file per
  /// chapter (recording.h, chapterIndexCachePath). Not used by open(Recording).
  std::string indexCachePath;
  /// Receives the index cache's problems while opening (frame_index.h); none when empty.
  ProblemCallback onProblem;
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
  /// One file.
  static Result<FrameReader> open(const std::string& path, const ReaderOptions& options = {});
  /// The chapters of one recording, in recording order (one path: the same as open(path)).
  static Result<FrameReader> openChapters(const std::vector<std::string>& chapterPaths,
                                          const ReaderOptions& options = {});
  /// A recording already indexed (its chapters' files are opened when first needed; an
  /// unreadable chapter makes only its frames fail).
  static Result<FrameReader> open(Recording recording, const ReaderOptions& options = {});

  FrameReader(FrameReader&&) noexcept;
  FrameReader& operator=(FrameReader&&) noexcept;
  ~FrameReader();

  /// The first chapter's probe; durationSeconds is the whole recording's (from its index).
  const VideoInfo& info() const;
  /// The joined clock: frame count, times, chapters.
  const Recording& recording() const;
  /// The first chapter's own frame index: the whole video's only when it is one file.
  const FrameIndex& index() const;
  std::int64_t frameCount() const;

  /// Frame n (0-based presentation order, joined clock); moves the cursor to n.
  Result<VideoFrame> frame(std::int64_t n);
  /// The frame shown at video time t (s from frame 0, joined clock); moves the cursor to it.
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
  static Result<FrameReader> create(Recording recording, const ReaderOptions& options,
                                    VideoInfo info);
  std::unique_ptr<Impl> impl_;
};

}  // namespace kicklab::video
