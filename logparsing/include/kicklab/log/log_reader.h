#pragma once
// Reads a NaoTH game.log and indexes it on open (a log of up to 64 MiB read whole into memory
// and indexed there; a larger one mapped read-only and indexed streaming through pread, its
// pages mapped on demand: bounded memory for multi-GB logs), and decodes any representation of
// any frame on demand, without a copy.
//
// Thread-safety: a LogReader is immutable after open; concurrent const calls are safe.
// Lifetime: payload views are valid as long as the LogReader lives.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "kicklab/core/result.h"
#include "kicklab/log/log_index.h"
#include "kicklab/log/representations.h"

namespace kicklab::log {

class LogReader {
 public:
  /// Logs up to this size are read whole and indexed in memory; larger ones through pread.
  static constexpr std::uint64_t kInMemoryLimit = std::uint64_t{64} << 20;

  /// Reads (or maps) and indexes the file. Fails only when the file cannot be opened, read or
  /// mapped; format problems are reported to `onProblem` (and kept in index().problems()).
  static core::Result<LogReader> open(const std::filesystem::path& path,
                                      const ProblemSink& onProblem = {});
  /// Indexes an in-memory log (tests, fuzzing); `name` names it in problems.
  static LogReader fromBuffer(std::string name, std::string data,
                              const ProblemSink& onProblem = {});

  LogReader(LogReader&&) noexcept;
  LogReader& operator=(LogReader&&) noexcept;
  ~LogReader();

  const std::string& file() const { return file_; }
  const LogIndex& index() const { return index_; }
  /// The whole log as bytes.
  std::string_view data() const { return data_; }
  std::uint64_t fileSize() const { return data_.size(); }
  std::string_view payload(const EntryRef& entry) const {
    return data_.substr(entry.payloadOffset, entry.size);
  }

  /// Decodes representation T (FrameInfo, RobotPose, BallModel, WhistlePercept) of `frame`.
  /// Errors (one line, naming file, byte offset and frame): T absent, payload undecodable.
  template <typename T>
  core::Result<T> decode(const FrameRef& frame) const;

  /// Formats a problem at an entry of a frame.
  std::string describe(const EntryRef& entry, const FrameRef& frame,
                       const std::string& cause) const;

 private:
  struct Mapping;
  LogReader(std::string file, std::unique_ptr<Mapping> mapping, std::string owned);

  std::string file_;
  std::unique_ptr<Mapping> mapping_;
  std::string owned_;
  std::string_view data_;
  LogIndex index_;
};

}  // namespace kicklab::log
