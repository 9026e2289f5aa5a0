// The element tangent equals the central finite-difference derivative of the element residual,
// for every degree, on elements of a rough (curved) patch, with a body force, for the full
// thermo-viscoelastic law with damage (algorithmic tangent) and for an elastic body (whole rows,
// and the upper triangles mirrored as the assembly forms them for a symmetric law).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "assembly/body_quadrature.hpp"
#include "basis/degree_dispatch.hpp"
#include "geometry/sample.hpp"
#include "reference_point.hpp"

namespace {

using namespace slipscale;

/// The element tangent (whole rows, or upper triangles mirrored when Symmetric) against central
/// differences of the element residual.
template <int P, bool Symmetric>
void check_element(const assembly::BodyQuadrature& q, int l, const assembly::BodyMaterial& mat) {
  constexpr int NB = (P + 1) * (P + 1), nd = 2 * NB;
  auto N = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q.N);
  auto dN = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q.dNdX);
  auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q.weight);
  std::mt19937 gen(5 + l);
  std::uniform_real_distribution<double> d(-0.08, 0.08);
  double u[NB][2];
  for (auto& a : u) a[0] = d(gen), a[1] = d(gen);
  using Matrix = element::ElementMatrix<NB, Symmetric>;
  auto element = [&](const double(*uu)[2], double* R, Matrix* K) {
    for (int a = 0; a < nd; ++a) R[a] = 0.0;
    if (K) K->zero();
    for (int iq = 0; iq < q.points; ++iq)
      test_support::reference_point<NB, Symmetric>(
          mat, 0.01, test_support::point_at<NB>(N, dN, w, l, iq, 0.3, -0.7), uu, R, K);
    if (K) K->finish();
  };
  std::vector<double> R(nd), Rp(nd), Rm(nd);
  auto Km = std::make_unique<Matrix>();
  element(u, R.data(), Km.get());
  const double* K = Km->K;
  double kmax = 0.0;
  for (int k = 0; k < nd * nd; ++k) kmax = std::max(kmax, std::abs(K[k]));
  const double h = 1e-6;
  double err = 0.0;
  for (int b = 0; b < nd; ++b) {
    double up[NB][2], um[NB][2];
    for (int A = 0; A < NB; ++A)
      for (int i = 0; i < 2; ++i) up[A][i] = um[A][i] = u[A][i];
    up[b / 2][b % 2] += h;
    um[b / 2][b % 2] -= h;
    element(up, Rp.data(), nullptr);
    element(um, Rm.data(), nullptr);
    for (int a = 0; a < nd; ++a)
      err = std::max(err, std::abs((Rp[a] - Rm[a]) / (2 * h) - K[a * nd + b]));
  }
  EXPECT_LT(err, 1e-7 * kmax) << "P=" << P << " element " << l << " symmetric " << Symmetric;
}

TEST(ElementTangent, MatchesFiniteDifferencesOfTheResidual) {
  for (int P = 1; P <= 4; ++P) {
    geometry::SampleSpec spec;
    spec.slave = {P, 6, 3};
    spec.master = {P, 6, 3};
    spec.roughness.type = "bilateral";
    const geometry::Sample s = geometry::build_sample(spec);
    assembly::Discretization d({&s.bodies[0]}, 1, 0);
    const auto q = assembly::build_body_quadrature(d, 0);
    // The full law (viscous branch, damage, off θ₀) and the elastic body.
    assembly::BodyMaterial visco, elastic;
    visco.law.damage = true;
    visco.theta = 310.0;
    elastic.law.mu_v = 0.0;
    for (const auto* m : {&visco, &elastic})
      for (int l : {0, 4, q.num_elements() - 1})
        basis::with_degree(P, [&](auto pc) {
          constexpr int Pc = decltype(pc)::value;
          check_element<Pc, false>(q, l, *m);
          if (m->law.symmetric_tangent()) check_element<Pc, true>(q, l, *m);
        });
  }
}

}  // namespace
