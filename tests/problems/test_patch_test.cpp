// Homogeneous-deformation patch test: uniaxial-strain compression of a periodic block with a
// rough (curved) face under a dead-load pressure reproduces the exact homogeneous state for
// every degree: u = (0, ε y) at every control point and P = P(diag(1, 1+ε)) at every point.
#include <gtest/gtest.h>

#include <cmath>

#include "material/kinematics.hpp"
#include "problems/compression.hpp"
#include "single_body.hpp"

namespace {

using namespace slipscale;

TEST(PatchTest, UniaxialStrainCompressionOfARoughBlockIsExact) {
  auto comm = Tpetra::getDefaultComm();
  const double L = 10.0, H = 6.0, p = 1.0;
  material::ElasticOgden m;
  const double lam = problems::uniaxial_strain_stretch(m, p);
  const double eps = lam - 1.0;
  // Exact homogeneous stress P = F S at F = diag(1, λ).
  material::ElasticOgden::Response r;
  const double c[3] = {1.0, lam * lam, 0.0};
  m.response(c, r);
  const double P11 = r.S[0], P22 = lam * r.S[1];
  ASSERT_NEAR(P22, -p, 1e-13);
  for (int P = 1; P <= 4; ++P) {
    const auto z = geometry::FourierProfile::cosine(L, L, 1.5, -1.0);
    geometry::Patch patch(P, 10, 5, L, {z, 0.0}, {geometry::FourierProfile::flat(L), H});
    test_support::SingleBody sb(patch, m, comm);
    auto& prob = *sb.prob;
    // Rough face: u = (0, ε Y) (exact: y is in the spline space); outer face: u_x = 0.
    prob.prescribe_face(0, problems::Face::bottom, 0, [](double, double) { return 0.0; });
    prob.prescribe_face(0, problems::Face::bottom, 1, [&](double, double y) { return eps * y; });
    prob.prescribe_face(0, problems::Face::top, 0, [](double, double) { return 0.0; });
    prob.set_external_force(*prob.face_traction(0, problems::Face::top, 0.0, -p));
    Vector u(sb.sys->owned_map());
    prob.apply_dirichlet(u);
    Teuchos::ParameterList lp;
    solvers::LinearSolver ls(lp);
    solvers::NewtonOptions opt;
    opt.relative_tolerance = 1e-14;
    opt.absolute_tolerance = 1e-13;
    const auto nr = solvers::newton_solve(prob, ls, u, opt);
    ASSERT_TRUE(nr.converged) << nr.message;
    // Control values.
    auto uh = u.getLocalViewHost(Tpetra::Access::ReadOnly);
    double err_u = 0.0;
    for (size_t l = 0; l < uh.extent(0); ++l) {
      const GO g = u.getMap()->getGlobalElement(l);
      int b, cp;
      sb.disc->node_location(static_cast<int>(g / 2), b, cp);
      const double exact = g % 2 == 0 ? 0.0 : eps * patch.cp_y(cp);
      err_u = std::max(err_u, std::abs(uh(l, 0) - exact));
    }
    EXPECT_LT(err_u, 1e-10 * std::abs(eps) * H) << "P=" << P;
    // Stress at every quadrature point.
    std::vector<double> grad;
    sb.at_points(sb.sys->quadrature()[0], u, &grad);
    double err_p = 0.0;
    for (size_t k = 0; k < grad.size() / 4; ++k) {
      const double F[2][2] = {{1 + grad[4 * k], grad[4 * k + 1]},
                              {grad[4 * k + 2], 1 + grad[4 * k + 3]}};
      double cc[3], Pq[2][2];
      material::right_cauchy_green(F, cc);
      material::ElasticOgden::Response rq;
      m.response(cc, rq);
      material::first_piola(F, rq.S, Pq);
      for (int i = 0; i < 2; ++i)
        for (int J = 0; J < 2; ++J) {
          const double ex = (i == 0 && J == 0) ? P11 : (i == 1 && J == 1) ? P22 : 0.0;
          err_p = std::max(err_p, std::abs(Pq[i][J] - ex));
        }
    }
    EXPECT_LT(err_p, 1e-10 * p) << "P=" << P;
  }
}

}  // namespace
