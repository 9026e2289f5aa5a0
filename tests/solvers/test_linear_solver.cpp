// LinearSolver on a matrix with a known solution: 1D Dirichlet Laplacian, x = ones; KLU2 with
// reused factors: after the values change, GMRES on the old factors reaches the new solution,
// and a matrix too far from the factored one is factored again.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "solvers/linear_solver.hpp"

namespace {

using namespace slipscale;

Teuchos::RCP<CrsMatrix> laplacian(Teuchos::RCP<const Map> map) {
  auto A = Teuchos::rcp(new CrsMatrix(map, 3));
  const GO n = map->getGlobalNumElements();
  for (size_t l = 0; l < map->getNodeNumElements(); ++l) {
    const GO g = map->getGlobalElement(l);
    std::vector<GO> cols;
    std::vector<double> vals;
    if (g > 0) cols.push_back(g - 1), vals.push_back(-1.0);
    cols.push_back(g), vals.push_back(2.0);
    if (g + 1 < n) cols.push_back(g + 1), vals.push_back(-1.0);
    A->insertGlobalValues(g, cols.size(), vals.data(), cols.data());
  }
  A->fillComplete();
  return A;
}

void check(const std::string& type, const std::string& method = "CG") {
  auto comm = Tpetra::getDefaultComm();
  auto map = Teuchos::rcp(new Map(400, 0, comm));
  auto A = laplacian(map);
  Vector ones(map), b(map), x(map);
  ones.putScalar(1.0);
  A->apply(ones, b);
  Teuchos::ParameterList p;
  p.set("type", type);
  p.sublist("Belos").set("method", method);
  p.sublist("Belos").set("Convergence Tolerance", 1e-12);
  p.sublist("MueLu").set("verbosity", "none");
  solvers::LinearSolver ls(p);
  ls.set_matrix(A);
  const auto r = ls.solve(b, x);
  EXPECT_TRUE(r.converged) << r.message;
  x.update(-1.0, ones, 1.0);
  EXPECT_LT(x.normInf(), 1e-8) << type;
}

TEST(LinearSolver, KLU2SolvesLaplacian) {
  check("KLU2");
}
TEST(LinearSolver, BelosMueLuSolvesLaplacian) {
  check("Belos");
}

// Scale the matrix values in place (the same matrix object, new values, as Newton's tangent).
void scale_values(CrsMatrix& A, double diagonal, double off) {
  A.resumeFill();
  for (size_t l = 0; l < A.getNodeNumRows(); ++l) {
    const GO g = A.getRowMap()->getGlobalElement(l);
    CrsMatrix::nonconst_global_inds_host_view_type cols("c", A.getNumEntriesInGlobalRow(g));
    CrsMatrix::nonconst_values_host_view_type vals("v", A.getNumEntriesInGlobalRow(g));
    size_t n = 0;
    A.getGlobalRowCopy(g, cols, vals, n);
    for (size_t k = 0; k < n; ++k) vals(k) = cols(k) == g ? diagonal : off;
    A.replaceGlobalValues(g, n, vals.data(), cols.data());
  }
  A.fillComplete();
}

// KLU2 with GMRES on the factors of an earlier matrix, at most `iterations` per solve.
Teuchos::ParameterList klu_reusing(int iterations) {
  Teuchos::ParameterList p;
  p.set("type", "KLU2");
  p.set("reuse factorization", iterations);
  return p;
}

TEST(LinearSolver, KLU2ReusedFactorsSolveAChangedMatrix) {
  auto comm = Tpetra::getDefaultComm();
  if (comm->getSize() > 1) GTEST_SKIP() << "reuse is a one-rank option";
  auto map = Teuchos::rcp(new Map(400, 0, comm));
  auto A = laplacian(map);
  solvers::LinearSolver ls(klu_reusing(20));
  ls.set_matrix(A);  // factored
  Vector ones(map), b(map), x(map);
  ones.putScalar(1.0);
  // A slightly changed matrix (diagonal 2 → 2.05): a few GMRES iterations on the old factors.
  scale_values(*A, 2.05, -1.0);
  ls.set_matrix(A);
  A->apply(ones, b);
  auto r = ls.solve(b, x);
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_GT(r.iterations, 0);
  EXPECT_LE(r.iterations, 20);
  EXPECT_LT(r.relative_residual, 1e-11);
  x.update(-1.0, ones, 1.0);
  EXPECT_LT(x.normInf(), 1e-8);
  // A very different matrix (a scaled and sign-changed stencil): GMRES fails within the limit,
  // the matrix is factored and solved directly.
  scale_values(*A, 10.0, 1.0);
  ls.set_matrix(A);
  A->apply(ones, b);
  x.putScalar(0.0);
  r = ls.solve(b, x);
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_EQ(r.iterations, 20);  // GMRES used its limit, then the direct solve
  EXPECT_LT(r.relative_residual, 1e-12);
  x.update(-1.0, ones, 1.0);
  EXPECT_LT(x.normInf(), 1e-10);
}

TEST(LinearSolver, KLU2ReusedFactorsStopAtTheRequestedTolerance) {
  auto comm = Tpetra::getDefaultComm();
  if (comm->getSize() > 1) GTEST_SKIP() << "reuse is a one-rank option";
  auto map = Teuchos::rcp(new Map(400, 0, comm));
  Vector ones(map), b(map), x(map), r(map);
  ones.putScalar(1.0);
  int its[2];
  const double tol[2] = {0.0, 1e-6};  // 0: the default 1e-12
  for (int k = 0; k < 2; ++k) {
    auto A = laplacian(map);
    solvers::LinearSolver ls(klu_reusing(40));
    ls.set_matrix(A);  // factored
    scale_values(*A, 2.05, -1.0);
    ls.set_matrix(A);  // GMRES on the old factors
    A->apply(ones, b);
    x.putScalar(0.0);
    const auto res = ls.solve(b, x, tol[k]);
    ASSERT_TRUE(res.converged) << res.message;
    its[k] = res.iterations;
    // The true residual, computed here: within the request, and not far below it either (the
    // looser request must have stopped early).
    r.assign(b);
    A->apply(x, r, Teuchos::NO_TRANS, -1.0, 1.0);
    const double rel = r.norm2() / b.norm2();
    EXPECT_LE(rel, 10.0 * std::max(1e-12, tol[k]));
    if (k == 1) EXPECT_GT(rel, 1e-12);
  }
  std::printf("GMRES on reused factors: %d iterations to 1e-12, %d to 1e-6\n", its[0], its[1]);
  EXPECT_GT(its[1], 0);
  EXPECT_LT(its[0], 40);  // converged on the old factors, no refactorization
  EXPECT_LT(its[1], its[0]);
}

TEST(LinearSolver, UnknownTypeIsRejected) {
  Teuchos::ParameterList p;
  p.set("type", "Pardiso");
  EXPECT_THROW(
      {
        try {
          solvers::LinearSolver ls(p);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("'Pardiso'"), std::string::npos);
          EXPECT_NE(std::string(e.what()).find("KLU2, Belos"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
}

}  // namespace
