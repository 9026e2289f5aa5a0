#pragma once
/// \file ordered_scatter.hpp
/// \brief A parallel loop whose scattered sums do not depend on the thread count.

#include <Kokkos_Core.hpp>
#include <memory>
#include <type_traits>
#include <vector>

namespace slipscale::util {

/// \brief compute(k, out) for k in [0, n) in parallel on the host, then accumulate(k, out) in the
/// order k = 0, 1, …, n − 1. Sums scattered by `accumulate` are then bitwise the same for every
/// thread count and equal to the Serial build's: atomics would add in whatever order the
/// threads arrive, and a nonlinear path with cutbacks turns that round-off into different
/// results (the regression scenes compare at 1e-8). With the Serial execution space both run in
/// one pass, without the buffer of `Out`s. An item whose compute returns false is not
/// accumulated; returns how many those were.
template <class Out, class Compute, class Accumulate>
int ordered_scatter(const char* label, int n, const Compute& compute,
                    const Accumulate& accumulate) {
  using Exec = Kokkos::DefaultHostExecutionSpace;
  int failures = 0;
#ifdef KOKKOS_ENABLE_SERIAL
  if constexpr (std::is_same_v<Exec, Kokkos::Serial>) {
    Kokkos::parallel_reduce(
        label, Kokkos::RangePolicy<Exec>(0, n),
        [&](const int k, int& fail) {
          Out out;
          if (compute(k, out))
            accumulate(k, out);
          else
            ++fail;
        },
        failures);
    return failures;
  }
#endif
  // Not value-initialized: compute writes what accumulate reads (an Out may be kilobytes).
  std::unique_ptr<Out[]> buffer(new Out[static_cast<size_t>(n)]);
  std::vector<char> ok(static_cast<size_t>(n), 0);
  Out* b = buffer.get();
  char* f = ok.data();
  Kokkos::parallel_for(label, Kokkos::RangePolicy<Exec>(0, n),
                       [&](const int k) { f[k] = compute(k, b[k]) ? 1 : 0; });
  Kokkos::fence();
  for (int k = 0; k < n; ++k) {
    if (f[k])
      accumulate(k, b[k]);
    else
      ++failures;
  }
  return failures;
}

}  // namespace slipscale::util
