/// \file thermal_contact.cpp
/// \brief The contact quantities of the thermal phase (DESIGN.md §1.5, §1.6): the mortar
/// matrices D, M (the coupled variant's partition of the frictional heat) and the thermal
/// contact integrated at the mortar integration points (kernels/contact/thermal_point.hpp).
#include <Kokkos_Core.hpp>
#include <cmath>

#include "basis/degree_dispatch.hpp"
#include "contact/mortar_contact.hpp"
#include "contact/mortar_point.hpp"
#include "contact/thermal_point.hpp"
#include "util/timers.hpp"

namespace slipscale::contact {

using PointData = detail::MortarPoint;

namespace {

/// Mortar matrices kernel: one integration point per work item, D and M summed with atomics.
template <int PS, int PM>
void integrate_mortar_matrices(const std::vector<PointData>& points, int moff,
                               MortarContact::MortarMatrices& mm) {
  using Exec = Kokkos::DefaultHostExecutionSpace;
  const PointData* pts = points.data();
  double* D = mm.D.data();
  double* M = mm.M.data();
  const int ns = mm.ns, nm = mm.nm;
  Kokkos::parallel_for(
      "slipscale::contact::mortar_matrices",
      Kokkos::RangePolicy<Exec>(0, static_cast<int>(points.size())), [=](const int k) {
        const PointData& d = pts[k];
        double Ns[PS + 1], dNs[PS + 1], Nm[PM + 1], dNm[PM + 1];
        basis::BSpline<PS>::eval(d.knots_s, d.eta, Ns, dNs);
        basis::BSpline<PM>::eval(d.knots_m, d.xi_start, Nm, dNm);
        double tx = 0.0, ty = 0.0;
        for (int a = 0; a <= PS; ++a) tx += dNs[a] * d.X[2 * a], ty += dNs[a] * d.X[2 * a + 1];
        const double dgamma = d.weight * std::sqrt(tx * tx + ty * ty);
        for (int a = 0; a <= PS; ++a) {
          const int A = d.node[a];
          for (int b = 0; b <= PS; ++b)
            Kokkos::atomic_add(&D[size_t(A) * ns + d.node[b]], Ns[a] * Ns[b] * dgamma);
          for (int c = 0; c <= PM; ++c) {
            const int C = (d.loc[2 * (PS + 1) + 2 * c] - moff) / 2;
            Kokkos::atomic_add(&M[size_t(A) * nm + C], Ns[a] * Nm[c] * dgamma);
          }
        }
      });
  Kokkos::fence();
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


namespace {

/// Thermal contact kernel: one integration point per work item (thermal_point), K, J and the
/// lengths summed with atomics.
template <int PS, int PM>
void integrate_thermal_contact(const std::vector<PointData>& points, int moff,
                               const std::vector<double>& lambda, double eps_n, double tolerance,
                               bool penalty, double k_c, double exponent, bool with_matrix,
                               MortarContact::ThermalContact& tc) {
  using Exec = Kokkos::DefaultHostExecutionSpace;
  const PointData* pts = points.data();
  const double* lam = lambda.data();
  double* K = tc.K.data();
  double* J = tc.J.data();
  const int ns = tc.ns, nc = tc.ns + tc.nm;
  double lengths[2] = {0.0, 0.0};  // conducting, whole
  double* len = lengths;
  Kokkos::parallel_for(
      "slipscale::contact::thermal_contact",
      Kokkos::RangePolicy<Exec>(0, static_cast<int>(points.size())), [=](const int k) {
        const PointData& d = pts[k];
        ThermalPointInput<PS, PM> in{d.knots_s, d.knots_m, d.X, d.eta, d.weight, d.xi_start,
                                     {},        eps_n,   tolerance,  penalty};
        for (int a = 0; a <= PS; ++a) in.lambda[a] = lam[d.node[a]];
        const ThermalPointValues<PS, PM> pt = thermal_point<PS, PM>(in);
        Kokkos::atomic_add(&len[1], pt.dgamma);
        if (!(pt.pressure > 0.0)) return;
        Kokkos::atomic_add(&len[0], pt.dgamma);
        constexpr int nl = PS + 1 + PM + 1;
        int row[nl];
        double v[nl];
        for (int a = 0; a <= PS; ++a) row[a] = d.node[a], v[a] = pt.Ns[a];
        for (int c = 0; c <= PM; ++c) {
          row[PS + 1 + c] = ns + (d.loc[2 * (PS + 1) + 2 * c] - moff) / 2;
          v[PS + 1 + c] = -pt.Nm[c];
        }
        for (int i = 0; i < nl; ++i) Kokkos::atomic_add(&J[row[i]], v[i] * pt.dgamma);
        if (!with_matrix) return;
        const double H = k_c * std::pow(pt.pressure, exponent) * pt.dgamma;
        for (int i = 0; i < nl; ++i)
          for (int j = 0; j < nl; ++j)
            Kokkos::atomic_add(&K[size_t(row[i]) * nc + row[j]], H * v[i] * v[j]);
      });
  Kokkos::fence();
  tc.conducting = lengths[0];
  tc.length = lengths[1];
}

}  // namespace

MortarContact::ThermalContact MortarContact::thermal_contact(const Vector& u, double k_c,
                                                             double exponent,
                                                             bool with_matrix) const {
  return thermal_contact(face_values(u), k_c, exponent, with_matrix);
}

MortarContact::ThermalContact MortarContact::thermal_contact(const std::vector<double>& fu,
                                                             double k_c, double exponent,
                                                             bool with_matrix) const {
  util::ScopedTimer timer(util::Phase::thermal_contact);
  ThermalContact tc;
  tc.ns = disc_.body(0).num_cp_x();
  tc.nm = disc_.body(1).num_cp_x();
  const size_t nc = size_t(tc.ns + tc.nm);
  tc.K.assign(with_matrix ? nc * nc : 0, 0.0);
  tc.J.assign(nc, 0.0);
  int num_segments = 0;
  const std::vector<PointData> data = prepare_points(fu, false, num_segments);
  const bool penalty = opt_.enforcement == Enforcement::penalty;
  const std::vector<double> lambda = penalty ? std::vector<double>(tc.ns, 0.0) : lambda_;
  basis::with_degree(disc_.body(0).degree(), [&](auto ps) {
    basis::with_degree(disc_.body(1).degree(), [&](auto pm) {
      integrate_thermal_contact<decltype(ps)::value, decltype(pm)::value>(
          data, 2 * tc.ns, lambda, eps_n(), penalty ? 0.0 : opt_.tolerance, penalty, k_c, exponent, with_matrix, tc);
    });
  });
  return tc;
}

double MortarContact::contact_support(const Vector& u) const {
  const ThermalContact tc = thermal_contact(u, 0.0, 1.0, false);
  return tc.length > 0.0 ? tc.conducting / tc.length : 0.0;
}

}  // namespace slipscale::contact
