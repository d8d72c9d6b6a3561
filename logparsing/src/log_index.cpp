#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <memory>
#include <optional>
#include <unordered_map>

#include "kicklab/log/log_index.h"
#include "kicklab/log/representations.h"

namespace kicklab::log {

const FrameRef* LogIndex::findFrame(std::uint32_t number) const {
  const auto it = std::lower_bound(frames_.begin(), frames_.end(), number,
                                   [](const FrameRef& f, std::uint32_t n) { return f.number < n; });
  return it != frames_.end() && it->number == number ? &*it : nullptr;
}

std::optional<std::uint16_t> LogIndex::nameId(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return static_cast<std::uint16_t>(i);
  }
  return std::nullopt;
}

const EntryRef* LogIndex::findEntry(const FrameRef& frame, std::uint16_t name) const {
  for (const EntryRef& e : entries(frame)) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

const EntryRef* LogIndex::findEntry(const FrameRef& frame, std::string_view name) const {
  const auto id = nameId(name);
  return id ? findEntry(frame, *id) : nullptr;
}

namespace {

// Bytes of an in-memory log.
class MemorySource {
 public:
  /// A window stays valid (and in place) for the whole build: nothing need be read again.
  static constexpr bool kStableWindows = true;
  explicit MemorySource(std::string_view data) : data_(data) {}
  std::uint64_t size() const { return data_.size(); }
  std::string_view window(std::uint64_t offset, std::size_t) { return data_.substr(offset); }
  const std::string& error() const { return error_; }

 private:
  std::string_view data_;
  std::string error_;
};

// Bytes of a file read with pread into one bounded buffer; the buffer is refilled from the
// requested offset, so payloads larger than it are skipped without being read.
class FileSource {
 public:
  /// One buffer: looking ahead moves the window.
  static constexpr bool kStableWindows = false;
  FileSource(int fd, std::uint64_t size)
      : fd_(fd), size_(size), buffer_(std::make_unique_for_overwrite<char[]>(kBufferSize)) {}
  std::uint64_t size() const { return size_; }
  std::string_view window(std::uint64_t offset, std::size_t min) {
    if (offset < begin_ ||
        offset + std::min<std::uint64_t>(min, size_ - offset) > begin_ + filled_) {
      begin_ = offset;
      filled_ = 0;
      const std::size_t want =
          static_cast<std::size_t>(std::min<std::uint64_t>(kBufferSize, size_ - offset));
      while (filled_ < want) {
        const ssize_t got = ::pread(fd_, buffer_.get() + filled_, want - filled_,
                                    static_cast<off_t>(offset + filled_));
        if (got < 0 && errno == EINTR) continue;
        if (got <= 0) {
          error_ = got < 0 ? std::strerror(errno) : "file shrank while reading";
          break;
        }
        filled_ += static_cast<std::size_t>(got);
      }
    }
    return std::string_view(buffer_.get() + (offset - begin_), begin_ + filled_ - offset);
  }
  const std::string& error() const { return error_; }

 private:
  static constexpr std::size_t kBufferSize = 1u << 20;
  int fd_;
  std::uint64_t size_;
  std::unique_ptr<char[]> buffer_;  ///< not zeroed: only what was read is looked at
  std::uint64_t begin_ = 0;
  std::size_t filled_ = 0;
  std::string error_;
};

}  // namespace

class LogIndexBuilder {
 public:
  LogIndexBuilder(const std::string& file, const ProblemSink& onProblem)
      : file_(file), onProblem_(onProblem) {}

  template <typename Source>
  LogIndex build(Source& source) {
    const std::uint64_t n = source.size();
    size_ = n;
    std::uint64_t pos = 0;
    std::uint16_t previousName = kNoName;
    while (pos < n) {
      const std::uint64_t start = pos;
      std::string_view w = source.window(pos, kMaxHeader);
      if (w.size() < std::min<std::uint64_t>(kMaxHeader, n - pos)) {
        return stop(start, std::nullopt, "read error: " + source.error());
      }
      const char* base = w.data();
      if (w.size() < 4) {
        if (const auto next = repairLastSize(source, start)) {
          pos = *next;
          previousName = kNoName;
          continue;
        }
        return truncated(start, std::nullopt);
      }
      const std::uint32_t frame = load32(base);
      if (haveFrame_ && frame < current_.number) {
        const std::uint32_t previous = current_.number;
        if (!index_.frames_.empty() && frame >= index_.frames_.back().number &&
            nextFrameBelow(source, start, n, previous)) {
          // The frame before this entry is the odd one out (a flipped bit raised its number):
          // drop it and go on from here; an equal number continues the frame before it.
          report(current_.begin, previous,
                 "frame number " + std::to_string(previous) + " is out of sequence (between " +
                     std::to_string(index_.frames_.back().number) + " and " +
                     std::to_string(frame) + "); frame " + std::to_string(previous) + " dropped");
          dropCurrentFrame();
          if (index_.frames_.back().number == frame) reopenLastFrame();
        } else {
          if (const auto next = repairLastSize(source, start)) {
            pos = *next;
            previousName = kNoName;
            continue;
          }
          closeFrame();  // the previous frame ended cleanly; the bad entry is not part of it
          if (const auto next =
                  resync(source, start, frame,
                         "frame number " + std::to_string(frame) +
                             " is smaller than the previous " + std::to_string(previous))) {
            pos = *next;
            previousName = kNoName;
            continue;
          }
          return finish();
        }
      }
      std::string_view name;
      std::uint32_t size = 0;
      // A file source has one window: looking ahead (nextFrameBelow above, unexpectedAt below)
      // may move it, so the header is read again from a window that holds it.
      if constexpr (!Source::kStableWindows) {
        w = source.window(start, kMaxHeader);
        if (w.size() < std::min<std::uint64_t>(kMaxHeader, n - pos))
          return stop(start, std::nullopt, "read error: " + source.error());
      }
      const Header h = parseHeader(w, n - pos, name, size);
      if (h == Header::Truncated) return truncated(start, frame);
      // What the messages below say of a bad header, kept: repairLastSize and nextGoodEntry look
      // ahead and may move the window `name` points into.
      const std::string badCause = h != Header::Ok ? describe(h, name, size) : std::string();
      const std::string badName = h != Header::Ok ? std::string(name) : std::string();
      if (h != Header::Ok) {
        if (const auto next = repairLastSize(source, start)) {
          pos = *next;
          previousName = kNoName;
          continue;
        }
      }
      if (h == Header::PastEnd) {
        // The file was cut inside this entry, or its size is damaged and good entries follow.
        if (haveFrame_ && frame != current_.number) closeFrame();  // that one ended cleanly
        if (!nextGoodEntry(source, start, resyncFloor())) return truncated(start, frame);
        if (const auto next = resync(source, start, frame,
                                     "damaged size " + std::to_string(size) + " of '" + badName +
                                         "' (it reaches past the end of the file at byte " +
                                         std::to_string(n) + ", but good entries follow)")) {
          pos = *next;
          previousName = kNoName;
          continue;
        }
        return finish();
      }
      if (h != Header::Ok) {
        if (haveFrame_ && frame != current_.number) closeFrame();  // that one ended cleanly
        if (const auto next = resync(source, start, frame, badCause)) {
          pos = *next;
          previousName = kNoName;
          continue;
        }
        return finish();
      }
      if (unexpectedAt(source, start, frame, name, size, previousName)) {
        // Where a grown size landed, maybe.
        if (const auto next = repairLastSize(source, start)) {
          pos = *next;
          previousName = kNoName;
          continue;
        }
      }
      if constexpr (!Source::kStableWindows) {
        // `name` pointed into the window unexpectedAt may have moved (it reads the next entry).
        w = source.window(start, kMaxHeader);
        if (w.size() < std::min<std::uint64_t>(kMaxHeader, n - pos))
          return stop(start, std::nullopt, "read error: " + source.error());
        parseHeader(w, n - pos, name, size);
      }
      pos += 4 + name.size() + 1 + 4;
      if (n - pos < size) return truncated(start, frame);
      const auto id = intern(name, previousName);
      if (!id) return stop(start, frame, "more than 65535 representation names");
      previousName = *id;
      if (!haveFrame_ || frame != current_.number) {
        // A frame without FrameInfo is reported once the next one has begun cleanly (an
        // out-of-sequence frame between them may still give it back its FrameInfo).
        flushSuspect();
        if (haveFrame_ && !currentHasFrameInfo_ && sawFrameInfo_) suspect_ = current_;
        closeFrame();
        current_ = FrameRef{frame, start, 0, static_cast<std::uint32_t>(index_.entries_.size()), 0};
        haveFrame_ = true;
        currentHasFrameInfo_ = false;
        reportedOrder_ = false;
      }
      if (currentHasFrameInfo_ && !reportedOrder_) {
        // FrameInfo is written last: a later entry of the same number belongs elsewhere.
        report(start, frame,
               "'" + std::string(name) + "' after the FrameInfo of frame " + std::to_string(frame) +
                   " (a frame number may be damaged)");
        reportedOrder_ = true;
      }
      if (index_.entries_.size() == index_.entries_.capacity()) reserveFor(pos, n);
      index_.entries_.push_back(EntryRef{pos, size, *id, static_cast<std::uint16_t>(pos - start)});
      ++current_.entryCount;
      current_.end = pos + size;
      currentHasFrameInfo_ = currentHasFrameInfo_ || *id == frameInfoName_;
      sawFrameInfo_ = sawFrameInfo_ || currentHasFrameInfo_;
      pos += size;
    }
    flushSuspect();
    if (haveFrame_ && !currentHasFrameInfo_ && previousHadFrameInfo_) {
      report(n, current_.number,
             "truncated at byte " + std::to_string(n) + ": last frame " +
                 std::to_string(current_.number) + " has no FrameInfo; frame dropped");
      haveFrame_ = false;
    }
    closeFrame();
    return std::move(index_);
  }

 private:
  static constexpr std::uint16_t kNoName = 0xffff;
  static constexpr std::size_t kMaxHeader = 4 + kMaxNameLength + 1 + 4;
  // A later entry is taken for the next good one only within this many frames (an hour).
  static constexpr std::uint32_t kMaxResyncJump = 30 * 3600;

  // PastEnd: a whole header whose size reaches past the end of the file.
  enum class Header { Ok, Truncated, PastEnd, NoTerminator, EmptyName, Unprintable, BadSize };

  // The entry header at the start of `w` (`left` bytes remain in the file): its name and size.
  static Header parseHeader(std::string_view w, std::uint64_t left, std::string_view& name,
                            std::uint32_t& size) {
    const char* base = w.data();
    const std::size_t window = std::min<std::size_t>(w.size() - 4, kMaxNameLength + 1);
    const void* zero = std::memchr(base + 4, '\0', window);
    if (zero == nullptr)
      return window < kMaxNameLength + 1 ? Header::Truncated : Header::NoTerminator;
    name = std::string_view(base + 4, static_cast<const char*>(zero) - (base + 4));
    if (name.empty()) return Header::EmptyName;
    for (const char c : name)
      if (c < 0x20 || c > 0x7e) return Header::Unprintable;
    const std::size_t sizeAt = 4 + name.size() + 1;
    if (w.size() - sizeAt < 4) return Header::Truncated;
    size = load32(base + sizeAt);
    if (size > kMaxPayloadSize) return Header::BadSize;
    if (left - (sizeAt + 4) < size) return Header::PastEnd;
    return Header::Ok;
  }

  static std::string describe(Header h, std::string_view name, std::uint32_t size) {
    switch (h) {
      case Header::NoTerminator:
        return "representation name has no '\\0' within " + std::to_string(kMaxNameLength) +
               " bytes";
      case Header::EmptyName:
        return "empty representation name";
      case Header::Unprintable:
        for (const char c : name)
          if (c < 0x20 || c > 0x7e)
            return "representation name is not printable (byte " +
                   std::to_string(static_cast<unsigned char>(c)) + ")";
        return "representation name is not printable";
      case Header::BadSize:
        return "corrupt size " + std::to_string(size) + " of '" + std::string(name) + "' (limit " +
               std::to_string(kMaxPayloadSize) + ")";
      default:
        return "bad entry header";
    }
  }

  // A log has a handful of names: comparing them is cheaper than hashing (this runs at every
  // frame, in plausibleAt).
  bool knownName(std::string_view name) const {
    if (index_.names_.size() > 16) return ids_.find(name) != ids_.end();
    for (const std::string& known : index_.names_)
      if (known == name) return true;
    return false;
  }

  // Representation names are C++ identifiers.
  static bool identifier(std::string_view name) {
    if (name.size() < 2) return false;
    for (const char c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    return true;
  }

  // A plausible entry at `at`: frame in [floor, floor + kMaxResyncJump], a size that fits and a
  // name seen before in this log, with the entry after it (or the end of the file) plausible
  // too; a name not seen before must be an identifier, with two plausible entries after it.
  template <typename Source>
  bool plausibleAt(Source& source, std::uint64_t at, std::uint32_t floor, int needed) {
    const std::uint64_t n = source.size();
    if (at == n) return true;
    if (n - at < 4 + 2 + 4) return false;
    const std::string_view w = source.window(at, kMaxHeader);
    if (w.size() < 4 + 2 + 4) return false;
    const std::uint32_t frame = load32(w.data());
    std::string_view name;
    std::uint32_t size = 0;
    if (parseHeader(w, n - at, name, size) != Header::Ok) return false;
    return plausibleWith(source, at, floor, frame, name, size, needed);
  }

  // plausibleAt() of an entry whose good header (`frame`, `name`, `size`) was read already.
  template <typename Source>
  bool plausibleWith(Source& source, std::uint64_t at, std::uint32_t floor, std::uint32_t frame,
                     std::string_view name, std::uint32_t size, int needed) {
    if (frame < floor || frame - floor > kMaxResyncJump) return false;
    if (!knownName(name)) {
      if (!identifier(name)) return false;
      needed = std::max(needed, 2);
    }
    if (needed == 0) return true;
    return plausibleAt(source, at + 4 + name.size() + 1 + 4 + size, frame, needed - 1);
  }

  // After a damaged entry at `start`: drops the frame being read, reports the cause and scans
  // forward for the next plausible entry of a later frame. Returns its offset, or nullopt
  // (reported too) when there is none.
  template <typename Source>
  std::optional<std::uint64_t> resync(Source& source, std::uint64_t start,
                                      std::optional<std::uint32_t> frame,
                                      const std::string& cause) {
    flushSuspect();
    const std::uint32_t floor = resyncFloor();
    std::string dropped;
    if (haveFrame_) {
      dropped = ", frame " + std::to_string(current_.number) + " dropped";
      dropCurrentFrame();
    }
    if (const auto at = nextGoodEntry(source, start, floor)) {
      report(start, frame,
             cause + dropped + "; skipped " + std::to_string(*at - start) +
                 " bytes to the next good entry at byte " + std::to_string(*at));
      return at;
    }
    report(start, frame, cause + "; reading stopped (no good entry after it)" + dropped);
    return std::nullopt;
  }

  // Whether the good header at `start` (of `frame`, `name` and `size`, after the entry named
  // `previous`) breaks the pattern of this log: a new frame that is implausible, or that leaves the
  // frame being read without FrameInfo, or a name not in its usual place.
  template <typename Source>
  bool unexpectedAt(Source& source, std::uint64_t start, std::uint32_t frame, std::string_view name,
                    std::uint32_t size, std::uint16_t previous) {
    if (!haveFrame_) return false;
    if (frame != current_.number)
      return (sawFrameInfo_ && !currentHasFrameInfo_) ||
             !plausibleWith(source, start, current_.number + 1, frame, name, size, 1);
    return previous != kNoName && next_[previous] != kNoName &&
           index_.names_[next_[previous]] != name;
  }

  // No good entry begins at `start`, where the last entry read ends: when a good entry of its
  // frame or a later one begins inside that entry's payload, the entry's size was damaged
  // (grown) and it ends there instead. Then its size is mended (reported) and the offset of the
  // good entry returned; the frame being read goes on. Nullopt otherwise (nothing changed).
  // A size damaged to less than the payload cannot be told from a damaged header after it.
  template <typename Source>
  std::optional<std::uint64_t> repairLastSize(Source& source, std::uint64_t start) {
    if (!haveFrame_ || index_.entries_.empty()) return std::nullopt;
    EntryRef& last = index_.entries_.back();
    if (last.payloadOffset + last.size != start) return std::nullopt;
    for (std::uint64_t at = last.payloadOffset; at < start; ++at) {
      if (!plausibleAt(source, at, current_.number, 1)) continue;
      const std::uint32_t damaged = last.size;
      last.size = static_cast<std::uint32_t>(at - last.payloadOffset);
      current_.end = at;
      report(last.offset(), current_.number,
             "damaged size " + std::to_string(damaged) + " of '" + index_.names_[last.name] +
                 "' (the next entry begins inside it, at byte " + std::to_string(at) +
                 "); size taken as " + std::to_string(last.size));
      return at;
    }
    return std::nullopt;
  }

  // The lowest frame number a good entry after a damaged one may have: past every closed frame
  // and past the frame being read (which the damage drops).
  std::uint32_t resyncFloor() const {
    std::uint32_t floor = index_.frames_.empty() ? 0 : index_.frames_.back().number + 1;
    if (haveFrame_) floor = std::max(floor, current_.number + 1);
    return floor;
  }

  // The offset of the first plausible entry after `start` of a frame from `floor` on, if any.
  template <typename Source>
  std::optional<std::uint64_t> nextGoodEntry(Source& source, std::uint64_t start,
                                             std::uint32_t floor) {
    for (std::uint64_t at = start + 1; at < source.size(); ++at)
      if (plausibleAt(source, at, floor, 1)) return at;
    return std::nullopt;
  }

  // Whether the entry after the one at `at` exists and has a frame number below `limit`: then
  // the frame being read (numbered `limit`) is out of sequence, not the entry at `at`.
  template <typename Source>
  bool nextFrameBelow(Source& source, std::uint64_t at, std::uint64_t n, std::uint32_t limit) {
    std::string_view name;
    std::uint32_t size = 0;
    const std::string_view w = source.window(at, kMaxHeader);
    if (w.size() < 4 + 2 + 4 || parseHeader(w, n - at, name, size) != Header::Ok) return false;
    const std::uint64_t next = at + 4 + name.size() + 1 + 4 + size;
    if (n - next < 4) return false;
    const std::string_view v = source.window(next, kMaxHeader);
    return v.size() >= 4 && load32(v.data()) < limit;
  }

  // The last closed frame goes on (a dropped out-of-sequence frame interrupted it); its
  // entries are the last ones of the index.
  void reopenLastFrame() {
    suspect_.reset();
    current_ = index_.frames_.back();
    index_.frames_.pop_back();
    haveFrame_ = true;
    currentHasFrameInfo_ = false;
    for (const EntryRef& e : index_.entries(current_))
      currentHasFrameInfo_ = currentHasFrameInfo_ || e.name == frameInfoName_;
  }

  static std::uint32_t load32(const char* p) {
    // The format is little-endian; so is every machine KickLab targets.
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
  }

  // Names repeat in the same order every frame: try the name that followed `previous` last time.
  std::optional<std::uint16_t> intern(std::string_view name, std::uint16_t previous) {
    if (previous != kNoName) {
      const std::uint16_t guess = next_[previous];
      if (guess != kNoName && index_.names_[guess] == name) return guess;
    }
    std::uint16_t id;
    if (const auto it = ids_.find(name); it != ids_.end()) {
      id = it->second;
    } else {
      if (index_.names_.size() >= kMaxRepresentationNames) return std::nullopt;
      id = static_cast<std::uint16_t>(index_.names_.size());
      index_.names_.emplace_back(name);
      ids_.emplace(std::string(name), id);
      next_.push_back(kNoName);
      if (name == FrameInfo::kName) frameInfoName_ = id;
    }
    if (previous != kNoName) next_[previous] = id;
    return id;
  }

  // Page faults dominate indexing on virtual machines; transparent huge pages (where the
  // system offers them on request) cut their number by 512. Purely advisory.
  static void adviseHugePages(const void* data, std::size_t bytes) {
    constexpr std::uintptr_t kHuge = 2u << 20;
    const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }

  // Growing by doubling touches (and page-faults) twice the final memory and copies it; once
  // some entries are known, reserve for the whole file at the density seen so far (+10 %).
  void reserveFor(std::uint64_t pos, std::uint64_t n) {
    auto& entries = index_.entries_;
    if (entries.size() < 1024 || pos == 0) return;
    const double perByte = static_cast<double>(entries.size()) / static_cast<double>(pos);
    const auto estimate = static_cast<std::size_t>(perByte * static_cast<double>(n) * 1.1) + 1024;
    entries.reserve(std::max(estimate, entries.size() * 2));
    adviseHugePages(entries.data(), entries.capacity() * sizeof(EntryRef));
    index_.frames_.reserve(static_cast<std::size_t>(static_cast<double>(index_.frames_.size()) /
                                                    static_cast<double>(pos) * n * 1.1) +
                           64);
  }

  void closeFrame() {
    if (!haveFrame_) return;
    index_.frames_.push_back(current_);
    previousHadFrameInfo_ = currentHasFrameInfo_;
    haveFrame_ = false;
  }

  // The frame being read is dropped: its entries may be incomplete.
  void dropCurrentFrame() {
    if (!haveFrame_) return;
    index_.entries_.resize(current_.firstEntry);
    haveFrame_ = false;
  }

  void flushSuspect() {
    if (!suspect_) return;
    const FrameRef f = *suspect_;
    suspect_.reset();
    report(f.begin, f.number, "frame " + std::to_string(f.number) + " has no FrameInfo");
  }

  void report(std::uint64_t offset, std::optional<std::uint32_t> frame, const std::string& cause) {
    LogProblem p{offset, frame, formatProblem(file_, offset, frame, cause)};
    if (onProblem_) onProblem_(p);
    index_.problems_.push_back(std::move(p));
  }

  // The bad entry starts a new frame when its number differs: the current frame is then
  // complete. With the number unknown (cut inside it), FrameInfo (always last) decides.
  void settleCurrentFrame(std::optional<std::uint32_t> frame) {
    if (!haveFrame_) return;
    if (frame ? *frame != current_.number : currentHasFrameInfo_) closeFrame();
  }

  LogIndex truncated(std::uint64_t start, std::optional<std::uint32_t> frame) {
    settleCurrentFrame(frame);
    report(start, frame,
           "truncated at byte " + std::to_string(start) + ": cut-off entry (file ends at byte " +
               std::to_string(size_) + ")" +
               (haveFrame_ ? "; frame " + std::to_string(current_.number) + " dropped" : ""));
    return finish();
  }

  LogIndex stop(std::uint64_t start, std::optional<std::uint32_t> frame, const std::string& cause) {
    settleCurrentFrame(frame);
    report(start, frame,
           cause + "; reading stopped" +
               (haveFrame_ ? ", frame " + std::to_string(current_.number) + " dropped" : ""));
    return finish();
  }

  LogIndex finish() {
    flushSuspect();
    dropCurrentFrame();
    return std::move(index_);
  }

  std::uint64_t size_ = 0;
  const std::string& file_;
  const ProblemSink& onProblem_;
  LogIndex index_;
  FrameRef current_;
  bool haveFrame_ = false;
  bool currentHasFrameInfo_ = false;
  bool previousHadFrameInfo_ = false;
  bool sawFrameInfo_ = false;        // some frame so far had a FrameInfo
  std::optional<FrameRef> suspect_;  // closed without FrameInfo, not yet reported
  bool reportedOrder_ = false;       // an entry after the FrameInfo was reported for this frame
  std::uint16_t frameInfoName_ = kNoName;
  // Looked up by string_view (at every frame, in plausibleAt): no string is built for a lookup.
  struct NameHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  std::unordered_map<std::string, std::uint16_t, NameHash, std::equal_to<>> ids_;
  std::vector<std::uint16_t> next_;
};

LogIndex buildIndex(std::string_view data, const std::string& file, const ProblemSink& onProblem) {
  MemorySource source(data);
  return LogIndexBuilder(file, onProblem).build(source);
}

LogIndex buildIndexFromFile(int fd, std::uint64_t size, const std::string& file,
                            const ProblemSink& onProblem) {
  FileSource source(fd, size);
  return LogIndexBuilder(file, onProblem).build(source);
}

}  // namespace kicklab::log
