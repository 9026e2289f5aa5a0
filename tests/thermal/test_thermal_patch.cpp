// Thermal patch test and 1D series conduction (DESIGN.md §5): two flat bodies with non-matching
// meshes and different degrees, compressed by t̄_N (augmented Lagrangian, uniform pressure),
// then the thermal phase with h̄ᶜ into the slave's outer face and θ_ABP⁽²⁾ on the master's.
// Exact solution (two bars in series with a contact conductance k_c p^a, spatial Fourier law on
// the uniformly compressed configuration): θ is linear in the current y in each body, the
// master's top is at θ̄⁽²⁾, the jump is h̄ᶜ/(k_c t̄_N^a) everywhere, the slave's slope h̄ᶜ/k⁽¹⁾.
// B-splines reproduce linear fields, so every control value is that linear function of its
// control point's current y. Energy balance: the heat leaving the master equals h̄ᶜ.
#include <gtest/gtest.h>

#include <Teuchos_CommHelpers.hpp>
#include <cmath>

#include "../contact/flat_stack.hpp"
#include "thermal/thermal_phase.hpp"

namespace {

using namespace slipscale;
using slipscale::testing::flat_stack;

void series_conduction(const Teuchos::ParameterList& linear, bool nodal = true) {
  auto comm = Tpetra::getDefaultComm();
  const double tN = 1.5;
  auto f = flat_stack(tN, 1e3, 0.2);
  auto& prob = *f.prob;
  auto& contact = *f.contact;
  Vector u(f.sys->owned_map());
  Teuchos::ParameterList lp;
  solvers::LinearSolver ls(lp);
  solvers::NewtonOptions opt;
  opt.relative_tolerance = 1e-11;  // the residual's round-off floor is ~1e-12 (BLAS-dependent)
  double change = 1.0;
  for (int uzawa = 0; uzawa < 30 && change > 1e-12; ++uzawa) {
    prob.apply_dirichlet(u);
    const auto nr = solvers::newton_solve(prob, ls, u, opt);
    ASSERT_TRUE(nr.converged) << nr.message;
    change = contact.augment();
  }
  ASSERT_LT(change, 1e-12);
  // Different conductivities through k_θ1 and the bodies' temperatures; a = 2.
  thermal::ThermalOptions to;
  to.k_theta0 = 1.0;
  to.k_theta1 = 0.02;
  to.k_c = 4.0;
  to.exponent = 2.0;
  to.heat_flux = 0.7;
  to.linear = linear;
  to.nodal_contact = nodal;
  const double theta0 = 293.15, th1 = theta0 + 10.0, th2 = theta0 - 5.0;
  const double k1 = 1.0 + 0.02 * 10.0, k2 = 1.0 - 0.02 * 5.0;
  thermal::ThermalPhase phase(*f.sys, to, {th1, th2}, theta0);
  const auto ts = phase.solve(u, contact);
  const double h = to.heat_flux, jump = h / (to.k_c * tN * tN);

  // Current y of the master's bottom and the slave's bottom (flat, uniform).
  const auto& d = *f.disc;
  const auto& map = *f.sys->owned_map();
  auto uv = u.getLocalViewHost(Tpetra::Access::ReadOnly);
  auto tv = phase.temperature().getLocalViewHost(Tpetra::Access::ReadOnly);
  auto y_of = [&](int node, int b, int cp) {
    return d.body(b).cp_y(cp) + uv(map.getLocalElement(2 * GO(node) + 1), 0);
  };
  double local_min[2] = {1e300, 1e300}, bottom[2], local_max = -1e300, master_top = 0.0;
  const auto& nmap = *phase.node_map();
  for (size_t l = 0; l < nmap.getNodeNumElements(); ++l) {
    const int n = static_cast<int>(nmap.getGlobalElement(l));
    int b, cp;
    d.node_location(n, b, cp);
    local_min[b] = std::min(local_min[b], y_of(n, b, cp));
    if (b == 1) local_max = std::max(local_max, y_of(n, b, cp));
  }
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MIN, 2, local_min, bottom);
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, 1, &local_max, &master_top);
  // ABP: the master's outer face at θ̄⁽²⁾ − h̄ᶜ H⁽²⁾/k⁽²⁾ with its current height, so that the
  // master's top is at θ̄⁽²⁾.
  const double theta_bottom = th2 - h * (master_top - bottom[1]) / k2;
  EXPECT_NEAR(ts.theta_abp_master, theta_bottom, 1e-12 * theta_bottom);
  double max_err = 0.0;
  for (size_t l = 0; l < nmap.getNodeNumElements(); ++l) {
    const int n = static_cast<int>(nmap.getGlobalElement(l));
    int b, cp;
    d.node_location(n, b, cp);
    const double y = y_of(n, b, cp);
    const double exact =
        b == 1 ? theta_bottom + h * (y - bottom[1]) / k2 : th2 + jump + h * (y - bottom[0]) / k1;
    max_err = std::max(max_err, std::abs(tv(l, 0) - exact));
  }
  EXPECT_LT(max_err, 1e-8 * jump) << "largest deviation from the linear series solution";
  EXPECT_NEAR(ts.contact_jump, jump, 1e-8 * jump);
  EXPECT_NEAR(ts.jump, jump, 1e-8 * jump);  // flat: ϑ̄_c = h̄ᶜ/(k_c t̄_N^a)
  EXPECT_NEAR(ts.contact_heat, h, 1e-10 * h);
  EXPECT_NEAR(ts.outflow, h, 1e-10 * h);
  EXPECT_LT(std::abs(ts.balance), 1e-10);
  EXPECT_NEAR(ts.contact_fraction, 1.0, 1e-12);
  if (comm->getRank() == 0)
    std::printf("%s, %s: max |theta - exact| %.3e K (jump %.6f K), jump error %.3e, balance %.3e\n",
                linear.isParameter("type") ? linear.get<std::string>("type").c_str() : "KLU2",
                nodal ? "nodal" : "Nitsche", max_err, jump, ts.jump - jump, ts.balance);
}

TEST(ThermalPatch, SeriesConductionThroughNonMatchingMeshesIsExact) {
  series_conduction(Teuchos::ParameterList());  // KLU2
}

// Nitsche's method is consistent: the linear series solution satisfies its interface terms
// exactly (σ = −hᶜ ϑ_c pointwise), so the discrete solution is that solution again, whatever
// the stabilization, on the same non-matching meshes.
TEST(ThermalPatch, SeriesConductionIsExactWithNitschesThermalContact) {
  series_conduction(Teuchos::ParameterList(), false);
}

TEST(ThermalPatch, SameWithConjugateGradientsAndMueLu) {
  Teuchos::ParameterList p;
  p.set("type", "Belos");
  p.sublist("Belos").set("method", "CG");
  p.sublist("Belos").set("Convergence Tolerance", 1e-14);
  p.sublist("Belos").set("Maximum Iterations", 500);
  p.sublist("MueLu").set("verbosity", "none");
  series_conduction(p);
}

}  // namespace
