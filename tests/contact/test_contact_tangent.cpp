// The contact block (normal + Coulomb friction, stick and slip, with the Hessian terms of the
// weighted gap and slip) is the exact derivative of the contact residual: central finite
// differences on a rough pair with part of the face open, sticking and slipping.
// The master is cubic: the slip Hessian neglects the motion of the segment ends, which is exact
// where the master curvature is continuous across its knots (degree ≥ 3; the default is 4).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "contact/mortar_contact.hpp"
#include "geometry/sample.hpp"

namespace {

using namespace slipscale;

struct Pair {
  geometry::Sample sample;
  std::unique_ptr<assembly::Discretization> disc;
  Teuchos::RCP<const Map> map;
};

Pair rough_pair() {
  auto comm = Tpetra::getDefaultComm();
  Pair p;
  geometry::SampleSpec spec;
  spec.roughness.type = "unilateral";
  spec.slave = {3, 16, 3};
  spec.master = {3, 11, 3};
  p.sample = geometry::build_sample(spec);
  p.disc.reset(new assembly::Discretization({&p.sample.bodies[0], &p.sample.bodies[1]}, 1, 0));
  p.map = Teuchos::rcp(new Map(p.disc->num_dofs(), 0, comm));
  return p;
}

// Face displacements: the slave pressed down by `depth` and moved by `dx` from the old state.
void configuration(const assembly::Discretization& d, double depth, double dx, unsigned seed,
                   std::vector<double>& fu, std::vector<double>& fu_old) {
  const int ns = d.body(0).num_cp_x(), n = 2 * (ns + d.body(1).num_cp_x());
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> r(-0.02, 0.02);
  fu_old.assign(n, 0.0);
  fu.assign(n, 0.0);
  for (int k = 0; k < n; ++k) fu_old[k] = r(gen);
  for (int k = 0; k < n; ++k) fu[k] = fu_old[k] + 0.1 * r(gen);
  for (int i = 0; i < ns; ++i) fu[2 * i] += dx, fu[2 * i + 1] -= depth;
}

void check_tangent(double dx, int want_state, double friction = 0.3) {
  auto p = rough_pair();
  contact::ContactOptions co;
  co.penalty = 50.0;
  co.tangential_penalty = 20.0;
  co.friction = friction;
  contact::MortarContact c(*p.disc, p.map, co);
  std::vector<double> fu, fu_old;
  configuration(*p.disc, 0.6, dx, 3, fu, fu_old);
  c.begin_step(fu_old);
  std::vector<double> R, K, Rp, Rm, dummy;
  c.face_block(fu, R, K, true);
  const auto states = c.state();
  int counts[3] = {0, 0, 0};
  for (int s : states) ++counts[s];
  EXPECT_GT(counts[0], 0) << "some of the face is open";
  EXPECT_GT(counts[want_state], 0) << "state " << want_state << " is exercised";
  const int n = static_cast<int>(fu.size());
  const double h = 1e-7;
  double kmax = 0.0;
  for (double v : K) kmax = std::max(kmax, std::abs(v));
  for (int j = 0; j < n; ++j) {
    auto fp = fu, fm = fu;
    fp[j] += h;
    fm[j] -= h;
    c.face_block(fp, Rp, dummy, false);
    const bool same_p = c.state() == states;
    c.face_block(fm, Rm, dummy, false);
    const bool same_m = c.state() == states;
    ASSERT_TRUE(same_p && same_m) << "the perturbation changes the contact states";
    for (int a = 0; a < n; ++a)
      EXPECT_NEAR(K[size_t(a) * n + j], (Rp[a] - Rm[a]) / (2 * h), 1e-6 * kmax)
          << "row " << a << " column " << j;
  }
}

TEST(ContactTangent, SlidingEqualsFiniteDifferences) {
  check_tangent(0.5, 2);
}
TEST(ContactTangent, StickingEqualsFiniteDifferences) {
  check_tangent(0.0, 1);
}
TEST(ContactTangent, FrictionlessEqualsFiniteDifferences) {
  check_tangent(0.05, 1, 0.0);
}

}  // namespace

namespace {

// The weighted gap and slip of every active control point: gradients against central
// differences of the values, Hessians against central differences of the gradients.
TEST(ContactTangent, WeightedGapAndSlipDerivatives) {
  auto p = rough_pair();
  contact::ContactOptions co;
  co.friction = 0.3;
  contact::MortarContact c(*p.disc, p.map, co);
  std::vector<double> fu, fu_old;
  configuration(*p.disc, 0.6, 0.05, 3, fu, fu_old);
  c.begin_step(fu_old);
  const int ns = p.disc->body(0).num_cp_x(), n = static_cast<int>(fu.size());
  const double h = 1e-7;
  for (int A : {ns - 3, ns - 2, ns - 1}) {
    for (bool on_slip : {false, true}) {
      contact::MortarContact::Evaluation ev, e1, e2, v1, v2;
      ev.slip = e1.slip = e2.slip = v1.slip = v2.slip = true;
      ev.cg.assign(ns, 0.0);
      ev.cs.assign(ns, 0.0);
      (on_slip ? ev.cs : ev.cg)[A] = 1.0;
      c.evaluate(fu, 2, ev);
      double scale = 0.0;
      for (int j = 0; j < n; ++j)
        scale = std::max(scale, std::abs((on_slip ? ev.S : ev.G)[size_t(A) * n + j]));
      for (int j = 0; j < n; ++j) {
        auto fp = fu, fm = fu;
        fp[j] += h;
        fm[j] -= h;
        c.evaluate(fp, 0, v1);
        c.evaluate(fm, 0, v2);
        c.evaluate(fp, 1, e1);
        c.evaluate(fm, 1, e2);
        const auto& D = on_slip ? ev.S : ev.G;
        const double fd = ((on_slip ? v1.s : v1.g)[A] - (on_slip ? v2.s : v2.g)[A]) / (2 * h);
        EXPECT_NEAR(D[size_t(A) * n + j], fd, 1e-7 * scale) << A << " " << j;
        const auto& D1 = on_slip ? e1.S : e1.G;
        const auto& D2 = on_slip ? e2.S : e2.G;
        for (int k = 0; k < n; ++k)
          EXPECT_NEAR(ev.K[size_t(k) * n + j],
                      (D1[size_t(A) * n + k] - D2[size_t(A) * n + k]) / (2 * h), 1e-6 * scale)
              << (on_slip ? "slip " : "gap ") << A << ": " << k << ", " << j;
      }
    }
  }
}

}  // namespace
