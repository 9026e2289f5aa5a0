#include "contact/normal_contact.hpp"

#include <cmath>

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
}

namespace {

/// Gap, gradient and Hessian (face-dof indices) of every slave control point's weighted gap.
struct GapDerivatives {
  int n;                           // face dofs
  std::vector<double> g, w, G, H;  // g[A], w[A], G[A n + k], H[(A n + k) n + j]
};

template <int PS, int PM>
void add_segment(const SurfaceCurve& slave, const SurfaceCurve& master, const MortarSegment& seg,
                 const geometry::Patch& sp, const geometry::Patch& mp, const double* fu,
                 int master_offset, GapDerivatives& out) {
  constexpr int nd = 2 * (PS + 1) + 2 * (PM + 1);
  using Inner = Sacado::Fad::SFad<double, nd>;
  using Outer = Sacado::Fad::SFad<Inner, nd>;
  const int nmx = mp.num_cp_x();
  const double L = sp.length();
  SegmentInput<PS, PM, Outer> in;
  int loc[nd];  // face-dof index of each local variable
  int k = 0;
  const int es = seg.slave_span;
  for (int a = 0; a <= PS; ++a) {
    const int i = es - PS + a, iw = sp.kx().wrap(i);
    const double X[2] = {sp.kx().greville(i) + fu[2 * iw], sp.cp_y(sp.cp(iw, 0)) + fu[2 * iw + 1]};
    for (int c = 0; c < 2; ++c, ++k) {
      loc[k] = 2 * iw + c;
      in.xs[a][c] = Outer(nd, k, Inner(nd, k, X[c]));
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
      in.xm[b][c] = Outer(nd, k, Inner(nd, k, X[c]));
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
  Outer gap[PS + 1], weight[PS + 1];
  for (int a = 0; a <= PS; ++a) gap[a] = 0.0, weight[a] = 0.0;
  const bool ok = segment_weighted_gap<PS, PM, Outer>(in, PS + PM + 2, gap, weight);
  TEUCHOS_TEST_FOR_EXCEPTION(!ok, std::runtime_error,
                             "NormalContact: projection onto the master did not converge");
  const int n = out.n;
  for (int a = 0; a <= PS; ++a) {
    const int A = sp.kx().wrap(es - PS + a);
    out.g[A] += gap[a].val().val();
    out.w[A] += weight[a].val().val();
    for (int p = 0; p < nd; ++p) {
      out.G[size_t(A) * n + loc[p]] += gap[a].dx(p).val();
      for (int q = 0; q < nd; ++q)
        out.H[(size_t(A) * n + loc[p]) * n + loc[q]] += gap[a].dx(p).dx(q);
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
  d.g.assign(nsx, 0.0);
  d.w.assign(nsx, 0.0);
  d.G.assign(size_t(nsx) * d.n, 0.0);
  d.H.assign(size_t(nsx) * d.n * d.n, 0.0);
  for (const auto& s : segs)
    basis::with_degree(sp.degree(), [&](auto ps) {
      basis::with_degree(mp.degree(), [&](auto pm) {
        add_segment<decltype(ps)::value, decltype(pm)::value>(slave, master, s, sp, mp, fu.data(),
                                                              moff, d);
      });
    });
  if (weight0_.empty()) weight0_ = d.w;  // reference mortar weights (first evaluation: u = 0)
  const int n = d.n;
  std::vector<double> Rc(n, 0.0), Kc(with_matrix ? size_t(n) * n : 0, 0.0);
  for (int A = 0; A < nsx; ++A) {
    gap_[A] = d.g[A] / weight0_[A];
    const double p = lambda_[A] - penalty_ * gap_[A];
    pressure_[A] = std::max(p, 0.0);
    if (p < 0.0) continue;  // inactive (touching, p = 0, stays active)
    const double* G = &d.G[size_t(A) * n];
    for (int a = 0; a < n; ++a) Rc[a] -= p * G[a];
    if (!with_matrix) continue;
    const double* H = &d.H[size_t(A) * n * n];
    const double kp = penalty_ / weight0_[A];
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        Kc[size_t(a) * n + b] += kp * G[a] * G[b] - p * H[size_t(a) * n + b];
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
