#pragma once
/// \file kinematics.hpp
/// \brief Plane-strain kinematics shared by the element kernels and material checks
/// (device-callable): C from F, and P = F S.

#include <Kokkos_Macros.hpp>

namespace slipscale::material {

/// \brief In-plane right Cauchy–Green components c = (C₁₁, C₂₂, C₁₂) of F (F₃₃ = 1).
KOKKOS_INLINE_FUNCTION void right_cauchy_green(const double F[2][2], double c[3]) {
  c[0] = F[0][0] * F[0][0] + F[1][0] * F[1][0];
  c[1] = F[0][1] * F[0][1] + F[1][1] * F[1][1];
  c[2] = F[0][0] * F[0][1] + F[1][0] * F[1][1];
}

/// \brief First Piola–Kirchhoff stress P = F S from the Voigt S = (S₁₁, S₂₂, S₁₂).
KOKKOS_INLINE_FUNCTION void first_piola(const double F[2][2], const double S[3], double P[2][2]) {
  for (int i = 0; i < 2; ++i) {
    P[i][0] = F[i][0] * S[0] + F[i][1] * S[2];
    P[i][1] = F[i][0] * S[2] + F[i][1] * S[1];
  }
}

}  // namespace slipscale::material
