#pragma once
// The frame index of a NaoTH game.log: frame number -> byte range and the entries it holds
// (representation name, payload offset and size). Built by scanning entry headers only; no
// payload is decoded. Memory: 24 bytes per entry plus 32 per frame; names are interned.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "kicklab/log/log_problem.h"

namespace kicklab::log {

/// One entry `u32 frame | name '\0' | u32 size | payload` of the log (16 bytes).
struct EntryRef {
  std::uint64_t payloadOffset = 0;  ///< byte offset of the payload
  std::uint32_t size = 0;           ///< payload size in bytes
  std::uint16_t name = 0;           ///< index into LogIndex::names()
  std::uint16_t headerSize = 0;     ///< bytes before the payload: 4 + name + 1 + 4
  /// Byte offset of the entry's first byte.
  std::uint64_t offset() const { return payloadOffset - headerSize; }
};

/// A run of consecutive entries with the same frame number.
struct FrameRef {
  std::uint32_t number = 0;
  std::uint64_t begin = 0;  ///< byte offset of the first entry
  std::uint64_t end = 0;    ///< one past the last payload byte
  std::uint32_t firstEntry = 0;
  std::uint32_t entryCount = 0;
};

class LogIndex {
 public:
  const std::vector<FrameRef>& frames() const { return frames_; }
  const std::vector<std::string>& names() const { return names_; }
  std::span<const EntryRef> entries(const FrameRef& frame) const {
    return {entries_.data() + frame.firstEntry, frame.entryCount};
  }
  std::size_t entryCount() const { return entries_.size(); }

  /// The frame with this number (binary search), or nullptr.
  const FrameRef* findFrame(std::uint32_t number) const;
  /// The interned id of a representation name, if any entry has it.
  std::optional<std::uint16_t> nameId(std::string_view name) const;
  /// The entry of `frame` with representation `name`, or nullptr.
  const EntryRef* findEntry(const FrameRef& frame, std::string_view name) const;
  const EntryRef* findEntry(const FrameRef& frame, std::uint16_t name) const;
  const std::string& name(const EntryRef& entry) const { return names_[entry.name]; }

  /// Problems found while indexing, in file order (also sent to the ProblemSink).
  const std::vector<LogProblem>& problems() const { return problems_; }
  /// Bytes covered by the indexed frames; everything after is unreadable or cut off.
  std::uint64_t validBytes() const { return frames_.empty() ? 0 : frames_.back().end; }

 private:
  friend class LogIndexBuilder;
  std::vector<FrameRef> frames_;
  std::vector<EntryRef> entries_;
  std::vector<std::string> names_;
  std::vector<LogProblem> problems_;
};

/// Limits that turn garbage into a reported problem instead of a huge allocation or a hang.
inline constexpr std::size_t kMaxNameLength = 255;
inline constexpr std::uint32_t kMaxPayloadSize = 256u << 20;  // 256 MiB
inline constexpr std::size_t kMaxRepresentationNames = 65535;

/// Scans `data` (the whole log) and builds its index. `file` names the log in problems.
/// Stops at the first structural problem (corrupt size, missing '\0', unprintable name,
/// decreasing frame number, cut-off entry); the frame in which it happens is dropped (a bad
/// entry with a new frame number, or a cut inside the frame number after a FrameInfo, leaves the
/// frame before it complete), every frame before it is kept. A cut-off entry at the end is reported
/// once as "truncated at byte N" (N = offset of the cut-off entry). A last frame without FrameInfo,
/// when the frame before it had one, counts as cut off too (N = end of file). Never allocates more
/// than the index.
LogIndex buildIndex(std::string_view data, const std::string& file, const ProblemSink& onProblem);
/// The same, reading an open file descriptor with pread through one 1 MiB buffer (page-cache
/// reads are several times faster than faulting in a mapping). A read error is reported like a
/// structural problem.
LogIndex buildIndexFromFile(int fd, std::uint64_t size, const std::string& file,
                            const ProblemSink& onProblem);

}  // namespace kicklab::log
