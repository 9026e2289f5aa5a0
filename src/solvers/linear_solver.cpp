#include "solvers/linear_solver.hpp"

#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <MueLu_CreateTpetraPreconditioner.hpp>
#include <algorithm>

#include "solvers/direct_solver.hpp"
#include "util/timers.hpp"

namespace slipscale::solvers {

using Teuchos::RCP;
using Teuchos::rcp;

namespace {

/// Amesos2 13.2's KLU2 loses the off-diagonal entries when it gathers a matrix distributed over
/// more than one rank (checked: a 1D Laplacian on 2 ranks is solved as if it were diagonal).
/// Its single-rank path is correct, so on several ranks the matrix and vectors are gathered to
/// rank 0 by Tpetra and factored there on a serial communicator.
struct RootGather {
  RCP<const Map> dist_map, root_map, serial_map, serial_col_map;
  RCP<const Import> to_root;
  RCP<CrsMatrix> root, serial;
  bool is_root = false;

  void build(const CrsMatrix& A) {
    auto comm = A.getComm();
    dist_map = A.getRowMap();
    const GO n = static_cast<GO>(dist_map->getGlobalNumElements());
    const GO base = dist_map->getIndexBase();
    TEUCHOS_TEST_FOR_EXCEPTION(dist_map->getMinAllGlobalIndex() != base ||
                                   dist_map->getMaxAllGlobalIndex() != base + n - 1,
                               std::invalid_argument,
                               "LinearSolver (KLU2): the row map must number rows contiguously");
    is_root = comm->getRank() == 0;
    root_map = rcp(new Map(n, is_root ? n : 0, base, comm));
    to_root = rcp(new Import(dist_map, root_map));
    serial_map = rcp(new Map(n, base, rcp(new Teuchos::SerialComm<int>())));
  }

  void gather(const CrsMatrix& A) {
    root = Tpetra::importAndFillCompleteCrsMatrix<CrsMatrix>(rcpFromRef(A), *to_root, root_map,
                                                             root_map);
    if (!is_root) return;
    auto local = root->getLocalMatrixHost();
    auto colmap = root->getColMap();
    std::vector<GO> cols(colmap->getNodeNumElements());
    for (size_t k = 0; k < cols.size(); ++k) cols[k] = colmap->getGlobalElement(k);
    serial_col_map =
        rcp(new Map(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(), cols.data(),
                    cols.size(), serial_map->getIndexBase(), serial_map->getComm()));
    typename CrsMatrix::local_matrix_device_type copy("slipscale::klu2::root", local);
    serial = rcp(new CrsMatrix(copy, serial_map, serial_col_map, serial_map, serial_map));
  }
};

/// The inverse of an earlier matrix through its direct factors, as a Belos preconditioner.
class FactorsOperator : public Operator {
 public:
  FactorsOperator(DirectSolver* direct, RCP<const Map> map) : direct_(direct), map_(map) {}
  RCP<const Map> getDomainMap() const override { return map_; }
  RCP<const Map> getRangeMap() const override { return map_; }
  void apply(const MultiVector& X, MultiVector& Y, Teuchos::ETransp mode = Teuchos::NO_TRANS,
             Scalar alpha = 1.0, Scalar beta = 0.0) const override {
    TEUCHOS_TEST_FOR_EXCEPTION(mode != Teuchos::NO_TRANS, std::logic_error,
                               "FactorsOperator: only the non-transposed inverse");
    MultiVector Z(map_, X.getNumVectors());
    direct_->solve(X, Z);
    Y.update(alpha, Z, beta);
  }

 private:
  DirectSolver* direct_;
  RCP<const Map> map_;
};

}  // namespace

struct LinearSolver::Impl {
  Teuchos::ParameterList params;
  std::string type;
  RCP<CrsMatrix> A;
  std::unique_ptr<DirectSolver> direct;
  std::unique_ptr<RootGather> gather;  // several ranks: the direct solver on rank 0
  RCP<MueLu::TpetraOperator<Scalar, LO, GO, Node>> prec;
  RCP<MultiVector> nullspace, coords;
  int block = 1;
  std::vector<int> band_ordering;  // set_band_ordering
  // "reuse factorization" (KLU2, one rank): GMRES preconditioned by the factors of an earlier
  // matrix, at most `reuse` iterations, before the matrix is factored again.
  int reuse = 0;
  bool stale = false;     // the factors are of an earlier matrix
  bool refactor = false;  // the last lagged solve was slow: factor the next matrix
  // With reuse: the values of the matrix the factors are of (a checkpoint keeps them, so that
  // a restarted run reuses the same factors), and those of a restored checkpoint.
  std::vector<double> factored_values, restored_values;
  std::string factor_failure;  // why the last factorization failed ("" if it did not)
  bool is_direct() const { return type == "KLU2" || type == "LAPACK"; }
  void factor(const RCP<CrsMatrix>& M);
  void factor_restored(const RCP<CrsMatrix>& M);
  void set_direct(RCP<CrsMatrix> A);
  void set_muelu(RCP<CrsMatrix> A);
  bool solve_on_lagged_factors(const Vector& b, Vector& x, double tolerance,
                               LinearSolveResult& res);
  void solve_direct(const Vector& b, Vector& x);
  void solve_iterative(const Vector& b, Vector& x, LinearSolveResult& res);
};

namespace {

Kokkos::View<double*, Kokkos::HostSpace> host_values(const CrsMatrix& M) {
  auto v = M.getLocalMatrixHost().values;
  return Kokkos::View<double*, Kokkos::HostSpace>(v.data(), v.extent(0));
}

}  // namespace

void LinearSolver::Impl::factor(const RCP<CrsMatrix>& M) {
  util::ScopedTimer timer(util::Phase::direct_factorization);
  stale = false;
  try {
    direct->factor(M);
    factor_failure.clear();
    refactor = false;
  } catch (const std::runtime_error& e) {  // a singular matrix: the solve reports it
    factor_failure = e.what();
    refactor = true;
  }
  if (reuse > 0 && gather == nullptr) {
    const auto v = host_values(*M);
    factored_values.assign(v.data(), v.data() + v.extent(0));
  }
}

/// The factors of a restored checkpoint: M's values swapped for the saved ones while they are
/// factored, then put back.
void LinearSolver::Impl::factor_restored(const RCP<CrsMatrix>& M) {
  auto v = host_values(*M);
  if (restored_values.size() != v.extent(0))
    throw std::runtime_error("checkpoint: the linear solver's saved matrix has " +
                             std::to_string(restored_values.size()) + " values, this one " +
                             std::to_string(v.extent(0)));
  std::vector<double> current(v.data(), v.data() + v.extent(0));
  std::copy(restored_values.begin(), restored_values.end(), v.data());
  factor(M);
  std::copy(current.begin(), current.end(), v.data());
  restored_values.clear();
}

LinearSolver::LinearSolver(const Teuchos::ParameterList& params) : impl_(new Impl) {
  impl_->params = params;
  impl_->type = impl_->params.get<std::string>("type", "KLU2");
  impl_->reuse = impl_->params.get<int>("reuse factorization", 0);
  if (impl_->reuse < 0)
    throw std::invalid_argument(
        "LinearSolver: key 'reuse factorization' = " + std::to_string(impl_->reuse) +
        "; allowed: 0 (factor every matrix) or a positive iteration limit");
  if (!impl_->is_direct() && impl_->type != "Belos")
    throw std::invalid_argument("LinearSolver: key 'type' = '" + impl_->type +
                                "'; allowed: LAPACK, KLU2, Belos");
}

LinearSolver::~LinearSolver() = default;

const std::string& LinearSolver::type() const {
  return impl_->type;
}

void LinearSolver::set_near_nullspace(RCP<MultiVector> ns, RCP<MultiVector> coords, int block) {
  impl_->nullspace = ns;
  impl_->coords = coords;
  impl_->block = block;
}

void LinearSolver::set_band_ordering(std::vector<int> order) {
  impl_->band_ordering = std::move(order);
}

void LinearSolver::set_matrix(RCP<CrsMatrix> A) {
  util::ScopedTimer timer(util::Phase::linear_setup);
  if (impl_->is_direct())
    impl_->set_direct(A);
  else
    impl_->set_muelu(A);
}

/// KLU2 or the banded LU: the matrix gathered to rank 0 on several ranks; factored, or (reuse)
/// kept as the operator that GMRES on the earlier factors solves.
void LinearSolver::Impl::set_direct(RCP<CrsMatrix> Anew) {
  RCP<CrsMatrix> M = Anew;
  if (Anew->getComm()->getSize() > 1) {
    if (gather == nullptr || A.get() != Anew.get()) {
      gather.reset(new RootGather);
      gather->build(*Anew);
      direct = nullptr;
    }
    gather->gather(*Anew);
    M = gather->serial;  // null off rank 0
  }
  if (M.is_null()) {
    A = Anew;
    return;
  }
  auto refactor_now = [&] { factor(M); };
  auto fresh = [&] {
    direct = DirectSolver::create(type);
    direct->set_ordering_candidate(band_ordering);
  };
  if (!restored_values.empty()) {
    // A restarted run: the factors it had at its checkpoint, then as the run went on.
    const bool saved_refactor = refactor;
    fresh();
    factor_restored(M);
    refactor = saved_refactor;
    if (!refactor)
      stale = true;
    else
      refactor_now();
  } else if (direct == nullptr || A.get() != Anew.get()) {
    fresh();
    factor(M);
  } else if (reuse > 0 && gather == nullptr && !refactor) {
    stale = true;  // the same matrix object with new values: factored only if needed
  } else {
    refactor_now();
  }
  A = Anew;
}

/// Belos + MueLu: the preconditioner built (or reused) for the matrix.
void LinearSolver::Impl::set_muelu(RCP<CrsMatrix> Anew) {
  const bool keep = params.get<bool>("reuse preconditioner", false);
  if (!prec.is_null() && keep && A.get() == Anew.get()) {
    MueLu::ReuseTpetraPreconditioner(Anew, *prec);
    return;
  }
  A = Anew;
  Teuchos::ParameterList mp = params.sublist("MueLu");
  mp.set("number of equations", block);
  if (A->getComm()->getSize() > 1 && !mp.isParameter("coarse: type")) {
    // MueLu's default coarse solver is Amesos2 KLU2, wrong on several ranks in 13.2 (see
    // RootGather): a symmetric Gauss–Seidel coarse smoother keeps the preconditioner SPD.
    mp.set("coarse: type", "RELAXATION");
    mp.sublist("coarse: params").set("relaxation: type", "Symmetric Gauss-Seidel");
    mp.sublist("coarse: params").set("relaxation: sweeps", 4);
  }
  if (!nullspace.is_null()) mp.sublist("user data").set("Nullspace", nullspace);
  if (!coords.is_null()) mp.sublist("user data").set("Coordinates", coords);
  RCP<Operator> op = A;
  prec = MueLu::CreateTpetraPreconditioner(op, mp);
}

/// GMRES on the current matrix, right-preconditioned by the factors of an earlier one; if it
/// does not reach the tolerance (1e-12 or the caller's) within `reuse` iterations, or its true
/// residual exceeds ten times that, the matrix is factored (and false returned: solve directly).
bool LinearSolver::Impl::solve_on_lagged_factors(const Vector& b, Vector& x, double tolerance,
                                                 LinearSolveResult& res) {
  const double tol = std::max(1e-12, tolerance);
  Teuchos::ParameterList bp;
  bp.set("Convergence Tolerance", tol);
  bp.set("Maximum Iterations", reuse);
  bp.set("Num Blocks", reuse);
  Belos::SolverFactory<Scalar, MultiVector, Operator> factory;
  auto solver = factory.create("GMRES", rcpFromRef(bp));
  RCP<Operator> Aop = A;
  auto problem = rcp(new Belos::LinearProblem<Scalar, MultiVector, Operator>(
      Aop, rcpFromRef(static_cast<MultiVector&>(x)),
      rcpFromRef(static_cast<const MultiVector&>(b))));
  problem->setRightPrec(rcp(new FactorsOperator(direct.get(), A->getRowMap())));
  problem->setProblem();
  solver->setProblem(problem);
  bool lagged = solver->solve() == Belos::Converged;
  if (lagged) {
    Vector r(b, Teuchos::Copy);
    A->apply(x, r, Teuchos::NO_TRANS, -1.0, 1.0);
    const double nb = b.norm2();
    lagged = r.norm2() <= 10.0 * tol * (nb > 0 ? nb : 1.0);
  }
  res.iterations = solver->getNumIters();
  res.converged = lagged;
  if (!lagged) {
    factor(A);
    x.putScalar(0.0);
  } else if (2 * res.iterations > reuse) {
    refactor = true;  // the factors have aged: the next matrix is factored
  }
  return lagged;
}

/// The direct solver on every rank's matrix gathered to rank 0 (see RootGather), or directly
/// on one rank.
void LinearSolver::Impl::solve_direct(const Vector& b, Vector& x) {
  if (gather == nullptr) {
    if (factor_failure.empty())
      direct->solve(b, x);
    else
      x.putScalar(0.0);  // its residual reports the failure
    return;
  }
  RootGather& g = *gather;
  Vector broot(g.root_map), xroot(g.root_map);
  broot.doImport(b, *g.to_root, Tpetra::INSERT);
  if (g.is_root) {
    // Same layout on the serial map (rank 0 holds every row in order).
    Vector bs(g.serial_map), xs(g.serial_map);
    Kokkos::deep_copy(bs.getLocalViewDevice(Tpetra::Access::OverwriteAll),
                      broot.getLocalViewDevice(Tpetra::Access::ReadOnly));
    if (factor_failure.empty()) direct->solve(bs, xs);
    Kokkos::deep_copy(xroot.getLocalViewDevice(Tpetra::Access::OverwriteAll),
                      xs.getLocalViewDevice(Tpetra::Access::ReadOnly));
  }
  x.doExport(xroot, *g.to_root, Tpetra::INSERT);
}

/// Belos (CG or GMRES, from the "Belos" sublist) preconditioned by MueLu.
void LinearSolver::Impl::solve_iterative(const Vector& b, Vector& x, LinearSolveResult& res) {
  Teuchos::ParameterList bp = params.sublist("Belos");
  const std::string method = bp.get<std::string>("method", "CG");
  bp.remove("method");
  if (!bp.isParameter("Convergence Tolerance")) bp.set("Convergence Tolerance", 1e-10);
  if (!bp.isParameter("Maximum Iterations")) bp.set("Maximum Iterations", 1000);
  Belos::SolverFactory<Scalar, MultiVector, Operator> factory;
  RCP<Belos::SolverManager<Scalar, MultiVector, Operator>> solver =
      factory.create(method, rcpFromRef(bp));
  RCP<Operator> Aop = A;
  auto problem = rcp(new Belos::LinearProblem<Scalar, MultiVector, Operator>(
      Aop, rcpFromRef(static_cast<MultiVector&>(x)),
      rcpFromRef(static_cast<const MultiVector&>(b))));
  if (method.find("CG") != std::string::npos)
    problem->setLeftPrec(prec);  // Belos CG takes a left (SPD) preconditioner
  else
    problem->setRightPrec(prec);
  TEUCHOS_TEST_FOR_EXCEPTION(!problem->setProblem(), std::runtime_error,
                             "LinearSolver::solve: Belos::LinearProblem::setProblem failed");
  solver->setProblem(problem);
  const Belos::ReturnType ret = solver->solve();
  res.iterations = solver->getNumIters();
  res.converged = ret == Belos::Converged;
  if (!res.converged)
    res.message = "Belos " + method + " did not converge in " + std::to_string(res.iterations) +
                  " iterations";
}

std::vector<double> LinearSolver::save_state() const {
  const Impl& s = *impl_;
  if (s.factored_values.empty()) return {};
  std::vector<double> v{s.refactor ? 1.0 : 0.0};
  v.insert(v.end(), s.factored_values.begin(), s.factored_values.end());
  return v;
}

void LinearSolver::restore_state(const std::vector<double>& v) {
  Impl& s = *impl_;
  if (v.empty()) return;
  if (s.reuse == 0 || !s.is_direct())
    throw std::runtime_error("checkpoint: saved factors, but this linear solver reuses none");
  s.refactor = v[0] != 0.0;
  s.restored_values.assign(v.begin() + 1, v.end());
}

LinearSolveResult LinearSolver::solve(const Vector& b, Vector& x, double tolerance) {
  util::ScopedTimer timer(util::Phase::linear_solve);
  Impl& s = *impl_;
  LinearSolveResult res;
  TEUCHOS_TEST_FOR_EXCEPTION(s.A.is_null(), std::logic_error,
                             "LinearSolver::solve: set_matrix was not called");
  const bool direct = s.is_direct();
  const bool lagged =
      direct && s.gather == nullptr && s.stale && s.solve_on_lagged_factors(b, x, tolerance, res);
  if (direct && !lagged) {
    s.solve_direct(b, x);
    res.converged = true;
  } else if (!direct) {
    s.solve_iterative(b, x, res);
  }
  // Achieved residual, computed independently of the solver.
  Vector r(b, Teuchos::Copy);
  s.A->apply(x, r, Teuchos::NO_TRANS, -1.0, 1.0);
  const double nb = b.norm2();
  res.relative_residual = nb > 0 ? r.norm2() / nb : r.norm2();
  if (direct && !lagged && !(res.relative_residual < 1e-6)) {
    res.converged = false;
    res.message = s.type + " residual " + std::to_string(res.relative_residual) +
                  " (singular or ill-conditioned matrix" +
                  (s.factor_failure.empty() ? "" : ": " + s.factor_failure) + ")";
  }
  return res;
}

}  // namespace slipscale::solvers
