#pragma once
// How much libav (FFmpeg) itself prints to stderr. Process-wide (libav keeps one log level);
// kicklab_video reports its own errors as values and never depends on this output.

namespace kicklab::video {

enum class LibavLog { kQuiet, kErrors, kWarnings, kInfo };

/// Sets libav's process-wide log level. Thread-safe; affects every libav user in the process.
void setLibavLog(LibavLog level);

}  // namespace kicklab::video
