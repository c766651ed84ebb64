// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_PARALLEL_H
#define CGAL_SWEEP_INTERNAL_PARALLEL_H

// The one thread pool of CGAL_sweep: the per-volume stages of assemblies (detect_sweeps(),
// detect_assembly()) run on it; `number_of_threads` (Sweep_parameters.h) sets its size and 1 runs
// serially. Every call writes only its own output slot, so the results do not depend on the
// number of threads. (CGAL::for_each with a concurrency tag needs TBB, which is optional in CGAL
// and not installed here; this pool has no dependency beyond the standard library.)

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

// `n` threads, or all cores for 0 (the default of every thread count of the package).
inline unsigned threads_or_all_cores(unsigned n)
{
  const unsigned hw = std::thread::hardware_concurrency();
  return n ? n : (hw == 0 ? 1u : hw);
}

// Runs f1(i) for i in [0, n1), then f2(j) for j in [0, n2), on `threads` threads started once
// (dynamic distribution in chunks; every call writes only its own output slot). The second
// phase starts when the first is complete. Exceptions are passed to the caller.
template <class F1, class F2>
void parallel_two_phases(unsigned threads, std::size_t n1, const F1& f1, std::size_t n2, const F2& f2)
{
  if(threads <= 1 || (n1 < 2 && n2 < 2)) {
    for(std::size_t i = 0; i < n1; ++i) f1(i);
    for(std::size_t i = 0; i < n2; ++i) f2(i);
    return;
  }
  const unsigned nt = unsigned((std::min)(std::size_t(threads), (std::max)(n1, n2)));
  auto chunk_of = [nt](std::size_t n) { return n / (std::size_t(nt) * 32) == 0 ? std::size_t(1) : n / (std::size_t(nt) * 32); };
  const std::size_t c1 = chunk_of(n1), c2 = chunk_of(n2);
  std::atomic<std::size_t> next1(0), next2(0);
  std::atomic<unsigned> done1(0);
  std::atomic<bool> failed(false);
  std::exception_ptr error;
  std::mutex m;
  std::condition_variable cv;
  auto run = [&](std::atomic<std::size_t>& next, std::size_t n, std::size_t c, const auto& f) {
    for(;;) {
      std::size_t b = next.fetch_add(c);
      if(b >= n || failed) return;
      try {
        for(std::size_t i = b; i < (std::min)(n, b + c); ++i) f(i);
      } catch(...) {
        std::lock_guard<std::mutex> lock(m);
        if(!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  auto work = [&]() {
    run(next1, n1, c1, f1);
    {
      std::unique_lock<std::mutex> lock(m);
      if(++done1 == nt) cv.notify_all();
      else cv.wait(lock, [&] { return done1 == nt; });
    }
    run(next2, n2, c2, f2);
  };
  std::vector<std::thread> pool;
  for(unsigned t = 1; t < nt; ++t) pool.emplace_back(work);
  work();
  for(auto& t : pool) t.join();
  if(error) std::rethrow_exception(error);
}

// Runs f(i) for i in [0, n) on `threads` threads (see parallel_two_phases()).
template <class F>
void parallel_for(std::size_t n, unsigned threads, const F& f)
{
  parallel_two_phases(threads, n, f, 0, [](std::size_t) {});
}

} // namespace internal

} // namespace Sweep
} // namespace CGAL

#endif
