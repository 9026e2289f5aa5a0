// Westergaard's periodic wavy contact (Johnson, Contact Mechanics §13.2): a slave with the small
// cosine z = −A cos(2πx/λ) pressed on a flat master, both elastic and thick (H = 2L), no
// friction. The contact half-width a obeys sin²(πa/λ) = t̄_N/p*, p* = πE*A/λ, and the pressure
// p(x) = 2 t̄_N cos(πx/λ)/sin²(πa/λ) · √(sin²(πa/λ) − sin²(πx/λ)). The half-width is read off
// the computed nodal pressures: p²/cos²(πx/λ) is linear in sin²(πx/λ) with its root at
// sin²(πa/λ); the fit uses the active points inside 0.85 a (the edge is smeared over one basis
// support). Checked within 2 % at t̄_N/p* = 0.2 and 0.5 (measured: 0.11 % and 0.22 %).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "assembly/face_loads.hpp"
#include "assembly/mechanics_problem.hpp"
#include "contact/mortar_contact.hpp"
#include "geometry/sample.hpp"

namespace {

using namespace slipscale;

TEST(Westergaard, ContactHalfWidthOfAWavySurface) {
  auto comm = Tpetra::getDefaultComm();
  const double lambda = 10.0, A = 0.05 * std::sqrt(2.0);
  geometry::SampleSpec spec;
  spec.length = lambda;
  spec.height = 2.0 * lambda;
  spec.roughness.type = "unilateral";
  spec.roughness.wavelength = lambda;
  spec.roughness.rms = A / std::sqrt(2.0);
  const int nx = 100;  // 75 gives 0.06 % / 1.2 %, 50 fails the low load (3.4 %)
  spec.slave = {2, nx, 2 * nx / 5};
  spec.master = {2, nx, 2 * nx / 5};
  const auto sample = geometry::build_sample(spec);
  assembly::Discretization disc({&sample.bodies[0], &sample.bodies[1]}, comm->getSize(),
                                comm->getRank());
  assembly::FESystem sys(disc, comm, 0, {contact::MortarContact::face_dofs(disc)});
  std::vector<assembly::BodyMaterial> mats(2);
  for (auto& m : mats) m.law.mu_v = 0.0;
  mats[0].law.mu_e = 5.0, mats[0].law.kappa_e = 60.0;
  mats[1].law.mu_e = 0.625, mats[1].law.kappa_e = 7.5;
  assembly::MechanicsProblem prob(sys, mats);
  auto zero = [](double, double) { return 0.0; };
  prob.prescribe_face(0, geometry::Face::top, 0, zero);
  prob.prescribe_face(1, geometry::Face::bottom, 0, zero);
  prob.prescribe_face(1, geometry::Face::bottom, 1, zero);
  contact::ContactOptions co;
  co.penalty = 50.0;  // ~25 E*/h: Newton robust at these small loads; Uzawa does the rest
  co.friction = 0.0;
  contact::MortarContact contact(disc, sys.owned_map(), co);
  prob.set_extra_terms(
      [&](const Vector& u, Vector& R, bool with_matrix) { contact.add(u, sys, R, with_matrix); });
  // Plane-strain E* of the pair: 1/E* = Σ (1 − ν²)/E.
  double inv = 0.0;
  for (const auto& m : mats) {
    const double mu = m.law.mu_e, k = m.law.kappa_e;
    const double E = 9 * k * mu / (3 * k + mu), nu = (3 * k - 2 * mu) / (2 * (3 * k + mu));
    inv += (1 - nu * nu) / E;
  }
  const double p_star = M_PI * (1.0 / inv) * A / lambda;
  auto unit = assembly::face_traction(sys, 0, geometry::Face::top, 0.0, -1.0);
  Vector u(sys.owned_map()), f(sys.owned_map());
  auto slave_y = Teuchos::rcp(new Vector(sys.owned_map()));
  {
    auto h = slave_y->getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t l = 0; l < disc.owned_dofs().size(); ++l) {
      int b, cp;
      disc.node_location(static_cast<int>(disc.owned_dofs()[l] / 2), b, cp);
      h(l, 0) = (b == 0 && disc.owned_dofs()[l] % 2 == 1) ? 1.0 : 0.0;
    }
  }
  Teuchos::ParameterList lp;
  solvers::LinearSolver ls(lp);
  solvers::NewtonOptions opt;
  opt.relative_tolerance = 1e-10;
  const auto& sp = sample.bodies[0];
  const int ns = sp.num_cp_x();
  bool first = true;
  const int substeps = 4;
  for (double ratio : {0.2, 0.5}) {
    // Load in a few steps up to t̄_N = ratio p*; augmented Lagrangian at each.
    for (int k = 1; k <= substeps; ++k) {
      const double load =
          ratio * p_star * (ratio == 0.2 ? double(k) / substeps : 0.4 + 0.6 * double(k) / substeps);
      f.update(load, *unit, 0.0);
      prob.set_external_force(f);
      if (first) u.update(-contact.rigid_approach(u, load * lambda), *slave_y, 1.0);
      first = false;
      double violation = 1.0;
      int aug = 0;
      for (; aug < 50 && violation > 1e-5; ++aug) {
        prob.apply_dirichlet(u);
        const auto nr = solvers::newton_solve(prob, ls, u, opt, f.norm2());
        ASSERT_TRUE(nr.converged) << nr.message << " " << prob.last_failure();
        violation = contact.augment();
      }
      ASSERT_LT(aug, 50);
    }
    // Nodal pressures against x_A (Greville abscissa of the slave's face control points; the
    // contact is centred on x = 0, where the cosine slave is lowest).
    double sxx = 0, sx = 0, sy = 0, sxy = 0, n = 0, active_length = 0;
    const double s_exact = ratio;  // sin²(πa/λ)
    const double a_exact = lambda / M_PI * std::asin(std::sqrt(s_exact));
    for (int A_ = 0; A_ < ns; ++A_) {
      double x = sp.kx().greville(A_);
      if (x > 0.5 * lambda) x -= lambda;
      if (contact.state()[A_] != 0) active_length += contact.weight0()[A_];
      if (std::abs(x) > 0.85 * a_exact || contact.pressure()[A_] <= 0) continue;
      const double c = std::cos(M_PI * x / lambda), s = std::sin(M_PI * x / lambda);
      const double X = s * s, Y = std::pow(contact.pressure()[A_], 2) / (c * c);
      sx += X, sy += Y, sxx += X * X, sxy += X * Y, n += 1;
    }
    ASSERT_GE(n, 5);
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    const double icpt = (sy - slope * sx) / n;
    const double s_fit = -icpt / slope;
    const double a_fit = lambda / M_PI * std::asin(std::sqrt(s_fit));
    if (comm->getRank() == 0)
      std::printf(
          "t_N/p* = %.2f: a exact %.4f, fitted %.4f (rel. %.2e), active nodal length / 2 = %.4f\n",
          ratio, a_exact, a_fit, (a_fit - a_exact) / a_exact, 0.5 * active_length);
    EXPECT_NEAR(a_fit, a_exact, 0.02 * a_exact);
  }
}

}  // namespace
