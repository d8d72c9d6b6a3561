#include "kicklab/video/video_check.h"

#include <algorithm>
#include <cstdio>

#include "frame_decoder.h"
#include "kicklab/video/chapters.h"
#include "kicklab/video/frame_index.h"
#include "kicklab/video/libav_log.h"
#include "kicklab/video/video_info.h"
#include "opened_input.h"

namespace kicklab::video {

namespace {

std::string withLog(std::string line, const LibavCapture& log) {
  const std::string said = log.summary();
  // openInput() names what libav said itself; do not say it twice.
  if (!said.empty() && line.find("(libav: ") == std::string::npos) line += " (" + said + ")";
  return line;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

}  // namespace

Result<VideoCheck> checkVideo(const std::string& path) {
  LibavCapture log;
  // Probed and indexed from one opening of the file (issue 28: each opening parses the whole
  // container index and reads the stream info again).
  detail::InputContextPtr input;
  if (auto err = detail::openInput(path, input); !err.empty()) return Error{withLog(err, log)};
  auto info = detail::describeInput(input.get(), path);
  if (!info) return Error{withLog(info.error(), log)};
  auto index = detail::indexInput(input.get(), path);
  if (!index) return Error{withLog(index.error(), log)};
  input.reset();
  std::unique_ptr<detail::FrameDecoder> decoder;
  if (auto err = detail::FrameDecoder::open(path, *index, 1, decoder); !err.empty())
    return Error{withLog(err, log)};
  bool decoded = false;
  const auto err = decoder->decode(
      0, 0, 0, 0, [](std::int64_t) { return true; }, [&](const VideoFrame&) { decoded = true; });
  if (!err.empty()) return Error{withLog(err, log)};
  if (!decoded) return Error{withLog(path + ": the first frame does not decode", log)};
  VideoCheck check;
  check.candidate = chapterCandidate(*info);
  check.frameCount = index->frameCount();
  check.durationSeconds = index->durationSeconds();
  const auto& stream = info->streams[static_cast<size_t>(info->videoStream)];
  check.announcedSeconds =
      stream.durationSeconds > 0 ? stream.durationSeconds : std::max(0.0, info->durationSeconds);
  const double shortBy = check.announcedSeconds - check.durationSeconds;
  if (shortBy > std::max(0.1, 0.01 * check.announcedSeconds)) {
    check.warning = withLog(path + ": truncated video: " + std::to_string(check.frameCount) +
                                " frames (" + seconds(check.durationSeconds) + ") usable of " +
                                seconds(check.announcedSeconds) + " announced",
                            log);
  }
  return check;
}

}  // namespace kicklab::video
