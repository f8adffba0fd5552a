// The one way independent work runs on threads here (the margins' batches, searches and rays; a
// campaign's runs and its search points): each thread takes the next index in [0, count). The
// first exception stops the others from taking more and is rethrown once all have joined.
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

// Up to `threads` threads, the caller's among them (at least one, at most `count`). Each thread
// first calls make_worker() for a body of its own (state a thread keeps, such as a worker process,
// lives in it and ends with the thread); body(i) returns false to end its thread, the others going
// on. `stop_early` (may be empty) is asked before each index: true ends every thread.
inline void for_each_index_on_workers(size_t count, int threads,
                                      const std::function<std::function<bool(size_t)>()>& make_worker,
                                      const std::function<bool()>& stop_early = {}) {
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::exception_ptr failure;
  auto work = [&] {
    try {
      const std::function<bool(size_t)> body = make_worker();
      for (;;) {
        if (stop.load() || (stop_early && stop_early())) return;
        const size_t i = next.fetch_add(1);
        if (i >= count || !body(i)) return;
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
      stop.store(true);
    }
  };
  std::vector<std::thread> pool;
  const size_t used = std::min(count, static_cast<size_t>(std::max(1, threads)));
  for (size_t w = 1; w < used; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

// The same with one body shared by every thread, which never ends its thread early.
inline void for_each_index_in_parallel(size_t count, int threads, const std::function<void(size_t)>& body) {
  for_each_index_on_workers(count, threads, [&] {
    return std::function<bool(size_t)>([&](size_t i) {
      body(i);
      return true;
    });
  });
}

}  // namespace cartpole
