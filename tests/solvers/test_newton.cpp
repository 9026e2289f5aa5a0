// Newton's method and pseudo-transient continuation on a system of decoupled cubic folds
// R_i(u) = u_i³ − u_i − λ_i. For λ > 2/(3√3) the lower branch has ceased to exist (a fold,
// the 1D picture of a snap-through): from a point left of the fold Newton with line search
// stalls at the fold, where ‖R‖ has a local minimum; pseudo-transient continuation follows the
// relaxation u̇ = −R(u) to the one remaining root. Exact answer: the real root of u³ − u = λ.
// The stabilized solve R(u) + c (u − u_ref) = 0 is the same relaxation in implicit steps: each
// step solves its equation exactly, and the steps approach the root.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "diagonal_matrix.hpp"
#include "solver_test_support.hpp"
#include "solvers/newton.hpp"

namespace {

using namespace slipscale;

class CubicFolds : public solvers::NonlinearProblem {
 public:
  CubicFolds(Teuchos::RCP<const Map> map, double lambda)
      : lambda_(lambda), K_(slipscale::testing::diagonal_matrix(map)) {}
  bool residual(const Vector& u, Vector& R) override {
    auto x = u.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto r = R.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < x.extent(0); ++i)
      r(i, 0) = std::pow(x(i, 0), 3) - x(i, 0) - lam(u.getMap()->getGlobalElement(i));
    return true;
  }
  bool residual_and_jacobian(const Vector& u, Vector& R, Teuchos::RCP<CrsMatrix>& K) override {
    residual(u, R);
    auto x = u.getLocalViewHost(Tpetra::Access::ReadOnly);
    slipscale::testing::set_diagonal(*K_, x.extent(0),
                                     [&](size_t i) { return 3.0 * x(i, 0) * x(i, 0) - 1.0; });
    K = K_;
    return true;
  }
  // λ varies a little between unknowns (by global index, so every partition solves the same
  // system), so the dofs are not all the same problem.
  double lam(GO g) const { return lambda_ * (1.0 + 0.01 * (g % 7)); }

 private:
  double lambda_;
  Teuchos::RCP<CrsMatrix> K_;
};

// Real root of u³ − u − λ = 0 for λ > 2/(3√3) (Cardano).
double root(double lambda) {
  const double q = -lambda / 2.0, disc = q * q - 1.0 / 27.0;
  return std::cbrt(-q + std::sqrt(disc)) + std::cbrt(-q - std::sqrt(disc));
}

TEST(PseudoTransient, NewtonStallsAtTheFoldContinuationFindsTheRemainingRoot) {
  auto comm = Tpetra::getDefaultComm();
  auto map = Teuchos::rcp(new Map(40, 0, comm));
  const double lambda = 0.5;
  ASSERT_GT(lambda, 2.0 / (3.0 * std::sqrt(3.0)));  // beyond the fold
  CubicFolds problem(map, lambda);
  solvers::LinearSolver linear(slipscale::testing::klu2_parameters());
  solvers::NewtonOptions opt;
  opt.max_iterations = 50;

  // Newton alone from the lower branch (u = −0.6, left of the fold at −1/√3) fails.
  Vector u(map);
  u.putScalar(-0.6);
  const auto newton = solvers::newton_solve(problem, linear, u, opt);
  EXPECT_FALSE(newton.converged);
  EXPECT_FALSE(newton.message.empty());

  // With the continuation fallback the same call converges to the root of every equation.
  opt.continuation_iterations = 200;
  u.putScalar(-0.6);
  const auto r = solvers::newton_solve(problem, linear, u, opt);
  ASSERT_TRUE(r.converged) << r.message;
  Vector R(map);
  problem.residual(u, R);
  EXPECT_LT(R.normInf(), 1e-11);
  auto x = u.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t i = 0; i < x.extent(0); ++i)
    EXPECT_NEAR(x(i, 0), root(problem.lam(map->getGlobalElement(i))), 1e-11) << "dof " << i;
  // It ends as Newton's method: the last residuals fall quadratically.
  const auto& n = r.residual_norms;
  ASSERT_GE(n.size(), 4u);
  const double e2 = n[n.size() - 2], e3 = n[n.size() - 3];
  if (e3 < 1e-2 && e2 > 1e-13) EXPECT_LT(e2, 10.0 * e3 * e3);
}

// Inexact Newton: with the linear solves on reused factors stopping at η_k = min(1e-6,
// forcing ‖R_k‖/scale), Newton reaches the same root to the same tolerance with the quadratic
// rate, and the linear solver works less than when every solve goes to 1e-12.
TEST(InexactNewton, ForcingKeepsTheRootAndTheRateAndSavesLinearIterations) {
  auto comm = Tpetra::getDefaultComm();
  if (comm->getSize() > 1) GTEST_SKIP() << "reuse factorization is a one-rank option";
  auto map = Teuchos::rcp(new Map(40, 0, comm));
  CubicFolds problem(map, 0.5);
  int linear_its[2], newton_its[2];
  for (int k = 0; k < 2; ++k) {
    Teuchos::ParameterList p = slipscale::testing::klu2_parameters();
    p.set("reuse factorization", 40);
    solvers::LinearSolver linear(p);
    solvers::NewtonOptions opt;
    opt.relative_tolerance = 1e-12;
    opt.forcing = k == 0 ? 0.0 : 0.1;
    Vector u(map);
    u.putScalar(2.0);  // upper branch: Newton converges from here
    const auto r = solvers::newton_solve(problem, linear, u, opt);
    ASSERT_TRUE(r.converged) << r.message;
    linear_its[k] = r.linear_iterations;
    newton_its[k] = r.iterations;
    auto x = u.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (size_t i = 0; i < x.extent(0); ++i)
      EXPECT_NEAR(x(i, 0), root(problem.lam(map->getGlobalElement(i))), 1e-12) << "dof " << i;
    // Quadratic at the end: ‖R_{k+1}‖ ≤ 10 ‖R_k‖² once ‖R‖ < 1e-2.
    const auto& n = r.residual_norms;
    for (size_t j = 1; j + 1 < n.size(); ++j)
      if (n[j] < 1e-2 && n[j + 1] > 1e-13) EXPECT_LT(n[j + 1], 10.0 * n[j] * n[j]) << "k " << k;
  }
  std::printf("Newton iterations %d / %d, linear iterations %d (1e-12) / %d (forcing 0.1)\n",
              newton_its[0], newton_its[1], linear_its[0], linear_its[1]);
  EXPECT_EQ(newton_its[1], newton_its[0]);
  EXPECT_LT(linear_its[1], linear_its[0]);
}

/// Counts the evaluations with and without the tangent.
class Counting : public solvers::NonlinearProblem {
 public:
  explicit Counting(solvers::NonlinearProblem& p) : p_(p) {}
  bool residual(const Vector& u, Vector& R) override {
    ++residual_only;
    return p_.residual(u, R);
  }
  bool residual_and_jacobian(const Vector& u, Vector& R, Teuchos::RCP<CrsMatrix>& K) override {
    ++with_tangent;
    return p_.residual_and_jacobian(u, R, K);
  }
  int residual_only = 0, with_tangent = 0;

 private:
  solvers::NonlinearProblem& p_;
};

// Newton on 40 cubic folds (λ = 0.5) from u = u0 at relative tolerance tol, the evaluations
// counted; every dof is checked at its root (Cardano, 1e-12).
struct CountedSolve {
  solvers::NewtonResult result;
  int residual_only = 0, with_tangent = 0;
};

CountedSolve counted_solve(double u0, double tol) {
  auto comm = Tpetra::getDefaultComm();
  auto map = Teuchos::rcp(new Map(40, 0, comm));
  CubicFolds folds(map, 0.5);
  Counting problem(folds);
  solvers::LinearSolver linear(slipscale::testing::klu2_parameters());
  solvers::NewtonOptions opt;
  opt.relative_tolerance = tol;
  Vector u(map);
  u.putScalar(u0);
  CountedSolve out{solvers::newton_solve(problem, linear, u, opt)};
  out.residual_only = problem.residual_only;
  out.with_tangent = problem.with_tangent;
  EXPECT_TRUE(out.result.converged) << out.result.message;
  auto x = u.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t i = 0; i < x.extent(0); ++i)
    EXPECT_NEAR(x(i, 0), root(folds.lam(map->getGlobalElement(i))), 1e-12) << "dof " << i;
  return out;
}

// Where the quadratic rate predicts that a full step converges, Newton evaluates that trial
// point without the tangent: from the upper branch it converges to the root with one
// evaluation fewer with the tangent, the last one, and no wrong prediction.
TEST(Newton, LastIterateEvaluatedWithoutTheTangent) {
  const CountedSolve c = counted_solve(2.0, 1e-12);
  const auto& r = c.result;
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_GE(r.iterations, 4);
  EXPECT_EQ(c.residual_only, 1);
  EXPECT_EQ(c.with_tangent, r.iterations);  // the initial guess and every trial but the last
  EXPECT_EQ(r.missed_predictions, 0);
}

// A trial point evaluated without the tangent that misses the tolerance takes a chord step on
// the last tangent's factors instead of a new tangent: from u = 1.5 at tolerance 1e-9 the
// fifth iterate (1.1e-8) misses; the chord step lands at 5e-13, a contraction of O(‖Δu‖) of
// the last step (a fresh tangent would give 1e-15), and every dof is at its root.
TEST(Newton, MissedPredictionTakesAChordStep) {
  const CountedSolve c = counted_solve(1.5, 1e-9);
  const auto& r = c.result;
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(r.missed_predictions, 1);
  EXPECT_EQ(r.chord_steps, 1);
  EXPECT_EQ(c.with_tangent, r.iterations - r.chord_steps);  // no tangent for the chord
  EXPECT_EQ(c.residual_only, 2);  // the missed trial and the chord step's point
  const auto& n = r.residual_norms;
  ASSERT_GE(n.size(), 2u);
  EXPECT_LT(n.back(), 1e-3 * n[n.size() - 2]);
}

// A time line of solves (λ = 0.5 + 10⁻³ n, each from the linear extrapolation of the last two
// roots, ‖R₀‖ ≈ 10⁻⁶) with a NewtonMemory: from the third solve on, the rate C = ‖R₁‖/‖R₀‖²
// of the last solve predicts that the first full step converges, so its trial point is
// evaluated without the tangent. The iterates are those without the memory (the same roots
// bitwise, the same iterations), with one tangent fewer per solve and no wrong prediction.
TEST(Newton, MemoryOfTheLastSolveSavesTheFirstTrialsTangent) {
  auto comm = Tpetra::getDefaultComm();
  auto map = Teuchos::rcp(new Map(40, 0, comm));
  constexpr int n = 12;
  std::vector<double> roots[2];
  int tangents[2], iterations[2];
  for (int with_memory = 0; with_memory < 2; ++with_memory) {
    solvers::LinearSolver linear(slipscale::testing::klu2_parameters());
    solvers::NewtonOptions opt;  // relative 1e-10 of the reference scale 1
    solvers::NewtonMemory memory;
    Vector u(map), u1(map), u2(map);
    u.putScalar(1.2);
    tangents[with_memory] = iterations[with_memory] = 0;
    for (int step = 0; step < n; ++step) {
      CubicFolds folds(map, 0.5 + 1e-3 * step);
      Counting problem(folds);
      if (step >= 2) u.update(2.0, u1, -1.0, u2, 0.0);  // linear extrapolation
      const auto r =
          solvers::newton_solve(problem, linear, u, opt, 1.0, with_memory ? &memory : nullptr);
      ASSERT_TRUE(r.converged) << "step " << step << ": " << r.message;
      EXPECT_EQ(r.missed_predictions, 0) << "step " << step;
      tangents[with_memory] += problem.with_tangent;
      iterations[with_memory] += r.iterations;
      u2.assign(u1);
      u1.assign(u);
    }
    auto x = u.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (size_t i = 0; i < x.extent(0); ++i) roots[with_memory].push_back(x(i, 0));
  }
  EXPECT_EQ(roots[1], roots[0]);
  EXPECT_EQ(iterations[1], iterations[0]);
  // Solves 3 … n converge in one iteration: two tangents each without the memory, one with it.
  EXPECT_EQ(tangents[0] - tangents[1], n - 2);
}

TEST(PseudoTransient, ConvergesFromARootAndLeavesIt) {
  auto comm = Tpetra::getDefaultComm();
  auto map = Teuchos::rcp(new Map(10, 0, comm));
  CubicFolds problem(map, 0.5);
  solvers::LinearSolver linear(slipscale::testing::klu2_parameters());
  solvers::NewtonOptions opt;
  opt.continuation_iterations = 10;
  Vector u(map);
  {
    auto x = u.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < x.extent(0); ++i) x(i, 0) = root(problem.lam(map->getGlobalElement(i)));
  }
  Vector u0(u, Teuchos::Copy);
  const auto r = solvers::pseudo_transient_solve(problem, linear, u, opt);
  ASSERT_TRUE(r.converged) << r.message;
  u0.update(-1.0, u, 1.0);
  EXPECT_LT(u0.normInf(), 1e-14);
}

TEST(Stabilized, EachStepSolvesItsEquationAndTheStepsRelaxToTheRoot) {
  auto comm = Tpetra::getDefaultComm();
  auto map = Teuchos::rcp(new Map(20, 0, comm));
  CubicFolds problem(map, 0.5);
  solvers::LinearSolver linear(slipscale::testing::klu2_parameters());
  solvers::NewtonOptions opt;
  opt.max_iterations = 50;
  opt.relative_tolerance = 1e-13;
  Vector u(map), u_ref(map), R(map), f(map);
  u.putScalar(-0.6);  // beyond the fold, where Newton alone fails
  // factor 20: c = 20 · (3·0.36 − 1) = 1.6 > 1 = max(1 − 3u²), every step's equation monotone.
  double c = 0.0;
  for (int step = 0; step < 600; ++step) {
    u_ref.assign(u);
    const auto r = solvers::stabilized_solve(problem, linear, u, u_ref, 20.0, opt);
    ASSERT_TRUE(r.newton.converged) << "step " << step << ": " << r.newton.message;
    if (step == 0) c = r.stiffness;
    if (step == 0) EXPECT_NEAR(c, 20.0 * (3.0 * 0.36 - 1.0), 1e-12);
    // R(u) = −c (u − u_ref): the step's own equation holds to round-off.
    problem.residual(u, R);
    f.update(r.stiffness, u, -r.stiffness, u_ref, 0.0);
    R.update(1.0, f, 1.0);
    EXPECT_LT(R.normInf(), 1e-11) << "step " << step;
    // Below the root R < 0, so every step moves every unknown up, never past the root: a
    // monotone relaxation (no overshoot, unlike an undamped Newton step across the fold).
    auto xs = u.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto xr = u_ref.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (size_t i = 0; i < xs.extent(0); ++i) {
      EXPECT_GE(xs(i, 0), xr(i, 0)) << "step " << step;
      EXPECT_LE(xs(i, 0), root(problem.lam(map->getGlobalElement(i))) + 1e-12) << "step " << step;
    }
  }
  auto x = u.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t i = 0; i < x.extent(0); ++i)
    EXPECT_NEAR(x(i, 0), root(problem.lam(map->getGlobalElement(i))), 1e-8) << "dof " << i;
}

}  // namespace
