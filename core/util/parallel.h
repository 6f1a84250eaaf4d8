#pragma once
// Work over many independent items on several threads, with progress and cancellation.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace ogsgg {

/** Called with (done, total); return false to cancel. Always called on the caller's thread. */
using ProgressFn = std::function<bool(size_t done, size_t total)>;

struct RunOptions {
  int threads = 0;      // 0: every core
  ProgressFn progress;  // may be empty
  int threadCount() const { return threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }
};

/** Runs fn(i) for i in [0, n) on run.threadCount() threads; false if the progress callback cancelled. */
inline bool parallelFor(size_t n, const RunOptions& run, const std::function<void(size_t)>& fn) {
  std::atomic<size_t> next{0}, done{0};
  std::atomic<bool> cancelled{false};
  auto worker = [&] {
    for (size_t i; !cancelled && (i = next.fetch_add(1)) < n;) {
      fn(i);
      done.fetch_add(1);
    }
  };
  const int extra = std::min<int>(run.threadCount() - 1, static_cast<int>(n > 1 ? n - 1 : 0));
  std::vector<std::thread> pool;
  pool.reserve(static_cast<size_t>(extra));
  for (int t = 0; t < extra; ++t) pool.emplace_back(worker);
  // The caller works too, and reports progress between its items.
  size_t reported = 0;
  for (size_t i; !cancelled && (i = next.fetch_add(1)) < n;) {
    fn(i);
    done.fetch_add(1);
    if (run.progress && done - reported >= std::max<size_t>(1, n / 200)) {
      reported = done;
      if (!run.progress(reported, n)) cancelled = true;
    }
  }
  for (std::thread& t : pool) t.join();
  if (run.progress && !cancelled) run.progress(n, n);
  return !cancelled;
}

}  // namespace ogsgg
