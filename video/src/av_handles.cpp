#include "av_handles.h"

#include <filesystem>

#include "kicklab/video/libav_log.h"

namespace kicklab::video::detail {

std::string openInput(const std::string& path, InputContextPtr& out) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return path + ": no such file";
  if (std::filesystem::is_directory(path, ec)) return path + ": is a directory, not a video";
  // A FIFO or device would block or never end; a video is a file.
  if (!std::filesystem::is_regular_file(path, ec)) return path + ": not a regular file";
  if (std::filesystem::file_size(path, ec) == 0 && !ec) return path + ": empty file (0 bytes)";
  // What libav logs while opening explains a refusal; it is named in the error, not printed.
  LibavCapture log;
  const auto cause = [&log](int rc) {
    const std::string said = log.summary();
    return avErrorText(rc) + (said.empty() ? "" : " (" + said + ")");
  };
  AVFormatContext* raw = nullptr;
  int rc = avformat_open_input(&raw, path.c_str(), nullptr, nullptr);
  if (rc < 0) return path + ": cannot open as video: " + cause(rc);
  InputContextPtr ctx(raw);
  rc = avformat_find_stream_info(ctx.get(), nullptr);
  if (rc < 0) return path + ": cannot read stream info: " + cause(rc);
  out = std::move(ctx);
  return {};
}

std::string openDecoder(const AVStream* stream, int threads, CodecContextPtr& out) {
  const AVCodec* codec = avcodec_find_decoder(stream->codecpar->codec_id);
  if (codec == nullptr) {
    return std::string("no decoder for codec '") + avcodec_get_name(stream->codecpar->codec_id) +
           "' (stream " + std::to_string(stream->index) + ")";
  }
  CodecContextPtr ctx(avcodec_alloc_context3(codec));
  if (!ctx) return "out of memory allocating decoder";
  int rc = avcodec_parameters_to_context(ctx.get(), stream->codecpar);
  if (rc < 0) return "bad codec parameters (stream " + std::to_string(stream->index) + ")";
  ctx->thread_count = threads;
  ctx->pkt_timebase = stream->time_base;
  rc = avcodec_open2(ctx.get(), codec, nullptr);
  if (rc < 0) {
    return std::string("cannot open decoder '") + codec->name + "': " + avErrorText(rc);
  }
  out = std::move(ctx);
  return {};
}

}  // namespace kicklab::video::detail
