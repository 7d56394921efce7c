// parallelFor: runs fn(i) for i in [0, count) on up to `threads` std::jthreads pulling indices from a
// shared counter (work-stealing by slab). Callers write disjoint outputs per index, so the result never
// depends on the thread count or the schedule (generation and chunk counting rely on that).
#pragma once

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace terranaut::planet {

// Threads to use when the caller says 0: the machine's, at least 1.
inline int defaultThreadCount() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

template <class Fn> void parallelFor(int count, int threads, Fn&& fn) {
  if (count <= 0)
    return;
  if (threads <= 0)
    threads = defaultThreadCount();
  threads = std::min(threads, count);
  if (threads == 1) {
    for (int i = 0; i < count; ++i)
      fn(i);
    return;
  }
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next.fetch_add(1, std::memory_order_relaxed); i < count;
         i = next.fetch_add(1, std::memory_order_relaxed))
      fn(i);
  };
  {
    std::vector<std::jthread> pool;
    pool.reserve(static_cast<std::size_t>(threads - 1));
    for (int t = 1; t < threads; ++t)
      pool.emplace_back(worker);
    worker(); // the calling thread works too
  }           // jthreads join here
}

} // namespace terranaut::planet
