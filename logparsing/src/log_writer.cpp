#include "kicklab/log/log_writer.h"

#include <cerrno>
#include <cstring>

#include "kicklab/log/log_index.h"

namespace kicklab::log {
using core::Error;
using core::Ok;

LogWriter::LogWriter(std::string& buffer) : buffer_(&buffer) {}

LogWriter::LogWriter(std::unique_ptr<std::FILE, FileCloser> file, std::string path)
    : file_(std::move(file)), path_(std::move(path)) {}

core::Result<LogWriter> LogWriter::create(const std::filesystem::path& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.string().c_str(), "wb"));
  if (!file) return Error{path.string() + ": cannot create: " + std::strerror(errno)};
  return LogWriter(std::move(file), path.string());
}

core::Status LogWriter::write(const void* data, std::size_t size) {
  if (buffer_ != nullptr) {
    buffer_->append(static_cast<const char*>(data), size);
  } else if (!file_) {
    return Error{path_ + ": writer is closed"};
  } else if (size > 0 && std::fwrite(data, 1, size, file_.get()) != size) {
    return Error{path_ + ": byte " + std::to_string(bytes_) +
                 ": write failed: " + std::strerror(errno)};
  }
  bytes_ += size;
  return Ok{};
}

core::Status LogWriter::append(std::uint32_t frame, std::string_view name,
                               std::string_view payload) {
  const auto where = [&] {
    return path_ + ": byte " + std::to_string(bytes_) + ", frame " + std::to_string(frame) + ": ";
  };
  if (static_cast<std::int64_t>(frame) < lastFrame_) {
    return Error{where() + "frame number is smaller than the previous " +
                 std::to_string(lastFrame_)};
  }
  if (name.empty() || name.size() > kMaxNameLength) {
    return Error{where() + "representation name must have 1.." + std::to_string(kMaxNameLength) +
                 " characters"};
  }
  for (const char c : name) {
    if (c < 0x20 || c > 0x7e) return Error{where() + "representation name is not printable"};
  }
  if (payload.size() > kMaxPayloadSize) return Error{where() + "payload too large"};
  // One contiguous header: u32 frame | name '\0' | u32 size (little-endian host).
  char header[4 + kMaxNameLength + 1 + 4];
  const auto size = static_cast<std::uint32_t>(payload.size());
  std::memcpy(header, &frame, 4);
  std::memcpy(header + 4, name.data(), name.size());
  header[4 + name.size()] = '\0';
  std::memcpy(header + 5 + name.size(), &size, 4);
  if (auto s = write(header, 9 + name.size()); !s) return s;
  if (auto s = write(payload.data(), payload.size()); !s) return s;
  lastFrame_ = frame;
  return Ok{};
}

core::Status LogWriter::close() {
  if (!file_) return Ok{};
  const bool failed = std::fflush(file_.get()) != 0 || std::ferror(file_.get()) != 0;
  const bool closeFailed = std::fclose(file_.release()) != 0;
  if (failed || closeFailed) return Error{path_ + ": write failed on close"};
  return Ok{};
}

}  // namespace kicklab::log
