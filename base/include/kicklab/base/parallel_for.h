#pragma once
// Runs fn(i) for i in [0, count) on `threads` std::threads (work stealing by an atomic counter).
// Results must be written to slot i by fn, so they do not depend on the thread count or order.
// fn must not throw.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace kicklab::base {

/// 0 or less means "all hardware threads".
inline int resolveThreads(int threads) {
  if (threads > 0) return threads;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

template <typename Fn>
void parallelFor(std::size_t count, int threads, Fn&& fn) {
  const int n =
      std::min<int>(resolveThreads(threads), static_cast<int>(std::max<std::size_t>(count, 1)));
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) fn(i);
  };
  if (n <= 1) {
    worker();
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(n - 1);
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

}  // namespace kicklab::base
