#include "kicklab/video/video_info.h"

#include <cmath>
#include <cstdio>

#include "opened_input.h"

namespace kicklab::video {

using namespace detail;

namespace {

double seconds(std::int64_t ts, AVRational tb) {
  return ts == AV_NOPTS_VALUE ? 0.0 : static_cast<double>(ts) * av_q2d(tb);
}

StreamKind kindOf(AVMediaType t) {
  switch (t) {
    case AVMEDIA_TYPE_VIDEO:
      return StreamKind::kVideo;
    case AVMEDIA_TYPE_AUDIO:
      return StreamKind::kAudio;
    case AVMEDIA_TYPE_SUBTITLE:
      return StreamKind::kSubtitle;
    case AVMEDIA_TYPE_DATA:
      return StreamKind::kData;
    default:
      return StreamKind::kOther;
  }
}

// "YYYY-MM-DDThh:mm:ss[.ffffff][Z]" as seconds since the Unix epoch (the tag's own zone).
std::optional<double> parseCreationTime(const char* text) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0;
  double s = 0.0;
  if (text == nullptr ||
      std::sscanf(text, "%4d-%2d-%2d%*1[T ]%2d:%2d:%lf", &y, &mo, &d, &h, &mi, &s) != 6)
    return std::nullopt;
  if (y < 1970 || mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 || mi > 59 || s < 0 || s >= 61)
    return std::nullopt;
  // Days from the civil date (Howard Hinnant's algorithm).
  const int yy = y - (mo <= 2 ? 1 : 0);
  const int era = yy / 400;
  const int yoe = yy - era * 400;
  const int doy = (153 * (mo + (mo > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const int doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  const std::int64_t days = static_cast<std::int64_t>(era) * 146097 + doe - 719468;
  return static_cast<double>(days * 86400 + h * 3600 + mi * 60) + s;
}

}  // namespace

Result<VideoInfo> probeVideo(const std::string& path) {
  InputContextPtr fmt;
  if (auto err = openInput(path, fmt); !err.empty()) return Error{err};
  return describeInput(fmt.get(), path);
}

Result<VideoInfo> detail::describeInput(AVFormatContext* fmt, const std::string& path) {
  VideoInfo info;
  info.path = path;
  info.container = fmt->iformat->name;
  info.durationSeconds =
      fmt->duration == AV_NOPTS_VALUE ? 0.0 : static_cast<double>(fmt->duration) / AV_TIME_BASE;
  info.startSeconds =
      fmt->start_time == AV_NOPTS_VALUE ? 0.0 : static_cast<double>(fmt->start_time) / AV_TIME_BASE;
  if (const AVDictionaryEntry* e = av_dict_get(fmt->metadata, "creation_time", nullptr, 0))
    info.creationTime = parseCreationTime(e->value);
  for (unsigned i = 0; i < fmt->nb_streams; ++i) {
    const AVStream* st = fmt->streams[i];
    StreamInfo s;
    s.index = static_cast<int>(i);
    s.kind = kindOf(st->codecpar->codec_type);
    s.codec = avcodec_get_name(st->codecpar->codec_id);
    s.width = st->codecpar->width;
    s.height = st->codecpar->height;
    s.sampleRate = st->codecpar->sample_rate;
    s.channels = st->codecpar->ch_layout.nb_channels;
    s.startSeconds = seconds(st->start_time, st->time_base);
    s.durationSeconds = seconds(st->duration, st->time_base);
    info.streams.push_back(s);
  }
  info.videoStream = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  info.audioStream = av_find_best_stream(fmt, AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0);
  if (info.audioStream < 0) info.audioStream = -1;
  if (info.videoStream < 0) return Error{path + ": no video stream"};
  AVStream* vs = fmt->streams[info.videoStream];
  info.width = vs->codecpar->width;
  info.height = vs->codecpar->height;
  const AVRational guessed = av_guess_frame_rate(fmt, vs, nullptr);
  info.frameRateNum = guessed.num;
  info.frameRateDen = guessed.den > 0 ? guessed.den : 1;
  info.frameRate = guessed.den > 0 ? av_q2d(guessed) : 0.0;
  if (vs->avg_frame_rate.num > 0 && vs->r_frame_rate.num > 0) {
    const double avg = av_q2d(vs->avg_frame_rate), base = av_q2d(vs->r_frame_rate);
    info.variableFrameRate = std::abs(avg - base) > 1e-3 * base;
  }
  return info;
}

}  // namespace kicklab::video
