#include "solvers/linear_solver.hpp"

#include <Amesos2.hpp>
#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <MueLu_CreateTpetraPreconditioner.hpp>
#include <Teuchos_TimeMonitor.hpp>

namespace slipscale::solvers {

using Teuchos::RCP;
using Teuchos::rcp;

struct LinearSolver::Impl {
  Teuchos::ParameterList params;
  std::string type;
  RCP<CrsMatrix> A;
  RCP<Amesos2::Solver<CrsMatrix, MultiVector>> direct;
  RCP<MueLu::TpetraOperator<Scalar, LO, GO, Node>> prec;
  RCP<MultiVector> nullspace, coords;
  int block = 1;
  bool symbolic_done = false;
};

LinearSolver::LinearSolver(const Teuchos::ParameterList& params) : impl_(new Impl) {
  impl_->params = params;
  impl_->type = impl_->params.get<std::string>("type", "KLU2");
  if (impl_->type != "KLU2" && impl_->type != "Belos")
    throw std::invalid_argument("LinearSolver: key 'type' = '" + impl_->type +
                                "'; allowed: KLU2, Belos");
}

LinearSolver::~LinearSolver() = default;

const std::string& LinearSolver::type() const { return impl_->type; }

void LinearSolver::set_near_nullspace(RCP<MultiVector> ns, RCP<MultiVector> coords, int block) {
  impl_->nullspace = ns;
  impl_->coords = coords;
  impl_->block = block;
}

void LinearSolver::set_matrix(RCP<CrsMatrix> A) {
  Teuchos::TimeMonitor timer(*Teuchos::TimeMonitor::getNewCounter("slipscale: linear setup"));
  Impl& s = *impl_;
  if (s.type == "KLU2") {
    if (s.direct.is_null() || s.A.get() != A.get()) {
      s.direct = Amesos2::create<CrsMatrix, MultiVector>("KLU2", A);
      s.symbolic_done = false;
    }
    s.A = A;
    if (!s.symbolic_done) {
      s.direct->symbolicFactorization();
      s.symbolic_done = true;
    }
    s.direct->numericFactorization();
    return;
  }
  const bool reuse = s.params.get<bool>("reuse preconditioner", false);
  if (!s.prec.is_null() && reuse && s.A.get() == A.get()) {
    MueLu::ReuseTpetraPreconditioner(A, *s.prec);
    return;
  }
  s.A = A;
  Teuchos::ParameterList mp = s.params.sublist("MueLu");
  mp.set("number of equations", s.block);
  if (!s.nullspace.is_null()) mp.sublist("user data").set("Nullspace", s.nullspace);
  if (!s.coords.is_null()) mp.sublist("user data").set("Coordinates", s.coords);
  RCP<Operator> op = A;
  s.prec = MueLu::CreateTpetraPreconditioner(op, mp);
}

LinearSolveResult LinearSolver::solve(const Vector& b, Vector& x) {
  Teuchos::TimeMonitor timer(*Teuchos::TimeMonitor::getNewCounter("slipscale: linear solve"));
  Impl& s = *impl_;
  LinearSolveResult res;
  TEUCHOS_TEST_FOR_EXCEPTION(s.A.is_null(), std::logic_error,
                             "LinearSolver::solve: set_matrix was not called");
  RCP<MultiVector> X = rcpFromRef(static_cast<MultiVector&>(x));
  RCP<const MultiVector> B = rcpFromRef(static_cast<const MultiVector&>(b));
  if (s.type == "KLU2") {
    s.direct->setX(X);
    s.direct->setB(B);
    s.direct->solve();
    res.converged = true;
  } else {
    Teuchos::ParameterList bp = s.params.sublist("Belos");
    const std::string method = bp.get<std::string>("method", "CG");
    bp.remove("method");
    if (!bp.isParameter("Convergence Tolerance")) bp.set("Convergence Tolerance", 1e-10);
    if (!bp.isParameter("Maximum Iterations")) bp.set("Maximum Iterations", 1000);
    Belos::SolverFactory<Scalar, MultiVector, Operator> factory;
    RCP<Belos::SolverManager<Scalar, MultiVector, Operator>> solver =
        factory.create(method, rcpFromRef(bp));
    RCP<Operator> Aop = s.A;
    auto problem = rcp(new Belos::LinearProblem<Scalar, MultiVector, Operator>(Aop, X, B));
    if (method.find("CG") != std::string::npos)
      problem->setLeftPrec(s.prec);  // Belos CG takes a left (SPD) preconditioner
    else
      problem->setRightPrec(s.prec);
    TEUCHOS_TEST_FOR_EXCEPTION(!problem->setProblem(), std::runtime_error,
                               "LinearSolver::solve: Belos::LinearProblem::setProblem failed");
    solver->setProblem(problem);
    const Belos::ReturnType ret = solver->solve();
    res.iterations = solver->getNumIters();
    res.converged = ret == Belos::Converged;
    if (!res.converged)
      res.message = "Belos " + method + " did not converge in " +
                    std::to_string(res.iterations) + " iterations";
  }
  // Achieved residual, computed independently of the solver.
  Vector r(b, Teuchos::Copy);
  s.A->apply(x, r, Teuchos::NO_TRANS, -1.0, 1.0);
  const double nb = b.norm2();
  res.relative_residual = nb > 0 ? r.norm2() / nb : r.norm2();
  if (s.type == "KLU2" && !(res.relative_residual < 1e-6)) {
    res.converged = false;
    res.message = "KLU2 residual " + std::to_string(res.relative_residual) +
                  " (singular or ill-conditioned matrix)";
  }
  return res;
}

}  // namespace slipscale::solvers
