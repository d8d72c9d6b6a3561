#include "kicklab/video/frame_reader.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include "frame_decoder.h"

namespace kicklab::video {

using detail::DecodeStats;
using detail::FrameDecoder;

namespace {

struct PrefetchJob {
  std::int64_t first = 0, last = 0;  // joined frames, both in one chapter
};

// The open decoders of one side (caller or prefetch thread), one per chapter, opened on first
// use. At most kOpenChapters stay open (least recently used closed first): a decoder holds its
// reference frames, and a long game has many chapters.
class ChapterDecoders {
 public:
  static constexpr size_t kOpenChapters = 2;

  ChapterDecoders(const Recording& recording, int threads, bool skipNonReference)
      : recording_(recording), threads_(threads), skip_(skipNonReference) {}

  // The decoder of `chapter`, or nullptr with `error` set.
  FrameDecoder* get(int chapter, std::string& error) {
    for (auto it = open_.begin(); it != open_.end(); ++it) {
      if (it->first != chapter) continue;
      std::rotate(open_.begin(), it, it + 1);
      return open_.front().second.get();
    }
    const Chapter& c = recording_.chapters()[static_cast<size_t>(chapter)];
    std::unique_ptr<FrameDecoder> d;
    error = FrameDecoder::open(c.path, c.index, threads_, d);
    if (!d) return nullptr;
    d->setSkipNonReference(skip_);
    if (open_.size() >= kOpenChapters) {
      add(retired_, open_.back().second->stats());
      open_.pop_back();
    }
    open_.insert(open_.begin(), {chapter, std::move(d)});
    return open_.front().second.get();
  }

  // The most recently used decoder (nullptr before any).
  FrameDecoder* recent() { return open_.empty() ? nullptr : open_.front().second.get(); }

  // Summed over every decoder this side ever had.
  DecodeStats stats() const {
    DecodeStats s = retired_;
    for (const auto& entry : open_) add(s, entry.second->stats());
    return s;
  }

 private:
  static void add(DecodeStats& to, const DecodeStats& s) {
    to.packetsSent += s.packetsSent;
    to.badPackets += s.badPackets;
    to.framesConverted += s.framesConverted;
    to.seeks += s.seeks;
  }

  const Recording& recording_;
  int threads_;
  bool skip_;
  std::vector<std::pair<int, std::unique_ptr<FrameDecoder>>> open_;
  DecodeStats retired_;  // of the decoders closed so far
};

std::string checkOutputSize(const std::string& path, const ReaderOptions& options) {
  if (options.outWidth < 0 || options.outHeight < 0 ||
      (options.outWidth == 0) != (options.outHeight == 0)) {
    return path + ": output size must be both 0 (native) or both positive";
  }
  return {};
}

}  // namespace

struct FrameReader::Impl {
  std::string path;  // the first chapter's, for messages about the recording as a whole
  ReaderOptions options;
  VideoInfo info;
  Recording recording;

  // Caller side, guarded by `mutex`.
  mutable std::mutex mutex;
  std::unique_ptr<ChapterDecoders> decoders;
  std::map<std::int64_t, VideoFrame> cache;
  std::int64_t cursor = -1;
  ReaderStats stats;

  // Prefetch side, guarded by `prefetchMutex`. Lock order: mutex before prefetchMutex.
  std::mutex prefetchMutex;
  std::condition_variable prefetchCv;
  std::deque<PrefetchJob> jobs;
  std::map<std::int64_t, VideoFrame> prefetched;
  std::deque<std::int64_t> prefetchedOrder;
  std::uint64_t generation = 0;  // bumped when the output size changes
  bool stop = false, busy = false;
  std::thread worker;

  ~Impl() {
    {
      std::lock_guard lock(prefetchMutex);
      stop = true;
    }
    prefetchCv.notify_all();
    if (worker.joinable()) worker.join();
  }

  Error frameError(std::int64_t n) const {
    return Error{path + ": frame " + std::to_string(n) + " outside 0.." +
                 std::to_string(recording.frameCount() - 1)};
  }

  void evict() {
    FrameDecoder* pool = decoders->recent();
    while (static_cast<int>(cache.size()) > std::max(1, options.cacheFrames)) {
      const auto front = cache.begin(), back = std::prev(cache.end());
      const auto victim = cursor - front->first >= back->first - cursor ? front : back;
      if (pool != nullptr) pool->recycle(std::move(victim->second.rgb));
      cache.erase(victim);
    }
  }

  // Decodes joined frames first..last (one chapter) with `decoder`, handing each wanted frame on
  // the joined clock to `sink`; "" or the decoder's error.
  std::string decodeChapter(ChapterDecoders& set, std::int64_t first, std::int64_t last, int w,
                            int h, const std::function<bool(std::int64_t)>& want,
                            const std::function<void(VideoFrame)>& sink) const {
    const ChapterFrame at = recording.locate(last);
    std::string error;
    FrameDecoder* d = set.get(at.chapter, error);
    if (d == nullptr) return error;
    const std::int64_t base = recording.chapters()[static_cast<size_t>(at.chapter)].firstFrame;
    return d->decode(
        first - base, last - base, w, h, [&](std::int64_t m) { return want(m + base); },
        [&](VideoFrame f) {
          f.number += base;
          f.time = recording.timeOf(f.number);
          sink(std::move(f));
        });
  }

  bool takePrefetched(std::int64_t n) {
    std::lock_guard lock(prefetchMutex);
    auto it = prefetched.find(n);
    if (it == prefetched.end()) return false;
    cache[n] = it->second;
    return true;
  }

  // Precondition: mutex held, 0 <= first <= last < frameCount, both in one chapter.
  Result<VideoFrame> decodeRange(std::int64_t first, std::int64_t last) {
    ++stats.decodes;
    auto err = decodeChapter(
        *decoders, first, last, options.outWidth, options.outHeight,
        [this](std::int64_t m) { return cache.count(m) == 0; },
        [this](VideoFrame f) { cache[f.number] = std::move(f); });
    const DecodeStats ds = decoders->stats();
    stats.seeks = ds.seeks;
    stats.framesConverted = ds.framesConverted;
    stats.badPackets = ds.badPackets;
    stats.packetsSent = ds.packetsSent;
    if (!err.empty()) return Error{err};
    cursor = last;
    auto it = cache.find(last);
    if (it == cache.end()) return Error{path + ": frame " + std::to_string(last) + " missing"};
    VideoFrame out = it->second;
    evict();
    return out;
  }

  Result<VideoFrame> at(std::int64_t n, std::int64_t firstToKeep) {
    if (n < 0 || n >= recording.frameCount()) return frameError(n);
    if (auto it = cache.find(n); it != cache.end()) {
      ++stats.cacheHits;
      cursor = n;
      return it->second;
    }
    if (takePrefetched(n)) {
      ++stats.prefetchHits;
      cursor = n;
      VideoFrame out = cache[n];
      evict();
      return out;
    }
    // A decode never crosses a cut: each chapter is decoded by its own decoder.
    const std::int64_t chapterStart =
        recording.chapters()[static_cast<size_t>(recording.locate(n).chapter)].firstFrame;
    return decodeRange(std::max(chapterStart, std::min(firstToKeep, n)), n);
  }

  void workerLoop() {
    ChapterDecoders own(recording, options.threads, options.skipNonReference);
    for (;;) {
      PrefetchJob job;
      std::uint64_t gen = 0;
      int w = 0, h = 0;
      {
        std::unique_lock lock(prefetchMutex);
        prefetchCv.wait(lock, [this] { return stop || !jobs.empty(); });
        if (stop) return;
        job = jobs.front();
        jobs.pop_front();
        busy = true;
        gen = generation;
        w = options.outWidth;
        h = options.outHeight;
      }
      {
        // Errors here only mean the frames are not prefetched; frame() reports them itself.
        (void)decodeChapter(
            own, job.first, job.last, w, h,
            [&](std::int64_t m) {
              std::lock_guard lock(prefetchMutex);
              return prefetched.count(m) == 0 && gen == generation;
            },
            [&](VideoFrame f) {
              std::lock_guard lock(prefetchMutex);
              if (gen != generation) return;
              prefetchedOrder.push_back(f.number);
              prefetched[f.number] = std::move(f);
              while (static_cast<int>(prefetched.size()) > std::max(1, options.prefetchCapacity)) {
                prefetched.erase(prefetchedOrder.front());
                prefetchedOrder.pop_front();
              }
            });
      }
      {
        std::lock_guard lock(prefetchMutex);
        busy = false;
      }
      prefetchCv.notify_all();
    }
  }
};

FrameReader::FrameReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FrameReader::FrameReader(FrameReader&&) noexcept = default;
FrameReader& FrameReader::operator=(FrameReader&&) noexcept = default;
FrameReader::~FrameReader() = default;

Result<FrameReader> FrameReader::open(const std::string& path, const ReaderOptions& options) {
  return openChapters({path}, options);
}

Result<FrameReader> FrameReader::openChapters(const std::vector<std::string>& chapterPaths,
                                              const ReaderOptions& options) {
  if (chapterPaths.empty()) return Error{"video: no file to open"};
  if (auto err = checkOutputSize(chapterPaths.front(), options); !err.empty()) return Error{err};
  // Probe first: a missing or non-video file is reported as probing finds it.
  auto info = probeVideo(chapterPaths.front());
  if (!info) return Error{info.error()};
  auto recording = openRecording(chapterPaths, options.indexCachePath, options.onProblem);
  if (!recording) return Error{recording.error()};
  return create(std::move(*recording), options, std::move(*info));
}

Result<FrameReader> FrameReader::open(Recording recording, const ReaderOptions& options) {
  if (recording.chapterCount() == 0) return Error{"video: recording has no chapter"};
  if (auto err = checkOutputSize(recording.path(), options); !err.empty()) return Error{err};
  auto info = probeVideo(recording.path());
  if (!info) return Error{info.error()};
  return create(std::move(recording), options, std::move(*info));
}

Result<FrameReader> FrameReader::create(Recording recording, const ReaderOptions& options,
                                        VideoInfo info) {
  auto impl = std::make_unique<Impl>();
  impl->path = recording.path();
  impl->options = options;
  impl->recording = std::move(recording);
  impl->info = std::move(info);
  impl->decoders =
      std::make_unique<ChapterDecoders>(impl->recording, options.threads, options.skipNonReference);
  // Open the first chapter's decoder now: a file without a usable decoder fails here.
  std::string error;
  if (impl->decoders->get(0, error) == nullptr) return Error{error};
  bool vfr = false;
  for (const Chapter& c : impl->recording.chapters()) vfr = vfr || c.index.isVariableFrameRate();
  impl->info.variableFrameRate = vfr;
  if (impl->recording.chapterCount() > 1)
    impl->info.durationSeconds = impl->recording.durationSeconds();
  Impl* raw = impl.get();
  impl->worker = std::thread([raw] { raw->workerLoop(); });
  return FrameReader(std::move(impl));
}

const VideoInfo& FrameReader::info() const {
  return impl_->info;
}
const Recording& FrameReader::recording() const {
  return impl_->recording;
}
const FrameIndex& FrameReader::index() const {
  return impl_->recording.chapters().front().index;
}
std::int64_t FrameReader::frameCount() const {
  return impl_->recording.frameCount();
}

Result<VideoFrame> FrameReader::frame(std::int64_t n) {
  std::lock_guard lock(impl_->mutex);
  return impl_->at(n, n);
}

Result<VideoFrame> FrameReader::frameAtTime(double seconds) {
  std::lock_guard lock(impl_->mutex);
  const std::int64_t n = impl_->recording.frameAt(seconds);
  if (n < 0) {
    return Error{impl_->path + ": time " + std::to_string(seconds) + " s outside the video (0 .. " +
                 std::to_string(impl_->recording.durationSeconds()) + " s)"};
  }
  return impl_->at(n, n);
}

Result<VideoFrame> FrameReader::next() {
  std::lock_guard lock(impl_->mutex);
  if (impl_->cursor < 0) return Error{impl_->path + ": next(): no frame read yet"};
  if (impl_->cursor + 1 >= impl_->recording.frameCount()) {
    return Error{impl_->path + ": next(): already at the last frame"};
  }
  return impl_->at(impl_->cursor + 1, impl_->cursor + 1);
}

Result<VideoFrame> FrameReader::previous() {
  std::lock_guard lock(impl_->mutex);
  if (impl_->cursor < 0) return Error{impl_->path + ": previous(): no frame read yet"};
  if (impl_->cursor == 0) return Error{impl_->path + ": previous(): already at frame 0"};
  const std::int64_t target = impl_->cursor - 1;
  const ChapterFrame local = impl_->recording.locate(target);
  const std::int64_t key = impl_->recording.joinedFrame(
      local.chapter,
      impl_->recording.chapters()[static_cast<size_t>(local.chapter)].index.keyframeAtOrBefore(
          local.frame));
  const int batch = std::max(1, std::min(impl_->options.backwardBatch, impl_->options.cacheFrames));
  return impl_->at(target, std::max(key, target - batch + 1));
}

std::int64_t FrameReader::cursor() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->cursor;
}

Status FrameReader::setOutputSize(int width, int height) {
  if (width < 0 || height < 0 || (width == 0) != (height == 0)) {
    return Error{impl_->path + ": output size must be both 0 (native) or both positive"};
  }
  std::lock_guard lock(impl_->mutex);
  std::lock_guard plock(impl_->prefetchMutex);
  impl_->options.outWidth = width;
  impl_->options.outHeight = height;
  impl_->cache.clear();
  impl_->prefetched.clear();
  impl_->prefetchedOrder.clear();
  ++impl_->generation;
  return Ok{};
}

void FrameReader::prefetch(const std::vector<double>& times) {
  std::vector<PrefetchJob> jobs;
  const Recording& r = impl_->recording;
  const int k = std::max(1, impl_->options.prefetchFrames);
  for (double t : times) {
    // The frames after a time may run on into the next chapter: one job per chapter touched.
    std::int64_t n = r.frameAt(t);
    const std::int64_t end = n < 0 ? n : std::min(r.frameCount() - 1, n + k - 1);
    while (n >= 0 && n <= end) {
      const Chapter& c = r.chapters()[static_cast<size_t>(r.locate(n).chapter)];
      const std::int64_t last = std::min(end, c.firstFrame + c.index.frameCount() - 1);
      jobs.push_back({n, last});
      n = last + 1;
    }
  }
  {
    std::lock_guard lock(impl_->prefetchMutex);
    impl_->jobs.assign(jobs.begin(), jobs.end());
  }
  impl_->prefetchCv.notify_all();
}

void FrameReader::waitForPrefetch() {
  std::unique_lock lock(impl_->prefetchMutex);
  impl_->prefetchCv.wait(lock, [this] { return impl_->jobs.empty() && !impl_->busy; });
}

ReaderStats FrameReader::stats() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->stats;
}

}  // namespace kicklab::video
