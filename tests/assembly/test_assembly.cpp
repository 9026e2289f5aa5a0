// Kokkos assembly into the Tpetra FECrsMatrix equals a plain serial reference assembly of the
// same operator (dense, every element on every rank), at np = 1 and np = 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "assembly/fe_system.hpp"
#include "geometry/sample.hpp"
#include "reference_point.hpp"

namespace {

using namespace slipscale;

template <int NB>
void reference_element(const assembly::BodyQuadrature& qh, int l, const assembly::BodyMaterial& mat,
                       double dt, const std::vector<double>& uglob, std::vector<double>& K,
                       std::vector<double>& R, int ndof) {
  constexpr int nd = 2 * NB;
  auto N = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), qh.N);
  auto dN = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), qh.dNdX);
  auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), qh.weight);
  auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), qh.nodes);
  double ue[NB][2];
  for (int A = 0; A < NB; ++A)
    for (int i = 0; i < 2; ++i) ue[A][i] = uglob[2 * nodes(l, A) + i];
  std::vector<double> Re(nd, 0.0), Ke(nd * nd);
  // The same operator as the assembly: upper triangles mirrored for a symmetric tangent.
  auto sum_points = [&](auto& E) {
    E.zero();
    for (int q = 0; q < qh.points; ++q)
      test_support::reference_point(mat, dt, test_support::point_at<NB>(N, dN, w, l, q), ue,
                                    Re.data(), &E);
    E.finish();
    std::copy(E.K, E.K + nd * nd, Ke.begin());
  };
  if (mat.law.symmetric_tangent()) {
    auto E = std::make_unique<element::ElementMatrix<NB, true>>();
    sum_points(*E);
  } else {
    auto E = std::make_unique<element::ElementMatrix<NB, false>>();
    sum_points(*E);
  }
  for (int a = 0; a < nd; ++a) {
    const int ga = 2 * nodes(l, a / 2) + a % 2;
    R[ga] += Re[a];
    for (int b = 0; b < nd; ++b)
      K[size_t(ga) * ndof + 2 * nodes(l, b / 2) + b % 2] += Ke[a * nd + b];
  }
}

TEST(Assembly, KokkosEqualsSerialReference) {
  auto comm = Tpetra::getDefaultComm();
  geometry::SampleSpec spec;
  spec.slave = {3, 6, 3};
  spec.master = {2, 5, 4};  // different degree and mesh per body
  spec.roughness.type = "bilateral";
  spec.length = 10.0;
  const geometry::Sample sample = geometry::build_sample(spec);
  std::vector<const geometry::Patch*> bodies{&sample.bodies[0], &sample.bodies[1]};
  assembly::Discretization disc(bodies, comm->getSize(), comm->getRank());
  assembly::FESystem sys(disc, comm);
  // Full law: viscoelastic slave with damage at 30 °C, viscoelastic master at θ₀.
  std::vector<assembly::BodyMaterial> mats(2);
  mats[0].law.damage = true;
  mats[0].theta = 303.15;
  mats[1].law.mu_e = 0.625;
  mats[1].law.kappa_e = 7.5;
  mats[1].law.mu_v = 3.125;
  mats[1].law.kappa_v = 37.5;
  const double dt = 0.01;

  // A smooth, non-trivial displacement field, the same on every rank.
  const int ndof = disc.num_dofs();
  std::vector<double> ug(ndof);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> dist(-0.05, 0.05);
  for (double& v : ug) v = dist(gen);
  Vector u(sys.owned_map()), R(sys.owned_map());
  // Natural dof index of a global dof of this (rank-renumbered) discretization.
  auto natural = [&](GO g) { return 2 * disc.natural(static_cast<int>(g / 2)) + g % 2; };
  for (size_t l = 0; l < sys.owned_map()->getNodeNumElements(); ++l)
    u.replaceLocalValue(l, ug[natural(sys.owned_map()->getGlobalElement(l))]);
  sys.assemble_mechanics(mats, dt, u, R, true);

  // Reference: dense, all elements, plain loops, natural numbering (one rank).
  assembly::Discretization all(bodies, 1, 0);
  std::vector<double> Kref(size_t(ndof) * ndof, 0.0), Rref(ndof, 0.0);
  for (int b = 0; b < 2; ++b) {
    const auto q = assembly::build_body_quadrature(all, b);
    for (int l = 0; l < q.num_elements(); ++l) {
      if (q.degree == 3) reference_element<16>(q, l, mats[b], dt, ug, Kref, Rref, ndof);
      if (q.degree == 2) reference_element<9>(q, l, mats[b], dt, ug, Kref, Rref, ndof);
    }
  }
  auto K = sys.matrix();
  double kmax = 0.0;
  for (double v : Kref) kmax = std::max(kmax, std::abs(v));
  double err_k = 0.0, err_r = 0.0, rmax = 0.0;
  const size_t nrow = K->getNodeNumRows();
  for (size_t l = 0; l < nrow; ++l) {
    const GO g = natural(K->getRowMap()->getGlobalElement(l));
    const size_t n = K->getNumEntriesInGlobalRow(K->getRowMap()->getGlobalElement(l));
    typename CrsMatrix::nonconst_global_inds_host_view_type cols("cols", n);
    typename CrsMatrix::nonconst_values_host_view_type vals("vals", n);
    size_t got;
    K->getGlobalRowCopy(K->getRowMap()->getGlobalElement(l), cols, vals, got);
    std::vector<double> row(Kref.begin() + g * ndof, Kref.begin() + (g + 1) * ndof);
    for (size_t k = 0; k < got; ++k) row[natural(cols(k))] -= vals(k);
    for (double v : row) err_k = std::max(err_k, std::abs(v));
    err_r = std::max(err_r, std::abs(R.getData()[l] - Rref[g]));
    rmax = std::max(rmax, std::abs(Rref[g]));
  }
  EXPECT_LT(err_k, 1e-12 * kmax);
  EXPECT_LT(err_r, 1e-12 * std::max(rmax, 1.0));
  EXPECT_GT(rmax, 0.0);
}

}  // namespace
