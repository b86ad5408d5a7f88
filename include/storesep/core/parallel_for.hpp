#pragma once
/// @file
/// A deterministic parallel loop over [0, n): the range is cut into `threads` contiguous chunks
/// (the same cut for the same n and thread count), each run on its own std::thread. Every index
/// is processed by exactly one call with the same arithmetic whatever the thread count, so a
/// body that writes only its own outputs (no shared sums) gives bit-identical results for any
/// `threads`. Used for the panel method's influence-matrix fill and field-point velocities.
/// No OpenMP: the header-only form needs no compiler flag.

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace storesep {

/// Threads to use: `requested` if > 0, else std::thread::hardware_concurrency() (at least 1).
inline int resolve_thread_count(int requested) {
  if (requested > 0) return requested;
  const unsigned h = std::thread::hardware_concurrency();
  return h == 0 ? 1 : static_cast<int>(h);
}

/// Calls body(begin, end) on disjoint chunks covering [0, n), on up to `threads` threads (0: all
/// cores). Chunks below `min_chunk` indices are not split off (small loops stay serial).
/// An exception thrown by a body is rethrown here after every thread has joined.
template <class Body>
void parallel_for(std::ptrdiff_t n, int threads, Body&& body, std::ptrdiff_t min_chunk = 16) {
  if (n <= 0) return;
  const std::ptrdiff_t t = std::clamp<std::ptrdiff_t>(
      std::min<std::ptrdiff_t>(resolve_thread_count(threads), n / std::max<std::ptrdiff_t>(min_chunk, 1)), 1, n);
  if (t == 1) {
    body(std::ptrdiff_t{0}, n);
    return;
  }
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(t));
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(t - 1));
  auto run = [&](std::ptrdiff_t k) {
    try {
      body(n * k / t, n * (k + 1) / t);
    } catch (...) {
      errors[static_cast<std::size_t>(k)] = std::current_exception();
    }
  };
  for (std::ptrdiff_t k = 1; k < t; ++k) pool.emplace_back(run, k);
  run(0);
  for (auto& th : pool) th.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace storesep
