#include "contact/mortar_contact.hpp"

#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "basis/degree_dispatch.hpp"
#include "contact/mortar_gap.hpp"
#include "contact/mortar_segments.hpp"
#include "contact/point_law_launch.hpp"
#include "util/ordered_scatter.hpp"
#include "util/timers.hpp"

namespace slipscale::contact {

using Teuchos::rcp;

constexpr int max_local = 20;  // 2 (PS + 1) + 2 (PM + 1) with degrees up to 4

namespace detail {

/// Everything one integration point's integrand needs, in plain numbers (copied into the
/// kernel): the slave span of its segment and the master span of its closest point.
struct MortarPoint {
  double knots_s[8], knots_m[8];
  double X[max_local];  // deformed slave then master control points (x, y), images unwrapped
  int loc[max_local];   // face-dof index of each local variable
  int node[5];          // slave face control point of each slave function
  double eta, weight, xi_start, xi_old;
};

}  // namespace detail

using PointData = detail::MortarPoint;

struct MortarContact::PointCache {
  bool slip = false;
  std::vector<double> fu;
  std::vector<PointData> points;
  int num_segments = 0;
  // The step start's master-knot crossings (fixed within the step: begin_step resets the cache).
  bool have_old_cuts = false;
  std::vector<double> old_cuts;
};

namespace {

template <int PS, int PM, int Order>
int integrate(const std::vector<PointData>& points, bool with_slip, MortarContact::Evaluation& ev);

}  // namespace

std::vector<GO> MortarContact::face_dofs(const assembly::Discretization& d) {
  std::vector<GO> dofs;
  for (int b : {geometry::slave, geometry::master})
    for (long long n : d.face_nodes(b, geometry::contact_face(b)))
      for (int c = 0; c < 2; ++c) dofs.push_back(2 * GO(n) + c);
  return dofs;
}

MortarContact::MortarContact(const assembly::Discretization& d, Teuchos::RCP<const Map> owned,
                             const ContactOptions& options)
    : disc_(d), opt_(options), dofs_(face_dofs(d)) {
  // Every rank holds the whole (small, 2D) contact surface.
  face_map_ = rcp(new Map(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(), dofs_.data(),
                          dofs_.size(), 0, owned->getComm()));
  import_ = rcp(new Import(owned, face_map_));
  const int ns = d.body(0).num_cp_x();
  for (auto* v :
       {&lambda_, &lambda_t_, &traction_old_, &pressure_, &traction_, &gap_, &slip_, &trial_})
    v->assign(ns, 0.0);
  state_.assign(ns, 0);
  fu_old_.assign(dofs_.size(), 0.0);
}

std::vector<double> MortarContact::face_values(const Vector& u) const {
  Vector uf(face_map_);
  uf.doImport(u, *import_, Tpetra::INSERT);
  auto fv = uf.getLocalViewHost(Tpetra::Access::ReadOnly);
  std::vector<double> fu(dofs_.size());
  for (size_t k = 0; k < fu.size(); ++k) fu[k] = fv(face_map_->getLocalElement(dofs_[k]), 0);
  return fu;
}

void MortarContact::begin_step(const Vector& u_old) {
  begin_step(face_values(u_old));
}

void MortarContact::begin_step(const std::vector<double>& fu_old) {
  fu_old_ = fu_old;
  cache_.reset();  // the slip's closest points at the step start changed
  lambda_t_ = traction_old_;
}

namespace {

/// The closest master points ξ_q of a segment's nq Gauss points (project_closest): Newton by
/// continuation along the segment from the midpoint's closest point, each start extrapolated
/// linearly from the two points before it on that side (one from the midpoint's).
void segment_feet(const SurfaceCurve& slave, const SurfaceCurve& master, const MortarSegment& seg,
                  int nq, double* xi) {
  double eta[max_segment_points];
  for (int q = 0; q < nq; ++q) {
    double t, w;
    basis::gauss_legendre(nq, q, t, w);
    eta[q] = seg.eta0 + t * (seg.eta1 - seg.eta0);
  }
  auto foot = [&](int q, double guess) {
    const auto x = slave.eval(eta[q]);
    const auto pr = master.project_closest(x.x, x.y, guess);
    TEUCHOS_TEST_FOR_EXCEPTION(!pr.converged, std::runtime_error,
                               "MortarContact: projection onto the master did not converge");
    return pr.xi;
  };
  // From point `from` (and `before` it, if any) towards q: ξ linear in η.
  auto start = [&](int q, int from, int before) {
    if (before < 0) return xi[from];
    return xi[from] + (xi[from] - xi[before]) * (eta[q] - eta[from]) / (eta[from] - eta[before]);
  };
  const int mid = nq / 2;
  xi[mid] = foot(mid, seg.xi_mid);
  for (int q = mid + 1; q < nq; ++q) xi[q] = foot(q, start(q, q - 1, q - 2 >= mid ? q - 2 : -1));
  for (int q = mid - 1; q >= 0; --q) xi[q] = foot(q, start(q, q + 1, q + 2 <= mid ? q + 2 : -1));
}

}  // namespace

/// The slave and master control points of the point's spans (master image unwrapped), their
/// face-dof indices and the spans' knots, into pd (eta, weight, xi_start set).
void MortarContact::point_locals(const std::vector<double>& fu, int slave_span,
                                 PointData& pd) const {
  const auto& sp = disc_.body(0);
  const auto& mp = disc_.body(1);
  const int PS = sp.degree(), PM = mp.degree(), nmx = mp.num_cp_x(), moff = 2 * sp.num_cp_x();
  const double L = sp.length(), hm = mp.kx().span_width();
  int v = 0;
  for (int a = 0; a <= PS; ++a) {
    const int i = slave_span - PS + a, iw = sp.kx().wrap(i);
    pd.node[a] = iw;
    pd.X[v] = sp.kx().greville(i) + fu[2 * iw];
    pd.loc[v++] = 2 * iw;
    pd.X[v] = sp.cp_y(sp.face_cp(geometry::contact_face(geometry::slave), iw)) + fu[2 * iw + 1];
    pd.loc[v++] = 2 * iw + 1;
  }
  const long span = static_cast<long>(std::floor(pd.xi_start / hm));
  const long image = static_cast<long>(std::floor(static_cast<double>(span) / nmx));
  const int km = static_cast<int>(span - image * nmx);
  const double shift = image * L;
  for (int b = 0; b <= PM; ++b) {
    const int i = km - PM + b, iw = mp.kx().wrap(i);
    const double* u = &fu[moff + 2 * iw];
    pd.X[v] = mp.kx().greville(i) + shift + u[0];
    pd.loc[v++] = moff + 2 * iw;
    pd.X[v] = mp.cp_y(mp.face_cp(geometry::contact_face(geometry::master), iw)) + u[1];
    pd.loc[v++] = moff + 2 * iw + 1;
  }
  for (int r = 0; r < 2 * PS; ++r) pd.knots_s[r] = sp.kx().span_knots(slave_span)[r];
  for (int r = 0; r < 2 * PM; ++r) pd.knots_m[r] = mp.kx().span_knots(km)[r] + shift;
}

std::vector<PointData> MortarContact::prepare_points(const std::vector<double>& fu, bool slip,
                                                     int& num_segments) const {
  const auto& sp = disc_.body(0);
  const auto& mp = disc_.body(1);
  const int nsx = sp.num_cp_x(), nmx = mp.num_cp_x(), moff = 2 * nsx;
  auto curves = [&](const std::vector<double>& f) {
    std::vector<double> sux(nsx), suy(nsx), mux(nmx), muy(nmx);
    for (int i = 0; i < nsx; ++i) sux[i] = f[2 * i], suy[i] = f[2 * i + 1];
    for (int i = 0; i < nmx; ++i) mux[i] = f[moff + 2 * i], muy[i] = f[moff + 2 * i + 1];
    return std::make_pair(SurfaceCurve(sp, geometry::contact_face(geometry::slave), sux, suy),
                          SurfaceCurve(mp, geometry::contact_face(geometry::master), mux, muy));
  };
  const auto [slave, master] = curves(fu);
  // With slip, the closest-point map of the step start has kinks where it crosses master knots:
  // cut there too (fixed within the step), so every segment's integrand is smooth.
  std::unique_ptr<std::pair<SurfaceCurve, SurfaceCurve>> old;
  std::vector<double> old_cuts;
  if (slip) {
    old.reset(new std::pair<SurfaceCurve, SurfaceCurve>(curves(fu_old_)));
    old_cuts = step_start_cuts(old->first, old->second);
  }
  const auto segs = mortar_segments(slave, master, old_cuts);
  const int nq = opt_.gauss_points > 0
                     ? opt_.gauss_points
                     : std::min(sp.degree() + mp.degree() + 2, max_segment_points);
  TEUCHOS_TEST_FOR_EXCEPTION(
      nq > max_segment_points, std::invalid_argument,
      "MortarContact: at most " << max_segment_points << " Gauss points per segment");
  // Host preparation per Gauss point: its closest master point (segment_feet), the master span
  // holding it (image unwrapped) and, for the slip, the closest master point ξₙ of its material
  // point at the step start (Newton from ξ plus the last point's ξₙ − ξ: the slip of the step
  // changes little along a segment).
  std::vector<PointData> data(segs.size() * nq);
  for (size_t k = 0; k < segs.size(); ++k) {
    const MortarSegment& seg = segs[k];
    double xi[max_segment_points];
    segment_feet(slave, master, seg, nq, xi);
    double slip_offset = 0.0;
    for (int q = 0; q < nq; ++q) {
      PointData& pd = data[k * nq + q];
      double t, w;
      basis::gauss_legendre(nq, q, t, w);
      pd.eta = seg.eta0 + t * (seg.eta1 - seg.eta0);
      pd.weight = w * (seg.eta1 - seg.eta0);
      pd.xi_start = xi[q];
      point_locals(fu, seg.slave_span, pd);
      pd.xi_old = 0.0;
      if (slip) {
        const auto x = old->first.eval(pd.eta);
        const auto pr = old->second.project(x.x, x.y, xi[q] + slip_offset);
        TEUCHOS_TEST_FOR_EXCEPTION(!pr.converged, std::runtime_error,
                                   "MortarContact: projection at the step start did not converge");
        pd.xi_old = pr.xi;
        slip_offset = pr.xi - xi[q];
      }
    }
  }
  num_segments = static_cast<int>(segs.size());
  return data;
}

std::vector<double> MortarContact::step_start_cuts(const SurfaceCurve& slave_old,
                                                   const SurfaceCurve& master_old) const {
  if (cache_ && cache_->have_old_cuts) return cache_->old_cuts;
  std::vector<double> cuts = master_knot_crossings(slave_old, master_old);
  if (cache_) cache_->old_cuts = cuts, cache_->have_old_cuts = true;
  return cuts;
}

const std::vector<PointData>& MortarContact::points(const std::vector<double>& fu, bool slip,
                                                    int& num_segments) const {
  auto& c = cache_;
  if (!c) c = std::make_shared<PointCache>();
  if (c->fu.empty() || c->slip != slip || c->fu != fu) {
    c->fu.clear();  // stays empty (no cache) if prepare_points throws
    c->points = prepare_points(fu, slip, c->num_segments);
    c->fu = fu;
    c->slip = slip;
  }
  num_segments = c->num_segments;
  return c->points;
}

void MortarContact::evaluate(const std::vector<double>& fu, int order, Evaluation& ev) const {
  const auto& sp = disc_.body(0);
  const int nsx = sp.num_cp_x(), PS = sp.degree(), PM = disc_.body(1).degree();
  const bool slip = ev.slip;
  int num_segments = 0;
  std::vector<PointData> data = points(fu, slip, num_segments);
  ev.n = static_cast<int>(dofs_.size());
  ev.g.assign(nsx, 0.0);
  ev.s.assign(nsx, 0.0);
  ev.w.assign(nsx, 0.0);
  if (order >= 1) {
    ev.G.assign(size_t(nsx) * ev.n, 0.0);
    ev.S.assign(slip ? size_t(nsx) * ev.n : 0, 0.0);
  }
  if (order == 2) ev.K.assign(size_t(ev.n) * ev.n, 0.0);
  // Gradients and Hessians are needed only where an active control point's function lives:
  // order ≥ 1 integrates only the points of spans that hold one (ev.cg/ev.cs non-empty).
  if (order >= 1 && !ev.active.empty()) {
    std::vector<PointData> kept;
    kept.reserve(data.size());
    for (const PointData& pd : data) {
      bool any = false;
      for (int a = 0; a <= PS; ++a) any = any || ev.active[pd.node[a]];
      if (any) kept.push_back(pd);
    }
    data.swap(kept);
  }
  int failures = 0;
  basis::with_degree(PS, [&](auto ps) {
    basis::with_degree(PM, [&](auto pm) {
      constexpr int S = decltype(ps)::value, M = decltype(pm)::value;
      if (order == 0) failures = integrate<S, M, 0>(data, slip, ev);
      if (order == 1) failures = integrate<S, M, 1>(data, slip, ev);
      if (order == 2) failures = integrate<S, M, 2>(data, slip, ev);
    });
  });
  TEUCHOS_TEST_FOR_EXCEPTION(failures > 0, std::runtime_error,
                             "MortarContact: the projection onto the master did not converge at "
                                 << failures << " integration points");
  const_cast<MortarContact*>(this)->num_segments_ = num_segments;
}

namespace {

/// One integration point's contributions to the weighted gaps, slips and weights of its slave
/// functions a (order 0), and, through the point scalars G = g_N dΓ and Sl (gap[a] = N_a G,
/// point_contact_reduced), to their gradients (∂g̃_a = N_a ∂G, order ≥ 1) and to the Hessian
/// term H = Σ_a N_a (cg_A ∂²G + cs_A ∂²Sl) (order 2), in the point's nd local variables.
template <int PS, int PM, int Order>
struct PointSums {
  static constexpr int nd = 2 * (PS + 1) + 2 * (PM + 1);
  static constexpr int NG = Order >= 1 ? nd : 1, NH = Order == 2 ? nd : 1;
  double g[PS + 1], s[PS + 1], w[PS + 1];
  double Ns[PS + 1];
  double dG[NG], dS[NG];
  double H[NH][NH];
  bool hessian;
};

/// The chain rule from the point's reduced variables y (point_contact_reduced) to its local
/// variables x: column v of ∂y/∂x as at most PM + 1 (row, coefficient) pairs.
template <int PS, int PM>
struct ReducedMap {
  static constexpr int nd = 2 * (PS + 1) + 2 * (PM + 1);
  int count[nd];
  int row[nd][PM + 1];
  double coef[nd][PM + 1];

  ReducedMap(const double (*ys)[2], const double (*ym)[PM + 1]) {
    for (int a = 0; a <= PS; ++a)
      for (int i = 0; i < 2; ++i) {
        const int v = 2 * a + i;
        count[v] = 2;
        row[v][0] = i, coef[v][0] = ys[a][0];      // p_i
        row[v][1] = 2 + i, coef[v][1] = ys[a][1];  // p′_i
      }
    for (int b = 0; b <= PM; ++b)
      for (int i = 0; i < 2; ++i) {
        const int v = 2 * (PS + 1) + 2 * b + i;
        count[v] = PM + 1;
        for (int k = 0; k <= PM; ++k) row[v][k] = 4 + 2 * k + i, coef[v][k] = ym[b][k];  // c⁽ᵏ⁾_i
      }
  }
  /// out[v] = Σ_r (∂y_r/∂x_v) d(r).
  template <class D>
  void gradient(const D& d, double* out) const {
    for (int v = 0; v < nd; ++v) {
      double x = 0.0;
      for (int j = 0; j < count[v]; ++j) x += coef[v][j] * d(row[v][j]);
      out[v] = x;
    }
  }
  /// H = (∂y/∂x)ᵀ Hy (∂y/∂x), Hy(r, s) the Hessian in y.
  template <int NR, class Hy>
  void hessian(const Hy& hy, double (*H)[nd]) const {
    double T1[NR][nd];  // Hy ∂y/∂x
    for (int r = 0; r < NR; ++r)
      for (int w = 0; w < nd; ++w) {
        double x = 0.0;
        for (int j = 0; j < count[w]; ++j) x += hy(r, row[w][j]) * coef[w][j];
        T1[r][w] = x;
      }
    for (int v = 0; v < nd; ++v)
      for (int w = 0; w < nd; ++w) {
        double x = 0.0;
        for (int j = 0; j < count[v]; ++j) x += coef[v][j] * T1[row[v][j]][w];
        H[v][w] = x;
      }
  }
};

/// The mortar integrand of point d at order `Order` (0: values; 1: gradients; 2: gradients and
/// the Hessian term) into out; false if its projection onto the master failed. The derivatives
/// are taken by Sacado (SFad, nested for the Hessian) in the 2 + 2(PM + 1) variables z of
/// point_contact_reduced (12 against the 20 local coordinates of a quartic pair; the nested
/// pass costs about the square of that count), the point's dΓ = w‖p′‖ joined by the product rule
/// (ReducedPoint), and mapped back from the reduced variables y by the chain rule.
template <int PS, int PM, int Order>
bool integrate_point(const PointData& d, bool with_slip, const double* cg, const double* cs,
                     PointSums<PS, PM, Order>& out) {
  PointInput<PS, PM, double> in;
  int v = 0;
  for (int a = 0; a <= PS; ++a)
    for (int c = 0; c < 2; ++c, ++v) in.xs[a][c] = d.X[v];
  for (int b = 0; b <= PM; ++b)
    for (int c = 0; c < 2; ++c, ++v) in.xm[b][c] = d.X[v];
  in.knots_s = d.knots_s;
  in.knots_m = d.knots_m;
  in.eta = d.eta;
  in.weight = d.weight;
  in.xi_start = d.xi_start;
  in.with_slip = with_slip;
  in.xi_old = d.xi_old;
  if constexpr (Order == 0) {
    for (int a = 0; a <= PS; ++a) out.g[a] = 0.0, out.s[a] = 0.0, out.w[a] = 0.0;
    return point_contact<PS, PM, double>(in, out.g, out.s, out.w);
  } else {
    constexpr int nr = 4 + 2 * (PM + 1), nz = nr - 2;  // y = (p, p′, c⁽ᵏ⁾), z without p′
    using Inner = Sacado::Fad::SFad<double, nz>;
    using Outer = Sacado::Fad::SFad<Inner, nz>;
    using T = std::conditional_t<Order == 1, Inner, Outer>;
    auto seed = [](int j, double x) -> T {
      if constexpr (Order == 1)
        return Inner(nz, j, x);
      else
        return Outer(nz, j, Inner(nz, j, x));
    };
    double ys[PS + 1][2], ym[PM + 1][PM + 1];
    ReducedPoint<T> pt;
    if (!point_contact_reduced<PS, PM, T>(in, seed, out.Ns, ys, ym, pt)) return false;
    const ReducedMap<PS, PM> map(ys, ym);
    map.gradient([&](int r) { return pt.first(pt.g, r); }, out.dG);
    if (with_slip) map.gradient([&](int r) { return pt.first(pt.s, r); }, out.dS);
    if constexpr (Order == 2) {
      double cgw = 0.0, csw = 0.0;
      for (int a = 0; a <= PS; ++a) {
        cgw += out.Ns[a] * cg[d.node[a]];
        if (with_slip) csw += out.Ns[a] * cs[d.node[a]];
      }
      out.hessian = !(cgw == 0.0 && csw == 0.0);
      if (out.hessian) {
        const T psi = csw != 0.0 ? T(cgw * pt.g + csw * pt.s) : T(cgw * pt.g);  // φ = ψ W
        map.template hessian<nr>([&](int r, int q) { return pt.second(psi, r, q); }, out.H);
      }
    }
    return true;
  }
}

/// The mortar integration kernel: one integration point (of a mortar segment) per work item,
/// its contributions summed into the evaluation's arrays in point order (util::ordered_scatter:
/// the same sums for every thread count). Order 0: values; 1: gradients; 2: gradients and the
/// Hessian term.
template <int PS, int PM, int Order>
int integrate(const std::vector<PointData>& points, bool with_slip, MortarContact::Evaluation& ev) {
  using Sums = PointSums<PS, PM, Order>;
  constexpr int nd = Sums::nd;
  const PointData* pts = points.data();
  const int n = ev.n;
  const double* cg = ev.cg.data();
  const double* cs = ev.cs.data();
  auto compute = [=](int k, Sums& out) {
    return integrate_point<PS, PM, Order>(pts[k], with_slip, cg, cs, out);
  };
  auto accumulate = [&](int k, const Sums& out) {
    const PointData& d = pts[k];
    for (int a = 0; a <= PS; ++a) {
      const size_t A = size_t(d.node[a]);
      if constexpr (Order == 0) {
        ev.g[A] += out.g[a];
        ev.w[A] += out.w[a];
        if (with_slip) ev.s[A] += out.s[a];
      } else {
        for (int p = 0; p < nd; ++p) {
          ev.G[A * n + d.loc[p]] += out.Ns[a] * out.dG[p];
          if (with_slip) ev.S[A * n + d.loc[p]] += out.Ns[a] * out.dS[p];
        }
      }
    }
    if constexpr (Order == 2) {
      if (!out.hessian) return;
      for (int p = 0; p < nd; ++p)
        for (int q = 0; q < nd; ++q) ev.K[size_t(d.loc[p]) * n + d.loc[q]] += out.H[p][q];
    }
  };
  return util::ordered_scatter<Sums>("slipscale::contact::mortar_integrate",
                                     static_cast<int>(points.size()), compute, accumulate);
}

}  // namespace

void MortarContact::add(const Vector& u, assembly::FESystem& sys, Vector& R, bool with_matrix) {
  std::vector<double> Rc, Kc;
  face_block(face_values(u), Rc, Kc, with_matrix);
  sys.add_block(dofs_, Rc, Kc, R, with_matrix);
}

std::vector<double> MortarContact::apply_point_law(Evaluation& ev) {
  const int nsx = disc_.body(0).num_cp_x();
  if (weight0_.empty()) weight0_ = ev.w;  // reference mortar weights (first evaluation)
  PointInputs in{lambda_, lambda_t_, std::vector<double>(nsx), std::vector<double>(nsx)};
  for (int A = 0; A < nsx; ++A) {
    gap_[A] = in.gap_over_w[A] = ev.g[A] / weight0_[A];
    slip_[A] = in.slip_over_w[A] = ev.s[A] / weight0_[A];
  }
  const PointLaw law{eps_n(), eps_t(), opt_.friction, disc_.body(0).length()};
  const std::vector<PointResponse> r = evaluate_point_law(law, in);
  ev.cg.assign(nsx, 0.0);
  ev.cs.assign(nsx, 0.0);
  std::vector<double> sgn(nsx, 0.0);
  for (int A = 0; A < nsx; ++A) {
    pressure_[A] = r[A].pressure;
    traction_[A] = r[A].traction;
    trial_[A] = r[A].trial;
    state_[A] = r[A].state;
    sgn[A] = r[A].sign;
    ev.cg[A] = r[A].cg;
    ev.cs[A] = r[A].cs;
  }
  return sgn;
}

void MortarContact::face_block(const std::vector<double>& fu, std::vector<double>& Rc,
                               std::vector<double>& Kc, bool with_matrix) {
  util::ScopedTimer timer(util::Phase::contact);
  const int nsx = disc_.body(0).num_cp_x();
  const bool friction = opt_.friction > 0.0;
  const double eN = eps_n(), eT = eps_t(), k0 = opt_.friction;
  Evaluation ev;
  ev.slip = friction;
  // Pass 1: weighted gaps and slips → pressures, tractions, contact states.
  evaluate(fu, 0, ev);
  const std::vector<double> sgn = apply_point_law(ev);
  // Pass 2: gradients (and the Hessian terms into K), only where an active point needs them.
  // With the edge tangent, a point that is open but within the tolerance of touching
  // (λ − ε_N g̃/w⁰ > −ε_N tol) enters the tangent as touching, without force: the augmented
  // Lagrangian's solution puts the edge points of a contact zone exactly at the kink of
  // ⟨λ − ε_N g̃/w⁰⟩ (λ → 0, g̃ → 0), and there Newton with the one-sided tangent of the open
  // branch pushes them into the penalty and back (the line search then finds a decrease only
  // within 1e-7 of the full step). So do the open points that the full Newton step before the
  // edge tangent was switched on put in contact (edge_points_). The residual, and so every
  // solution, is unchanged.
  ev.active.assign(nsx, 0);
  std::vector<char> near(nsx, 0);
  if (with_matrix) at_last_tangent_ = {state_, trial_};
  for (int A = 0; A < nsx; ++A) {
    const bool edge_point = A < static_cast<int>(edge_points_.size()) && edge_points_[A];
    near[A] = edge_tangent_ && state_[A] == open &&
              (lambda_[A] - eN * gap_[A] > -eN * opt_.tolerance || edge_point);
    ev.active[A] = state_[A] != open || near[A];
  }
  evaluate(fu, with_matrix ? 2 : 1, ev);
  const int n = ev.n;
  Rc.assign(n, 0.0);
  Kc.swap(ev.K);
  auto add_outer = [&](double k, const double* x, const double* y) {
    for (int a = 0; a < n; ++a)
      if (x[a] != 0.0)
        for (int b = 0; b < n; ++b) Kc[size_t(a) * n + b] += k * x[a] * y[b];
  };
  for (int A = 0; A < nsx; ++A) {
    const double* Ga = &ev.G[size_t(A) * n];
    const double kn = eN / weight0_[A];
    if (near[A] && with_matrix) add_outer(kn, Ga, Ga);  // near ⇒ open: no residual term
    if (state_[A] == open) continue;
    const double* Sa = friction ? &ev.S[size_t(A) * n] : nullptr;
    for (int a = 0; a < n; ++a) Rc[a] += ev.cg[A] * Ga[a];
    if (friction)
      for (int a = 0; a < n; ++a) Rc[a] += traction_[A] * Sa[a];
    if (!with_matrix) continue;
    add_outer(kn, Ga, Ga);
    if (!friction) continue;
    if (state_[A] == stick)  // stick: ∂t = (ε_T/w⁰) ∂s̃
      add_outer(eT / weight0_[A], Sa, Sa);
    else  // slip: ∂t = k₀ sign(τ) ∂p = −k₀ sign(τ) (ε_N/w⁰) ∂g̃
      add_outer(-k0 * sgn[A] * kn, Sa, Ga);
  }
}

void MortarContact::set_edge_tangent(bool on) {
  edge_tangent_ = on;
  edge_points_.assign(on ? at_last_tangent_.state.size() : 0, 0);
  for (size_t A = 0; A < edge_points_.size(); ++A)
    edge_points_[A] = at_last_tangent_.state[A] != open;
}

double MortarContact::reversal_fraction() const {
  const PointStates& o = line_search_origin_;
  double f = 1.0;
  for (size_t A = 0; A < o.state.size() && A < state_.size(); ++A)
    if (o.state[A] == slip && state_[A] == slip && o.trial[A] * trial_[A] < 0.0)
      f = std::min(f, o.trial[A] / (o.trial[A] - trial_[A]));
  return f < 1.0 ? f : 0.0;
}

double MortarContact::augment() {
  if (opt_.enforcement == Enforcement::penalty) return 0.0;
  const double eT = eps_t();
  double violation = 0.0;
  for (size_t A = 0; A < lambda_.size(); ++A) {
    violation = std::max(violation, std::abs(pressure_[A] - lambda_[A]) / eps_n());
    lambda_[A] = pressure_[A];
    if (opt_.friction > 0.0) {
      violation = std::max(violation, std::abs(traction_[A] - lambda_t_[A]) / eT);
      lambda_t_[A] = traction_[A];
    }
  }
  return violation;
}

void MortarContact::commit(double dt) {
  const bool penalty = opt_.enforcement == Enforcement::penalty;
  const double eT = eps_t();
  double power = 0.0;
  friction_power_nodes_.assign(traction_.size(), 0.0);
  for (size_t A = 0; A < traction_.size(); ++A) {
    double ds = slip_[A];
    if (penalty) ds -= (traction_[A] - traction_old_[A]) / eT;
    const double pA = traction_[A] * ds * weight0_[A];
    power += pA;
    friction_power_nodes_[A] = dt > 0.0 ? pA / dt : 0.0;
  }
  friction_power_ = dt > 0.0 ? power / dt : 0.0;
  traction_old_ = traction_;
  lambda_t_ = traction_;
}

double MortarContact::shifted_force(const std::vector<double>& fu, double delta) {
  const int nsx = disc_.body(0).num_cp_x();
  std::vector<double> f = fu;
  for (int i = 0; i < nsx; ++i) f[2 * i + 1] -= delta;
  Evaluation ev;
  evaluate(f, 0, ev);
  if (weight0_.empty()) weight0_ = ev.w;
  double total = 0.0;
  for (int A = 0; A < nsx; ++A)
    total += std::max(0.0, lambda_[A] - eps_n() * ev.g[A] / weight0_[A]) * weight0_[A];
  return total;
}

double MortarContact::normal_force(const Vector& u, double delta) {
  return shifted_force(face_values(u), delta);
}

double MortarContact::rigid_approach(const Vector& u, double force) {
  const std::vector<double> fu = face_values(u);
  // The force grows with the shift: bracket the root on the side the force at 0 asks for
  // (doubling from ε_N-scale steps), then bisect.
  const double step = force / (eps_n() * disc_.body(0).length());
  double lo = 0.0, hi = step;
  if (shifted_force(fu, 0.0) > force) {
    hi = 0.0, lo = -step;
    for (int k = 0; k < 60 && shifted_force(fu, lo) > force; ++k) hi = lo, lo *= 2.0;
  } else {
    for (int k = 0; k < 60 && shifted_force(fu, hi) < force; ++k) lo = hi, hi *= 2.0;
  }
  for (int k = 0; k < 50; ++k) {
    const double mid = 0.5 * (lo + hi);
    (shifted_force(fu, mid) < force ? lo : hi) = mid;
  }
  return hi;
}

void MortarContact::extrapolate_normal_multipliers(const std::vector<double>& before, double r) {
  TEUCHOS_TEST_FOR_EXCEPTION(before.size() != lambda_.size(), std::logic_error,
                             "MortarContact: " << before.size()
                                               << " multipliers to extrapolate from, "
                                               << lambda_.size() << " points");
  for (size_t A = 0; A < lambda_.size(); ++A)
    lambda_[A] = std::max(0.0, lambda_[A] + r * (lambda_[A] - before[A]));
}

MortarContact::Multipliers MortarContact::multipliers() const {
  return {lambda_, lambda_t_, traction_old_};
}

void MortarContact::set_multipliers(const Multipliers& m) {
  lambda_ = m.normal;
  lambda_t_ = m.tangential;
  traction_old_ = m.traction_old;
}

double MortarContact::normal_force() const {
  double f = 0.0;
  for (size_t A = 0; A < pressure_.size(); ++A) f += pressure_[A] * weight0_[A];
  return f;
}

double MortarContact::tangential_force() const {
  double f = 0.0;
  for (size_t A = 0; A < traction_.size(); ++A) f += traction_[A] * weight0_[A];
  return f;
}

double MortarContact::contact_length() const {
  double l = 0.0;
  for (size_t A = 0; A < state_.size(); ++A)
    if (state_[A] != 0) l += weight0_[A];
  return l;
}

double MortarContact::max_penetration() const {
  double m = 0.0;
  for (size_t A = 0; A < gap_.size(); ++A)
    if (state_[A] != 0) m = std::max(m, -gap_[A]);
  return m;
}

}  // namespace slipscale::contact

namespace slipscale::contact {

namespace {

/// One integration point's shape-function values and arc-length weight.
template <int PS, int PM>
struct MatrixPoint {
  double Ns[PS + 1], Nm[PM + 1], dgamma;
};

/// Mortar matrices kernel: one integration point per work item, D and M summed in point order
/// (util::ordered_scatter).
template <int PS, int PM>
void integrate_mortar_matrices(const std::vector<PointData>& points, int moff,
                               MortarContact::MortarMatrices& mm) {
  using Point = MatrixPoint<PS, PM>;
  const PointData* pts = points.data();
  const int ns = mm.ns, nm = mm.nm;
  auto compute = [=](int k, Point& o) {
    const PointData& d = pts[k];
    double dNs[PS + 1], dNm[PM + 1];
    basis::BSpline<PS>::eval(d.knots_s, d.eta, o.Ns, dNs);
    basis::BSpline<PM>::eval(d.knots_m, d.xi_start, o.Nm, dNm);
    double tx = 0.0, ty = 0.0;
    for (int a = 0; a <= PS; ++a) tx += dNs[a] * d.X[2 * a], ty += dNs[a] * d.X[2 * a + 1];
    o.dgamma = d.weight * std::sqrt(tx * tx + ty * ty);
    return true;
  };
  auto accumulate = [&](int k, const Point& o) {
    const PointData& d = pts[k];
    for (int a = 0; a <= PS; ++a) {
      const size_t A = size_t(d.node[a]);
      for (int b = 0; b <= PS; ++b) mm.D[A * ns + d.node[b]] += o.Ns[a] * o.Ns[b] * o.dgamma;
      for (int c = 0; c <= PM; ++c) {
        const int C = (d.loc[2 * (PS + 1) + 2 * c] - moff) / 2;
        mm.M[A * nm + C] += o.Ns[a] * o.Nm[c] * o.dgamma;
      }
    }
  };
  util::ordered_scatter<Point>("slipscale::contact::mortar_matrices",
                               static_cast<int>(points.size()), compute, accumulate);
}

}  // namespace

MortarContact::MortarMatrices MortarContact::mortar_matrices(const Vector& u) const {
  return mortar_matrices(face_values(u));
}

MortarContact::MortarMatrices MortarContact::mortar_matrices(const std::vector<double>& fu) const {
  util::ScopedTimer timer(util::Phase::thermal_contact);
  MortarMatrices mm;
  mm.ns = disc_.body(0).num_cp_x();
  mm.nm = disc_.body(1).num_cp_x();
  mm.D.assign(size_t(mm.ns) * mm.ns, 0.0);
  mm.M.assign(size_t(mm.ns) * mm.nm, 0.0);
  int num_segments = 0;
  const std::vector<PointData> data = prepare_points(fu, false, num_segments);
  basis::with_degree(disc_.body(0).degree(), [&](auto ps) {
    basis::with_degree(disc_.body(1).degree(), [&](auto pm) {
      integrate_mortar_matrices<decltype(ps)::value, decltype(pm)::value>(data, 2 * mm.ns, mm);
    });
  });
  return mm;
}

}  // namespace slipscale::contact

namespace slipscale::contact {

namespace {

/// InterfacePoint of one prepared point (host): functions, dγ and the pointwise gap as the
/// gap kernel computes it (mortar_gap.hpp point_contact, in double).
template <int PS, int PM>
MortarContact::InterfacePoint interface_point(const PointData& d, int moff) {
  MortarContact::InterfacePoint ip;
  ip.ns = PS + 1;
  ip.nm = PM + 1;
  basis::BSpline<PS>::eval(d.knots_s, d.eta, ip.Ns, ip.dNs);
  double dNm[PM + 1];
  basis::BSpline<PM>::eval(d.knots_m, d.xi_start, ip.Nm, dNm);
  double p[2] = {0, 0}, t[2] = {0, 0}, c[2] = {0, 0}, dc[2] = {0, 0};
  for (int a = 0; a <= PS; ++a) {
    ip.slave_cp[a] = d.node[a];
    for (int i = 0; i < 2; ++i)
      p[i] += ip.Ns[a] * d.X[2 * a + i], t[i] += ip.dNs[a] * d.X[2 * a + i];
  }
  for (int b = 0; b <= PM; ++b) {
    const int v = 2 * (PS + 1) + 2 * b;
    ip.master_cp[b] = (d.loc[v] - moff) / 2;
    for (int i = 0; i < 2; ++i) c[i] += ip.Nm[b] * d.X[v + i], dc[i] += dNm[b] * d.X[v + i];
  }
  ip.dgamma = d.weight * std::sqrt(t[0] * t[0] + t[1] * t[1]);
  ip.gap = ((p[0] - c[0]) * (-dc[1]) + (p[1] - c[1]) * dc[0]) / std::hypot(dc[0], dc[1]);
  return ip;
}

}  // namespace

std::vector<MortarContact::InterfacePoint> MortarContact::interface_points(
    const std::vector<double>& fu) const {
  util::ScopedTimer timer(util::Phase::thermal_contact);
  int num_segments = 0;
  const std::vector<PointData> data = prepare_points(fu, false, num_segments);
  const int moff = 2 * disc_.body(0).num_cp_x();
  std::vector<InterfacePoint> out(data.size());
  basis::with_degree(disc_.body(0).degree(), [&](auto ps) {
    basis::with_degree(disc_.body(1).degree(), [&](auto pm) {
      constexpr int PS = decltype(ps)::value, PM = decltype(pm)::value;
      for (size_t k = 0; k < data.size(); ++k) {
        out[k] = interface_point<PS, PM>(data[k], moff);
        // The slave functions' reference abscissae, unwrapped like the span's coordinates.
        for (int a = 0; a <= PS; ++a) {
          out[k].slave_x[a] = data[k].X[2 * a] - fu[2 * data[k].node[a]];
        }
      }
    });
  });
  return out;
}

}  // namespace slipscale::contact
