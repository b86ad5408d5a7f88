#pragma once
// Long numerical validations at coarse settings under the sanitizers (issue 9 item 8).
//
// The sanitizer configuration (.ci/run phase 3, STORESEP_SANITIZER_BUILD) is built at -O0 for
// its run-time checks of memory and undefined behaviour, where an Eigen-heavy trajectory runs
// 50-100x slower than in Release. A test whose run time comes from resolution (lattice size,
// grid nodes, step count, sample count) picks its setting with `full_or_coarse(full, coarse)`
// and carries the tag [coarse_under_sanitizers]: the sanitizers still see every code path, at a
// resolution whose numbers the test's tolerance must then allow (or the check that needs the
// full resolution is guarded by `if (!coarse_under_sanitizers)`). Release always runs in full.

namespace storesep::test {

#if defined(STORESEP_SANITIZER_BUILD)
inline constexpr bool coarse_under_sanitizers = true;
#else
inline constexpr bool coarse_under_sanitizers = false;
#endif

/// The full setting in Release, the coarse one under the sanitizers.
template <class T>
constexpr T full_or_coarse(T full, T coarse) {
  return coarse_under_sanitizers ? coarse : full;
}

}  // namespace storesep::test
