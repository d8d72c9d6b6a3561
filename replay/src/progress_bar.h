#pragma once
// Progress of a long command on stderr (issue 28): on a terminal one line redrawn in place
// (files and MB, or a count, and the ETA) at most ten times a second and erased at the end;
// otherwise a plain line at most every five seconds and (unless told not to) one at the end;
// nothing when quiet. Not thread-safe: the caller serialises update() (ImportOptions::progress
// is; RunOptions::progress comes from the calling thread).

#include <unistd.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace kicklab::cli {

class ProgressBar {
 public:
  /// `finalLine` false: off a terminal, no line at the end (only every five seconds), so a
  /// short command's stderr holds only what it has to say (one line for a refusal).
  ProgressBar(std::string what, bool quiet, bool finalLine = true)
      : what_(std::move(what)),
        quiet_(quiet),
        terminal_(::isatty(STDERR_FILENO) == 1),
        finalLine_(finalLine) {}
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  ~ProgressBar() { finish(); }

  /// `done` of `total` UNIT ("robot logs"), the share and ETA from the count.
  void updateCount(std::size_t done, std::size_t total, const std::string& unit) {
    unit_ = unit;
    update(static_cast<int>(done), static_cast<int>(total), 0, 0);
  }

  void update(int files, int totalFiles, std::uint64_t bytes, std::uint64_t totalBytes) {
    if (quiet_) return;
    const auto now = Clock::now();
    const bool last = files == totalFiles;
    if (last && !terminal_ && !finalLine_) return;
    const auto since = now - shown_;
    if (!last &&
        since < (terminal_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(5000)))
      return;
    shown_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double share = totalBytes > 0 ? static_cast<double>(bytes) / totalBytes
                                        : (totalFiles > 0 ? double(files) / totalFiles : 1.0);
    char eta[32] = "";
    if (!last && share > 0.0)
      std::snprintf(eta, sizeof eta, ", ETA %.0f s", elapsed * (1.0 - share) / share);
    char line[200];
    if (unit_.empty())
      std::snprintf(line, sizeof line, "%s: %d of %d files, %.1f of %.1f MB%s", what_.c_str(),
                    files, totalFiles, bytes / 1e6, totalBytes / 1e6, eta);
    else
      std::snprintf(line, sizeof line, "%s: %d of %d %s%s", what_.c_str(), files, totalFiles,
                    unit_.c_str(), eta);
    if (terminal_) {
      constexpr int kWidth = 20;
      const int filled = static_cast<int>(share * kWidth + 0.5);
      std::fprintf(stderr, "\r[%s%s] %s\033[K", std::string(filled, '#').c_str(),
                   std::string(kWidth - filled, ' ').c_str(), line);
      drawn_ = true;
    } else {
      std::fprintf(stderr, "%s\n", line);
    }
    std::fflush(stderr);
  }

  /// Erases the bar (a terminal) so that the lines after it start clean.
  void finish() {
    if (drawn_) std::fprintf(stderr, "\r\033[K");
    drawn_ = false;
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::string what_, unit_;
  bool quiet_, terminal_, finalLine_;
  bool drawn_ = false;
  Clock::time_point start_ = Clock::now(), shown_ = start_;
};

}  // namespace kicklab::cli
