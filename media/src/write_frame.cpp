#include "write_frame.h"

#include <filesystem>
#include <sstream>

#include "kicklab/video/chapters.h"
#include "kicklab/video/frame_reader.h"
#include "kicklab/video/image_file.h"
#include "kicklab/video/libav_log.h"

namespace kicklab::media {

FrameOutcome writeFrame(const FrameRequest& request) {
  // What libav logs meanwhile is summarised in the outcome's own line (libav_log.h).
  video::LibavCapture libavLog;
  const auto withLog = [&libavLog](const std::string& line) {
    const std::string said = libavLog.summary();
    return said.empty() || line.find("(libav: ") != std::string::npos ? line
                                                                      : line + " (" + said + ")";
  };
  std::vector<std::string> chapters = request.videos;
  if (chapters.size() > 1) {
    const auto recordings = video::findRecordings(chapters);
    if (recordings.size() != 1) {
      std::ostringstream line;
      line << "these files are not the chapters of one recording (";
      for (size_t i = 0; i < recordings.size(); ++i)
        line << (i ? "; " : "") << std::filesystem::path(recordings[i].front()).filename().string()
             << (recordings[i].size() > 1 ? " + chapters" : "");
      line << "); see docs/formats.md, Video chapters";
      return {2, line.str()};
    }
    chapters = recordings.front();
  }
  video::ReaderOptions options;
  options.indexCachePath = request.indexCache;
  options.onProblem = request.onWarning;
  auto reader = video::FrameReader::openChapters(chapters, options);
  if (!reader) return {1, withLog(reader.error())};
  auto frame = request.frame ? reader->frame(*request.frame) : reader->frameAtTime(*request.time);
  if (!frame) return {1, withLog(frame.error())};
  if (auto written = video::writeImage(*frame, request.out); !written) return {1, written.error()};
  if (libavLog.count() > 0 && request.onWarning)
    request.onWarning(chapters.front() + ": damaged video data skipped (" + libavLog.summary() +
                      ")");
  const video::Recording& recording = reader->recording();
  const video::ChapterFrame at = recording.locate(frame->number);
  const video::Chapter& chapter = recording.chapters()[static_cast<size_t>(at.chapter)];
  const auto& e = chapter.index.entry(at.frame);
  std::ostringstream line;
  line << "frame " << frame->number << " of " << reader->frameCount() << " (";
  if (recording.chapterCount() > 1)
    line << "chapter " << at.chapter + 1 << " of " << recording.chapterCount() << ": "
         << std::filesystem::path(chapter.path).filename().string() << " frame " << at.frame
         << ", ";
  line << "t = " << frame->time << " s, pts " << e.pts << " in " << chapter.index.timeBaseNum()
       << "/" << chapter.index.timeBaseDen() << ", " << frame->width << "x" << frame->height
       << ") -> " << request.out;
  return {0, line.str()};
}

}  // namespace kicklab::media
