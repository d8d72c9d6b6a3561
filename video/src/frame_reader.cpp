#include "kicklab/video/frame_reader.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

#include "frame_decoder.h"

namespace kicklab::video {

using detail::FrameDecoder;

namespace {

struct PrefetchJob {
  std::int64_t first = 0, last = 0;
};

}  // namespace

struct FrameReader::Impl {
  std::string path;
  ReaderOptions options;
  VideoInfo info;
  FrameIndex index;

  // Caller side, guarded by `mutex`.
  mutable std::mutex mutex;
  std::unique_ptr<FrameDecoder> decoder;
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
                 std::to_string(index.frameCount() - 1)};
  }

  void evict() {
    while (static_cast<int>(cache.size()) > std::max(1, options.cacheFrames)) {
      const auto front = cache.begin(), back = std::prev(cache.end());
      const auto victim = cursor - front->first >= back->first - cursor ? front : back;
      decoder->recycle(std::move(victim->second.rgb));
      cache.erase(victim);
    }
  }

  bool takePrefetched(std::int64_t n) {
    std::lock_guard lock(prefetchMutex);
    auto it = prefetched.find(n);
    if (it == prefetched.end()) return false;
    cache[n] = it->second;
    return true;
  }

  // Precondition: mutex held, 0 <= first <= last < frameCount.
  Result<VideoFrame> decodeRange(std::int64_t first, std::int64_t last) {
    ++stats.decodes;
    auto err = decoder->decode(
        first, last, options.outWidth, options.outHeight,
        [this](std::int64_t m) { return cache.count(m) == 0; },
        [this](VideoFrame f) { cache[f.number] = std::move(f); });
    const auto& ds = decoder->stats();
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
    if (n < 0 || n >= index.frameCount()) return frameError(n);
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
    return decodeRange(std::max<std::int64_t>(0, std::min(firstToKeep, n)), n);
  }

  void workerLoop() {
    std::unique_ptr<FrameDecoder> own;
    std::string openError;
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
      if (!own && openError.empty()) {
        openError = FrameDecoder::open(path, index, options.threads, own);
        if (own) own->setSkipNonReference(options.skipNonReference);
      }
      if (own) {
        // Errors here only mean the frames are not prefetched; frame() reports them itself.
        (void)own->decode(
            job.first, job.last, w, h,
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
  if (options.outWidth < 0 || options.outHeight < 0 ||
      (options.outWidth == 0) != (options.outHeight == 0)) {
    return Error{path + ": output size must be both 0 (native) or both positive"};
  }
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->options = options;
  auto info = probeVideo(path);
  if (!info) return Error{info.error()};
  impl->info = std::move(*info);
  auto index = options.indexCachePath.empty() ? buildFrameIndex(path)
                                              : loadOrBuildFrameIndex(path, options.indexCachePath);
  if (!index) return Error{index.error()};
  impl->index = std::move(*index);
  if (auto err = FrameDecoder::open(path, impl->index, options.threads, impl->decoder);
      !err.empty()) {
    return Error{err};
  }
  impl->decoder->setSkipNonReference(options.skipNonReference);
  impl->info.variableFrameRate = impl->index.isVariableFrameRate();
  Impl* raw = impl.get();
  impl->worker = std::thread([raw] { raw->workerLoop(); });
  return FrameReader(std::move(impl));
}

const VideoInfo& FrameReader::info() const {
  return impl_->info;
}
const FrameIndex& FrameReader::index() const {
  return impl_->index;
}
std::int64_t FrameReader::frameCount() const {
  return impl_->index.frameCount();
}

Result<VideoFrame> FrameReader::frame(std::int64_t n) {
  std::lock_guard lock(impl_->mutex);
  return impl_->at(n, n);
}

Result<VideoFrame> FrameReader::frameAtTime(double seconds) {
  std::lock_guard lock(impl_->mutex);
  const std::int64_t n = impl_->index.frameAt(seconds);
  if (n < 0) {
    return Error{impl_->path + ": time " + std::to_string(seconds) + " s outside the video (0 .. " +
                 std::to_string(impl_->index.durationSeconds()) + " s)"};
  }
  return impl_->at(n, n);
}

Result<VideoFrame> FrameReader::next() {
  std::lock_guard lock(impl_->mutex);
  if (impl_->cursor < 0) return Error{impl_->path + ": next(): no frame read yet"};
  if (impl_->cursor + 1 >= impl_->index.frameCount()) {
    return Error{impl_->path + ": next(): already at the last frame"};
  }
  return impl_->at(impl_->cursor + 1, impl_->cursor + 1);
}

Result<VideoFrame> FrameReader::previous() {
  std::lock_guard lock(impl_->mutex);
  if (impl_->cursor < 0) return Error{impl_->path + ": previous(): no frame read yet"};
  if (impl_->cursor == 0) return Error{impl_->path + ": previous(): already at frame 0"};
  const std::int64_t target = impl_->cursor - 1;
  const std::int64_t key = impl_->index.keyframeAtOrBefore(target);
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
  const auto count = impl_->index.frameCount();
  const int k = std::max(1, impl_->options.prefetchFrames);
  for (double t : times) {
    const std::int64_t n = impl_->index.frameAt(t);
    if (n >= 0) jobs.push_back({n, std::min(count - 1, n + k - 1)});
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
