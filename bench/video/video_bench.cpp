// kicklab_video benchmarks. Input files come from environment variables (bench/video/run.sh
// makes them and runs the ffmpeg baselines):
//   KICKLAB_BENCH_LONG_1080   10-minute 1080p H.264 (index build)
//   KICKLAB_BENCH_1080        1080p H.264, GOP 250, B-frames (decode throughput, seeks, prefetch)
//   KICKLAB_BENCH_720         720p H.264 (decode throughput)
//   KICKLAB_BENCH_THREADS     decoder/encoder threads (default 2)
// A benchmark whose file is not given is skipped with a message.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "kicklab/video/frame_index.h"
#include "kicklab/video/frame_reader.h"
#include "kicklab/video/libav_log.h"
#include "kicklab/video/video_encoder.h"

namespace kicklab::video {
namespace {

using Clock = std::chrono::steady_clock;

std::string envPath(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? v : "";
}

int threads() {
  const char* v = std::getenv("KICKLAB_BENCH_THREADS");
  return v != nullptr ? std::atoi(v) : 2;
}

double ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

void BM_IndexBuild(benchmark::State& state) {
  const auto path = envPath("KICKLAB_BENCH_LONG_1080");
  if (path.empty()) return state.SkipWithError("KICKLAB_BENCH_LONG_1080 not set");
  std::int64_t frames = 0;
  for (auto _ : state) {
    auto index = buildFrameIndex(path);
    if (!index) return state.SkipWithError(index.error().c_str());
    frames = index->frameCount();
  }
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_IndexBuild)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_IndexFromCache(benchmark::State& state) {
  const auto path = envPath("KICKLAB_BENCH_LONG_1080");
  if (path.empty()) return state.SkipWithError("KICKLAB_BENCH_LONG_1080 not set");
  const std::string cache = path + ".kvidx";
  std::filesystem::remove(cache);
  if (!loadOrBuildFrameIndex(path, cache)) return state.SkipWithError("index failed");
  for (auto _ : state) {
    bool hit = false;
    auto index = loadOrBuildFrameIndex(path, cache, &hit);
    if (!index || !hit) return state.SkipWithError("cache not used");
  }
  std::filesystem::remove(cache);
}
BENCHMARK(BM_IndexFromCache)->Unit(benchmark::kMillisecond)->Iterations(5);

// Sequential decoding + RGB conversion at full size, args: 0 = 1080p file, 1 = 720p file.
void BM_DecodeThroughput(benchmark::State& state) {
  const auto path = envPath(state.range(0) == 0 ? "KICKLAB_BENCH_1080" : "KICKLAB_BENCH_720");
  if (path.empty()) return state.SkipWithError("decode file not set");
  ReaderOptions options;
  options.threads = threads();
  std::int64_t frames = 0;
  for (auto _ : state) {
    auto reader = FrameReader::open(path, options);
    if (!reader) return state.SkipWithError(reader.error().c_str());
    if (!reader->frame(0)) return state.SkipWithError("frame 0");
    frames = 1;
    while (reader->next()) ++frames;
  }
  state.counters["frames"] = static_cast<double>(frames);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(frames),
                                             benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_DecodeThroughput)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

// Random frame-accurate seeks; arg: 1 = skip non-reference frames (default), 0 = naive.
void BM_RandomSeek(benchmark::State& state) {
  const auto path = envPath("KICKLAB_BENCH_1080");
  if (path.empty()) return state.SkipWithError("KICKLAB_BENCH_1080 not set");
  ReaderOptions options;
  options.threads = threads();
  options.skipNonReference = state.range(0) == 1;
  auto reader = FrameReader::open(path, options);
  if (!reader) return state.SkipWithError(reader.error().c_str());
  std::mt19937 rng(42);
  std::uniform_int_distribution<std::int64_t> pick(0, reader->frameCount() - 1);
  std::vector<double> latencies;
  for (auto _ : state) {
    const auto n = pick(rng);
    const auto t0 = Clock::now();
    auto f = reader->frame(n);
    latencies.push_back(ms(Clock::now() - t0));
    if (!f) return state.SkipWithError(f.error().c_str());
  }
  state.counters["p50_ms"] = percentile(latencies, 0.5);
  state.counters["p95_ms"] = percentile(latencies, 0.95);
  state.counters["max_ms"] = percentile(latencies, 1.0);
  const auto stats = reader->stats();
  state.counters["seeks"] = static_cast<double>(stats.seeks);
  state.counters["packets"] = static_cast<double>(stats.packetsSent);
}
BENCHMARK(BM_RandomSeek)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(100)
    ->UseRealTime();

// Jump to the next event after prefetching the upcoming event times.
void BM_PrefetchedJump(benchmark::State& state) {
  const auto path = envPath("KICKLAB_BENCH_1080");
  if (path.empty()) return state.SkipWithError("KICKLAB_BENCH_1080 not set");
  ReaderOptions options;
  options.threads = threads();
  auto reader = FrameReader::open(path, options);
  if (!reader) return state.SkipWithError(reader.error().c_str());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pick(0.0, reader->index().durationSeconds() - 1.0);
  std::vector<double> latencies;
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<double> events = {pick(rng), pick(rng), pick(rng)};
    reader->prefetch(events);
    reader->waitForPrefetch();  // the user is still watching the current kick meanwhile
    state.ResumeTiming();
    const auto t0 = Clock::now();
    auto f = reader->frameAtTime(events[0]);
    latencies.push_back(ms(Clock::now() - t0));
    if (!f) return state.SkipWithError(f.error().c_str());
  }
  state.counters["p50_ms"] = percentile(latencies, 0.5);
  state.counters["p95_ms"] = percentile(latencies, 0.95);
}
BENCHMARK(BM_PrefetchedJump)->Unit(benchmark::kMillisecond)->Iterations(20)->UseRealTime();

// Encoding 720p30 RGB frames (a moving synthetic pattern) + 48 kHz audio; arg = frames.
void BM_Encode720(benchmark::State& state) {
  const int w = 1280, h = 720, frames = static_cast<int>(state.range(0));
  const char* preset = std::getenv("KICKLAB_BENCH_PRESET");
  std::vector<std::uint8_t> rgb(static_cast<size_t>(w) * h * 3), background(rgb.size());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      auto* p = &background[(static_cast<size_t>(y) * w + x) * 3];
      p[0] = 40, p[2] = 40;
      p[1] = static_cast<std::uint8_t>(120 + (x / 64 + y / 64) % 2 * 20);
    }
  }
  std::vector<float> audio(1600);
  const std::string path =
      (std::filesystem::temp_directory_path() / "kicklab_bench_encode.mp4").string();
  for (auto _ : state) {
    EncoderSettings s;
    s.width = w;
    s.height = h;
    s.threads = threads();
    if (preset != nullptr) s.preset = preset;
    auto enc = VideoEncoder::open(path, s);
    if (!enc) return state.SkipWithError(enc.error().c_str());
    for (int k = 0; k < frames; ++k) {
      // A field-like background with a moving ball: cheap to draw, so the encoder is measured.
      std::copy(background.begin(), background.end(), rgb.begin());
      const int bx = 40 + (3 * k) % (w - 80), by = h / 2;
      for (int y = by - 20; y < by + 20; ++y) {
        for (int x = bx - 20; x < bx + 20; ++x) {
          if ((x - bx) * (x - bx) + (y - by) * (y - by) >= 400) continue;
          auto* p = &rgb[(static_cast<size_t>(y) * w + x) * 3];
          p[0] = 255, p[1] = 128, p[2] = 0;
        }
      }
      if (!enc->addFrame(rgb.data(), w * 3)) return state.SkipWithError("addFrame");
      if (!enc->addAudio(audio.data(), audio.size())) return state.SkipWithError("addAudio");
    }
    if (!enc->finish()) return state.SkipWithError("finish");
  }
  std::filesystem::remove(path);
  state.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Encode720)->Arg(900)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace kicklab::video

int main(int argc, char** argv) {
  kicklab::video::setLibavLog(kicklab::video::LibavLog::kErrors);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
