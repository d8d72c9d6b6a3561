#pragma once
// What libav (FFmpeg) logs, routed into KickLab's own problem reporting.
//
// libav keeps one process-wide log callback; kicklab_video installs its own (on the first call
// of either function below) and from then on nothing libav logs reaches stderr directly. A
// message is kept only by a LibavCapture: the innermost capture alive on the thread that logs
// it, or, for a thread without one (libav's own decoder threads), the capture begun most
// recently in the process. Messages nobody captures are dropped. Every function and member here
// is thread-safe.

#include <cstdint>
#include <memory>
#include <string>

namespace kicklab::video {

enum class LibavLog { kQuiet, kErrors, kWarnings, kInfo };

/// Which libav messages are captured (kErrors: errors and worse; kQuiet: none). Installs the
/// callback. Affects every libav user in the process.
void setLibavLog(LibavLog level);

/// Collects the libav messages of one operation (RAII scope; not movable): their number and the
/// first one's text, for one summarised line in the operation's error or problem.
class LibavCapture {
 public:
  LibavCapture();
  ~LibavCapture();
  LibavCapture(const LibavCapture&) = delete;
  LibavCapture& operator=(const LibavCapture&) = delete;

  /// Messages captured so far.
  std::int64_t count() const;
  /// "" when none; else "libav: 'moov atom not found'" or
  /// "libav: 93 messages, first: 'moov atom not found'" (the text trimmed to one short line).
  std::string summary() const;
  /// Forgets what was captured so far.
  void clear();

  struct State;  // internal

 private:
  std::shared_ptr<State> state_;
  LibavCapture* outer_;  // the capture this one hides on its thread
};

}  // namespace kicklab::video
