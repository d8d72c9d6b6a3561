#include "clips.h"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace kicklab::video::testing {

namespace {

struct ScratchDir {
  std::string path;
  ScratchDir() {
    auto base = std::filesystem::temp_directory_path() /
                ("kicklab_video_tests_" + std::to_string(::getpid()));
    std::filesystem::create_directories(base);
    path = base.string();
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

std::string run(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) {
    status = -1;
    return out;
  }
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  status = ::pclose(p);
  return out;
}

}  // namespace

bool haveFfmpeg() {
  static const bool have = std::system("ffmpeg -version > /dev/null 2>&1") == 0;
  return have;
}

const std::string& scratchDir() {
  static ScratchDir dir;
  return dir.path;
}

bool runFfmpeg(const std::string& args) {
  return std::system(("ffmpeg -nostdin -y -loglevel error " + args).c_str()) == 0;
}

std::string makeClip(const std::string& name, const std::string& ffmpegArgs) {
  // Clips are shared by every test process of this build (ctest runs each test on its own):
  // named after a hash of their arguments, written under a temporary name and renamed. One
  // process at a time makes them (a lock file): x264 with threads is not bit-exact from run to
  // run, so a second encode renamed over the first would change a clip under a running test.
  static std::mutex mutex;
  std::lock_guard lock(mutex);
  const std::filesystem::path dir = std::filesystem::path(KICKLAB_BINARY_DIR) / "tests/video/clips";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const int lockFd = ::open((dir / ".lock").c_str(), O_RDWR | O_CREAT, 0644);
  if (lockFd < 0 || ::flock(lockFd, LOCK_EX) != 0) {
    if (lockFd >= 0) ::close(lockFd);
    return "";
  }
  struct Unlock {
    int fd;
    ~Unlock() { ::close(fd); }  // closing releases the lock
  } unlock{lockFd};
  const auto tag = std::hash<std::string>{}(ffmpegArgs)&0xffffffffu;
  const std::string path = (dir / (std::to_string(tag) + "_" + name)).string();
  if (std::filesystem::exists(path, ec)) return path;
  const auto dot = name.rfind('.');
  const std::string tmp = path + ".tmp" + std::to_string(::getpid()) +
                          (dot == std::string::npos ? "" : name.substr(dot));
  if (!runFfmpeg(ffmpegArgs + " " + tmp)) {
    std::filesystem::remove(tmp, ec);
    return "";
  }
  std::filesystem::rename(tmp, path, ec);
  return ec ? "" : path;
}

std::vector<std::string> ffmpegFrameHashes(const std::string& path) {
  // Cached per path and file size: clips are made once per process and some are rewritten.
  static std::mutex mutex;
  static std::map<std::pair<std::string, std::uintmax_t>, std::vector<std::string>> cache;
  std::error_code ec;
  const auto key = std::make_pair(path, std::filesystem::file_size(path, ec));
  {
    std::lock_guard lock(mutex);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
  }
  int status = 0;
  const std::string out =
      run("ffmpeg -nostdin -loglevel error -i " + path +
              " -map 0:v:0 -an -fps_mode passthrough -pix_fmt rgb24 -f framehash -hash CRC32 -",
          status);
  std::vector<std::string> hashes;
  if (status != 0) return hashes;
  std::istringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto comma = line.rfind(',');
    std::string h = line.substr(comma + 1);
    h.erase(0, h.find_first_not_of(' '));
    // "CRC32=" prefix? ffmpeg prints the bare hash for framehash; strip any "name=" anyway.
    if (auto eq = h.find('='); eq != std::string::npos) h = h.substr(eq + 1);
    hashes.push_back(h);
  }
  std::lock_guard lock(mutex);
  cache[key] = hashes;
  return hashes;
}

std::string crc32Hex(const std::uint8_t* data, std::size_t size) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
  crc ^= 0xFFFFFFFFu;
  char buf[9];
  std::snprintf(buf, sizeof buf, "%08x", crc);
  return buf;
}

}  // namespace kicklab::video::testing
