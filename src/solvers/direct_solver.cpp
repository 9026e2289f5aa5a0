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

/// Reverse Cuthill–McKee started from a whole level: the deepest level of a breadth-first
/// search from `root`, numbered first (by increasing degree), then level by level, each vertex's
/// unnumbered neighbours by increasing degree; reversed (new index → old). On a strip that is
/// periodic in x (the sample), a single start vertex gives levels that wrap around the period;
/// from the far level, a whole row, they run along the strip instead (the default sample: half
/// band 188 → 175). They stay P rows thick, so the problem's row ordering is narrower still.
std::vector<int> level_rcm_order(const Pattern& p, int root) {
  std::vector<int> degree(p.n, 0);
  std::vector<std::vector<int>> adj(p.n);
  for (int i = 0; i < p.n; ++i)
    for (size_t k = p.row_start[i]; k < p.row_start[i + 1]; ++k)
      if (p.col[k] != i) adj[i].push_back(p.col[k]), adj[p.col[k]].push_back(i);
  for (int i = 0; i < p.n; ++i) {
    std::sort(adj[i].begin(), adj[i].end());
    adj[i].erase(std::unique(adj[i].begin(), adj[i].end()), adj[i].end());
    degree[i] = static_cast<int>(adj[i].size());
  }
  auto by_degree = [&](int a, int b) {
    return degree[a] != degree[b] ? degree[a] < degree[b] : a < b;
  };
  // Breadth-first levels from the root.
  std::vector<int> level(p.n, -1), queue{root};
  level[root] = 0;
  for (size_t h = 0; h < queue.size(); ++h)
    for (int j : adj[queue[h]])
      if (level[j] < 0) level[j] = level[queue[h]] + 1, queue.push_back(j);
  if (static_cast<int>(queue.size()) != p.n) return {};  // not connected: keep the others
  const int deepest = level[queue.back()];
  std::vector<int> order;
  std::vector<char> numbered(p.n, 0);
  for (int v : queue)
    if (level[v] == deepest) order.push_back(v), numbered[v] = 1;
  std::sort(order.begin(), order.end(), by_degree);
  for (size_t h = 0; h < order.size(); ++h) {
    std::vector<int> next;
    for (int j : adj[order[h]])
      if (!numbered[j]) next.push_back(j), numbered[j] = 1;
    std::sort(next.begin(), next.end(), by_degree);
    order.insert(order.end(), next.begin(), next.end());
  }
  std::reverse(order.begin(), order.end());
  return order;
}

/// Banded LU with partial pivoting (LAPACK dgbtrf), in the ordering whose band costs the fewest
/// operations, n·kl·(kl + ku): natural, RCM, RCM from a far level, or the problem's candidate.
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
  void set_ordering_candidate(std::vector<int> order) override { candidate_ = std::move(order); }
  int lower_bandwidth() const override { return kl_; }
  int upper_bandwidth() const override { return ku_; }

 private:
  static bool is_permutation(const std::vector<int>& order, int n) {
    if (static_cast<int>(order.size()) != n) return false;
    std::vector<char> seen(n, 0);
    for (int v : order) {
      if (v < 0 || v >= n || seen[v]) return false;
      seen[v] = 1;
    }
    return true;
  }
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
    // The cheapest band, n·kl·(kl + ku), of the natural ordering, RCM, RCM from the level
    // farthest from RCM's start vertex, and the problem's candidate.
    std::vector<std::vector<int>> orders{natural, rcm_order(p)};
    if (n_ > 1) orders.push_back(level_rcm_order(p, orders[1].back()));
    if (is_permutation(candidate_, n_)) orders.push_back(candidate_);
    double best_cost = -1.0;
    std::vector<int> position(n_);
    for (const auto& order : orders) {
      if (static_cast<int>(order.size()) != n_) continue;
      for (int k = 0; k < n_; ++k) position[order[k]] = k;
      const auto [kl, ku] = widths(p, position);
      const double cost = double(kl) * (kl + ku);
      if (best_cost >= 0.0 && cost >= best_cost) continue;
      best_cost = cost;
      order_ = order;
      position_ = position;
      kl_ = kl;
      ku_ = ku;
    }
    ld_ = 2 * kl_ + ku_ + 1;  // dgbtrf's storage: kl extra rows for the fill of pivoting
    band_.assign(static_cast<size_t>(ld_) * n_, 0.0);
    pivots_.assign(n_, 0);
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
  std::vector<int> candidate_;  // set_ordering_candidate
};

}  // namespace

std::unique_ptr<DirectSolver> DirectSolver::create(const std::string& type) {
  if (type == "KLU2") return std::make_unique<Klu2Solver>();
  if (type == "LAPACK") return std::make_unique<BandedSolver>();
  throw std::invalid_argument("DirectSolver: type '" + type + "'; allowed: KLU2, LAPACK");
}

}  // namespace slipscale::solvers
