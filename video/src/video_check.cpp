#include "kicklab/video/video_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string_view>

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

// How far short of the announced duration the frames may end before a video counts as
// truncated: max(0.1 s, 1 %).
double truncationTolerance(double announcedSeconds) {
  return std::max(0.1, 0.01 * announcedSeconds);
}

// The video's duration as the header announces it: the stream's, else the container's; 0 when
// neither says.
double announcedSeconds(const VideoInfo& info) {
  const auto& stream = info.streams[static_cast<size_t>(info.videoStream)];
  return stream.durationSeconds > 0 ? stream.durationSeconds : std::max(0.0, info.durationSeconds);
}

struct SampleTable {
  std::int64_t frames = 0;
  double seconds = 0.0;
};

// Packets read for the first frame's decode when the sample table stands for the rest: enough
// to hold frame 0 in presentation order whatever the B-frame delay (libav allows 16).
constexpr std::int64_t kFirstPackets = 64;

// What the container's own table of samples says of video stream `vs`, when it can stand for
// reading every packet (issue 28: reading them was 70 % of import's video time). An MP4/MOV
// file lists every sample (stts, stsz, stco), the demuxer reads that table on opening, and for
// H.264 and HEVC (no parser splits or joins them in MP4) a packet is read from exactly the bytes
// its entry names. So when every entry's bytes lie within the file, its decode times step evenly
// (a constant frame rate: the presentation times then span the same), and the table spans the
// announced duration well within the truncation tolerance, reading the packets finds what the
// table tells. Anything else (another container or codec, a fragmented file whose table grows
// while reading, a cut file, a variable frame rate, a duration near the tolerance) is nullopt:
// every packet is read. Discarded samples (before an edit list's start) are not frames, as in
// the index. What the table cannot tell: bytes that cannot be read (a failing card); reading
// every packet would have counted the frames before them.
std::optional<SampleTable> completeSampleTable(AVFormatContext* fmt, int vs, double announced) {
  if (fmt->pb == nullptr || fmt->iformat != av_find_input_format("mov")) return std::nullopt;
  AVStream* st = fmt->streams[vs];
  const AVCodecID codec = st->codecpar->codec_id;
  if (codec != AV_CODEC_ID_H264 && codec != AV_CODEC_ID_HEVC) return std::nullopt;
  const int n = avformat_index_get_entries_count(st);
  const std::int64_t fileSize = avio_size(fmt->pb);
  if (n < 2 || fileSize <= 0 || announced <= 0 || st->time_base.num <= 0 || st->time_base.den <= 0)
    return std::nullopt;
  std::int64_t frames = 0, first = 0, last = 0, step = 0, previous = INT64_MIN;
  for (int i = 0; i < n; ++i) {
    const AVIndexEntry* e = avformat_index_get_entry(st, i);
    if (e == nullptr || e->pos < 0 || e->size <= 0 || e->size > fileSize - e->pos ||
        e->timestamp == AV_NOPTS_VALUE || e->timestamp < previous)
      return std::nullopt;
    previous = e->timestamp;
    if (e->flags & AVINDEX_DISCARD_FRAME) continue;
    if (frames == 1) step = e->timestamp - last;
    // Even steps, within a tick (a rate such as 30000/1001 in a coarse time base rounds).
    if (frames > 1 && std::abs(e->timestamp - last - step) > 1) return std::nullopt;
    if (frames == 0) first = e->timestamp;
    last = e->timestamp;
    ++frames;
  }
  const std::int64_t lastDelta = step;
  if (frames < 2) return std::nullopt;
  SampleTable table;
  table.frames = frames;
  table.seconds =
      static_cast<double>(last + lastDelta - first) * st->time_base.num / st->time_base.den;
  if (std::abs(announced - table.seconds) > 0.5 * truncationTolerance(announced))
    return std::nullopt;
  return table;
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
  const double announced = announcedSeconds(*info);
  const auto table = completeSampleTable(input.get(), info->videoStream, announced);
  // With a complete sample table only the first frames are indexed, for the decode below.
  auto index = detail::indexInput(input.get(), path, table ? kFirstPackets : -1);
  if (!index) return Error{withLog(index.error(), log)};
  // The first frame is decoded from the same opening (the decoder seeks back to it).
  std::unique_ptr<detail::FrameDecoder> decoder;
  if (auto err = detail::FrameDecoder::adopt(std::move(input), path, *index, 1, decoder);
      !err.empty())
    return Error{withLog(err, log)};
  bool decoded = false;
  const auto err = decoder->decode(
      0, 0, 0, 0, [](std::int64_t) { return true; }, [&](const VideoFrame&) { decoded = true; });
  if (!err.empty()) return Error{withLog(err, log)};
  if (!decoded) return Error{withLog(path + ": the first frame does not decode", log)};
  VideoCheck check;
  check.candidate = chapterCandidate(*info);
  check.frameCount = table ? table->frames : index->frameCount();
  check.durationSeconds = table ? table->seconds : index->durationSeconds();
  check.announcedSeconds = announced;
  check.fromSampleTable = table.has_value();
  const double shortBy = check.announcedSeconds - check.durationSeconds;
  if (shortBy > truncationTolerance(check.announcedSeconds)) {
    check.warning = withLog(path + ": truncated video: " + std::to_string(check.frameCount) +
                                " frames (" + seconds(check.durationSeconds) + ") usable of " +
                                seconds(check.announcedSeconds) + " announced",
                            log);
  }
  return check;
}

}  // namespace kicklab::video
