#pragma once
// Problems found while reading a log: where they are and what went wrong, as one line.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace kicklab::log {

struct LogProblem {
  std::uint64_t offset = 0;            ///< byte offset in the file where the problem was found
  std::optional<std::uint32_t> frame;  ///< frame number, when known
  /// One line naming file, byte offset, frame and cause, e.g.
  /// "game.log: byte 1234, frame 56: representation name is not printable".
  std::string message;
};

/// Receives problems as they are found; reading continues (or stops cleanly) afterwards.
/// Called on the reading thread; may be empty.
using ProblemSink = std::function<void(const LogProblem&)>;

/// Formats "<file>: byte <offset>[, frame <frame>]: <cause>".
std::string formatProblem(const std::string& file, std::uint64_t offset,
                          std::optional<std::uint32_t> frame, const std::string& cause);

}  // namespace kicklab::log
