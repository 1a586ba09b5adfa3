// Splits an index range over the machine's cores for the planner's per-point loops (coverage, sampling).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <system_error>
#include <thread>
#include <vector>

namespace specscan::core {

/// Calls f(begin, end) for consecutive chunks of [0, n) of `chunk` indices (the last may be shorter), on up
/// to hardware_concurrency() threads (the calling one included). Every chunk is handed out exactly once;
/// which thread runs it is not fixed, so f must write only to the slots of its own range for the result to be
/// deterministic. f returns false to stop handing out further chunks (cancellation); parallelChunks then
/// returns false. Runs on the calling thread alone when n fits one chunk or no thread can be started.
template <typename F>
bool parallelChunks(size_t n, size_t chunk, F&& f) {
  chunk = std::max<size_t>(chunk, 1);
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  const auto worker = [&]() {
    while (!stop.load(std::memory_order_relaxed)) {
      const size_t begin = next.fetch_add(chunk, std::memory_order_relaxed);
      if (begin >= n) return;
      if (!f(begin, std::min(n, begin + chunk))) stop.store(true, std::memory_order_relaxed);
    }
  };
  const size_t chunks = (n + chunk - 1) / chunk;
  const size_t helpers = std::min<size_t>(std::max(1u, std::thread::hardware_concurrency()), chunks) - 1;
  std::vector<std::thread> threads;
  threads.reserve(helpers);
  for (size_t t = 0; t < helpers; ++t) {
    try {
      threads.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // out of threads: the ones started and this one take the whole range
    }
  }
  worker();
  for (auto& t : threads) t.join();
  return !stop.load();
}

}  // namespace specscan::core
