#pragma once
// Test helper: one quadrature point of body quadrature data as a MechanicsPoint, and the plain
// (serial, no Kokkos launch) material update + element integrand at it, from the reference state.
#include "assembly/body_material.hpp"
#include "assembly/body_quadrature.hpp"
#include "element/mechanics.hpp"
#include "material/kinematics.hpp"

namespace slipscale::test_support {

template <int NB, class HostN, class HostDN, class HostW>
element::MechanicsPoint<NB> point_at(const HostN& N, const HostDN& dN, const HostW& w, int l, int q,
                                     double bx = 0.0, double by = 0.0) {
  element::MechanicsPoint<NB> pt;
  for (int A = 0; A < NB; ++A) {
    pt.N[A] = N(l, q, A);
    pt.dNdX[A][0] = dN(l, q, A, 0);
    pt.dNdX[A][1] = dN(l, q, A, 1);
  }
  pt.weight = w(l, q);
  pt.body_force[0] = bx;
  pt.body_force[1] = by;
  return pt;
}

/// Material update from the reference state (committed C_v⁻¹ = I, u_n = 0) and the point's
/// residual/tangent contribution (Ke null: residual only).
template <int NB, bool Symmetric = false>
void reference_point(const assembly::BodyMaterial& m, double dt,
                     const element::MechanicsPoint<NB>& pt, const double (*u)[2], double* Re,
                     element::ElementMatrix<NB, Symmetric>* Ke) {
  double F[2][2], c[3];
  element::deformation_gradient<NB>(pt, u, F);
  material::right_cauchy_green(F, c);
  const double c0[3] = {1.0, 1.0, 0.0};
  material::ThermoViscoelastic::State old, next;
  material::ThermoViscoelastic::Response r;
  m.law.update(c, c0, m.theta, dt, old, next, r);
  // Symmetric = false forms full rows, a reference for any tangent; true forms the upper
  // triangles only (completed by Ke->finish()), as the assembly does for such laws.
  element::mechanics_point<NB, Symmetric>(pt, F, r.S, r.D, Re, Ke);
}

}  // namespace slipscale::test_support
