// The frame index cache file: little-endian binary, written to "<cache>.tmp" and renamed.
//   magic "KLVIDX02" | u64 video size | i64 video mtime (ns) | i32 stream | i32 tb num | i32 tb den
//   | u64 count | count × {i64 pts, i64 dts, i64 pos, i32 size, i32 decodeOrder, u8 key}
//   | u64 FNV-1a checksum of everything before it
// So a cache of N frames is exactly kHeaderBytes + N · kEntryBytes + 8 bytes, and N is at most
// the video's size in bytes (every frame is a packet of at least one byte): the reader knows
// the size to expect before it reads, and reads nothing else.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>

#include "kicklab/video/frame_index.h"

namespace kicklab::video {

namespace {

constexpr char kMagic[8] = {'K', 'L', 'V', 'I', 'D', 'X', '0', '2'};
constexpr size_t kHeaderBytes = sizeof kMagic + 8 + 8 + 4 * 3 + 8;
constexpr size_t kEntryBytes = 8 * 3 + 4 * 2 + 1;
constexpr size_t kChecksumBytes = 8;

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

// Owns a POSIX file descriptor.
struct Fd {
  int fd = -1;
  explicit Fd(int f) : fd(f) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

bool readExactly(int fd, std::string& out, size_t n) {
  out.resize(n);
  size_t got = 0;
  while (got < n) {
    const ssize_t r = ::read(fd, out.data() + got, n - got);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    got += static_cast<size_t>(r);
  }
  return true;
}

std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a named pipe";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// What to do with the cache file found at a path.
enum class CacheState {
  kUsed,       // read and valid: `out` holds it
  kAbsent,     // no file: build and write
  kStale,      // a valid cache of another version of the video: rebuild silently and rewrite
  kDamaged,    // ours but truncated or damaged: rebuild with a warning and rewrite
  kForbidden,  // not a regular file, unreadable, or not ours: rebuild, warn, leave it alone
};

CacheState readCache(const std::string& cachePath, const FileStamp& stamp, FrameIndex& out,
                     std::string& why) {
  // O_NONBLOCK: opening a named pipe must not wait for a writer; only a regular file is read.
  Fd f(::open(cachePath.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (f.fd < 0) {
    if (errno == ENOENT) return CacheState::kAbsent;
    why = std::strerror(errno);
    return CacheState::kForbidden;
  }
  struct stat st {};
  if (::fstat(f.fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    why = kindOf(st.st_mode);
    return CacheState::kForbidden;
  }
  const auto fileSize = static_cast<std::uint64_t>(st.st_size);
  if (fileSize == 0) return CacheState::kAbsent;
  std::string header;
  if (fileSize < sizeof kMagic || !readExactly(f.fd, header, sizeof kMagic) ||
      std::memcmp(header.data(), kMagic, sizeof kMagic) != 0) {
    why = "not a KickLab frame index cache";
    return CacheState::kForbidden;
  }
  if (fileSize < kHeaderBytes + kChecksumBytes) {
    why = "truncated (" + std::to_string(fileSize) + " bytes)";
    return CacheState::kDamaged;
  }
  std::string rest;
  if (!readExactly(f.fd, rest, kHeaderBytes - sizeof kMagic)) {
    why = "read error";
    return CacheState::kDamaged;
  }
  header += rest;
  std::uint64_t count = 0;
  std::memcpy(&count, header.data() + kHeaderBytes - 8, 8);
  // The bound keeps the expected size from overflowing and refuses absurd counts unread.
  if (count == 0 || count > stamp.size || count > (1ull << 40)) {
    why = "damaged (frame count " + std::to_string(count) + ")";
    return CacheState::kDamaged;
  }
  const std::uint64_t expected = kHeaderBytes + count * kEntryBytes + kChecksumBytes;
  if (fileSize != expected) {
    why = (fileSize < expected ? "truncated (" : "damaged (") + std::to_string(fileSize) +
          " bytes, " + std::to_string(expected) + " expected for " + std::to_string(count) +
          " frames)";
    return CacheState::kDamaged;
  }
  if (!readExactly(f.fd, rest, static_cast<size_t>(expected - kHeaderBytes))) {
    why = "read error";
    return CacheState::kDamaged;
  }
  std::string body = header + rest.substr(0, rest.size() - kChecksumBytes);
  std::uint64_t sum = 0;
  std::memcpy(&sum, rest.data() + rest.size() - kChecksumBytes, kChecksumBytes);
  if (fnv1a(body) != sum) {
    why = "damaged (checksum mismatch)";
    return CacheState::kDamaged;
  }
  Reader r{body, sizeof kMagic};
  FileStamp s;
  std::int32_t stream = 0, num = 0, den = 0;
  r.get(s.size), r.get(s.mtimeNs), r.get(stream), r.get(num), r.get(den), r.get(count);
  if (s.size != stamp.size || s.mtimeNs != stamp.mtimeNs) return CacheState::kStale;
  if (num <= 0 || den <= 0 || stream < 0) {
    why = "damaged (time base " + std::to_string(num) + "/" + std::to_string(den) + ")";
    return CacheState::kDamaged;
  }
  // Entries as buildFrameIndex makes them: presentation order (pts never decreasing) and
  // timestamps far from the int64 limits, so differences of them cannot overflow.
  constexpr std::int64_t kMaxTimestamp = std::int64_t{1} << 52;
  std::vector<FrameIndexEntry> entries(count);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    auto& e = entries[i];
    std::uint8_t key = 0;
    r.get(e.pts), r.get(e.dts), r.get(e.pos), r.get(e.size), r.get(e.decodeOrder), r.get(key);
    e.keyframe = key != 0;
    if (e.pts < -kMaxTimestamp || e.pts > kMaxTimestamp || e.dts < -kMaxTimestamp ||
        e.dts > kMaxTimestamp || (i > 0 && e.pts < entries[i - 1].pts) || e.size < 0) {
      why = "damaged (frame " + std::to_string(i) + ": timestamps out of order or out of range)";
      return CacheState::kDamaged;
    }
  }
  out = FrameIndex(stream, num, den, std::move(entries));
  return CacheState::kUsed;
}

// "" or why the cache could not be written.
std::string writeCache(const std::string& cachePath, const FileStamp& stamp,
                       const FrameIndex& index) {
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
    Fd f(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0644));
    if (f.fd < 0) return std::string("cannot create ") + tmp + ": " + std::strerror(errno);
    size_t done = 0;
    while (done < out.size()) {
      const ssize_t w = ::write(f.fd, out.data() + done, out.size() - done);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        const std::string err = std::strerror(errno);
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        return "cannot write " + tmp + ": " + err;
      }
      done += static_cast<size_t>(w);
    }
  }
  if (::rename(tmp.c_str(), cachePath.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return "cannot replace it: " + err;
  }
  return {};
}

}  // namespace

Result<FrameIndex> loadOrBuildFrameIndex(const std::string& videoPath, const std::string& cachePath,
                                         bool* fromCache, const ProblemCallback& onProblem) {
  if (fromCache != nullptr) *fromCache = false;
  const auto warn = [&](const std::string& what) {
    if (onProblem) onProblem(cachePath + ": frame index cache: " + what);
  };
  FileStamp stamp;
  if (!stampOf(videoPath, stamp)) return Error{videoPath + ": no such file"};
  FrameIndex cached;
  std::string why;
  const CacheState state = readCache(cachePath, stamp, cached, why);
  if (state == CacheState::kUsed) {
    if (fromCache != nullptr) *fromCache = true;
    return cached;
  }
  if (state == CacheState::kDamaged) warn(why + "; ignored and rebuilt");
  if (state == CacheState::kForbidden) warn(why + "; not used, not overwritten");
  auto built = buildFrameIndex(videoPath);
  if (built && state != CacheState::kForbidden) {
    if (auto err = writeCache(cachePath, stamp, *built); !err.empty()) warn("not saved: " + err);
  }
  return built;
}

}  // namespace kicklab::video
