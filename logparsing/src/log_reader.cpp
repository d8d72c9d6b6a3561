#include "kicklab/log/log_reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace kicklab::log {
using core::Error;

// The bytes of a whole file (`size` of them): a read-only mapping of the file, or memory the
// file was read into (`read`; `length` may be larger). Unmaps or frees in its destructor.
struct LogReader::Mapping {
  struct FdCloser {
    void operator()(const int* fd) const {
      ::close(*fd);
      delete fd;
    }
  };
  void* address = MAP_FAILED;
  std::size_t length = 0, size = 0;
  bool read = false;
  ~Mapping() {
    if (address == MAP_FAILED) return;
    if (read)
      std::free(address);
    else
      ::munmap(address, length);
  }
};

namespace {

// Reads the `size` bytes of `fd` into memory from the allocator; "" or why not. A log of 2 MiB
// or more gets a 2 MiB-aligned block with huge pages asked for. On a virtual machine a fault or
// TLB miss per 4 KiB page of a file mapping costs more than copying the page, and a block the
// allocator hands out again (replay keeps freed blocks, base/batch_allocator.h) is neither
// faulted in nor zeroed again (issue 28: import of 200 logs 1.24 s mapped, 1.10 s read into
// fresh memory, 1.0 s into reused memory). `address` is the block (to be freed) whenever one was
// allocated, else MAP_FAILED.
std::string readWhole(int fd, std::size_t size, void*& address, std::size_t& length) {
  constexpr std::size_t kHugePage = std::size_t{2} << 20;
  const bool huge = size >= kHugePage;
  length = huge ? (size + kHugePage - 1) / kHugePage * kHugePage : size;
  address = huge ? std::aligned_alloc(kHugePage, length) : std::malloc(length);
  if (address == nullptr) {
    address = MAP_FAILED;
    return "cannot allocate " + std::to_string(length) + " bytes";
  }
  if (huge) ::madvise(address, length, MADV_HUGEPAGE);  // advisory: 4 KiB pages work too
  auto* bytes = static_cast<char*>(address);
  std::size_t got = 0;
  while (got < size) {
    const ssize_t r = ::pread(fd, bytes + got, size - got, static_cast<off_t>(got));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return std::string("cannot read: ") + std::strerror(errno);
    if (r == 0)
      return "file shrank while reading (" + std::to_string(got) + " of " + std::to_string(size) +
             " bytes)";
    got += static_cast<std::size_t>(r);
  }
  return {};
}

}  // namespace

LogReader::LogReader(std::string file, std::unique_ptr<Mapping> mapping, std::string owned)
    : file_(std::move(file)), mapping_(std::move(mapping)), owned_(std::move(owned)) {
  if (mapping_) {
    data_ = std::string_view(static_cast<const char*>(mapping_->address), mapping_->size);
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
  // A log of a game half (a few MB) is read whole into memory and indexed there: the file is
  // read once, and analysis finds every byte present (issue 28). A larger log is mapped and
  // indexed through pread (much faster than faulting in each page of a mapping); only the pages
  // asked for are mapped: memory stays bounded for multi-GB logs.
  const bool whole = static_cast<std::uint64_t>(st.st_size) <= kInMemoryLimit;
  std::unique_ptr<Mapping> mapping;
  if (st.st_size > 0) {
    mapping = std::make_unique<Mapping>();
    mapping->size = static_cast<std::size_t>(st.st_size);
    if (whole) {
      mapping->read = true;
      if (auto err = readWhole(fd, static_cast<std::size_t>(st.st_size), mapping->address,
                               mapping->length);
          !err.empty())
        return Error{file + ": " + err};
    } else {
      mapping->length = static_cast<std::size_t>(st.st_size);
      mapping->address = ::mmap(nullptr, mapping->length, PROT_READ, MAP_PRIVATE, fd, 0);
      if (mapping->address == MAP_FAILED)
        return Error{file + ": cannot map: " + std::strerror(errno)};
    }
  }
  LogReader reader(file, std::move(mapping), {});
  reader.index_ =
      whole ? buildIndex(reader.data_, file, onProblem)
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
