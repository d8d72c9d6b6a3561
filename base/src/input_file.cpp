#include "kicklab/base/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace kicklab::base {
namespace {

std::string kindOf(mode_t mode) {
  if (S_ISFIFO(mode)) return "a named pipe";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISDIR(mode)) return "a directory";
  return "not a file";
}

struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

Result<std::string> readInputFile(const std::filesystem::path& path, std::uint64_t limit,
                                  std::string_view what) {
  const std::string name = path.string();
  // O_NONBLOCK: opening a named pipe must not wait for a writer (it is refused below); on a
  // regular file the flag changes nothing.
  Fd f{::open(name.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (f.fd < 0) {
    const int e = errno;
    return Error{name + ": cannot open file" +
                 (e == ENOENT ? std::string() : " (" + std::string(std::strerror(e)) + ")")};
  }
  struct stat st {};
  if (::fstat(f.fd, &st) != 0)
    return Error{name + ": cannot open file (" + std::strerror(errno) + ")"};
  if (!S_ISREG(st.st_mode))
    return Error{name + ": not a regular file (" + kindOf(st.st_mode) + ")"};
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > limit)
    return Error{name + ": " + std::to_string(size) + " bytes, more than a " + std::string(what) +
                 " may have (" + std::to_string(limit) + ")"};
  std::string text;
  text.reserve(static_cast<std::size_t>(size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(f.fd, buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      return Error{name + ": read failed (" + std::strerror(errno) + ")"};
    }
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > limit)  // grew while being read
      return Error{name + ": more than a " + std::string(what) + " may have (" +
                   std::to_string(limit) + " bytes)"};
  }
  return text;
}

}  // namespace kicklab::base
