// Homogeneous-deformation patch test: uniaxial-strain compression of a periodic block with a
// rough (curved) face under a dead-load pressure reproduces the exact homogeneous state for
// every degree and for the elastic, viscoelastic and damaged laws (one time step): u = (0, ε y)
// at every control point and P = P(diag(1, 1+ε)) at every point.
#include <gtest/gtest.h>

#include <cmath>

#include "material/kinematics.hpp"
#include "problems/compression.hpp"
#include "single_body.hpp"

namespace {

using namespace slipscale;

TEST(PatchTest, UniaxialStrainCompressionOfARoughBlockIsExact) {
  auto comm = Tpetra::getDefaultComm();
  const double L = 10.0, H = 6.0, p = 1.0, dt = 0.01;
  using State = material::ThermoViscoelastic::State;
  // Elastic body, viscoelastic body, viscoelastic body with damage off θ₀: one time step.
  std::vector<assembly::BodyMaterial> laws(3);
  laws[0].law.mu_v = 0.0;
  laws[2].law.damage = true;
  laws[2].theta = 310.0;
  for (const auto& bm : laws) {
    const double lam = problems::uniaxial_strain_history(bm, {p}, dt)[0];
    const double eps = lam - 1.0;
    // Exact homogeneous stress P = F S at F = diag(1, λ), from the same point update.
    const double c_exact[3] = {1.0, lam * lam, 0.0}, c0[3] = {1.0, 1.0, 0.0};
    State s0, s1;
    material::ThermoViscoelastic::Response r;
    bm.law.update(c_exact, c0, bm.theta, dt, s0, s1, r);
    const double P11 = r.S[0], P22 = lam * r.S[1];
    ASSERT_NEAR(P22, -p, 1e-11);  // the helper's Newton stops at the update's round-off floor
    for (int P = 1; P <= 4; ++P) {
      const auto z = geometry::FourierProfile::cosine(L, L, 1.5, -1.0);
      geometry::Patch patch(P, 10, 5, L, {z, 0.0}, {geometry::FourierProfile::flat(L), H});
      test_support::SingleBody sb(patch, bm, comm);
      auto& prob = *sb.prob;
      prob.set_time_step(dt);
      // Rough face: u = (0, ε Y) (exact: y is in the spline space); outer face: u_x = 0.
      prob.prescribe_face(0, geometry::Face::bottom, 0, [](double, double) { return 0.0; });
      prob.prescribe_face(0, geometry::Face::bottom, 1, [&](double, double y) { return eps * y; });
      prob.prescribe_face(0, geometry::Face::top, 0, [](double, double) { return 0.0; });
      prob.set_external_force(*assembly::face_traction(*sb.sys, 0, geometry::Face::top, 0.0, -p));
      Vector u(sb.sys->owned_map());
      prob.apply_dirichlet(u);
      Teuchos::ParameterList lp;
      solvers::LinearSolver ls(lp);
      solvers::NewtonOptions opt;
      // Above the residual's round-off floor (~4e-12 viscous, ~4e-11 with damage), far below
      // the exactness checked below.
      opt.relative_tolerance = 1e-12;
      opt.absolute_tolerance = 1e-10;
      const auto nr = solvers::newton_solve(prob, ls, u, opt);
      ASSERT_TRUE(nr.converged) << nr.message << " (law " << (&bm - &laws[0]) << ", P=" << P << ")";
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
        State a, b;
        material::ThermoViscoelastic::Response rq;
        bm.law.update(cc, c0, bm.theta, dt, a, b, rq);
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
}

}  // namespace
