#include "thermal/nitsche_contact.hpp"

#include <algorithm>
#include <cmath>

#include "basis/bspline.hpp"
#include "basis/degree_dispatch.hpp"

namespace slipscale::thermal {

namespace {

/// The slave's geometry at one interface point: the flux coefficients σ_i = k ∇N_i·n of the
/// slave functions of its span on the face row (local nodes 0..ns−1) and the second row
/// (ns + nm + column), and the element thickness normal to the face.
struct SlaveFlux {
  std::vector<std::pair<int, double>> flux;
  double normal_thickness = 0.0;
};

template <int P>
SlaveFlux slave_flux(const contact::MortarContact::InterfacePoint& ip, int nm,
                     const geometry::Patch& slave, const std::vector<double>& face_u,
                     const std::vector<double>& row1_u, double k) {
  const int ns = slave.num_cp_x();
  // ζ-functions of the first span at the face: only the first two have a derivative there.
  double Ny[P + 1], dNy[P + 1];
  basis::BSpline<P>::eval(slave.ky().span_knots(0), 0.0, Ny, dNy);
  double xe[2] = {0, 0}, xz[2] = {0, 0};
  double X0[P + 1][2], X1[P + 1][2];
  for (int a = 0; a <= P; ++a) {
    const int A = ip.slave_cp[a];
    X0[a][0] = ip.slave_x[a] + face_u[2 * A];
    X0[a][1] = slave.cp_y(slave.cp(A, 0)) + face_u[2 * A + 1];
    X1[a][0] = ip.slave_x[a] + row1_u[2 * A];
    X1[a][1] = slave.cp_y(slave.cp(A, 1)) + row1_u[2 * A + 1];
    for (int i = 0; i < 2; ++i) {
      xe[i] += ip.dNs[a] * X0[a][i];
      xz[i] += ip.Ns[a] * (dNy[0] * X0[a][i] + dNy[1] * X1[a][i]);
    }
  }
  const double det = xe[0] * xz[1] - xe[1] * xz[0];
  const double te = std::hypot(xe[0], xe[1]);
  const double n[2] = {xe[1] / te, -xe[0] / te};  // outward: away from the slave's interior
  // ∇v = J⁻ᵀ (v_η, v_ζ); ∂_n v = ∇v·n = (a_η v_η + a_ζ v_ζ).
  const double a_eta = (xz[1] * n[0] - xz[0] * n[1]) / det;
  const double a_zeta = (-xe[1] * n[0] + xe[0] * n[1]) / det;
  SlaveFlux out;
  for (int a = 0; a <= P; ++a) {
    const int A = ip.slave_cp[a];
    out.flux.push_back({A, k * (a_eta * ip.dNs[a] + a_zeta * ip.Ns[a] * dNy[0])});
    out.flux.push_back({ns + nm + A, k * a_zeta * ip.Ns[a] * dNy[1]});
  }
  out.normal_thickness = std::abs(n[0] * xz[0] + n[1] * xz[1]) * slave.ky().span_width();
  return out;
}

void add_point(const NitscheContact::Row& r, double delta, int n, std::vector<double>& K) {
  const double w = r.dgamma;
  for (const auto& [i, ji] : r.jump) {
    for (const auto& [j, jj] : r.jump) K[size_t(i) * n + j] += w * r.alpha * ji * jj;
    for (const auto& [j, sj] : r.flux) {
      K[size_t(i) * n + j] -= w * r.beta * ji * sj;
      K[size_t(j) * n + i] -= w * r.beta * ji * sj;
    }
  }
  for (const auto& [i, si] : r.flux)
    for (const auto& [j, sj] : r.flux) K[size_t(i) * n + j] -= w * delta * si * sj;
}

/// The gap that counts as closed: the tolerance, or the largest pointwise gap inside the
/// contact (points whose slave functions are all active), where the mortar gap oscillates.
double closed_gap(const std::vector<contact::MortarContact::InterfacePoint>& points,
                  const std::vector<double>& pressure, double tolerance) {
  double closed = tolerance;
  for (const auto& ip : points) {
    bool inside = true;
    for (int a = 0; a < ip.ns; ++a) inside = inside && pressure[ip.slave_cp[a]] > 0.0;
    if (inside) closed = std::max(closed, ip.gap);
  }
  return closed;
}

}  // namespace

NitscheContact nitsche_contact(const std::vector<contact::MortarContact::InterfacePoint>& points,
                               const std::vector<double>& pressure, int nm,
                               const geometry::Patch& slave, const std::vector<double>& face_u,
                               const std::vector<double>& row1_u, const NitscheSettings& st) {
  NitscheContact nc;
  nc.ns = slave.num_cp_x();
  nc.nm = nm;
  const int n = 2 * nc.ns + nm;
  nc.K.assign(size_t(n) * n, 0.0);
  const double closed = closed_gap(points, pressure, st.gap_tolerance);
  for (const auto& ip : points) {
    nc.total_length += ip.dgamma;
    double p = 0.0;
    for (int a = 0; a < ip.ns; ++a) p += ip.Ns[a] * pressure[ip.slave_cp[a]];
    if (!(p > 0.0) || !(ip.gap <= closed)) continue;
    const double hc = st.k_c * std::pow(p, st.exponent);
    if (!(hc > 0.0)) continue;
    const SlaveFlux sf = basis::with_degree(slave.degree(), [&](auto P) {
      return slave_flux<decltype(P)::value>(ip, nm, slave, face_u, row1_u, st.conductivity);
    });
    const double s = st.stabilization * sf.normal_thickness / st.conductivity;
    NitscheContact::Row r;
    r.dgamma = ip.dgamma;
    r.alpha = hc / (1.0 + hc * s);
    r.beta = hc * s / (1.0 + hc * s);
    const double delta = s / (1.0 + hc * s);
    for (int a = 0; a < ip.ns; ++a) r.jump.push_back({ip.slave_cp[a], ip.Ns[a]});
    for (int b = 0; b < ip.nm; ++b) r.jump.push_back({nc.ns + ip.master_cp[b], -ip.Nm[b]});
    r.flux = sf.flux;
    add_point(r, delta, n, nc.K);
    nc.conducting_length += ip.dgamma;
    nc.rows.push_back(std::move(r));
  }
  return nc;
}

NitscheResults nitsche_results(const NitscheContact& nc, const std::vector<double>& theta) {
  NitscheResults out;
  double jump_w = 0.0;
  for (const auto& r : nc.rows) {
    double jump = 0.0, flux = 0.0;
    for (const auto& [i, c] : r.jump) jump += c * theta[i];
    for (const auto& [i, c] : r.flux) flux += c * theta[i];
    out.heat += (r.alpha * jump - r.beta * flux) * r.dgamma;
    jump_w += jump * r.dgamma;
  }
  out.mean_jump = nc.conducting_length > 0.0 ? jump_w / nc.conducting_length : 0.0;
  return out;
}

}  // namespace slipscale::thermal
