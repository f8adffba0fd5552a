// The margins' one way of running independent work on threads: body(i) for every i in
// [0, count), each thread taking the next index. The first exception stops the others from
// taking more and is rethrown once all have joined. Private to src/margins/.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace cartpole {

// Up to `threads` threads, the caller's among them (at least one, at most `count`).
inline void for_each_index_in_parallel(size_t count, int threads, const std::function<void(size_t)>& body) {
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::exception_ptr failure;
  auto work = [&] {
    for (;;) {
      if (stop.load()) return;
      const size_t i = next.fetch_add(1);
      if (i >= count) return;
      try {
        body(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        stop.store(true);
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  const size_t used = std::min(count, static_cast<size_t>(std::max(1, threads)));
  for (size_t w = 1; w < used; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace cartpole
