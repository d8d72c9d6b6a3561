#include <algorithm>
#include <cstring>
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

class LogIndexBuilder {
 public:
  LogIndexBuilder(std::string_view data, const std::string& file, const ProblemSink& onProblem)
      : data_(data), file_(file), onProblem_(onProblem) {}

  LogIndex build() {
    const char* base = data_.data();
    const std::uint64_t n = data_.size();
    std::uint64_t pos = 0;
    std::uint16_t previousName = kNoName;
    while (pos < n) {
      const std::uint64_t start = pos;
      if (n - pos < 4) return truncated(start, std::nullopt);
      const std::uint32_t frame = load32(base + pos);
      if (haveFrame_ && frame < current_.number) {
        const std::uint32_t previous = current_.number;
        closeFrame();  // the previous frame ended cleanly; the bad entry is not part of it
        return stop(start, frame,
                    "frame number " + std::to_string(frame) + " is smaller than the previous " +
                        std::to_string(previous));
      }
      const std::uint64_t nameBegin = pos + 4;
      const std::uint64_t window = std::min<std::uint64_t>(n - nameBegin, kMaxNameLength + 1);
      const void* zero = std::memchr(base + nameBegin, '\0', window);
      if (zero == nullptr) {
        if (window < kMaxNameLength + 1) return truncated(start, frame);
        return stop(
            start, frame,
            "representation name has no '\\0' within " + std::to_string(kMaxNameLength) + " bytes");
      }
      const std::string_view name(base + nameBegin,
                                  static_cast<const char*>(zero) - (base + nameBegin));
      if (name.empty()) return stop(start, frame, "empty representation name");
      for (const char c : name) {
        if (c < 0x20 || c > 0x7e) {
          return stop(start, frame,
                      "representation name is not printable (byte " +
                          std::to_string(static_cast<unsigned char>(c)) + ")");
        }
      }
      pos = nameBegin + name.size() + 1;
      if (n - pos < 4) return truncated(start, frame);
      const std::uint32_t size = load32(base + pos);
      pos += 4;
      if (size > kMaxPayloadSize) {
        return stop(start, frame,
                    "corrupt size " + std::to_string(size) + " of '" + std::string(name) +
                        "' (limit " + std::to_string(kMaxPayloadSize) + ")");
      }
      if (n - pos < size) return truncated(start, frame);
      const auto id = intern(name, previousName);
      if (!id) return stop(start, frame, "more than 65535 representation names");
      previousName = *id;
      if (!haveFrame_ || frame != current_.number) {
        closeFrame();
        current_ = FrameRef{frame, start, 0, static_cast<std::uint32_t>(index_.entries_.size()), 0};
        haveFrame_ = true;
        currentHasFrameInfo_ = false;
      }
      index_.entries_.push_back(EntryRef{start, pos, size, *id});
      ++current_.entryCount;
      current_.end = pos + size;
      currentHasFrameInfo_ = currentHasFrameInfo_ || *id == frameInfoName_;
      pos += size;
    }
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
    if (const auto it = ids_.find(std::string(name)); it != ids_.end()) {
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
               std::to_string(data_.size()) + ")" +
               (haveFrame_ ? "; frame " + std::to_string(current_.number) + " dropped" : ""));
    return finish();
  }

  LogIndex stop(std::uint64_t start, std::uint32_t frame, const std::string& cause) {
    settleCurrentFrame(frame);
    report(start, frame,
           cause + "; reading stopped" +
               (haveFrame_ ? ", frame " + std::to_string(current_.number) + " dropped" : ""));
    return finish();
  }

  LogIndex finish() {
    dropCurrentFrame();
    return std::move(index_);
  }

  std::string_view data_;
  const std::string& file_;
  const ProblemSink& onProblem_;
  LogIndex index_;
  FrameRef current_;
  bool haveFrame_ = false;
  bool currentHasFrameInfo_ = false;
  bool previousHadFrameInfo_ = false;
  std::uint16_t frameInfoName_ = kNoName;
  std::unordered_map<std::string, std::uint16_t> ids_;
  std::vector<std::uint16_t> next_;
};

LogIndex buildIndex(std::string_view data, const std::string& file, const ProblemSink& onProblem) {
  return LogIndexBuilder(data, file, onProblem).build();
}

}  // namespace kicklab::log
