#include "kicklab/video/frame_index.h"

#include <algorithm>
#include <cmath>

#include "opened_input.h"

namespace kicklab::video {

using namespace detail;

FrameIndex::FrameIndex(int streamIndex, int timeBaseNum, int timeBaseDen,
                       std::vector<FrameIndexEntry> e)
    : stream_(streamIndex), tbNum_(timeBaseNum), tbDen_(timeBaseDen), entries_(std::move(e)) {}

double FrameIndex::timeOf(std::int64_t n) const {
  return static_cast<double>(entry(n).pts - entries_.front().pts) * tbNum_ / tbDen_;
}

double FrameIndex::durationSeconds() const {
  if (entries_.empty()) return 0.0;
  const std::int64_t last = frameCount() - 1;
  const std::int64_t lastDelta = last > 0 ? entry(last).pts - entry(last - 1).pts : 0;
  return static_cast<double>(entry(last).pts + lastDelta - entries_.front().pts) * tbNum_ / tbDen_;
}

std::int64_t FrameIndex::frameAt(double t) const {
  if (entries_.empty() || !std::isfinite(t)) return -1;
  // Round to the nearest tick, with 1 µs of tolerance so that timeOf(n) maps back onto n.
  const double ticks = (t + 1e-6) * tbDen_ / tbNum_;
  if (ticks < 0) return -1;
  const std::int64_t pts = entries_.front().pts + static_cast<std::int64_t>(std::floor(ticks));
  auto it = std::upper_bound(entries_.begin(), entries_.end(), pts,
                             [](std::int64_t p, const FrameIndexEntry& e) { return p < e.pts; });
  if (it == entries_.begin()) return -1;
  const std::int64_t n = (it - entries_.begin()) - 1;
  if (n == frameCount() - 1 && t >= durationSeconds() - 1e-9 && frameCount() > 1) return -1;
  return n;
}

bool FrameIndex::isVariableFrameRate() const {
  if (entries_.size() < 3) return false;
  std::int64_t lo = INT64_MAX, hi = INT64_MIN;
  for (size_t i = 1; i < entries_.size(); ++i) {
    const std::int64_t d = entries_[i].pts - entries_[i - 1].pts;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return hi - lo > 1;
}

std::int64_t FrameIndex::keyframeAtOrBefore(std::int64_t n) const {
  for (std::int64_t i = std::min(n, frameCount() - 1); i >= 0; --i) {
    if (entry(i).keyframe) return i;
  }
  return 0;
}

Result<FrameIndex> buildFrameIndex(const std::string& path) {
  InputContextPtr fmt;
  if (auto err = openInput(path, fmt); !err.empty()) return Error{err};
  return indexInput(fmt.get(), path);
}

Result<FrameIndex> detail::indexInput(AVFormatContext* fmt, const std::string& path,
                                      std::int64_t maxPackets) {
  const int vs = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (vs < 0) return Error{path + ": no video stream"};
  // Only the video stream's packets are needed; the demuxer can skip the others' payloads.
  for (unsigned i = 0; i < fmt->nb_streams; ++i) {
    if (static_cast<int>(i) != vs) fmt->streams[i]->discard = AVDISCARD_ALL;
  }
  const AVRational tb = fmt->streams[vs]->time_base;
  std::vector<FrameIndexEntry> entries;
  PacketPtr pkt(av_packet_alloc());
  if (!pkt) return Error{path + ": out of memory"};
  std::int32_t order = 0;
  while (maxPackets < 0 || order < maxPackets) {
    const int rc = av_read_frame(fmt, pkt.get());
    if (rc == AVERROR_EOF) break;
    if (rc < 0) {
      if (entries.empty()) return Error{path + ": cannot read packets: " + avErrorText(rc)};
      break;  // a truncated tail: keep what was read
    }
    if (pkt->stream_index == vs && !(pkt->flags & AV_PKT_FLAG_DISCARD)) {
      FrameIndexEntry e;
      e.pts = pkt->pts != AV_NOPTS_VALUE ? pkt->pts : pkt->dts;
      e.dts = pkt->dts != AV_NOPTS_VALUE ? pkt->dts : e.pts;
      if (e.pts == AV_NOPTS_VALUE) {
        return Error{path + ": video packet " + std::to_string(order) +
                     " has no timestamp; cannot index"};
      }
      e.pos = pkt->pos;
      e.size = pkt->size;
      e.decodeOrder = order++;
      e.keyframe = (pkt->flags & AV_PKT_FLAG_KEY) != 0;
      entries.push_back(e);
    }
    av_packet_unref(pkt.get());
  }
  if (entries.empty()) return Error{path + ": video stream has no packets"};
  std::stable_sort(
      entries.begin(), entries.end(),
      [](const FrameIndexEntry& a, const FrameIndexEntry& b) { return a.pts < b.pts; });
  // Two packets with one pts cannot both be shown; ffmpeg's passthrough output keeps both, but
  // no player does. Keep them, so frame numbers match `ffmpeg -fps_mode passthrough`.
  return FrameIndex(vs, tb.num, tb.den, std::move(entries));
}

}  // namespace kicklab::video
