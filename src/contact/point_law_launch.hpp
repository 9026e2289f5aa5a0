#pragma once
/// \file point_law_launch.hpp
/// \brief Launch the contact point law (kernels/contact/point_law.hpp) over the slave control
/// points on an execution space, one work item per point ("slipscale::contact::point_law").

#include <Kokkos_Core.hpp>
#include <vector>

#include "contact/point_law.hpp"

namespace slipscale::contact {

/// \brief The per-point inputs of the law: multipliers and normalized weighted gap and slip.
struct PointInputs {
  std::vector<double> lambda_n, lambda_t, gap_over_w, slip_over_w;
};

/// \brief r[A] = law.evaluate(λ_N,A, λ_T,A, g̃_A/w_A⁰, s̃_A/w_A⁰) for every point A, on `exec`.
template <class Exec>
std::vector<PointResponse> evaluate_point_law(const Exec& exec, const PointLaw& law,
                                              const PointInputs& in) {
  using Memory = typename Exec::memory_space;
  const int n = static_cast<int>(in.gap_over_w.size());
  Kokkos::View<double* [4], Memory> x("slipscale::contact::point_inputs", n);
  auto xh = Kokkos::create_mirror_view(x);
  for (int A = 0; A < n; ++A) {
    xh(A, 0) = in.lambda_n[A];
    xh(A, 1) = in.lambda_t[A];
    xh(A, 2) = in.gap_over_w[A];
    xh(A, 3) = in.slip_over_w[A];
  }
  Kokkos::deep_copy(x, xh);
  Kokkos::View<PointResponse*, Memory> r("slipscale::contact::point_responses", n);
  Kokkos::parallel_for(
      "slipscale::contact::point_law", Kokkos::RangePolicy<Exec>(exec, 0, n),
      KOKKOS_LAMBDA(const int A) { r(A) = law.evaluate(x(A, 0), x(A, 1), x(A, 2), x(A, 3)); });
  auto rh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), r);
  return std::vector<PointResponse>(rh.data(), rh.data() + n);
}

/// \brief The same on the default execution space.
inline std::vector<PointResponse> evaluate_point_law(const PointLaw& law, const PointInputs& in) {
  return evaluate_point_law(Kokkos::DefaultExecutionSpace(), law, in);
}

}  // namespace slipscale::contact
