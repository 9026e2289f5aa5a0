// LinearSolver on a matrix with a known solution: 1D Dirichlet Laplacian, x = ones.
#include <gtest/gtest.h>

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
