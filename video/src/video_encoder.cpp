#include "kicklab/video/video_encoder.h"

#include <algorithm>
#include <vector>

#include "av_handles.h"

extern "C" {
#include <libavutil/opt.h>
}

namespace kicklab::video {

using namespace detail;

struct VideoEncoder::Impl {
  std::string path;
  EncoderSettings settings;
  OutputContextPtr out;
  CodecContextPtr videoCodec, audioCodec;
  AVStream* videoStream = nullptr;
  AVStream* audioStream = nullptr;
  SwsPtr sws;
  FramePtr videoFrame, audioFrame;
  PacketPtr packet;
  std::vector<float> pendingAudio;
  std::int64_t frames = 0, samples = 0, audioPts = 0;
  bool failed = false, finished = false;

  Error fail(const std::string& what) {
    failed = true;
    return Error{path + ": " + what};
  }

  // Sends `frame` (nullptr = flush) and writes every packet the encoder returns.
  std::string encode(AVCodecContext* codec, AVStream* stream, AVFrame* frame) {
    int rc = avcodec_send_frame(codec, frame);
    if (rc < 0) return "encoder rejected input: " + avErrorText(rc);
    for (;;) {
      rc = avcodec_receive_packet(codec, packet.get());
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return {};
      if (rc < 0) return "encoding failed: " + avErrorText(rc);
      av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      rc = av_interleaved_write_frame(out.get(), packet.get());
      if (rc < 0) return "writing packet failed: " + avErrorText(rc);
    }
  }

  std::string encodeAudioFrames(bool flushPartial) {
    const auto frameSize = static_cast<std::size_t>(audioCodec->frame_size);
    std::size_t used = 0;
    while (pendingAudio.size() - used >= frameSize ||
           (flushPartial && pendingAudio.size() > used)) {
      const std::size_t n = std::min(frameSize, pendingAudio.size() - used);
      if (av_frame_make_writable(audioFrame.get()) < 0) return "audio frame not writable";
      audioFrame->nb_samples = static_cast<int>(n);
      std::copy_n(pendingAudio.data() + used, n, reinterpret_cast<float*>(audioFrame->data[0]));
      audioFrame->pts = audioPts;
      audioPts += static_cast<std::int64_t>(n);
      used += n;
      if (auto err = encode(audioCodec.get(), audioStream, audioFrame.get()); !err.empty()) {
        return err;
      }
    }
    pendingAudio.erase(pendingAudio.begin(), pendingAudio.begin() + static_cast<long>(used));
    return {};
  }
};

VideoEncoder::VideoEncoder(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VideoEncoder::VideoEncoder(VideoEncoder&&) noexcept = default;
VideoEncoder& VideoEncoder::operator=(VideoEncoder&&) noexcept = default;
VideoEncoder::~VideoEncoder() = default;

Result<VideoEncoder> VideoEncoder::open(const std::string& path, const EncoderSettings& s) {
  auto fail = [&](const std::string& what) { return Error{path + ": " + what}; };
  if (s.width <= 0 || s.height <= 0 || s.width % 2 != 0 || s.height % 2 != 0) {
    return fail("frame size must be positive and even, got " + std::to_string(s.width) + "x" +
                std::to_string(s.height));
  }
  if (s.fps <= 0 || s.gop <= 0) return fail("fps and gop must be positive");
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->settings = s;

  AVFormatContext* raw = nullptr;
  int rc = avformat_alloc_output_context2(&raw, nullptr, "mp4", path.c_str());
  if (rc < 0 || raw == nullptr) return fail("cannot create MP4 muxer: " + avErrorText(rc));
  impl->out.reset(raw);
  const bool globalHeader = (raw->oformat->flags & AVFMT_GLOBALHEADER) != 0;

  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if (h264 == nullptr) return fail("libavcodec has no libx264 encoder");
  impl->videoCodec.reset(avcodec_alloc_context3(h264));
  AVCodecContext* vc = impl->videoCodec.get();
  vc->width = s.width;
  vc->height = s.height;
  vc->time_base = AVRational{1, s.fps};
  vc->framerate = AVRational{s.fps, 1};
  vc->pix_fmt = AV_PIX_FMT_YUV420P;
  vc->gop_size = s.gop;
  vc->keyint_min = s.gop;
  vc->max_b_frames = s.maxBFrames;
  vc->thread_count = s.threads;
  if (globalHeader) vc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(vc->priv_data, "preset", s.preset.c_str(), 0);
  av_opt_set(vc->priv_data, "crf", std::to_string(s.crf).c_str(), 0);
  rc = avcodec_open2(vc, h264, nullptr);
  if (rc < 0) return fail("cannot open libx264: " + avErrorText(rc));
  impl->videoStream = avformat_new_stream(raw, nullptr);
  if (impl->videoStream == nullptr) return fail("cannot add video stream");
  impl->videoStream->time_base = vc->time_base;
  impl->videoStream->avg_frame_rate = vc->framerate;
  avcodec_parameters_from_context(impl->videoStream->codecpar, vc);

  if (s.audioSampleRate > 0) {
    const AVCodec* aac = avcodec_find_encoder(AV_CODEC_ID_AAC);
    if (aac == nullptr) return fail("libavcodec has no AAC encoder");
    impl->audioCodec.reset(avcodec_alloc_context3(aac));
    AVCodecContext* ac = impl->audioCodec.get();
    ac->sample_fmt = AV_SAMPLE_FMT_FLTP;
    ac->sample_rate = s.audioSampleRate;
    av_channel_layout_default(&ac->ch_layout, 1);
    ac->bit_rate = s.audioBitRate;
    ac->time_base = AVRational{1, s.audioSampleRate};
    if (globalHeader) ac->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    rc = avcodec_open2(ac, aac, nullptr);
    if (rc < 0) return fail("cannot open AAC encoder: " + avErrorText(rc));
    impl->audioStream = avformat_new_stream(raw, nullptr);
    if (impl->audioStream == nullptr) return fail("cannot add audio stream");
    impl->audioStream->time_base = ac->time_base;
    avcodec_parameters_from_context(impl->audioStream->codecpar, ac);
    impl->audioFrame.reset(av_frame_alloc());
    impl->audioFrame->format = ac->sample_fmt;
    impl->audioFrame->sample_rate = ac->sample_rate;
    impl->audioFrame->nb_samples = ac->frame_size;
    av_channel_layout_copy(&impl->audioFrame->ch_layout, &ac->ch_layout);
    if (av_frame_get_buffer(impl->audioFrame.get(), 0) < 0) return fail("out of memory");
  }

  impl->videoFrame.reset(av_frame_alloc());
  impl->videoFrame->format = vc->pix_fmt;
  impl->videoFrame->width = s.width;
  impl->videoFrame->height = s.height;
  if (av_frame_get_buffer(impl->videoFrame.get(), 0) < 0) return fail("out of memory");
  impl->packet.reset(av_packet_alloc());
  impl->sws.reset(sws_getContext(s.width, s.height, AV_PIX_FMT_RGB24, s.width, s.height,
                                 AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr, nullptr, nullptr));
  if (!impl->sws || !impl->packet) return fail("out of memory");

  rc = avio_open(&raw->pb, path.c_str(), AVIO_FLAG_WRITE);
  if (rc < 0) return fail("cannot create file: " + avErrorText(rc));
  rc = avformat_write_header(raw, nullptr);
  if (rc < 0) return fail("cannot write MP4 header: " + avErrorText(rc));
  return VideoEncoder(std::move(impl));
}

Status VideoEncoder::addFrame(const std::uint8_t* rgb24, int strideBytes) {
  Impl& m = *impl_;
  if (m.failed || m.finished) return m.fail("addFrame after an error or finish()");
  if (rgb24 == nullptr || strideBytes < m.settings.width * 3) {
    return m.fail("addFrame: null frame or stride below width*3");
  }
  if (av_frame_make_writable(m.videoFrame.get()) < 0) return m.fail("video frame not writable");
  const std::uint8_t* src[1] = {rgb24};
  const int srcStride[1] = {strideBytes};
  sws_scale(m.sws.get(), src, srcStride, 0, m.settings.height, m.videoFrame->data,
            m.videoFrame->linesize);
  m.videoFrame->pts = m.frames;
  if (auto err = m.encode(m.videoCodec.get(), m.videoStream, m.videoFrame.get()); !err.empty()) {
    return m.fail("frame " + std::to_string(m.frames) + ": " + err);
  }
  ++m.frames;
  return Ok{};
}

Status VideoEncoder::addAudio(const float* mono, std::size_t count) {
  Impl& m = *impl_;
  if (m.failed || m.finished) return m.fail("addAudio after an error or finish()");
  if (!m.audioCodec) return m.fail("addAudio: encoder was opened without audio");
  if (count == 0) return Ok{};
  if (mono == nullptr) return m.fail("addAudio: null samples");
  m.pendingAudio.insert(m.pendingAudio.end(), mono, mono + count);
  m.samples += static_cast<std::int64_t>(count);
  if (auto err = m.encodeAudioFrames(false); !err.empty()) return m.fail("audio: " + err);
  return Ok{};
}

Status VideoEncoder::finish() {
  Impl& m = *impl_;
  if (m.failed || m.finished) return m.fail("finish after an error or finish()");
  if (auto err = m.encode(m.videoCodec.get(), m.videoStream, nullptr); !err.empty()) {
    return m.fail("flushing video: " + err);
  }
  if (m.audioCodec) {
    if (auto err = m.encodeAudioFrames(true); !err.empty()) return m.fail("audio: " + err);
    if (auto err = m.encode(m.audioCodec.get(), m.audioStream, nullptr); !err.empty()) {
      return m.fail("flushing audio: " + err);
    }
  }
  const int rc = av_write_trailer(m.out.get());
  if (rc < 0) return m.fail("cannot write MP4 trailer: " + avErrorText(rc));
  m.finished = true;
  m.out.reset();
  return Ok{};
}

std::int64_t VideoEncoder::framesWritten() const {
  return impl_->frames;
}
std::int64_t VideoEncoder::samplesWritten() const {
  return impl_->samples;
}

}  // namespace kicklab::video
