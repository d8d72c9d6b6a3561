// libFuzzer target: any bytes as the frame index cache of a video must give the index (from the
// cache, or rebuilt from the video) without a crash, hang, leak or UB (issue 14).
// The first byte picks the mode: even = the bytes are the whole cache file (magic, checksum and
// stamp are tested); odd = the rest is placed after a valid magic and the stamp of the clip and
// followed by its valid FNV-1a checksum, so that the stream/time base/entry parsing is reached
// (layout in video/src/frame_index_cache.cpp). The clip (8 frames, 64x64) is encoded once at start.

#include <unistd.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "kicklab/video/frame_index.h"
#include "kicklab/video/video_encoder.h"

namespace {
namespace fs = std::filesystem;

fs::path gDir;
std::string gClip;

template <typename T>
void put(std::string& out, T v) {
  char buf[sizeof(T)];
  std::memcpy(buf, &v, sizeof(T));
  out.append(buf, sizeof(T));
}

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  gDir = fs::temp_directory_path() / ("kicklab-index-fuzz-" + std::to_string(::getpid()));
  fs::create_directories(gDir);
  gClip = (gDir / "clip.mp4").string();
  kicklab::video::EncoderSettings s;
  s.width = 64;
  s.height = 64;
  s.gop = 3;
  s.preset = "ultrafast";
  s.threads = 1;
  s.audioSampleRate = 0;
  auto enc = kicklab::video::VideoEncoder::open(gClip, s);
  if (!enc) std::abort();
  std::vector<std::uint8_t> rgb(64 * 64 * 3);
  for (int k = 0; k < 8; ++k) {
    for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i * k);
    if (!enc->addFrame(rgb.data(), 64 * 3)) std::abort();
  }
  if (!enc->finish()) std::abort();
  std::atexit([] {
    std::error_code ec;
    fs::remove_all(gDir, ec);
  });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string cache;
  if (size > 0 && (data[0] & 1) != 0) {
    cache = "KLVIDX02";
    put<std::uint64_t>(cache, fs::file_size(gClip));
    put<std::int64_t>(cache, std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 fs::last_write_time(gClip).time_since_epoch())
                                 .count());
    cache.append(reinterpret_cast<const char*>(data) + 1, size - 1);
    put(cache, fnv1a(cache));
  } else {
    cache.assign(reinterpret_cast<const char*>(data), size);
  }
  const std::string cachePath = (gDir / "clip.idx").string();
  {
    std::ofstream f(cachePath, std::ios::binary | std::ios::trunc);
    f.write(cache.data(), static_cast<std::streamsize>(cache.size()));
  }
  const auto index = kicklab::video::loadOrBuildFrameIndex(gClip, cachePath);
  if (!index) std::abort();  // the clip is valid: a bad cache is rebuilt, never an error
  // What `replay frame` and the sync ask of an index.
  const std::int64_t n = index->frameCount();
  if (n > 0) {
    (void)index->timeOf(n - 1);
    (void)index->frameAt(index->timeOf(n / 2));
    (void)index->keyframeAtOrBefore(n - 1);
  }
  (void)index->durationSeconds();
  (void)index->isVariableFrameRate();
  return 0;
}
