#pragma once
/// \file conduction.hpp
/// \brief Heat conduction on a frozen deformed configuration at one quadrature point
/// (device-callable): the spatial Fourier law q = −k grad θ (paper §5.1) pulled back to the
/// reference configuration, Q = −k J C⁻¹ Grad θ, so the conduction matrix is
///   K_AB = ∫_Ω₀ k J (C⁻¹ ∇N_A)·∇N_B dV,
/// plus, for a transient step of length Δt by backward Euler, the capacity matrix
///   C_AB = ∫_Ω₀ c₀ N_A N_B dV / Δt   (c₀ per unit reference volume).
/// Plane strain: F₃₃ = 1, so J = det F of the in-plane 2 × 2 block.

#include <Kokkos_Macros.hpp>

#include "element/mechanics.hpp"

namespace slipscale::element {

/// \brief Add the point's conduction (and capacity, if c0_dt > 0) contribution to the element
/// matrix Ke (NB × NB, row-major) at the deformation gradient F; returns J (det F).
template <int NB>
KOKKOS_INLINE_FUNCTION double conduction_point(const MechanicsPoint<NB>& q, const double F[2][2],
                                               double k, double c0_dt, double* Ke) {
  const double J = F[0][0] * F[1][1] - F[0][1] * F[1][0];
  // C⁻¹ = F⁻¹ F⁻ᵀ; F⁻¹ = adj(F)/J.
  const double Fi[2][2] = {{F[1][1] / J, -F[0][1] / J}, {-F[1][0] / J, F[0][0] / J}};
  double Ci[2][2];
  for (int I = 0; I < 2; ++I)
    for (int K = 0; K < 2; ++K) Ci[I][K] = Fi[I][0] * Fi[K][0] + Fi[I][1] * Fi[K][1];
  const double w = q.weight;
  for (int A = 0; A < NB; ++A) {
    const double ga[2] = {k * J * (Ci[0][0] * q.dNdX[A][0] + Ci[0][1] * q.dNdX[A][1]),
                          k * J * (Ci[1][0] * q.dNdX[A][0] + Ci[1][1] * q.dNdX[A][1])};
    for (int B = 0; B < NB; ++B)
      Ke[A * NB + B] += w * (ga[0] * q.dNdX[B][0] + ga[1] * q.dNdX[B][1] + c0_dt * q.N[A] * q.N[B]);
  }
  return J;
}

}  // namespace slipscale::element
