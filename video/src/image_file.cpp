#include "kicklab/video/image_file.h"

#include <algorithm>
#include <cctype>
#include <fstream>

#include "av_handles.h"

namespace kicklab::video {

using namespace detail;

namespace {

std::string lowerExtension(const std::string& path) {
  const auto dot = path.rfind('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

Status writeBytes(const std::string& path, const char* data, size_t size) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) return Error{path + ": cannot create file"};
  f.write(data, static_cast<std::streamsize>(size));
  f.close();
  if (!f) return Error{path + ": write failed"};
  return Ok{};
}

Status writePpm(const VideoFrame& frame, const std::string& path) {
  std::string out =
      "P6\n" + std::to_string(frame.width) + " " + std::to_string(frame.height) + "\n255\n";
  out.append(reinterpret_cast<const char*>(frame.data()),
             static_cast<size_t>(frame.stride()) * static_cast<size_t>(frame.height));
  return writeBytes(path, out.data(), out.size());
}

Status writePng(const VideoFrame& frame, const std::string& path) {
  const AVCodec* png = avcodec_find_encoder(AV_CODEC_ID_PNG);
  if (png == nullptr) return Error{path + ": libavcodec has no PNG encoder"};
  CodecContextPtr codec(avcodec_alloc_context3(png));
  FramePtr f(av_frame_alloc());
  PacketPtr pkt(av_packet_alloc());
  if (!codec || !f || !pkt) return Error{path + ": out of memory"};
  codec->width = frame.width;
  codec->height = frame.height;
  codec->pix_fmt = AV_PIX_FMT_RGB24;
  codec->time_base = AVRational{1, 1};
  int rc = avcodec_open2(codec.get(), png, nullptr);
  if (rc < 0) return Error{path + ": cannot open PNG encoder: " + avErrorText(rc)};
  f->format = AV_PIX_FMT_RGB24;
  f->width = frame.width;
  f->height = frame.height;
  if (av_frame_get_buffer(f.get(), 0) < 0) return Error{path + ": out of memory"};
  for (int y = 0; y < frame.height; ++y) {
    std::copy_n(frame.data() + static_cast<size_t>(y) * frame.stride(), frame.stride(),
                f->data[0] + static_cast<ptrdiff_t>(y) * f->linesize[0]);
  }
  f->pts = 0;
  rc = avcodec_send_frame(codec.get(), f.get());
  if (rc >= 0) rc = avcodec_send_frame(codec.get(), nullptr);
  if (rc < 0) return Error{path + ": PNG encoding failed: " + avErrorText(rc)};
  rc = avcodec_receive_packet(codec.get(), pkt.get());
  if (rc < 0) return Error{path + ": PNG encoding failed: " + avErrorText(rc)};
  return writeBytes(path, reinterpret_cast<const char*>(pkt->data), static_cast<size_t>(pkt->size));
}

}  // namespace

Status writeImage(const VideoFrame& frame, const std::string& path) {
  if (!frame.rgb || frame.width <= 0 || frame.height <= 0 ||
      frame.rgb->size() < static_cast<size_t>(frame.stride()) * frame.height) {
    return Error{path + ": no frame to write"};
  }
  const std::string ext = lowerExtension(path);
  if (ext == "ppm") return writePpm(frame, path);
  if (ext == "png") return writePng(frame, path);
  return Error{path + ": unknown image format '." + ext + "' (use .png or .ppm)"};
}

}  // namespace kicklab::video
