// Time per linear solve of the sliding test's mechanical system (a driver that prints figures;
// perf/linear_crossover.py --per-solve runs it over sample sizes and refinements).
//
//   ./build/perf/bench_linear SCENE [--set key=value ...] [--repeat N]
//
// The scene's sample and solver.linear are built as `slipscale run` builds them (the same
// SlidingModel, the contact faces coupled all-to-all in the matrix's pattern). The matrix is the
// tangent of the first ramp step's state: its load and boundary conditions, the slave pressed
// rigidly onto the master until contact carries that load (as the run's first step starts).
// Printed, one line of key=value pairs:
//   dofs, assembly_ms (residual + tangent, bulk and contact)
//   first_setup_ms (the first set_matrix: the banded LU's ordering, KLU2's symbolic analysis,
//                   MueLu's hierarchy, then the factorization)
//   setup_ms, solve_ms (medians of the further N set_matrix and solve calls, every setup a
//                       factorization or hierarchy of its own: "reuse factorization" 0)
//   matvec_ms (one y = K x: with one solve on the factors, what a GMRES iteration on reused
//              factors costs, "reuse factorization")
//   residual (the relative residual of the solve), krylov (its Krylov iterations)
// Only the Trilinos components that the run uses are timed; nothing here is a test.
#include <Tpetra_Core.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "io/scene.hpp"
#include "problems/sliding_test.hpp"
#include "util/blas_threads.hpp"

namespace {

using namespace slipscale;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return 1e3 * std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? -1.0 : v[v.size() / 2];
}

struct Args {
  std::string scene;
  std::vector<std::string> overrides;
  int repeat = 3;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--set" && i + 1 < argc)
      a.overrides.push_back(argv[++i]);
    else if (s == "--repeat" && i + 1 < argc)
      a.repeat = std::max(1, std::stoi(argv[++i]));
    else if (a.scene.empty() && s.rfind("--", 0) != 0)
      a.scene = s;
    else
      throw std::invalid_argument("bench_linear: unknown argument '" + s +
                                  "'; usage: bench_linear SCENE [--set key=value ...] "
                                  "[--repeat N]");
  }
  if (a.scene.empty()) throw std::invalid_argument("bench_linear: no scene file given");
  return a;
}

/// The first ramp step's state (sliding.cpp: point_at, attempt_from and predict at the first
/// step): the step's load and boundary conditions, the slave shifted rigidly until contact
/// carries that load.
void first_state(const io::Scene& scene, problems::detail::SlidingModel& m, Vector& u) {
  const stepping::TimeLine line(scene);
  homogenization::StepPoint p;
  p.step = 1;
  p.t = line.time_of(1);
  p.dt = p.t - line.time_of(0);
  p.pressure = line.pressure_at(p.t);
  p.slip = line.slip_at(p.t);
  Vector f(m.sys.owned_map());
  m.load_step(p, f);
  u.putScalar(0.0);
  m.contact.begin_step(u);
  u.update(-m.contact.rigid_approach(u, p.pressure * m.L), *m.slave_y, 1.0);
  m.prob.apply_dirichlet(u);
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error("bench_linear: " + what);
}

/// A linear solver set up as the run's (SlidingModel::configure).
std::unique_ptr<solvers::LinearSolver> configured(const Teuchos::ParameterList& params,
                                                  const problems::detail::SlidingModel& m) {
  auto s = std::make_unique<solvers::LinearSolver>(params);
  m.configure(*s);
  return s;
}

struct Timings {
  double first_setup = 0.0, setup = 0.0, solve = 0.0;
  solvers::LinearSolveResult last;
};

/// The first set_matrix, then `repeat` solves with a fresh set_matrix before each but the first.
Timings time_solver(solvers::LinearSolver& lin, const Teuchos::RCP<CrsMatrix>& K, const Vector& R,
                    Vector& x, int repeat) {
  Timings t;
  auto t0 = Clock::now();
  lin.set_matrix(K);
  t.first_setup = ms_since(t0);
  std::vector<double> setup, solve;
  for (int i = 0; i < repeat; ++i) {
    if (i > 0) {
      t0 = Clock::now();
      lin.set_matrix(K);
      setup.push_back(ms_since(t0));
    }
    x.putScalar(0.0);
    t0 = Clock::now();
    t.last = lin.solve(R, x);
    solve.push_back(ms_since(t0));
    require(t.last.converged, "the solve failed: " + t.last.message);
  }
  t.setup = setup.empty() ? t.first_setup : median(setup);
  t.solve = median(solve);
  return t;
}

/// The median time of y = K x, the operator applied once per Krylov iteration (GMRES on
/// reused factors costs one solve with the factors and one of these an iteration).
double time_matvec(const CrsMatrix& K, const Vector& x, Vector& y, int repeat) {
  std::vector<double> t;
  for (int i = 0; i < std::max(repeat, 5); ++i) {
    const auto t0 = Clock::now();
    K.apply(x, y);
    t.push_back(ms_since(t0));
  }
  return median(t);
}

int run(const Args& a) {
  const io::Scene scene = io::read_scene(a.scene, a.overrides);
  auto comm = Tpetra::getDefaultComm();
  problems::detail::SlidingModel m(scene, comm);
  Vector u(m.sys.owned_map()), R(m.sys.owned_map()), x(m.sys.owned_map());
  first_state(scene, m, u);
  Teuchos::RCP<CrsMatrix> K;
  const auto t0 = Clock::now();
  require(m.prob.residual_and_jacobian(u, R, K), "the tangent could not be assembled");
  const double assembly_ms = ms_since(t0);

  // Every setup a factorization (or a hierarchy) of its own.
  Teuchos::ParameterList fresh = scene.linear_solver;
  if (fresh.isParameter("reuse factorization")) fresh.set("reuse factorization", 0);
  const Timings t = time_solver(*configured(fresh, m), K, R, x, a.repeat);
  Vector y(m.sys.owned_map());
  const double matvec_ms = time_matvec(*K, x, y, a.repeat);
  if (comm->getRank() == 0)
    std::printf(
        "solver=%s dofs=%zu assembly_ms=%.3f first_setup_ms=%.3f setup_ms=%.3f solve_ms=%.3f "
        "matvec_ms=%.3f residual=%.2e krylov=%d\n",
        m.linear.type().c_str(), static_cast<size_t>(m.sys.owned_map()->getGlobalNumElements()),
        assembly_ms, t.first_setup, t.setup, t.solve, matvec_ms, t.last.relative_residual,
        t.last.iterations);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Tpetra::ScopeGuard guard(&argc, &argv);
  slipscale::util::limit_blas_threads();
  try {
    return run(parse(argc, argv));
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
