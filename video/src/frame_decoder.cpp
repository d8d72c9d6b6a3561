#include "frame_decoder.h"

#include <algorithm>

namespace kicklab::video::detail {

std::string FrameDecoder::open(const std::string& path, const FrameIndex& index, int threads,
                               std::unique_ptr<FrameDecoder>& out) {
  InputContextPtr fmt;
  if (auto err = openInput(path, fmt); !err.empty()) return err;
  return adopt(std::move(fmt), path, index, threads, out);
}

std::string FrameDecoder::adopt(InputContextPtr fmt, const std::string& path,
                                const FrameIndex& index, int threads,
                                std::unique_ptr<FrameDecoder>& out) {
  std::unique_ptr<FrameDecoder> d(new FrameDecoder(path, index));
  d->fmt_ = std::move(fmt);
  const int vs = index.streamIndex();
  if (vs < 0 || vs >= static_cast<int>(d->fmt_->nb_streams) ||
      d->fmt_->streams[vs]->codecpar->codec_type != AVMEDIA_TYPE_VIDEO) {
    return path + ": frame index does not describe this file (no video stream " +
           std::to_string(vs) + ")";
  }
  for (unsigned i = 0; i < d->fmt_->nb_streams; ++i) {
    if (static_cast<int>(i) != vs) d->fmt_->streams[i]->discard = AVDISCARD_ALL;
  }
  if (auto err = openDecoder(d->fmt_->streams[vs], threads, d->codec_); !err.empty()) {
    return path + ": " + err;
  }
  d->packet_.reset(av_packet_alloc());
  d->frame_.reset(av_frame_alloc());
  if (!d->packet_ || !d->frame_) return path + ": out of memory";
  out = std::move(d);
  return {};
}

std::int64_t FrameDecoder::numberOf(std::int64_t pts) const {
  if (pts == AV_NOPTS_VALUE) return -1;
  const auto& e = index_.entries();
  auto it = std::lower_bound(e.begin(), e.end(), pts,
                             [](const FrameIndexEntry& a, std::int64_t p) { return a.pts < p; });
  return it != e.end() && it->pts == pts ? it - e.begin() : -1;
}

std::string FrameDecoder::seekTo(std::int64_t keyframe) {
  ++stats_.seeks;
  // Demuxers differ in which timestamp they search: mov with an edit list indexes by
  // presentation time and lands a whole GOP early on the keyframe's dts; MPEG-TS searches dts
  // and lands after the keyframe on its pts. So try the latest timestamp first and check where
  // the demuxer landed: on or before the keyframe is right (frames before it are not passed on).
  std::vector<std::int64_t> candidates = {index_.entry(keyframe).pts, index_.entry(keyframe).dts};
  for (std::int64_t k = keyframe; k > 0 && candidates.size() < 5;) {
    k = index_.keyframeAtOrBefore(k - 1);
    candidates.push_back(index_.entry(k).dts);
  }
  candidates.push_back(index_.entry(0).dts - 1);
  std::string lastError = path_ + ": seek to frame " + std::to_string(keyframe) + " failed";
  for (const std::int64_t ts : candidates) {
    const int rc = av_seek_frame(fmt_.get(), index_.streamIndex(), ts, AVSEEK_FLAG_BACKWARD);
    if (rc < 0) {
      lastError =
          path_ + ": seek to frame " + std::to_string(keyframe) + " failed: " + avErrorText(rc);
      continue;
    }
    avcodec_flush_buffers(codec_.get());
    lastOut_ = -1;
    demuxEof_ = false;
    drained_ = false;
    pending_ = false;
    while (av_read_frame(fmt_.get(), packet_.get()) >= 0) {
      if (packet_->stream_index == index_.streamIndex()) {
        pending_ = true;
        break;
      }
      av_packet_unref(packet_.get());
    }
    if (!pending_) {
      demuxEof_ = true;
      return {};  // nothing left to read: decode() drains and reports what is missing
    }
    const std::int64_t n = numberOf(packet_->pts);
    if (n <= keyframe) return {};  // on or before the keyframe (or not numbered: let it decode)
    av_packet_unref(packet_.get());
    pending_ = false;
  }
  return lastError;
}

VideoFrame FrameDecoder::convert(const AVFrame* f, std::int64_t n, int outW, int outH) {
  const int w = outW > 0 ? outW : f->width, h = outH > 0 ? outH : f->height;
  SwsContext* ctx = sws_getCachedContext(sws_.release(), f->width, f->height,
                                         static_cast<AVPixelFormat>(f->format), w, h,
                                         AV_PIX_FMT_RGB24, SWS_BICUBIC, nullptr, nullptr, nullptr);
  if (ctx != sws_.get()) swsColorspace_ = swsRange_ = -1;
  sws_.reset(ctx);
  VideoFrame out;
  if (!sws_) return out;
  // The same YUV matrix and range choice as ffmpeg's scale filter: from the frame's tags.
  if (swsColorspace_ != f->colorspace || swsRange_ != f->color_range) {
    int *inv = nullptr, *table = nullptr, srcRange = 0, dstRange = 0, b = 0, c = 0, s = 0;
    sws_getColorspaceDetails(sws_.get(), &inv, &srcRange, &table, &dstRange, &b, &c, &s);
    sws_setColorspaceDetails(sws_.get(), sws_getCoefficients(f->colorspace),
                             f->color_range == AVCOL_RANGE_JPEG ? 1 : 0, table, dstRange, b, c, s);
    swsColorspace_ = f->colorspace;
    swsRange_ = f->color_range;
  }
  const size_t bytes = static_cast<size_t>(w) * h * 3;
  std::shared_ptr<std::vector<std::uint8_t>> pixels;
  if (!pool_.empty() && pool_.back()->size() == bytes) {
    pixels = std::move(pool_.back());
    pool_.pop_back();
  } else {
    pool_.clear();
    pixels = std::make_shared<std::vector<std::uint8_t>>(bytes);
  }
  std::uint8_t* dst[4] = {pixels->data(), nullptr, nullptr, nullptr};
  int dstStride[4] = {w * 3, 0, 0, 0};
  sws_scale(sws_.get(), f->data, f->linesize, 0, f->height, dst, dstStride);
  ++stats_.framesConverted;
  out.number = n;
  out.time = index_.timeOf(n);
  out.width = w;
  out.height = h;
  out.rgb = std::move(pixels);
  return out;
}

void FrameDecoder::recycle(std::shared_ptr<const std::vector<std::uint8_t>>&& pixels) {
  // Sole owner: no one else can see the buffer, so handing it out as writable is safe (it was
  // created non-const by convert()).
  if (pixels && pixels.use_count() == 1 && pool_.size() < 4) {
    pool_.push_back(std::const_pointer_cast<std::vector<std::uint8_t>>(std::move(pixels)));
  }
}

std::string FrameDecoder::decode(std::int64_t first, std::int64_t last, int outW, int outH,
                                 const std::function<bool(std::int64_t)>& want,
                                 const std::function<void(VideoFrame)>& sink) {
  if (first < 0 || last >= index_.frameCount() || first > last) {
    return path_ + ": frame range " + std::to_string(first) + ".." + std::to_string(last) +
           " outside 0.." + std::to_string(index_.frameCount() - 1);
  }
  std::int64_t key = index_.keyframeAtOrBefore(first);
  for (int attempt = 0; attempt < 3; ++attempt) {
    // Continuing is cheaper than seeking when no keyframe lies between the decoder and `first`.
    const bool resume =
        attempt == 0 && !drained_ && lastOut_ >= 0 && lastOut_ < first && key <= lastOut_ + 1;
    if (!resume) {
      if (auto err = seekTo(key); !err.empty()) return err;
    }
    bool reachedLast = false, sawLast = false;
    while (!reachedLast) {
      int rc = avcodec_receive_frame(codec_.get(), frame_.get());
      if (rc == 0) {
        const std::int64_t pts =
            frame_->pts != AV_NOPTS_VALUE ? frame_->pts : frame_->best_effort_timestamp;
        const std::int64_t n = numberOf(pts);
        if (n >= 0) {
          lastOut_ = n;
          if (n >= first && n <= last && want(n)) {
            VideoFrame vf = convert(frame_.get(), n, outW, outH);
            if (!vf.rgb) {
              av_frame_unref(frame_.get());
              return path_ + ": cannot convert frame " + std::to_string(n) + " to RGB";
            }
            sink(std::move(vf));
          }
          sawLast = sawLast || n == last;
          reachedLast = n >= last;
        }
        av_frame_unref(frame_.get());
        continue;
      }
      if (rc == AVERROR_EOF) {
        drained_ = true;
        break;
      }
      if (rc != AVERROR(EAGAIN)) continue;  // a broken frame: the decoder goes on with the next
      if (demuxEof_) {
        avcodec_send_packet(codec_.get(), nullptr);  // drain what is buffered
        continue;
      }
      // The packet seekTo() read to see where the demuxer landed comes first.
      rc = pending_ ? 0 : av_read_frame(fmt_.get(), packet_.get());
      pending_ = false;
      if (rc < 0) {
        demuxEof_ = true;  // end of file, or a truncated/unreadable tail: drain what we have
        continue;
      }
      if (packet_->stream_index != index_.streamIndex()) {
        av_packet_unref(packet_.get());
        continue;
      }
      const std::int64_t n = numberOf(packet_->pts);
      // Nothing refers to a non-reference frame, so those before `first` need no decoding.
      codec_->skip_frame =
          skipNonReference_ && n >= 0 && n < first ? AVDISCARD_NONREF : AVDISCARD_DEFAULT;
      rc = avcodec_send_packet(codec_.get(), packet_.get());
      av_packet_unref(packet_.get());
      ++stats_.packetsSent;
      if (rc < 0 && rc != AVERROR(EAGAIN)) ++stats_.badPackets;  // corrupt: skip, keep going
    }
    if (sawLast) return {};
    // The frame did not come out (damaged data, or the container seeked imprecisely): start
    // from the keyframe before, then give up.
    if (key == 0) break;
    key = index_.keyframeAtOrBefore(key - 1);
    drained_ = true;
  }
  return path_ + ": frame " + std::to_string(last) +
         " could not be decoded (damaged data or undecodable stream)";
}

}  // namespace kicklab::video::detail
