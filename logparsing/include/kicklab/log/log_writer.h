#pragma once
// Writes the NaoTH game.log format (DESIGN.md §3): entries `u32 frame | name '\0' | u32 size |
// payload`, little-endian, frames in non-decreasing order. Output goes to a file or to an
// in-memory buffer. Not thread-safe; one writer per output.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "kicklab/core/result.h"
#include "kicklab/log/representations.h"

namespace kicklab::log {

class LogWriter {
 public:
  /// Creates (truncates) a file. Error: cannot open.
  static core::Result<LogWriter> create(const std::filesystem::path& path);
  /// Appends to `buffer`, which must outlive the writer.
  explicit LogWriter(std::string& buffer);

  LogWriter(LogWriter&&) noexcept = default;
  LogWriter& operator=(LogWriter&&) noexcept = default;
  ~LogWriter() = default;  // flushes and closes a file; use close() to see write errors

  /// Appends one entry. Errors: frame number smaller than the previous one, name empty, too long
  /// or not printable ASCII, payload over kMaxPayloadSize, write failure.
  core::Status append(std::uint32_t frame, std::string_view name, std::string_view payload);

  /// Appends representation T (FrameInfo, RobotPose, BallModel, WhistlePercept) encoded.
  template <typename T>
  core::Status appendRepresentation(std::uint32_t frame, const T& value) {
    return append(frame, T::kName, encode(value));
  }

  /// Flushes and closes a file (no-op for a buffer). Error: a write failed.
  core::Status close();
  std::uint64_t bytesWritten() const { return bytes_; }

 private:
  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  LogWriter(std::unique_ptr<std::FILE, FileCloser> file, std::string path);
  core::Status write(const void* data, std::size_t size);

  std::unique_ptr<std::FILE, FileCloser> file_;
  std::string* buffer_ = nullptr;
  std::string path_ = "<memory>";
  std::uint64_t bytes_ = 0;
  std::int64_t lastFrame_ = -1;
};

}  // namespace kicklab::log
