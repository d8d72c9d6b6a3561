#include "kicklab/base/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace kicklab::base {
namespace {

Error failed(const std::filesystem::path& path, int error) {
  return Error{path.string() + ": cannot write (" + std::strerror(error) + ")"};
}

// Writes all of `text` to `fd`; 0 or the errno of the failure.
int writeAll(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return 0;
}

}  // namespace

Status writeOutputFile(const std::filesystem::path& path, std::string_view text) {
  const std::string name = path.string();
  struct stat st {};
  const bool exists = ::stat(name.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) return Error{name + ": cannot write (a directory)"};
  if (exists && !S_ISREG(st.st_mode)) {
    // A device or a pipe: never replaced by a file (as root, a rename would replace /dev/full).
    const int fd = ::open(name.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) return failed(path, errno);
    int error = writeAll(fd, text);
    if (::close(fd) != 0 && error == 0) error = errno;
    return error == 0 ? Status{Ok{}} : Status{failed(path, error)};
  }
  const std::filesystem::path dir =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::string temp = (dir / ("." + path.filename().string() + ".kicklab-XXXXXX")).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) return failed(path, errno);
  // The mode a new file gets (0666 less the umask), or the one the replaced file had.
  mode_t mode = st.st_mode & 07777;
  if (!exists) {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  int error = ::fchmod(fd, mode) == 0 ? 0 : errno;
  if (error == 0) error = writeAll(fd, text);
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && ::rename(temp.c_str(), name.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlink(temp.c_str());
    return failed(path, error);
  }
  return Ok{};
}

}  // namespace kicklab::base
