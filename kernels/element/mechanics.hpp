#pragma once
/// \file mechanics.hpp
/// \brief Total-Lagrangian plane-strain internal force and consistent tangent at one
/// quadrature point (device-callable). Element dofs are ordered 2A + i.

#include <Kokkos_Macros.hpp>

#include "material/kinematics.hpp"

namespace slipscale::element {

/// \brief Inputs of one quadrature point of an element with NB basis functions.
template <int NB>
struct MechanicsPoint {
  double N[NB];          ///< basis values
  double dNdX[NB][2];    ///< reference gradients ∂N_A/∂X_J
  double weight;         ///< quadrature weight × det(∂X/∂ξ)
  double body_force[2];  ///< b per unit reference volume
};

/// \brief Basis values, reference gradients and weight of quadrature point iq of element l
/// from a body's quadrature views N(l, q, A), dNdX(l, q, A, J), weight(l, q).
template <int NB, class ViewN, class ViewG, class ViewW>
KOKKOS_INLINE_FUNCTION void load_point(const ViewN& N, const ViewG& dNdX, const ViewW& weight,
                                       int l, int iq, MechanicsPoint<NB>& pt) {
  for (int A = 0; A < NB; ++A) {
    pt.N[A] = N(l, iq, A);
    pt.dNdX[A][0] = dNdX(l, iq, A, 0);
    pt.dNdX[A][1] = dNdX(l, iq, A, 1);
  }
  pt.weight = weight(l, iq);
}

/// \brief Deformation gradient F = I + Σ_A u_A ⊗ ∇N_A at the point.
template <int NB>
KOKKOS_INLINE_FUNCTION void deformation_gradient(const MechanicsPoint<NB>& q, const double (*u)[2],
                                                 double F[2][2]) {
  F[0][0] = F[1][1] = 1.0;
  F[0][1] = F[1][0] = 0.0;
  for (int A = 0; A < NB; ++A)
    for (int i = 0; i < 2; ++i)
      for (int J = 0; J < 2; ++J) F[i][J] += u[A][i] * q.dNdX[A][J];
}

/// \brief An element's tangent while its points are summed: the material part Bᵀ𝔻B in K
/// (row-major 2NB × 2NB) and the geometric part ∇N_A · S∇N_B in G (NB × NB, the same for both
/// displacement components), added into K by finish(). Symmetric: only upper triangles are
/// formed, and finish() mirrors K; an algorithmic tangent that is not symmetric (damage of a
/// viscous branch) needs Symmetric = false.
template <int NB, bool Symmetric = true>
struct ElementMatrix {
  static constexpr int nd = 2 * NB;
  double K[nd * nd];
  double G[NB * NB];

  KOKKOS_INLINE_FUNCTION void zero() {
    for (int k = 0; k < nd * nd; ++k) K[k] = 0.0;
    for (int k = 0; k < NB * NB; ++k) G[k] = 0.0;
  }
  /// \brief K ← K + G ⊗ I₂ (entries (2A+i, 2B+i)), then the lower triangle from the upper.
  KOKKOS_INLINE_FUNCTION void finish() {
    for (int A = 0; A < NB; ++A)
      for (int Bn = Symmetric ? A : 0; Bn < NB; ++Bn) {
        const double g = G[A * NB + Bn];
        K[(2 * A) * nd + 2 * Bn] += g;
        K[(2 * A + 1) * nd + 2 * Bn + 1] += g;
      }
    if (Symmetric)
      for (int a = 0; a < nd; ++a)
        for (int b = 0; b < a; ++b) K[a * nd + b] = K[b * nd + a];
  }
};

/// \brief Add the point's contribution to the element residual R_Ai = ∫ P_iJ N_A,J − N_A b_i and,
/// when Ke is not null, to the tangent K = ∫ B_Aᵀ 𝔻 B_B + δ_ik ∇N_A·S∇N_B (call Ke->finish()
/// after the last point), given the material's second Piola–Kirchhoff stress S and tangent 𝔻
/// (Voigt 11, 22, 12) at F.
template <int NB, bool Symmetric = true>
KOKKOS_INLINE_FUNCTION void mechanics_point(const MechanicsPoint<NB>& q, const double F[2][2],
                                            const double Sv[3], const double (*Dm)[3], double* Re,
                                            ElementMatrix<NB, Symmetric>* Ke) {
  constexpr int nd = 2 * NB;
  const double S[2][2] = {{Sv[0], Sv[2]}, {Sv[2], Sv[1]}};
  double Pk[2][2];
  material::first_piola(F, Sv, Pk);
  const double w = q.weight;
  for (int A = 0; A < NB; ++A)
    for (int i = 0; i < 2; ++i)
      Re[2 * A + i] +=
          w * (Pk[i][0] * q.dNdX[A][0] + Pk[i][1] * q.dNdX[A][1] - q.N[A] * q.body_force[i]);
  if (Ke == nullptr) return;
  // Strain-displacement rows B (Voigt 11, 22, 2·12) and w𝔻B per element dof, stored by Voigt
  // component so that the row updates below run over contiguous memory.
  double B[3][nd], DB[3][nd];
  for (int A = 0; A < NB; ++A)
    for (int i = 0; i < 2; ++i) {
      const int a = 2 * A + i;
      B[0][a] = F[i][0] * q.dNdX[A][0];
      B[1][a] = F[i][1] * q.dNdX[A][1];
      B[2][a] = F[i][0] * q.dNdX[A][1] + F[i][1] * q.dNdX[A][0];
    }
  for (int I = 0; I < 3; ++I)
    for (int a = 0; a < nd; ++a)
      DB[I][a] = w * (Dm[I][0] * B[0][a] + Dm[I][1] * B[1][a] + Dm[I][2] * B[2][a]);
  double SG[2][NB];  // w S ∇N_B
  for (int J = 0; J < 2; ++J)
    for (int Bn = 0; Bn < NB; ++Bn)
      SG[J][Bn] = w * (S[J][0] * q.dNdX[Bn][0] + S[J][1] * q.dNdX[Bn][1]);
  for (int A = 0; A < NB; ++A) {
    // Upper triangles from column A (G) and 2A (K; its (2A+1, 2A) entry lies below the
    // diagonal and finish() overwrites it), or whole rows.
    const int first = Symmetric ? A : 0;
    const double gx = q.dNdX[A][0], gy = q.dNdX[A][1];
    double* grow = Ke->G + A * NB;
    for (int Bn = first; Bn < NB; ++Bn) grow[Bn] += gx * SG[0][Bn] + gy * SG[1][Bn];
    for (int i = 0; i < 2; ++i) {
      const int a = 2 * A + i;
      const double b0 = B[0][a], b1 = B[1][a], b2 = B[2][a];
      double* row = Ke->K + a * nd;
      for (int b = 2 * first; b < nd; ++b) row[b] += b0 * DB[0][b] + b1 * DB[1][b] + b2 * DB[2][b];
    }
  }
}

}  // namespace slipscale::element
