#pragma once
/// \file point_output.hpp
/// \brief What the field output shows at a material point (device-callable): the Cauchy
/// stress from F and S, its in-plane von Mises measure, and a scalar viscous strain.

#include <Kokkos_Macros.hpp>
#include <cmath>

namespace slipscale::element {

/// \brief σ = F S Fᵀ / det F (σ_xx, σ_yy, σ_xy) and √(σ_xx² − σ_xx σ_yy + σ_yy² + 3σ_xy²), the
/// von Mises measure of the in-plane stress (plane strain's σ_zz, the reaction of the
/// constraint, is not part of the law's 2D response).
KOKKOS_INLINE_FUNCTION void cauchy_stress(const double F[2][2], const double S[3], double out[4]) {
  const double Sm[2][2] = {{S[0], S[2]}, {S[2], S[1]}};
  const double J = F[0][0] * F[1][1] - F[0][1] * F[1][0];
  double FS[2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) FS[i][j] = F[i][0] * Sm[0][j] + F[i][1] * Sm[1][j];
  double s[2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) s[i][j] = (FS[i][0] * F[j][0] + FS[i][1] * F[j][1]) / J;
  out[0] = s[0][0];
  out[1] = s[1][1];
  out[2] = s[0][1];
  out[3] = std::sqrt(s[0][0] * s[0][0] - s[0][0] * s[1][1] + s[1][1] * s[1][1] +
                     3.0 * s[0][1] * s[0][1]);
}

/// \brief ε_v = ½ ‖ln C_v‖ from the stored C_v⁻¹ (in-plane V₁₁, V₂₂, V₁₂ and v₃₃): the size of
/// the logarithmic viscous strain (0 at rest).
KOKKOS_INLINE_FUNCTION double viscous_strain(const double V[3], double v33) {
  const double m = 0.5 * (V[0] + V[1]);
  const double r = std::sqrt(0.25 * (V[0] - V[1]) * (V[0] - V[1]) + V[2] * V[2]);
  const double l1 = std::log(m + r), l2 = std::log(m - r), l3 = std::log(v33);
  return 0.5 * std::sqrt(l1 * l1 + l2 * l2 + l3 * l3);
}

}  // namespace slipscale::element
