// Newton's slip-reversal step (NewtonOptions::reversal_step) on decoupled penalty-friction
// points, the one-dof picture of a contact point held by a soft body: R_i(s) = k s + t(s) − f_i
// with the return map t = ε s in the stick range |ε s| ≤ c, t = c sign s beyond (slip).
// With ε ≫ k the stick range is 2c/ε wide in s. On the slip branch the tangent is k alone, so
// the full Newton step from one slip direction lands at (f ∓ c)/k, deep in the other; the next
// one back. The line search then halves towards the stick range, at a linear rate. The reversal
// step goes to where the trial traction ε s, interpolated along the step, is zero: in stick,
// where the tangent is exact and the next full step lands on the root s* = f/(k + ε).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Teuchos_CommHelpers.hpp>

#include "diagonal_matrix.hpp"
#include "solver_test_support.hpp"
#include "solvers/newton.hpp"

namespace {

using namespace slipscale;

constexpr double k = 1.0, eps = 1000.0, c = 1.0;

class FrictionPoints : public solvers::NonlinearProblem {
 public:
  explicit FrictionPoints(Teuchos::RCP<const Map> map)
      : K_(slipscale::testing::diagonal_matrix(map)) {}
  // The same point at every dof (each rank holds some; the reversal fraction is their minimum
  // over all ranks). Points of different f reverse at different fractions of one step, and
  // one reversal step puts only the first into its stick range.
  static double force(GO) { return 0.5; }
  static double root(GO g) { return force(g) / (k + eps); }

  bool residual(const Vector& u, Vector& R) override {
    auto x = u.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto r = R.getLocalViewHost(Tpetra::Access::OverwriteAll);
    trial_.assign(x.extent(0), 0.0);
    for (size_t i = 0; i < x.extent(0); ++i) {
      const double tau = eps * x(i, 0);  // the trial traction
      trial_[i] = tau;
      r(i, 0) = k * x(i, 0) + std::clamp(tau, -c, c) - force(u.getMap()->getGlobalElement(i));
    }
    return true;
  }
  bool residual_and_jacobian(const Vector& u, Vector& R, Teuchos::RCP<CrsMatrix>& K) override {
    residual(u, R);
    at_tangent_ = trial_;
    slipscale::testing::set_diagonal(*K_, trial_.size(),
                                     [&](size_t i) { return slips(trial_[i]) ? k : k + eps; });
    K = K_;
    return true;
  }
  void begin_line_search() override { origin_ = at_tangent_; }
  // The smallest τ₀/(τ₀ − τ₁) over the points slipping at the origin and at the trial in
  // opposite directions, over all ranks (as MortarContact::reversal_fraction on its replicated
  // face); 0 where none.
  double reversal_fraction() const override {
    double f = 1.0;
    for (size_t i = 0; i < origin_.size() && i < trial_.size(); ++i)
      if (slips(origin_[i]) && slips(trial_[i]) && origin_[i] * trial_[i] < 0.0)
        f = std::min(f, origin_[i] / (origin_[i] - trial_[i]));
    double global = f;
    Teuchos::reduceAll(*K_->getRowMap()->getComm(), Teuchos::REDUCE_MIN, 1, &f, &global);
    return global < 1.0 ? global : 0.0;
  }

 private:
  static bool slips(double tau) { return std::abs(tau) > c; }
  std::vector<double> trial_, at_tangent_, origin_;
  Teuchos::RCP<CrsMatrix> K_;
};

solvers::NewtonResult solve(bool reversal, Vector& u) {
  solvers::LinearSolver linear(slipscale::testing::klu2_parameters());
  FrictionPoints problem(u.getMap());
  solvers::NewtonOptions opt;
  opt.relative_tolerance = 1e-12;
  opt.max_iterations = 25;
  opt.reversal_step = reversal;
  u.putScalar(1.0);  // slipping, τ = 1000 c
  return solvers::newton_solve(problem, linear, u, opt);
}

double max_error(const Vector& u) {
  auto x = u.getLocalViewHost(Tpetra::Access::ReadOnly);
  double e = 0.0;
  for (size_t i = 0; i < x.extent(0); ++i)
    e = std::max(e, std::abs(x(i, 0) - FrictionPoints::root(u.getMap()->getGlobalElement(i))));
  return slipscale::testing::max_over_ranks(*u.getMap(), e);
}

// f = c/2. From s = 1 (τ = 1000 c, R = 1.5) the full step lands at s = −0.5 (R = −2); its
// reversal fraction 1000/1500 is above one half, so it is halved to s = 0.25 (R = 0.75). From
// there the full step reverses again, the reversal step (fraction 250/750) lands at s = 0, in
// stick (R = −0.5), and the next full step, on the exact stick tangent, is the root: three
// iterations. Halving alone takes seven: each accepted halving brings s towards the stick range
// (2c/ε = 2e-3 wide) by about one half.
TEST(NewtonReversal, TheReversalStepLandsInTheStickRange) {
  auto comm = Tpetra::getDefaultComm();
  auto map = Teuchos::rcp(new Map(6, 0, comm));
  Vector u_rev(map), u_halving(map);
  const auto with = solve(true, u_rev);
  const auto without = solve(false, u_halving);
  ASSERT_TRUE(with.converged) << with.message;
  std::printf("iterations: %d with the reversal step, %d (%s) by halving\n", with.iterations,
              without.iterations, without.converged ? "converged" : without.message.c_str());
  EXPECT_EQ(with.iterations, 3);
  EXPECT_LT(max_error(u_rev), 1e-12);  // the root s* = f/(k + ε) of every point
  EXPECT_GE(without.iterations, 2 * with.iterations);
}

}  // namespace
