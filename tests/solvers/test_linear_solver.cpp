// LinearSolver on a matrix with a known solution: 1D Dirichlet Laplacian, x = ones; KLU2 with
// reused factors: after the values change, GMRES on the old factors reaches the new solution,
// and a matrix too far from the factored one is factored again. The banded LU (LAPACK) on a
// non-symmetric 2D stencil numbered at random (its natural band is the whole matrix): the
// reverse Cuthill–McKee ordering narrows it to about the grid width, and the solution is exact
// to round-off; a singular matrix is reported by the solve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "solvers/direct_solver.hpp"
#include "solvers/linear_solver.hpp"
#include "util/blas_threads.hpp"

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
TEST(LinearSolver, BandedLapackSolvesLaplacian) {
  check("LAPACK");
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

// Convection–diffusion on an m × m grid (5-point, upwind: not symmetric), unknown (i, j)
// numbered by a fixed pseudo-random permutation.
Teuchos::RCP<CrsMatrix> scrambled_stencil(Teuchos::RCP<const Map> map, int m) {
  std::vector<GO> id(m * m);
  for (int k = 0; k < m * m; ++k) id[k] = k;
  unsigned state = 12345u;
  for (int k = m * m - 1; k > 0; --k) {  // Fisher–Yates with a fixed linear congruence
    state = state * 1103515245u + 12345u;
    std::swap(id[k], id[(state >> 8) % (k + 1)]);
  }
  std::vector<int> where(m * m);
  for (int k = 0; k < m * m; ++k) where[id[k]] = k;
  auto A = Teuchos::rcp(new CrsMatrix(map, 5));
  for (size_t l = 0; l < map->getNodeNumElements(); ++l) {
    const GO g = map->getGlobalElement(l);
    const int k = where[g], i = k % m, j = k / m;
    std::vector<GO> cols{g};
    std::vector<double> vals{4.5};
    auto add = [&](int ii, int jj, double v) {
      if (ii < 0 || jj < 0 || ii >= m || jj >= m) return;
      cols.push_back(id[ii + m * jj]);
      vals.push_back(v);
    };
    add(i - 1, j, -1.5), add(i + 1, j, -0.5), add(i, j - 1, -1.2), add(i, j + 1, -0.8);
    A->insertGlobalValues(g, cols.size(), vals.data(), cols.data());
  }
  A->fillComplete();
  return A;
}

TEST(LinearSolver, BandedLapackSolvesAScrambledNonSymmetricStencil) {
  auto comm = Tpetra::getDefaultComm();
  const int m = 30;
  auto map = Teuchos::rcp(new Map(m * m, 0, comm));
  auto A = scrambled_stencil(map, m);
  Vector xe(map), b(map), x(map);
  {
    auto h = xe.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t l = 0; l < h.extent(0); ++l)
      h(l, 0) = std::sin(0.37 * static_cast<double>(map->getGlobalElement(l)) + 0.1);
  }
  A->apply(xe, b);
  Teuchos::ParameterList p;
  p.set("type", "LAPACK");
  solvers::LinearSolver ls(p);
  ls.set_matrix(A);
  const auto r = ls.solve(b, x);
  ASSERT_TRUE(r.converged) << r.message;
  x.update(-1.0, xe, 1.0);
  // Diagonally dominant, condition number about 10: round-off only.
  EXPECT_LT(x.normInf(), 1e-12);
  EXPECT_LT(r.relative_residual, 1e-14);
  if (comm->getSize() == 1) {  // the band: RCM of a grid gives about its width (m = 30)
    auto direct = solvers::DirectSolver::create("LAPACK");
    direct->factor(A);
    std::printf("band half widths after RCM: %d, %d (n = %d)\n", direct->lower_bandwidth(),
                direct->upper_bandwidth(), m * m);
    EXPECT_LE(direct->lower_bandwidth(), 2 * m);
    EXPECT_LE(direct->upper_bandwidth(), 2 * m);
  }
}

// A grid of nx × ny unknowns, periodic in i, each coupled to every (i + di, j + dj) with |di|,
// |dj| ≤ 4 (the reach of a quartic B-spline's support; not symmetric), numbered column by column
// (j + ny i). Row by row (i + nx j) the band is 4 nx + nx − 1 wide, while Cuthill–McKee's levels
// are four rows thick.
Teuchos::RCP<CrsMatrix> periodic_box(Teuchos::RCP<const Map> map, int nx, int ny) {
  auto A = Teuchos::rcp(new CrsMatrix(map, 81));
  for (size_t l = 0; l < map->getNodeNumElements(); ++l) {
    const GO g = map->getGlobalElement(l);
    const int j = static_cast<int>(g % ny), i = static_cast<int>(g / ny);
    std::vector<GO> cols;
    std::vector<double> vals;
    for (int dj = -4; dj <= 4; ++dj)
      for (int di = -4; di <= 4; ++di) {
        if (j + dj < 0 || j + dj >= ny) continue;
        cols.push_back((j + dj) + ny * ((i + di + nx) % nx));
        vals.push_back(di == 0 && dj == 0 ? 100.0 : -0.5 - 0.1 * di);
      }
    A->insertGlobalValues(g, cols.size(), vals.data(), cols.data());
  }
  A->fillComplete();
  return A;
}

TEST(LinearSolver, BandedLapackWeighsTheProblemsOrdering) {
  // The periodic grid numbered column by column, with its rows as the candidate: the band
  // chosen costs no more than the rows' (kl ≤ 5 nx − 1, the pattern is symmetric) and is
  // narrower than without the candidate (RCM's levels); a candidate that is not a permutation
  // is ignored. Every solve exact.
  auto comm = Tpetra::getDefaultComm();
  if (comm->getSize() > 1) GTEST_SKIP() << "the band of one rank's matrix";
  const int nx = 15, ny = 26;  // the default sample's control net, both bodies
  const int n = nx * ny;
  auto map = Teuchos::rcp(new Map(n, 0, comm));
  auto A = periodic_box(map, nx, ny);
  std::vector<int> rows(n);  // new i + nx j → old j + ny i
  for (int k = 0; k < n; ++k) rows[k] = k / nx + ny * (k % nx);
  Vector xe(map), b(map);
  xe.randomize();
  A->apply(xe, b);
  int widths[3];
  for (int c = 0; c < 3; ++c) {  // the rows, none, an invalid one (a repeated row)
    auto direct = solvers::DirectSolver::create("LAPACK");
    std::vector<int> candidate = rows;
    if (c == 2) candidate[0] = candidate[1];
    if (c != 1) direct->set_ordering_candidate(candidate);
    direct->factor(A);
    widths[c] = direct->lower_bandwidth();
    std::printf("candidate %s: band half widths %d, %d\n",
                c == 0   ? "rows"
                : c == 1 ? "none"
                         : "invalid",
                direct->lower_bandwidth(), direct->upper_bandwidth());
    MultiVector x(map, 1);
    direct->solve(b, x);
    x.update(-1.0, xe, 1.0);
    EXPECT_LT(x.getVector(0)->normInf(), 1e-12);
  }
  EXPECT_LE(widths[0], 5 * nx - 1);
  EXPECT_LT(widths[0], widths[1]);
  EXPECT_EQ(widths[2], widths[1]);
}

TEST(LinearSolver, BandedLapackReportsASingularMatrix) {
  auto comm = Tpetra::getDefaultComm();
  auto map = Teuchos::rcp(new Map(50, 0, comm));
  auto A = laplacian(map);
  scale_values(*A, 1.0, -0.5);  // every row but the ends sums to 0 ...
  A->resumeFill();              // ... and the ends too: the ones vector is a null vector
  for (GO g : {GO(0), GO(49)})
    if (map->isNodeGlobalElement(g)) {
      const double half = 0.5;
      A->replaceGlobalValues(g, 1, &half, &g);
    }
  A->fillComplete();
  Vector b(map), x(map);
  b.putScalar(1.0);
  Teuchos::ParameterList p;
  p.set("type", "LAPACK");
  solvers::LinearSolver ls(p);
  ls.set_matrix(A);
  const auto r = ls.solve(b, x);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("LAPACK residual"), std::string::npos) << r.message;
  if (comm->getRank() == 0)  // the rank that factored names the pivot
    EXPECT_NE(r.message.find("zero pivot in column"), std::string::npos) << r.message;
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
          EXPECT_NE(std::string(e.what()).find("LAPACK, KLU2, Belos"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
}

}  // namespace

// The BLAS the tests run with, as the program's: OpenBLAS on one thread (its banded LU of the
// default scene 46 ms a factorization with its two threads on this machine's 2 vCPUs, 1.4 ms
// with one), or the user's OPENBLAS_NUM_THREADS where set. On a machine with one core the count
// is one either way; on 2 or more this fails if the limit is not applied.
TEST(BlasThreads, OneOpenBlasThreadUnlessTheUserSetsThem) {
  const slipscale::util::BlasThreads b = slipscale::util::limit_blas_threads();
  if (!b.openblas) GTEST_SKIP() << "the BLAS is not OpenBLAS: nothing to limit";
  if (b.user_set) {
    EXPECT_EQ(b.threads, std::atoi(std::getenv("OPENBLAS_NUM_THREADS")));
  } else {
    EXPECT_EQ(b.threads, 1);
  }
}
