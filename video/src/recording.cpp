#include "kicklab/video/recording.h"

#include <algorithm>
#include <cmath>

namespace kicklab::video {

namespace {
constexpr double kTolerance = 1e-6;  // s, the same as FrameIndex::frameAt
}

Result<Recording> Recording::join(std::vector<std::pair<std::string, FrameIndex>> chapters) {
  if (chapters.empty()) return Error{"recording: no chapter"};
  Recording r;
  double start = 0.0;
  for (auto& [path, index] : chapters) {
    if (index.frameCount() == 0) return Error{path + ": chapter has no frame"};
    Chapter c;
    c.path = std::move(path);
    c.firstFrame = r.frameCount_;
    c.startSeconds = start;
    r.frameCount_ += index.frameCount();
    start += index.durationSeconds();
    c.index = std::move(index);
    r.chapters_.push_back(std::move(c));
  }
  return r;
}

const std::string& Recording::path() const {
  static const std::string kNone;
  return chapters_.empty() ? kNone : chapters_.front().path;
}

double Recording::durationSeconds() const {
  if (chapters_.empty()) return 0.0;
  return chapters_.back().startSeconds + chapters_.back().index.durationSeconds();
}

ChapterFrame Recording::locate(std::int64_t n) const {
  if (n < 0 || n >= frameCount_) return {};
  auto it = std::upper_bound(chapters_.begin(), chapters_.end(), n,
                             [](std::int64_t m, const Chapter& c) { return m < c.firstFrame; });
  const auto c = static_cast<int>(it - chapters_.begin()) - 1;
  return {c, n - chapters_[static_cast<size_t>(c)].firstFrame};
}

std::int64_t Recording::joinedFrame(int chapter, std::int64_t frame) const {
  return chapters_[static_cast<size_t>(chapter)].firstFrame + frame;
}

double Recording::timeOf(std::int64_t n) const {
  const ChapterFrame at = locate(n);
  const Chapter& c = chapters_[static_cast<size_t>(at.chapter)];
  return c.startSeconds + c.index.timeOf(at.frame);
}

int Recording::chapterAt(double t) const {
  if (chapters_.empty() || !std::isfinite(t) || t + kTolerance < 0.0) return -1;
  if (t >= durationSeconds() - 1e-9) return -1;
  // A time within the tolerance before a cut belongs to the chapter after it, so that
  // timeOf(n) maps back onto n across the cut as within one file.
  auto it = std::upper_bound(chapters_.begin(), chapters_.end(), t + kTolerance,
                             [](double x, const Chapter& c) { return x < c.startSeconds; });
  return std::max(0, static_cast<int>(it - chapters_.begin()) - 1);
}

std::int64_t Recording::frameAt(double t) const {
  const int c = chapterAt(t);
  if (c < 0) return -1;
  const Chapter& ch = chapters_[static_cast<size_t>(c)];
  // Within the tolerance before the chapter's start: its frame 0.
  const std::int64_t local = ch.index.frameAt(std::max(0.0, t - ch.startSeconds));
  if (local >= 0) return ch.firstFrame + local;
  // At the very end of a chapter (rounding of the sum of durations): its last frame.
  return ch.firstFrame + ch.index.frameCount() - 1;
}

std::string chapterIndexCachePath(const std::string& cachePath, int chapter) {
  if (cachePath.empty() || chapter == 0) return cachePath;
  return cachePath + "-" + std::to_string(chapter + 1);
}

Result<Recording> openRecording(const std::vector<std::string>& chapterPaths,
                                const std::string& cachePath, const ProblemCallback& onProblem) {
  if (chapterPaths.empty()) return Error{"recording: no video file"};
  std::vector<std::pair<std::string, FrameIndex>> chapters;
  for (size_t c = 0; c < chapterPaths.size(); ++c) {
    const std::string& path = chapterPaths[c];
    const std::string cache = chapterIndexCachePath(cachePath, static_cast<int>(c));
    auto index = cache.empty() ? buildFrameIndex(path)
                               : loadOrBuildFrameIndex(path, cache, nullptr, onProblem);
    if (!index) return Error{index.error()};
    chapters.emplace_back(path, std::move(*index));
  }
  return Recording::join(std::move(chapters));
}

}  // namespace kicklab::video
