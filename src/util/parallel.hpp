#pragma once
// parallel_for(n, threads, f): calls f(i) for i = 0..n-1 on up to `threads` threads and returns
// when all are done.  Results must be written by index, so the outcome does not depend on the
// thread count or the schedule.  Each thread has its own MPFR working precision and caches
// (mp_real.hpp, gauss_legendre.hpp are thread-local), so f must set the precision it needs.
// MPFR is used from several threads only if it was built thread-safe (mpfr_buildopt_tls_p);
// otherwise everything runs on the calling thread.  The first exception thrown by any f is
// rethrown after all threads have stopped.
#include <mpfr.h>

#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace diskcert {

// The default thread count of the commands: every core.
inline int default_threads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

inline int usable_threads(int requested) {
  if (requested <= 1 || !mpfr_buildopt_tls_p()) return 1;
  return requested;
}

inline void parallel_for(size_t n, int threads, const std::function<void(size_t)>& f) {
  const int t = std::min<int>(usable_threads(threads), static_cast<int>(n));
  if (t <= 1) {
    for (size_t i = 0; i < n; ++i) f(i);
    return;
  }
  std::atomic<size_t> next{0};
  std::exception_ptr error;
  std::mutex mu;
  const auto worker = [&]() {
    for (;;) {
      const size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        f(i);
      } catch (...) {
        std::lock_guard<std::mutex> g(mu);
        if (!error) error = std::current_exception();
        next = n;  // stop handing out work
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < t; ++k) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace diskcert
