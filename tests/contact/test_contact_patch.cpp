// Contact patch test: two flat bodies with non-matching meshes and different degrees under a
// uniform pressure: the augmented Lagrangian drives the contact pressure at every slave control
// point to t̄_N and the penetration to zero (np 1 and 2).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "flat_stack.hpp"

namespace {

using namespace slipscale;
using slipscale::testing::flat_stack;

TEST(ContactPatch, PenaltyPenetrationIsInverselyProportionalToThePenalty) {
  const double tN = 1.0;
  for (double eps : {1e1, 1e2, 1e3, 1e4}) {
    auto f = flat_stack(tN, eps);
    Vector u(f.sys->owned_map());
    Teuchos::ParameterList lp;
    solvers::LinearSolver ls(lp);
    solvers::NewtonOptions opt;
    opt.relative_tolerance = 1e-11;  // the residual's round-off floor is ~1e-12 (BLAS-dependent)
    f.prob->apply_dirichlet(u);
    const auto nr = solvers::newton_solve(*f.prob, ls, u, opt);
    ASSERT_TRUE(nr.converged) << nr.message;
    for (size_t A = 0; A < f.contact->pressure().size(); ++A) {
      EXPECT_NEAR(-f.contact->normalized_gap()[A] * eps, tN, 1e-8);  // penetration = t̄_N/ε
      EXPECT_NEAR(f.contact->pressure()[A], tN, 1e-8);
    }
  }
}

TEST(ContactPatch, UniformPressureIsTransmittedExactly) {
  auto comm = Tpetra::getDefaultComm();
  const double tN = 1.0;
  auto f = flat_stack(tN, 1e3, 0.3);  // friction on: no tangential traction may appear
  auto& sys = *f.sys;
  auto& prob = *f.prob;
  auto& contact = *f.contact;
  Vector u(sys.owned_map());
  Teuchos::ParameterList lp;
  solvers::LinearSolver ls(lp);
  solvers::NewtonOptions opt;
  opt.relative_tolerance = 1e-11;  // the residual's round-off floor is ~1e-12 (BLAS-dependent)
  double change = 1.0;
  int uzawa = 0;
  for (; uzawa < 30 && change > 1e-12; ++uzawa) {
    prob.apply_dirichlet(u);
    const auto nr = solvers::newton_solve(prob, ls, u, opt);
    ASSERT_TRUE(nr.converged) << nr.message << " " << prob.last_failure();
    change = contact.augment();
  }
  EXPECT_LT(uzawa, 30);
  double max_dev = 0.0, max_pen = 0.0, max_t = 0.0;
  for (size_t A = 0; A < contact.pressure().size(); ++A) {
    max_dev = std::max(max_dev, std::abs(contact.pressure()[A] - tN));
    max_t = std::max(max_t, std::abs(contact.traction()[A]));
    max_pen = std::max(max_pen, std::abs(contact.normalized_gap()[A]));
  }
  if (comm->getRank() == 0)
    std::printf("Uzawa iterations %d, max |p - tN| %.3e, max |gap| %.3e, max |t_T| %.3e\n", uzawa,
                max_dev, max_pen, max_t);
  EXPECT_LT(max_dev, 1e-8 * tN);
  EXPECT_LT(max_t, 1e-8 * tN);
  EXPECT_LT(max_pen, 1e-10);
}

}  // namespace
