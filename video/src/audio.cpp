#include "kicklab/video/audio.h"

#include <cmath>

#include "av_handles.h"

namespace kicklab::video {

using namespace detail;

Result<AudioTrack> decodeAudioMono(const std::string& path, int sampleRate) {
  if (sampleRate < 1000 || sampleRate > 384000) {
    return Error{path + ": audio sample rate " + std::to_string(sampleRate) + " Hz out of range"};
  }
  InputContextPtr fmt;
  if (auto err = openInput(path, fmt); !err.empty()) return Error{err};
  const int as = av_find_best_stream(fmt.get(), AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0);
  if (as < 0) return Error{path + ": no audio stream"};
  const int vs = av_find_best_stream(fmt.get(), AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  for (unsigned i = 0; i < fmt->nb_streams; ++i) {
    if (static_cast<int>(i) != as) fmt->streams[i]->discard = AVDISCARD_ALL;
  }
  AVStream* stream = fmt->streams[as];
  CodecContextPtr codec;
  if (auto err = openDecoder(stream, 1, codec); !err.empty()) return Error{path + ": " + err};

  AVChannelLayout mono = AV_CHANNEL_LAYOUT_MONO;
  SwrPtr swr;
  PacketPtr pkt(av_packet_alloc());
  FramePtr frame(av_frame_alloc());
  if (!pkt || !frame) return Error{path + ": out of memory"};

  AudioTrack track;
  track.sampleRate = sampleRate;
  bool first = true;
  std::vector<float> chunk;
  auto consume = [&](AVFrame* f) -> std::string {
    if (!swr) {
      SwrContext* raw = nullptr;
      if (swr_alloc_set_opts2(&raw, &mono, AV_SAMPLE_FMT_FLT, sampleRate, &f->ch_layout,
                              static_cast<AVSampleFormat>(f->format), f->sample_rate, 0,
                              nullptr) < 0) {
        return "cannot set up resampler";
      }
      swr.reset(raw);
      if (swr_init(swr.get()) < 0) return "cannot initialise resampler";
    }
    if (first) {
      const std::int64_t pts = f->pts != AV_NOPTS_VALUE ? f->pts : f->best_effort_timestamp;
      const double audioStart = pts != AV_NOPTS_VALUE ? pts * av_q2d(stream->time_base) : 0.0;
      double videoStart = 0.0;
      if (vs >= 0 && fmt->streams[vs]->start_time != AV_NOPTS_VALUE) {
        videoStart = fmt->streams[vs]->start_time * av_q2d(fmt->streams[vs]->time_base);
      } else if (vs < 0) {
        videoStart = audioStart;
      }
      track.startTime = audioStart - videoStart;
      first = false;
    }
    const int room = swr_get_out_samples(swr.get(), f ? f->nb_samples : 0);
    chunk.resize(static_cast<size_t>(std::max(room, 0)));
    auto* out = reinterpret_cast<std::uint8_t*>(chunk.data());
    const int n = swr_convert(swr.get(), &out, room,
                              f ? const_cast<const std::uint8_t**>(f->extended_data) : nullptr,
                              f ? f->nb_samples : 0);
    if (n < 0) return "resampling failed";
    track.samples.insert(track.samples.end(), chunk.begin(), chunk.begin() + n);
    return {};
  };

  bool eof = false;
  for (;;) {
    int rc = avcodec_receive_frame(codec.get(), frame.get());
    if (rc == 0) {
      if (auto err = consume(frame.get()); !err.empty()) return Error{path + ": " + err};
      av_frame_unref(frame.get());
      continue;
    }
    if (rc == AVERROR_EOF) break;
    if (rc != AVERROR(EAGAIN)) continue;  // a damaged frame: skip it
    if (eof) {
      avcodec_send_packet(codec.get(), nullptr);
      continue;
    }
    rc = av_read_frame(fmt.get(), pkt.get());
    if (rc < 0) {
      eof = true;
      continue;
    }
    if (pkt->stream_index == as) avcodec_send_packet(codec.get(), pkt.get());
    av_packet_unref(pkt.get());
  }
  if (swr) {
    if (auto err = consume(nullptr); !err.empty()) return Error{path + ": " + err};
  }
  if (track.samples.empty()) return Error{path + ": audio stream has no decodable samples"};
  return track;
}

Result<AudioTrack> decodeAudioMono(const Recording& recording, int sampleRate) {
  if (recording.chapterCount() == 0) return Error{"recording: no chapter"};
  AudioTrack joined;
  for (const Chapter& c : recording.chapters()) {
    auto track = decodeAudioMono(c.path, sampleRate);
    if (!track) return Error{track.error()};
    if (&c == &recording.chapters().front()) {
      joined = std::move(*track);
      continue;
    }
    // Sample positions from the chapter's place on the joined clock, not from the length of
    // what came before: the cut stays where the video has it.
    const double at = c.startSeconds + track->startTime - joined.startTime;
    const auto pos = static_cast<std::int64_t>(std::llround(at * sampleRate));
    std::int64_t skip = 0;
    if (pos < 0) {
      skip = -pos;
      joined.samples.clear();
    } else {
      joined.samples.resize(static_cast<size_t>(pos), 0.0f);
    }
    if (skip < static_cast<std::int64_t>(track->samples.size()))
      joined.samples.insert(joined.samples.end(), track->samples.begin() + skip,
                            track->samples.end());
  }
  return joined;
}

}  // namespace kicklab::video
