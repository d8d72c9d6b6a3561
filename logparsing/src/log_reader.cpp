#include "kicklab/log/log_reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace kicklab::log {
using core::Error;

// A read-only mapping of a whole file; unmaps and closes in its destructor.
struct LogReader::Mapping {
  struct FdCloser {
    void operator()(const int* fd) const {
      ::close(*fd);
      delete fd;
    }
  };
  void* address = MAP_FAILED;
  std::size_t length = 0;
  ~Mapping() {
    if (address != MAP_FAILED) ::munmap(address, length);
  }
};

LogReader::LogReader(std::string file, std::unique_ptr<Mapping> mapping, std::string owned)
    : file_(std::move(file)), mapping_(std::move(mapping)), owned_(std::move(owned)) {
  if (mapping_) {
    data_ = std::string_view(static_cast<const char*>(mapping_->address), mapping_->length);
  } else {
    data_ = owned_;
  }
}

LogReader::LogReader(LogReader&& other) noexcept
    : file_(std::move(other.file_)),
      mapping_(std::move(other.mapping_)),
      owned_(std::move(other.owned_)),
      index_(std::move(other.index_)) {
  // A moved std::string may use its small buffer: rebind the view to this object's storage.
  data_ = mapping_ ? other.data_ : std::string_view(owned_);
}

LogReader& LogReader::operator=(LogReader&& other) noexcept {
  file_ = std::move(other.file_);
  mapping_ = std::move(other.mapping_);
  owned_ = std::move(other.owned_);
  index_ = std::move(other.index_);
  data_ = mapping_ ? other.data_ : std::string_view(owned_);
  return *this;
}

LogReader::~LogReader() = default;

core::Result<LogReader> LogReader::open(const std::filesystem::path& path,
                                        const ProblemSink& onProblem) {
  const std::string file = path.string();
  // O_NONBLOCK: opening a named pipe must not wait for a writer (it is refused below).
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return Error{file + ": cannot open: " + std::strerror(errno)};
  const std::unique_ptr<const int, Mapping::FdCloser> fdOwner(new int(fd));
  struct stat st {};
  if (::fstat(fd, &st) != 0) return Error{file + ": cannot stat: " + std::strerror(errno)};
  if (!S_ISREG(st.st_mode))
    return Error{file + ": not a regular file (" +
                 (S_ISDIR(st.st_mode)    ? "a directory"
                  : S_ISFIFO(st.st_mode) ? "a named pipe"
                  : S_ISCHR(st.st_mode)  ? "a character device"
                                         : "not a file") +
                 ")"};
  // A log of a game half (a few MB) is mapped with every page populated at once and indexed in
  // the mapping: the file is read once, and analysis finds every page present (issue 28). A
  // larger log is indexed through pread (much faster than faulting in each page of a mapping),
  // and only the pages asked for are mapped: memory stays bounded for multi-GB logs.
  const bool populate = static_cast<std::uint64_t>(st.st_size) <= kPopulateLimit;
  std::unique_ptr<Mapping> mapping;
  if (st.st_size > 0) {
    mapping = std::make_unique<Mapping>();
    mapping->length = static_cast<std::size_t>(st.st_size);
    mapping->address = ::mmap(nullptr, mapping->length, PROT_READ,
                              MAP_PRIVATE | (populate ? MAP_POPULATE : 0), fd, 0);
    if (mapping->address == MAP_FAILED) {
      return Error{file + ": cannot map: " + std::strerror(errno)};
    }
  }
  LogReader reader(file, std::move(mapping), {});
  reader.index_ =
      populate ? buildIndex(reader.data_, file, onProblem)
               : buildIndexFromFile(fd, static_cast<std::uint64_t>(st.st_size), file, onProblem);
  return reader;
}

LogReader LogReader::fromBuffer(std::string name, std::string data, const ProblemSink& onProblem) {
  LogReader reader(std::move(name), nullptr, std::move(data));
  reader.index_ = buildIndex(reader.data_, reader.file_, onProblem);
  return reader;
}

std::string LogReader::describe(const EntryRef& entry, const FrameRef& frame,
                                const std::string& cause) const {
  return formatProblem(file_, entry.offset(), frame.number, cause);
}

template <typename T>
core::Result<T> LogReader::decode(const FrameRef& frame) const {
  const EntryRef* entry = index_.findEntry(frame, T::kName);
  if (entry == nullptr) {
    return Error{formatProblem(file_, frame.begin, frame.number,
                               "no " + std::string(T::kName) + " in this frame")};
  }
  auto value = decodeRepresentation<T>(payload(*entry));
  if (!value) return Error{describe(*entry, frame, value.error())};
  return value;
}

template core::Result<FrameInfo> LogReader::decode<FrameInfo>(const FrameRef&) const;
template core::Result<RobotPose> LogReader::decode<RobotPose>(const FrameRef&) const;
template core::Result<BallModel> LogReader::decode<BallModel>(const FrameRef&) const;
template core::Result<WhistlePercept> LogReader::decode<WhistlePercept>(const FrameRef&) const;

}  // namespace kicklab::log
