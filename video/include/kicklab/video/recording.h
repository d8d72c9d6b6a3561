#pragma once
// A recording: one camera take, stored as one file or as several chapter files (cameras split
// long takes into chapters, e.g. GoPro at 4 GB; see chapters.h for which files belong together).
// Its chapters form one video clock, the "joined clock":
//
// - Frames are numbered across the chapters in order: chapter c's frame 0 is joined frame
//   firstFrame(c) = the sum of the frame counts of the chapters before it.
// - Times are seconds from the first chapter's frame 0. A chapter starts where the one before it
//   ends (that chapter's FrameIndex::durationSeconds(): its last frame lasts as long as the one
//   before it), so time(n) = start(c) + the chapter's own time of its frame (frame_index.h).
//   Chapters of one take are back to back: no frame is lost or doubled at a cut.
//
// A one-file recording's joined clock is the file's own clock. A Recording is an immutable value;
// share it freely between threads.

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "kicklab/video/frame_index.h"
#include "kicklab/video/result.h"

namespace kicklab::video {

/// One file of a recording, placed on the joined clock.
struct Chapter {
  std::string path;
  FrameIndex index;             ///< the file's own frame index (its frames, its clock)
  std::int64_t firstFrame = 0;  ///< joined number of the chapter's frame 0
  double startSeconds = 0.0;    ///< joined time of the chapter's frame 0, s
};

/// Where a joined frame is stored: which chapter and which frame of that file.
struct ChapterFrame {
  int chapter = -1;         ///< index into Recording::chapters(); -1 outside the recording
  std::int64_t frame = -1;  ///< frame number within the chapter's file (frame_index.h)
};

class Recording {
 public:
  Recording() = default;
  /// Joins the chapters' indexes (path, index), in recording order. Errors: no chapter, or a
  /// chapter whose index has no frame.
  static Result<Recording> join(std::vector<std::pair<std::string, FrameIndex>> chapters);

  const std::vector<Chapter>& chapters() const { return chapters_; }
  int chapterCount() const { return static_cast<int>(chapters_.size()); }
  /// The first chapter's path ("" for a default-constructed Recording).
  const std::string& path() const;

  std::int64_t frameCount() const { return frameCount_; }
  /// Joined time of joined frame n, s. Precondition: 0 <= n < frameCount().
  double timeOf(std::int64_t n) const;
  /// The joined frame shown at joined time `t` (s): the last frame with time <= t (1 µs
  /// tolerance, as FrameIndex::frameAt); -1 before frame 0 or at/after the end of the last frame.
  std::int64_t frameAt(double t) const;
  /// From frame 0 to the end of the last chapter's last frame, s.
  double durationSeconds() const;
  /// The chapter and its own frame number of joined frame n; {-1, -1} outside 0..frameCount()-1.
  ChapterFrame locate(std::int64_t n) const;
  /// Joined number of frame `frame` of chapter `chapter`. Precondition: both in range.
  std::int64_t joinedFrame(int chapter, std::int64_t frame) const;
  /// The chapter holding joined time t (the last one starting at or before t, 1 µs tolerance);
  /// -1 before frame 0 or at/after the end.
  int chapterAt(double t) const;

 private:
  std::vector<Chapter> chapters_;
  std::int64_t frameCount_ = 0;
};

/// The index cache file of chapter c when a recording's cache is `cachePath`: `cachePath`
/// itself for chapter 0, `cachePath` + "-" + (c + 1) for the others. "" when `cachePath` is "".
std::string chapterIndexCachePath(const std::string& cachePath, int chapter);

/// Indexes every chapter (in the given order) and joins them. With a `cachePath`, each chapter's
/// index is loaded from / written to chapterIndexCachePath(cachePath, c) (frame_index.h,
/// loadOrBuildFrameIndex; its cache problems go to `onProblem`). Errors: no file, or one chapter
/// that cannot be indexed (named).
Result<Recording> openRecording(const std::vector<std::string>& chapterPaths,
                                const std::string& cachePath = "",
                                const ProblemCallback& onProblem = {});

}  // namespace kicklab::video
