#include "solvers/direct_solver.hpp"

#include <Amesos2.hpp>
#include <Teuchos_LAPACK.hpp>
#include <algorithm>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/cuthill_mckee_ordering.hpp>
#include <stdexcept>
#include <vector>

namespace slipscale::solvers {

using Teuchos::RCP;

namespace {

/// KLU2 (Amesos2): symbolic factorization once, numeric per matrix.
class Klu2Solver : public DirectSolver {
 public:
  void factor(const RCP<CrsMatrix>& M) override {
    if (solver_.is_null()) {
      solver_ = Amesos2::create<CrsMatrix, MultiVector>("KLU2", M);
      solver_->symbolicFactorization();
    } else {
      solver_->setA(M, Amesos2::SYMBFACT);  // same pattern: keep the symbolic factorization
    }
    solver_->numericFactorization();
  }
  void solve(const MultiVector& B, MultiVector& X) override {
    solver_->setX(Teuchos::rcpFromRef(X));
    solver_->setB(Teuchos::rcpFromRef(B));
    solver_->solve();
  }

 private:
  RCP<Amesos2::Solver<CrsMatrix, MultiVector>> solver_;
};

/// The matrix's pattern as row → global columns (0-based), from its local CRS on one rank.
struct Pattern {
  int n = 0;
  std::vector<size_t> row_start;
  std::vector<int> col;
  explicit Pattern(const CrsMatrix& M) {
    auto local = M.getLocalMatrixHost();
    auto colmap = M.getColMap();
    const GO base = M.getRowMap()->getIndexBase();
    n = static_cast<int>(M.getNodeNumRows());
    row_start.assign(local.graph.row_map.data(), local.graph.row_map.data() + n + 1);
    col.resize(local.graph.entries.extent(0));
    for (size_t k = 0; k < col.size(); ++k)
      col[k] = static_cast<int>(colmap->getGlobalElement(local.graph.entries(k)) - base);
  }
};

/// Reverse Cuthill–McKee of the symmetrized pattern: new index → old index.
std::vector<int> rcm_order(const Pattern& p) {
  using Graph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                            boost::property<boost::vertex_color_t, boost::default_color_type,
                                            boost::property<boost::vertex_degree_t, int>>>;
  Graph g(p.n);
  for (int i = 0; i < p.n; ++i)
    for (size_t k = p.row_start[i]; k < p.row_start[i + 1]; ++k)
      if (p.col[k] != i) boost::add_edge(i, p.col[k], g);
  std::vector<Graph::vertex_descriptor> order(p.n);
  boost::cuthill_mckee_ordering(g, order.rbegin(), boost::get(boost::vertex_color, g),
                                boost::make_degree_map(g));
  return std::vector<int>(order.begin(), order.end());
}

/// Banded LU with partial pivoting (LAPACK dgbtrf), in the ordering (natural or RCM) whose band
/// costs fewer operations, n·kl·(kl + ku).
class BandedSolver : public DirectSolver {
 public:
  void factor(const RCP<CrsMatrix>& M) override {
    if (slot_.empty())
      analyze(*M);
    else if (M.get() != slotted_)  // another matrix object (gathered anew): its own CRS order
      place(Pattern(*M));
    slotted_ = M.get();
    auto local = M->getLocalMatrixHost();
    std::fill(band_.begin(), band_.end(), 0.0);
    for (size_t k = 0; k < slot_.size(); ++k) band_[slot_[k]] += local.values(k);
    int info = 0;
    Teuchos::LAPACK<int, double>().GBTRF(n_, n_, kl_, ku_, band_.data(), ld_, pivots_.data(),
                                         &info);
    if (info != 0)
      throw std::runtime_error("banded LU (LAPACK dgbtrf): " +
                               (info > 0 ? "zero pivot in column " + std::to_string(info) + " of " +
                                               std::to_string(n_) + " (singular matrix)"
                                         : "argument " + std::to_string(-info) + " invalid"));
  }
  void solve(const MultiVector& B, MultiVector& X) override {
    auto b = B.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto x = X.getLocalViewHost(Tpetra::Access::OverwriteAll);
    const int nrhs = static_cast<int>(B.getNumVectors());
    work_.resize(static_cast<size_t>(n_) * nrhs);
    for (int c = 0; c < nrhs; ++c)
      for (int i = 0; i < n_; ++i) work_[c * n_ + i] = b(order_[i], c);
    int info = 0;
    Teuchos::LAPACK<int, double>().GBTRS('N', n_, kl_, ku_, nrhs, band_.data(), ld_, pivots_.data(),
                                         work_.data(), n_, &info);
    if (info != 0)
      throw std::runtime_error("banded LU (LAPACK dgbtrs): argument " + std::to_string(-info) +
                               " invalid");
    for (int c = 0; c < nrhs; ++c)
      for (int i = 0; i < n_; ++i) x(order_[i], c) = work_[c * n_ + i];
  }
  int lower_bandwidth() const override { return kl_; }
  int upper_bandwidth() const override { return ku_; }

 private:
  /// Half widths of the band of the pattern in an ordering (new → old).
  static std::pair<int, int> widths(const Pattern& p, const std::vector<int>& position) {
    int kl = 0, ku = 0;
    for (int i = 0; i < p.n; ++i)
      for (size_t k = p.row_start[i]; k < p.row_start[i + 1]; ++k) {
        const int d = position[i] - position[p.col[k]];
        kl = std::max(kl, d);
        ku = std::max(ku, -d);
      }
    return {kl, ku};
  }

  void analyze(const CrsMatrix& M) {
    const Pattern p(M);
    n_ = p.n;
    std::vector<int> natural(n_);
    for (int i = 0; i < n_; ++i) natural[i] = i;
    const std::vector<int> rcm = rcm_order(p);
    std::vector<int> rcm_position(n_);
    for (int k = 0; k < n_; ++k) rcm_position[rcm[k]] = k;
    const auto [kl0, ku0] = widths(p, natural);
    const auto [kl1, ku1] = widths(p, rcm_position);
    const bool use_rcm = double(kl1) * (kl1 + ku1) < double(kl0) * (kl0 + ku0);
    order_ = use_rcm ? rcm : natural;
    const std::vector<int>& position = use_rcm ? rcm_position : natural;
    kl_ = use_rcm ? kl1 : kl0;
    ku_ = use_rcm ? ku1 : ku0;
    ld_ = 2 * kl_ + ku_ + 1;  // dgbtrf's storage: kl extra rows for the fill of pivoting
    band_.assign(static_cast<size_t>(ld_) * n_, 0.0);
    pivots_.assign(n_, 0);
    position_ = position;
    place(p);
  }

  /// Each CRS entry's place in the band (the ordering fixed by analyze).
  void place(const Pattern& p) {
    if (p.n != n_)
      throw std::runtime_error("banded LU: a matrix of " + std::to_string(p.n) +
                               " rows after one of " + std::to_string(n_));
    slot_.resize(p.col.size());
    for (int i = 0; i < n_; ++i)
      for (size_t k = p.row_start[i]; k < p.row_start[i + 1]; ++k) {
        const int r = position_[i], c = position_[p.col[k]];
        if (r - c > kl_ || c - r > ku_)
          throw std::runtime_error("banded LU: the matrix's pattern is not the analyzed one");
        slot_[k] = static_cast<size_t>(kl_ + ku_ + r - c) + static_cast<size_t>(c) * ld_;
      }
  }

  int n_ = 0, kl_ = 0, ku_ = 0, ld_ = 1;
  const CrsMatrix* slotted_ = nullptr;  // the matrix slot_ was made for
  std::vector<int> order_;              // new index → old (row of M)
  std::vector<int> position_;           // old index → new
  std::vector<size_t> slot_;            // CRS entry → its place in band_
  std::vector<double> band_;            // column-major band storage, ld_ × n_
  std::vector<int> pivots_;
  std::vector<double> work_;
};

}  // namespace

std::unique_ptr<DirectSolver> DirectSolver::create(const std::string& type) {
  if (type == "KLU2") return std::make_unique<Klu2Solver>();
  if (type == "LAPACK") return std::make_unique<BandedSolver>();
  throw std::invalid_argument("DirectSolver: type '" + type + "'; allowed: KLU2, LAPACK");
}

}  // namespace slipscale::solvers
