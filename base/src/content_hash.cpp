#include "kicklab/base/content_hash.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <xxhash.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace kicklab::base {
namespace {

// An open regular file, closed on scope exit.
struct OpenFile {
  int fd = -1;
  std::uint64_t size = 0;
  ~OpenFile() {
    if (fd >= 0) ::close(fd);
  }
};

Status openRegular(const std::filesystem::path& path, OpenFile& f) {
  f.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (f.fd < 0) return Error{path.string() + ": cannot open file (" + std::strerror(errno) + ")"};
  struct stat st {};
  if (::fstat(f.fd, &st) != 0 || !S_ISREG(st.st_mode))
    return Error{path.string() + ": not a regular file"};
  f.size = static_cast<std::uint64_t>(st.st_size);
  return Ok{};
}

// Reads up to `n` bytes at `offset`; the count read, or -1 with errno set.
long readAt(int fd, char* buffer, std::size_t n, std::uint64_t offset) {
  std::size_t done = 0;
  while (done < n) {
    const ssize_t got = ::pread(fd, buffer + done, n - done, static_cast<off_t>(offset + done));
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) return -1;
    if (got == 0) break;
    done += static_cast<std::size_t>(got);
  }
  return static_cast<long>(done);
}

Error readFailed(const std::filesystem::path& path) {
  return Error{path.string() + ": read failed (" + std::strerror(errno) + ")"};
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

Result<std::string> contentHash(const std::filesystem::path& path) {
  OpenFile f;
  if (auto s = openRegular(path, f); !s) return Error{s.error()};
  ::posix_fadvise(f.fd, 0, 0, POSIX_FADV_SEQUENTIAL);
  const std::unique_ptr<XXH3_state_t, decltype(&XXH3_freeState)> state(XXH3_createState(),
                                                                       &XXH3_freeState);
  if (!state || XXH3_128bits_reset(state.get()) == XXH_ERROR)
    return Error{path.string() + ": cannot set up the content hash"};
  constexpr std::size_t kChunk = std::size_t{1} << 20;
  // Not zeroed: every byte hashed was read first.
  const auto buffer = std::make_unique_for_overwrite<char[]>(kChunk);
  for (std::uint64_t offset = 0;;) {
    const long got = readAt(f.fd, buffer.get(), kChunk, offset);
    if (got < 0) return readFailed(path);
    if (got == 0) break;
    XXH3_128bits_update(state.get(), buffer.get(), static_cast<std::size_t>(got));
    offset += static_cast<std::uint64_t>(got);
  }
  const XXH128_hash_t h = XXH3_128bits_digest(state.get());
  return hex(h.high64) + hex(h.low64);
}

std::string contentHash(std::string_view bytes) {
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  return hex(h.high64) + hex(h.low64);
}

Result<std::string> sampledFingerprint(const std::filesystem::path& path) {
  OpenFile f;
  if (auto s = openRegular(path, f); !s) return Error{s.error()};
  std::uint64_t h = 1469598103934665603ULL;
  const auto mix = [&h](const char* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      h = (h ^ static_cast<unsigned char>(p[i])) * 1099511628211ULL;
  };
  const std::uint64_t size = f.size;
  mix(reinterpret_cast<const char*>(&size), sizeof size);
  constexpr std::uint64_t kChunk = 1 << 20;
  std::vector<char> buffer(kChunk);
  long got = readAt(f.fd, buffer.data(), static_cast<std::size_t>(std::min(size, kChunk)), 0);
  if (got < 0) return readFailed(path);
  mix(buffer.data(), static_cast<std::size_t>(got));
  if (size > kChunk) {
    const std::uint64_t tail = std::min(size - kChunk, kChunk);
    got = readAt(f.fd, buffer.data(), static_cast<std::size_t>(tail), size - tail);
    if (got < 0) return readFailed(path);
    mix(buffer.data(), static_cast<std::size_t>(got));
  }
  return hex(h);
}

Result<bool> sameContent(const std::filesystem::path& path, const std::string& stored) {
  auto h = stored.size() == 16 ? sampledFingerprint(path) : contentHash(path);
  if (!h) return Error{h.error()};
  return *h == stored;
}

}  // namespace kicklab::base
