// Manufactured finite-strain solution: u* = a (sin 2πx sin πy, ½ cos 2πx sin πy) on the
// periodic unit block (u* = 0 on both faces), body force b = −Div P(I + ∇u*). The observed L2
// convergence order of the Newton solution is P+1 (2 for P = 1) within 0.3.
#include <gtest/gtest.h>

#include <cmath>

#include "material/kinematics.hpp"
#include "single_body.hpp"

namespace {

using namespace slipscale;
constexpr double pi = 3.14159265358979323846;
constexpr double amp = 0.03;

void exact(double x, double y, double u[2], double g[2][2]) {
  const double sx = std::sin(2 * pi * x), cx = std::cos(2 * pi * x);
  const double sy = std::sin(pi * y), cy = std::cos(pi * y);
  u[0] = amp * sx * sy;
  u[1] = 0.5 * amp * cx * sy;
  g[0][0] = amp * 2 * pi * cx * sy;
  g[0][1] = amp * pi * sx * cy;
  g[1][0] = -0.5 * amp * 2 * pi * sx * sy;
  g[1][1] = 0.5 * amp * pi * cx * cy;
}

// P(F(X)) from the material.
void piola_at(const material::ElasticOgden& m, double x, double y, double P[2][2]) {
  double u[2], g[2][2];
  exact(x, y, u, g);
  const double F[2][2] = {{1 + g[0][0], g[0][1]}, {g[1][0], 1 + g[1][1]}};
  double c[3];
  material::right_cauchy_green(F, c);
  material::ElasticOgden::Response r;
  m.response(c, r);
  material::first_piola(F, r.S, P);
}

// b = −Div P by fourth-order central differences (error ~1e-12, far below the FE errors).
void body_force(const material::ElasticOgden& m, double x, double y, double* b) {
  const double h = 1e-3;
  const double w[4] = {1.0 / 12, -8.0 / 12, 8.0 / 12, -1.0 / 12};
  const double o[4] = {-2, -1, 1, 2};
  b[0] = b[1] = 0.0;
  for (int k = 0; k < 4; ++k) {
    double Px[2][2], Py[2][2];
    piola_at(m, x + o[k] * h, y, Px);
    piola_at(m, x, y + o[k] * h, Py);
    for (int i = 0; i < 2; ++i) b[i] -= w[k] * (Px[i][0] + Py[i][1]) / h;
  }
}

double l2_error(int P, int n, Teuchos::RCP<const Comm> comm) {
  material::ElasticOgden m;
  m.mu = 1.0;
  m.kappa = 10.0;
  const auto flat = geometry::FourierProfile::flat(1.0);
  geometry::Patch patch(P, n, n, 1.0, {flat, 0.0}, {flat, 1.0});
  assembly::BodyMaterial bm;  // the same law: elastic body at θ₀
  bm.law.mu_e = m.mu;
  bm.law.kappa_e = m.kappa;
  bm.law.mu_v = 0.0;
  test_support::SingleBody sb(patch, bm, comm);
  auto& prob = *sb.prob;
  for (auto face : {geometry::Face::bottom, geometry::Face::top})
    for (int c = 0; c < 2; ++c) prob.prescribe_face(0, face, c, [](double, double) { return 0.0; });
  assembly::set_body_force(sb.sys->quadrature()[0],
                           [&](double x, double y, double* b) { body_force(m, x, y, b); });
  Vector u(sb.sys->owned_map());
  Teuchos::ParameterList lp;
  solvers::LinearSolver ls(lp);
  solvers::NewtonOptions opt;
  opt.relative_tolerance = 1e-13;
  const auto nr = solvers::newton_solve(prob, ls, u, opt);
  EXPECT_TRUE(nr.converged) << nr.message;
  // Error with P+3 Gauss points per direction.
  const auto q = assembly::build_body_quadrature(*sb.disc, 0, P + 3);
  const auto uq = sb.at_points(q, u);
  auto X = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q.X);
  auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), q.weight);
  double e2 = 0.0, n2 = 0.0;
  size_t k = 0;
  for (int l = 0; l < q.num_elements(); ++l)
    for (int iq = 0; iq < q.points; ++iq, ++k) {
      double ue[2], g[2][2];
      exact(X(l, iq, 0), X(l, iq, 1), ue, g);
      e2 += w(l, iq) * (std::pow(uq[k][0] - ue[0], 2) + std::pow(uq[k][1] - ue[1], 2));
      n2 += w(l, iq) * (ue[0] * ue[0] + ue[1] * ue[1]);
    }
  double ge2 = 0.0, gn2 = 0.0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, e2, Teuchos::outArg(ge2));
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, n2, Teuchos::outArg(gn2));
  return std::sqrt(ge2 / gn2);
}

TEST(Manufactured, L2ConvergenceOrderIsPPlusOne) {
  auto comm = Tpetra::getDefaultComm();
  for (int P = 1; P <= 4; ++P) {
    const std::vector<int> meshes =
        P == 1 ? std::vector<int>{8, 16, 32} : std::vector<int>{6, 12, 24};
    std::vector<double> err;
    for (int n : meshes) err.push_back(l2_error(P, n, comm));
    const double order = std::log2(err[1] / err[2]);
    const double expected = P == 1 ? 2.0 : P + 1.0;
    if (comm->getRank() == 0)
      std::printf("P=%d errors %.3e %.3e %.3e  observed order %.2f (expected %.0f)\n", P, err[0],
                  err[1], err[2], order, expected);
    EXPECT_NEAR(order, expected, 0.3) << "P=" << P;
  }
}

}  // namespace
