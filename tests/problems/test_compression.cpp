// The compression problem end to end: KLU2 and Belos+MueLu give the same Newton solution;
// np = 1 and np = 2 give the same solution (the np = 2 run also solves on MPI_COMM_SELF and
// compares); the flat master matches the exact uniaxial-strain compression; Newton converges
// quadratically.
#include <gtest/gtest.h>

#include <Teuchos_DefaultMpiComm.hpp>
#include <cmath>
#include <cstdio>

#include "problems/compression.hpp"

namespace {

using namespace slipscale;

io::Scene small_scene(const std::string& solver) {
  std::string text = R"(
name: small
problem: compression
sample:
  slave:  {degree: 3, elements: [8, 4]}
  master: {degree: 2, elements: [9, 5]}
roughness: {type: bilateral}
loading: {pressure: 1.0, ramp_steps: 2}
solver:
  newton: {relative_tolerance: 1.0e-11}  # the viscous update's round-off floor is ~2e-12
  linear:
    type: )" + solver +
                     R"(
    Belos: {method: CG, Convergence Tolerance: 1.0e-13, Maximum Iterations: 2000}
    MueLu: {verbosity: none, "coarse: max size": 100}
)";
  return io::parse_scene(text, "small.yaml");
}

double rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0, n = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    d = std::max(d, std::abs(a[i] - b[i]));
    n = std::max(n, std::abs(b[i]));
  }
  return d / n;
}

TEST(Compression, DirectAndAlgebraicMultigridAgree) {
  auto comm = Tpetra::getDefaultComm();
  const auto a = problems::run_compression(small_scene("KLU2"), comm, true);
  const auto b = problems::run_compression(small_scene("Belos"), comm, true);
  ASSERT_TRUE(a.converged) << a.message;
  ASSERT_TRUE(b.converged) << b.message;
  EXPECT_LT(rel_diff(b.displacement, a.displacement), 1e-8);
  int its = 0;
  for (const auto& s : b.steps) its += s.linear_iterations;
  EXPECT_GT(its, 0);
}

TEST(Compression, SameSolutionOnOneAndTwoRanks) {
  auto world = Tpetra::getDefaultComm();
  Teuchos::RCP<const Comm> self = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
  const auto dist = problems::run_compression(small_scene("KLU2"), world, true);
  const auto serial = problems::run_compression(small_scene("KLU2"), self, true);
  ASSERT_TRUE(dist.converged && serial.converged);
  EXPECT_LT(rel_diff(dist.displacement, serial.displacement), 1e-10)
      << world->getSize() << " ranks";
}

TEST(Compression, FlatMasterIsExactAndNewtonIsQuadratic) {
  auto comm = Tpetra::getDefaultComm();
  const auto r = problems::run_compression(small_scene("KLU2"), comm, false);
  ASSERT_TRUE(r.converged);
  // The bilateral master is rough; a unilateral one is flat: check that case too.
  io::Scene s = small_scene("KLU2");
  s.sample.roughness.type = "unilateral";
  const auto f = problems::run_compression(s, comm, false);
  ASSERT_TRUE(f.converged);
  EXPECT_NEAR(f.steps.back().master_mean_uy, f.master_uy_uniaxial,
              1e-10 * std::abs(f.master_uy_uniaxial));
  // Residual histories (printed for the log) and the observed order on the last iteration
  // pair clear of the round-off floor (~5e-12 relative with the viscous law):
  // q = log(r_{k+1}/r_0) / log(r_k/r_0).
  for (const auto& st : r.steps) {
    const auto& h = st.residual_norms;
    if (comm->getRank() == 0) {
      std::printf("step p=%.2f residuals:", st.pressure);
      for (double v : h) std::printf(" %.3e", v);
      std::printf("\n");
    }
    ASSERT_GE(h.size(), 3u);
    double q = 0.0;
    for (size_t k = 1; k + 1 < h.size(); ++k)
      if (h[k + 1] / h[0] > 1e-10) q = std::log(h[k + 1] / h[0]) / std::log(h[k] / h[0]);
    EXPECT_GT(q, 1.8);
  }
}

}  // namespace

namespace {

TEST(Compression, NewtonFailureCutsTheStepBackThenStopsWithItsReason) {
  auto comm = Tpetra::getDefaultComm();
  const std::string text = R"(
problem: compression
sample:
  slave:  {degree: 3, elements: [8, 4]}
  master: {degree: 2, elements: [9, 5]}
material: {slave: {mu_ov: 0}, master: {mu_ov: 0}}
loading: {pressure: 3.0, ramp_steps: 1}
)";
  // Three iterations are not enough for the whole step: it is halved until they are.
  const auto ok = problems::run_compression(
      io::parse_scene(text, "cut.yaml",
                      {"solver.newton.max_iterations=3", "solver.newton.relative_tolerance=1e-8"}),
      comm);
  ASSERT_TRUE(ok.converged) << ok.message;
  EXPECT_GT(ok.steps.back().cutbacks, 0);
  EXPECT_NEAR(ok.steps.back().pressure, 3.0, 1e-14);
  EXPECT_NEAR(ok.steps.back().master_mean_uy, ok.master_uy_uniaxial,
              1e-6 * std::abs(ok.master_uy_uniaxial));
  // Two are never enough: after the allowed cutbacks the run stops and says why.
  const auto bad = problems::run_compression(
      io::parse_scene(text, "cut.yaml",
                      {"solver.newton.max_iterations=2", "solver.newton.relative_tolerance=1e-8"}),
      comm);
  EXPECT_FALSE(bad.converged);
  EXPECT_NE(bad.message.find("Newton failed after 4 step cutbacks"), std::string::npos)
      << bad.message;
  EXPECT_NE(bad.message.find("no convergence in 2 iterations"), std::string::npos) << bad.message;
}

}  // namespace
