// The frame index cache file: little-endian binary, written to "<cache>.tmp" and renamed.
//   magic "KLVIDX02" | u64 video size | i64 video mtime (ns) | i32 stream | i32 tb num | i32 tb den
//   | u64 count | count × {i64 pts, i64 dts, i64 pos, i32 size, i32 decodeOrder, u8 key}
//   | u64 FNV-1a checksum of everything before it

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "kicklab/video/frame_index.h"

namespace kicklab::video {

namespace {

constexpr char kMagic[8] = {'K', 'L', 'V', 'I', 'D', 'X', '0', '2'};

struct FileStamp {
  std::uint64_t size = 0;
  std::int64_t mtimeNs = 0;
};

bool stampOf(const std::string& path, FileStamp& out) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return false;
  const auto mtime = std::filesystem::last_write_time(path, ec);
  if (ec) return false;
  out.size = size;
  out.mtimeNs =
      std::chrono::duration_cast<std::chrono::nanoseconds>(mtime.time_since_epoch()).count();
  return true;
}

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

template <typename T>
void put(std::string& out, T v) {
  char buf[sizeof(T)];
  std::memcpy(buf, &v, sizeof(T));
  out.append(buf, sizeof(T));
}

struct Reader {
  const std::string& in;
  size_t at = 0;
  template <typename T>
  bool get(T& v) {
    if (in.size() - at < sizeof(T)) return false;
    std::memcpy(&v, in.data() + at, sizeof(T));
    at += sizeof(T);
    return true;
  }
};

bool readCache(const std::string& cachePath, const FileStamp& stamp, FrameIndex& out) {
  std::ifstream f(cachePath, std::ios::binary);
  if (!f) return false;
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (bytes.size() < sizeof kMagic + 8 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    return false;
  }
  std::uint64_t sum = 0;
  std::memcpy(&sum, bytes.data() + bytes.size() - 8, 8);
  const std::string body = bytes.substr(0, bytes.size() - 8);
  if (fnv1a(body) != sum) return false;
  Reader r{body, sizeof kMagic};
  FileStamp s;
  std::int32_t stream = 0, num = 0, den = 0;
  std::uint64_t count = 0;
  if (!r.get(s.size) || !r.get(s.mtimeNs) || !r.get(stream) || !r.get(num) || !r.get(den) ||
      !r.get(count)) {
    return false;
  }
  if (s.size != stamp.size || s.mtimeNs != stamp.mtimeNs || num <= 0 || den <= 0) return false;
  constexpr size_t kEntryBytes = 8 * 3 + 4 * 2 + 1;
  if (count == 0 || (body.size() - r.at) != count * kEntryBytes) return false;
  std::vector<FrameIndexEntry> entries(count);
  for (auto& e : entries) {
    std::uint8_t key = 0;
    r.get(e.pts), r.get(e.dts), r.get(e.pos), r.get(e.size), r.get(e.decodeOrder), r.get(key);
    e.keyframe = key != 0;
  }
  out = FrameIndex(stream, num, den, std::move(entries));
  return true;
}

void writeCache(const std::string& cachePath, const FileStamp& stamp, const FrameIndex& index) {
  std::string out(kMagic, sizeof kMagic);
  put(out, stamp.size);
  put(out, stamp.mtimeNs);
  put<std::int32_t>(out, index.streamIndex());
  put<std::int32_t>(out, index.timeBaseNum());
  put<std::int32_t>(out, index.timeBaseDen());
  put<std::uint64_t>(out, static_cast<std::uint64_t>(index.frameCount()));
  for (const auto& e : index.entries()) {
    put(out, e.pts), put(out, e.dts), put(out, e.pos), put(out, e.size), put(out, e.decodeOrder);
    put<std::uint8_t>(out, e.keyframe ? 1 : 0);
  }
  put(out, fnv1a(out));
  const std::string tmp = cachePath + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) return;
    f.write(out.data(), static_cast<std::streamsize>(out.size()));
    if (!f) return;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, cachePath, ec);
  if (ec) std::filesystem::remove(tmp, ec);
}

}  // namespace

Result<FrameIndex> loadOrBuildFrameIndex(const std::string& videoPath, const std::string& cachePath,
                                         bool* fromCache) {
  if (fromCache != nullptr) *fromCache = false;
  FileStamp stamp;
  if (!stampOf(videoPath, stamp)) return Error{videoPath + ": no such file"};
  FrameIndex cached;
  if (readCache(cachePath, stamp, cached)) {
    if (fromCache != nullptr) *fromCache = true;
    return cached;
  }
  auto built = buildFrameIndex(videoPath);
  if (built) writeCache(cachePath, stamp, *built);
  return built;
}

}  // namespace kicklab::video
