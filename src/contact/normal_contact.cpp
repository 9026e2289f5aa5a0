#include "contact/normal_contact.hpp"

#include <cmath>
#include <type_traits>

#include "basis/degree_dispatch.hpp"
#include "contact/mortar_gap.hpp"
#include "contact/mortar_segments.hpp"

namespace slipscale::contact {

using Teuchos::rcp;

std::vector<GO> NormalContact::face_dofs(const assembly::Discretization& d) {
  std::vector<GO> dofs;
  for (int b = 0; b < 2; ++b) {
    const auto& p = d.body(b);
    const int j = b == 0 ? 0 : p.num_cp_y() - 1;
    for (int i = 0; i < p.num_cp_x(); ++i)
      for (int c = 0; c < 2; ++c) dofs.push_back(2 * GO(d.node(b, p.cp(i, j))) + c);
  }
  return dofs;
}

NormalContact::NormalContact(const assembly::Discretization& d, Teuchos::RCP<const Map> owned,
                             double penalty)
    : disc_(d), penalty_(penalty), dofs_(face_dofs(d)) {
  // Every rank holds the whole (small, 2D) contact surface.
  face_map_ = rcp(new Map(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(), dofs_.data(),
                          dofs_.size(), 0, owned->getComm()));
  import_ = rcp(new Import(owned, face_map_));
  const int ns = d.body(0).num_cp_x();
  lambda_.assign(ns, 0.0);
  pressure_.assign(ns, 0.0);
  gap_.assign(ns, 0.0);
  active_.assign(ns, false);
}

namespace {

/// Weighted gaps, weights and gradients (face-dof indices) of every slave control point; the
/// Hessian part −Σ_A p_A ∂²g̃_A goes straight into the dense face block K (no per-point storage).
struct GapDerivatives {
  int n;                                   // face dofs
  std::vector<double> g, w, G, K;          // g[A], w[A], G[A n + k], K[k n + j]
  const std::vector<double>* p = nullptr;  // p_A for the Hessian term (order 2)
};

/// One segment's contribution, with derivatives of the given order (0, 1 or 2).
template <int PS, int PM, int Order>
void add_segment(const SurfaceCurve& slave, const SurfaceCurve& master, const MortarSegment& seg,
                 const geometry::Patch& sp, const geometry::Patch& mp, const double* fu,
                 int master_offset, GapDerivatives& out) {
  constexpr int nd = 2 * (PS + 1) + 2 * (PM + 1);
  using Inner = Sacado::Fad::SFad<double, nd>;
  using Outer = Sacado::Fad::SFad<Inner, nd>;
  using T = std::conditional_t<Order == 0, double, std::conditional_t<Order == 1, Inner, Outer>>;
  auto seed = [](int k, double x) -> T {
    if constexpr (Order == 0)
      return x;
    else if constexpr (Order == 1)
      return Inner(nd, k, x);
    else
      return Outer(nd, k, Inner(nd, k, x));
  };
  const int nmx = mp.num_cp_x();
  const double L = sp.length();
  SegmentInput<PS, PM, T> in;
  int loc[nd];  // face-dof index of each local variable
  int k = 0;
  const int es = seg.slave_span;
  for (int a = 0; a <= PS; ++a) {
    const int i = es - PS + a, iw = sp.kx().wrap(i);
    const double X[2] = {sp.kx().greville(i) + fu[2 * iw], sp.cp_y(sp.cp(iw, 0)) + fu[2 * iw + 1]};
    for (int c = 0; c < 2; ++c, ++k) {
      loc[k] = 2 * iw + c;
      in.xs[a][c] = seed(k, X[c]);
    }
  }
  const long image = static_cast<long>(std::floor(static_cast<double>(seg.master_span) / nmx));
  const int km = static_cast<int>(seg.master_span - image * nmx);
  const double shift = image * L;
  const int jm = mp.num_cp_y() - 1;
  for (int b = 0; b <= PM; ++b) {
    const int i = km - PM + b, iw = mp.kx().wrap(i);
    const double* u = fu + master_offset + 2 * iw;
    const double X[2] = {mp.kx().greville(i) + shift + u[0], mp.cp_y(mp.cp(iw, jm)) + u[1]};
    for (int c = 0; c < 2; ++c, ++k) {
      loc[k] = master_offset + 2 * iw + c;
      in.xm[b][c] = seed(k, X[c]);
    }
  }
  double knots_m[2 * PM];
  for (int q = 0; q < 2 * PM; ++q) knots_m[q] = mp.kx().span_knots(km)[q] + shift;
  in.knots_s = sp.kx().span_knots(es);
  in.knots_m = knots_m;
  in.eta0 = seg.eta0;
  in.eta1 = seg.eta1;
  const auto mid = slave.eval(0.5 * (seg.eta0 + seg.eta1));
  in.xi_guess = master.project(mid.x, mid.y).xi;
  T gap[PS + 1], weight[PS + 1];
  for (int a = 0; a <= PS; ++a) gap[a] = 0.0, weight[a] = 0.0;
  const bool ok = segment_weighted_gap<PS, PM, T>(in, PS + PM + 2, gap, weight);
  TEUCHOS_TEST_FOR_EXCEPTION(!ok, std::runtime_error,
                             "NormalContact: projection onto the master did not converge");
  const int n = out.n;
  for (int a = 0; a <= PS; ++a) {
    const int A = sp.kx().wrap(es - PS + a);
    if constexpr (Order == 0) {
      out.g[A] += gap[a];
      out.w[A] += weight[a];
    } else if constexpr (Order == 1) {
      for (int p = 0; p < nd; ++p) out.G[size_t(A) * n + loc[p]] += gap[a].dx(p);
    } else {
      const double pA = (*out.p)[A];
      for (int p = 0; p < nd; ++p) {
        out.G[size_t(A) * n + loc[p]] += gap[a].dx(p).val();
        if (pA != 0.0)
          for (int q = 0; q < nd; ++q)
            out.K[size_t(loc[p]) * n + loc[q]] -= pA * gap[a].dx(p).dx(q);
      }
    }
  }
}

}  // namespace

void NormalContact::add(const Vector& u, assembly::FESystem& sys, Vector& R, bool with_matrix) {
  Vector uf(face_map_);
  uf.doImport(u, *import_, Tpetra::INSERT);
  auto fv = uf.getLocalViewHost(Tpetra::Access::ReadOnly);
  std::vector<double> fu(dofs_.size());
  for (size_t k = 0; k < fu.size(); ++k) fu[k] = fv(face_map_->getLocalElement(dofs_[k]), 0);
  const auto& sp = disc_.body(0);
  const auto& mp = disc_.body(1);
  const int nsx = sp.num_cp_x(), nmx = mp.num_cp_x(), moff = 2 * nsx;
  std::vector<double> sux(nsx), suy(nsx), mux(nmx), muy(nmx);
  for (int i = 0; i < nsx; ++i) sux[i] = fu[2 * i], suy[i] = fu[2 * i + 1];
  for (int i = 0; i < nmx; ++i) mux[i] = fu[moff + 2 * i], muy[i] = fu[moff + 2 * i + 1];
  const SurfaceCurve slave(sp, Side::bottom, sux, suy), master(mp, Side::top, mux, muy);
  const auto segs = mortar_segments(slave, master);
  GapDerivatives d;
  d.n = static_cast<int>(dofs_.size());
  const int n = d.n;
  d.g.assign(nsx, 0.0);
  d.w.assign(nsx, 0.0);
  d.G.assign(size_t(nsx) * n, 0.0);
  auto each_segment = [&](auto order) {
    constexpr int O = decltype(order)::value;
    for (const auto& s : segs)
      basis::with_degree(sp.degree(), [&](auto ps) {
        basis::with_degree(mp.degree(), [&](auto pm) {
          add_segment<decltype(ps)::value, decltype(pm)::value, O>(slave, master, s, sp, mp,
                                                                   fu.data(), moff, d);
        });
      });
  };
  // Pass 1: weighted gaps → pressures and active set.
  each_segment(std::integral_constant<int, 0>{});
  if (weight0_.empty()) weight0_ = d.w;  // reference mortar weights (first evaluation: u = 0)
  std::vector<double> p_active(nsx, 0.0);
  for (int A = 0; A < nsx; ++A) {
    gap_[A] = d.g[A] / weight0_[A];
    const double p = lambda_[A] - penalty_ * gap_[A];
    pressure_[A] = std::max(p, 0.0);
    active_[A] = p >= 0.0;  // touching (p = 0) stays active
    p_active[A] = active_[A] ? p : 0.0;
  }
  // Pass 2: gradients (and the Hessian term into K).
  d.p = &p_active;
  if (with_matrix) {
    d.K.assign(size_t(n) * n, 0.0);
    each_segment(std::integral_constant<int, 2>{});
  } else {
    each_segment(std::integral_constant<int, 1>{});
  }
  std::vector<double> Rc(n, 0.0);
  std::vector<double>& Kc = d.K;
  for (int A = 0; A < nsx; ++A) {
    if (!active_[A]) continue;
    const double* G = &d.G[size_t(A) * n];
    for (int a = 0; a < n; ++a) Rc[a] -= p_active[A] * G[a];
    if (!with_matrix) continue;
    const double kp = penalty_ / weight0_[A];
    for (int a = 0; a < n; ++a)
      if (G[a] != 0.0)
        for (int b = 0; b < n; ++b) Kc[size_t(a) * n + b] += kp * G[a] * G[b];
  }
  sys.add_block(dofs_, Rc, Kc, R, with_matrix);
}

double NormalContact::update_multipliers() {
  double change = 0.0;
  for (size_t A = 0; A < lambda_.size(); ++A) {
    change = std::max(change, std::abs(pressure_[A] - lambda_[A]));
    lambda_[A] = pressure_[A];
  }
  return change;
}

}  // namespace slipscale::contact
