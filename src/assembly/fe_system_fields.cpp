/// \file fe_system_fields.cpp
/// \brief FESystem::point_fields: the field output's values at the quadrature points, by a
/// Kokkos kernel that repeats the material update of the last assembly (only when a field
/// frame is written, so the assembly kernel stays as it is).
#include "assembly/fe_system.hpp"

#include "basis/degree_dispatch.hpp"
#include "element/mechanics.hpp"
#include "element/point_output.hpp"

namespace slipscale::assembly {

namespace {

template <int P>
void launch_point_fields(const BodyQuadrature& q, const BodyMaterial& mat, double dt,
                         Kokkos::View<LO**> rl,
                         typename Vector::dual_view_type::t_dev::const_type u,
                         typename Vector::dual_view_type::t_dev::const_type u_old,
                         Kokkos::View<double***> committed, Kokkos::View<double**> point_theta,
                         const PointFields& out) {
  using State = material::ThermoViscoelastic::State;
  constexpr int NB = (P + 1) * (P + 1);
  const bool has_state = committed.extent(0) > 0;
  const bool local_theta = point_theta.extent(0) > 0;
  const auto N = q.N;
  const auto dNdX = q.dNdX;
  const auto weight = q.weight;
  const auto X = q.X;
  const int nq = q.points;
  const material::ThermoViscoelastic law = mat.law;
  const double theta = mat.theta;
  Kokkos::parallel_for(
      "slipscale::assembly::point_fields", Kokkos::RangePolicy<ExecSpace>(0, q.num_elements()),
      KOKKOS_LAMBDA(const int l) {
        double ue[NB][2], uo[NB][2];
        for (int a = 0; a < 2 * NB; ++a) {
          ue[a / 2][a % 2] = u(rl(l, a), 0);
          uo[a / 2][a % 2] = u_old(rl(l, a), 0);
        }
        element::MechanicsPoint<NB> pt;
        for (int iq = 0; iq < nq; ++iq) {
          element::load_point<NB>(N, dNdX, weight, l, iq, pt);
          double F[2][2], Fo[2][2], c[3], co[3];
          element::deformation_gradient<NB>(pt, ue, F);
          element::deformation_gradient<NB>(pt, uo, Fo);
          material::right_cauchy_green(F, c);
          material::right_cauchy_green(Fo, co);
          State old, next;
          if (has_state) law.unpack_state(&committed(l, iq, 0), old);
          material::ThermoViscoelastic::Response mr;
          law.update(c, co, local_theta ? point_theta(l, iq) : theta, dt, old, next, mr, false);
          for (int i = 0; i < 2; ++i) {
            double ui = 0.0;
            for (int A = 0; A < NB; ++A) ui += pt.N[A] * ue[A][i];
            out.u(l, iq, i) = ui;
            out.x(l, iq, i) = X(l, iq, i) + ui;
          }
          double s[4];
          element::cauchy_stress(F, mr.S, s);
          for (int k = 0; k < 4; ++k) out.stress(l, iq, k) = s[k];
          out.viscous_strain(l, iq) = law.viscous() ? element::viscous_strain(next.V, next.v33) : 0;
          out.damage(l, iq, 0) = next.xi_e;
          out.damage(l, iq, 1) = next.xi_v;
          out.dissipation(l, iq) = mr.viscous + mr.damage;
        }
      });
}

}  // namespace

PointFields FESystem::point_fields(const std::vector<BodyMaterial>& materials, double dt,
                                   const Vector& u, int b) {
  const BodyQuadrature& q = quad_[b];
  const int ne = q.num_elements(), nq = q.points;
  PointFields out{Kokkos::View<double***>("slipscale::fields::x", ne, nq, 2),
                  Kokkos::View<double***>("slipscale::fields::u", ne, nq, 2),
                  Kokkos::View<double***>("slipscale::fields::stress", ne, nq, 4),
                  Kokkos::View<double**>("slipscale::fields::viscous_strain", ne, nq),
                  Kokkos::View<double***>("slipscale::fields::damage", ne, nq, 2),
                  Kokkos::View<double**>("slipscale::fields::dissipation", ne, nq)};
  to_overlap(u, *u_overlap_);
  auto uv = u_overlap_->getLocalViewDevice(Tpetra::Access::ReadOnly);
  auto uo = u_committed_overlap_->getLocalViewDevice(Tpetra::Access::ReadOnly);
  basis::with_degree(q.degree, [&](auto p) {
    constexpr int P = decltype(p)::value;
    launch_point_fields<P>(q, materials[b], dt, fe_.row_lids[b], uv, uo, committed_[b],
                           point_theta_[b], out);
  });
  return out;
}

}  // namespace slipscale::assembly
