// Newton's watchdog step (NewtonOptions::watchdog) on decoupled curved valleys, the two-dof
// picture of the elastic pair's onset of gross slip: a soft mode x (the contact face's slide,
// stiffness s) and a stiff one y (the normal gap) that must follow the curved surface,
// R_x = s (x − 1), R_y = y − c x², root (1, c). From (0, 0) the full Newton step slides x to 1
// along the surface's tangent line, y = 0: R = (0, −c), so ‖R‖ grows from s to c where c ≫ s
// and the step is rejected. Backtracking creeps along the valley: a step α lowers ‖R‖ only
// where c α² < s, i.e. α ~ (s/c)^½. The Newton step from the rejected trial point with its own
// tangent [[s, 0], [−2c, 1]] keeps x = 1 and lifts y onto the surface: the root, exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "assembly/tpetra_types.hpp"
#include "solver_test_support.hpp"
#include "solvers/newton.hpp"

namespace {

using namespace slipscale;

constexpr double s = 1e-3, c = 1.0;

/// Pairs (x, y) at dofs (2j, 2j + 1), both on the rank that owns j.
class CurvedValleys : public solvers::NonlinearProblem {
 public:
  explicit CurvedValleys(Teuchos::RCP<const Map> map) : K_(Teuchos::rcp(new CrsMatrix(map, 2))) {
    for (size_t l = 0; l < map->getNodeNumElements(); l += 2) {
      const GO x = map->getGlobalElement(l), y = x + 1, cols[2] = {x, y};
      const double ones[2] = {1.0, 1.0};
      K_->insertGlobalValues(x, 1, ones, cols);
      K_->insertGlobalValues(y, 2, ones, cols);
    }
    K_->fillComplete();
  }

  bool residual(const Vector& u, Vector& R) override {
    auto v = u.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto r = R.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t l = 0; l < v.extent(0); l += 2) {
      r(l, 0) = s * (v(l, 0) - 1.0);
      r(l + 1, 0) = v(l + 1, 0) - c * v(l, 0) * v(l, 0);
    }
    return true;
  }
  bool residual_and_jacobian(const Vector& u, Vector& R, Teuchos::RCP<CrsMatrix>& K) override {
    residual(u, R);
    auto v = u.getLocalViewHost(Tpetra::Access::ReadOnly);
    K_->resumeFill();
    for (size_t l = 0; l < v.extent(0); l += 2) {
      const GO x = u.getMap()->getGlobalElement(l), y = x + 1, cols[2] = {x, y};
      const double row_x[1] = {s}, row_y[2] = {-2.0 * c * v(l, 0), 1.0};
      K_->replaceGlobalValues(x, 1, row_x, cols);
      K_->replaceGlobalValues(y, 2, row_y, cols);
    }
    K_->fillComplete();
    K = K_;
    return true;
  }

 private:
  Teuchos::RCP<CrsMatrix> K_;
};

solvers::NewtonResult solve(bool watchdog, Vector& u) {
  solvers::LinearSolver linear(slipscale::testing::klu2_parameters());
  CurvedValleys problem(u.getMap());
  solvers::NewtonOptions opt;
  opt.relative_tolerance = 1e-12;
  opt.max_iterations = 50;
  opt.watchdog = watchdog;
  u.putScalar(0.0);
  return solvers::newton_solve(problem, linear, u, opt);
}

double max_error(const Vector& u) {
  auto v = u.getLocalViewHost(Tpetra::Access::ReadOnly);
  double e = 0.0;
  for (size_t l = 0; l < v.extent(0); l += 2)
    e = std::max({e, std::abs(v(l, 0) - 1.0), std::abs(v(l + 1, 0) - c)});
  return slipscale::testing::max_over_ranks(*u.getMap(), e);
}

// With the watchdog: two iterations (the rejected full step, then the step from it), ‖R‖ from
// s √n to c √n and then 0, and the root to round-off. Without: the line search creeps along the
// valley (measured: ‖R‖ down by 5 % after 50 iterations, not converged); asserted: at least
// twice as many iterations.
TEST(NewtonWatchdog, TheStepFromTheRejectedTrialReachesTheCurvedValleysRoot) {
  auto comm = Tpetra::getDefaultComm();
  const size_t pairs_per_rank = 3;
  auto map = Teuchos::rcp(new Map(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(),
                                  2 * pairs_per_rank, 0, comm));
  Vector u_wd(map), u_ls(map);
  const auto with = solve(true, u_wd);
  const auto without = solve(false, u_ls);
  ASSERT_TRUE(with.converged) << with.message;
  std::printf("iterations: %d with the watchdog (%d watchdog steps), %d (%s) without\n",
              with.iterations, with.watchdog_steps, without.iterations,
              without.converged ? "converged" : without.message.c_str());
  EXPECT_EQ(with.iterations, 2);
  EXPECT_EQ(with.watchdog_steps, 1);
  const double n = std::sqrt(static_cast<double>(map->getGlobalNumElements() / 2));
  ASSERT_EQ(with.residual_norms.size(), 3u);
  EXPECT_NEAR(with.residual_norms[0], s * n, 1e-15);
  EXPECT_NEAR(with.residual_norms[1], c * n, 1e-12);  // the rejected full step, counted
  EXPECT_LT(max_error(u_wd), 1e-14);
  EXPECT_GE(without.iterations, 2 * with.iterations);
}

}  // namespace
