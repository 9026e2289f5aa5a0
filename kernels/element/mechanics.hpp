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

/// \brief An element's tangent while its points are summed (row-major 2NB × 2NB).
/// Symmetric: only upper triangles are formed, and finish() mirrors them; an algorithmic tangent
/// that is not symmetric (damage of a viscous branch) needs Symmetric = false.
template <int NB, bool Symmetric = true>
struct ElementMatrix {
  static constexpr int nd = 2 * NB;
  double K[nd * nd];

  KOKKOS_INLINE_FUNCTION void zero() {
    for (int k = 0; k < nd * nd; ++k) K[k] = 0.0;
  }
  /// \brief The lower triangle from the upper (nothing to do for Symmetric = false).
  KOKKOS_INLINE_FUNCTION void finish() {
    if (Symmetric)
      for (int a = 0; a < nd; ++a)
        for (int b = 0; b < a; ++b) K[a * nd + b] = K[b * nd + a];
  }
};

/// \brief Add the point's contribution to the element residual R_Ai = ∫ P_iJ N_A,J − N_A b_i,
/// given the material's second Piola–Kirchhoff stress S (Voigt 11, 22, 12) at F.
template <int NB>
KOKKOS_INLINE_FUNCTION void mechanics_residual(const MechanicsPoint<NB>& q, const double F[2][2],
                                               const double Sv[3], double* Re) {
  double Pk[2][2];
  material::first_piola(F, Sv, Pk);
  const double w = q.weight;
  for (int A = 0; A < NB; ++A)
    for (int i = 0; i < 2; ++i)
      Re[2 * A + i] +=
          w * (Pk[i][0] * q.dNdX[A][0] + Pk[i][1] * q.dNdX[A][1] - q.N[A] * q.body_force[i]);
}

/// \brief A point's share of the tangent K_(Ai)(Bk) = ∫ N_A,J 𝔸_iJkL N_B,L, with the mixed
/// tangent 𝔸_iJkL = F_iI ℂ_IJKL F_kK + δ_ik S_JL (material and geometric parts at once; ℂ_IJKL =
/// 𝔻 in Voigt form, with both minor symmetries), as the columns T[i][J][2B + k] = w 𝔸_iJkL N_B,L
/// and the row factors N_A,J: every entry is then two multiply-adds (add_tangent).
template <int NB>
struct TangentColumns {
  double T[2][2][2 * NB];
  double dN[NB][2];
};

template <int NB>
KOKKOS_INLINE_FUNCTION void tangent_columns(const MechanicsPoint<NB>& q, const double F[2][2],
                                            const double Sv[3], const double (*Dm)[3],
                                            TangentColumns<NB>& tc) {
  const double S[2][2] = {{Sv[0], Sv[2]}, {Sv[2], Sv[1]}};
  constexpr int voigt[2][2] = {{0, 2}, {2, 1}};
  double FC[2][2][2][2];  // F_iI ℂ_IJKL
  for (int i = 0; i < 2; ++i)
    for (int J = 0; J < 2; ++J)
      for (int K = 0; K < 2; ++K)
        for (int L = 0; L < 2; ++L)
          FC[i][J][K][L] =
              F[i][0] * Dm[voigt[0][J]][voigt[K][L]] + F[i][1] * Dm[voigt[1][J]][voigt[K][L]];
  double A4[2][2][2][2];  // 𝔸_iJkL
  for (int i = 0; i < 2; ++i)
    for (int J = 0; J < 2; ++J)
      for (int k = 0; k < 2; ++k)
        for (int L = 0; L < 2; ++L)
          A4[i][J][k][L] =
              FC[i][J][0][L] * F[k][0] + FC[i][J][1][L] * F[k][1] + (i == k ? S[J][L] : 0.0);
  const double w = q.weight;
  for (int Bn = 0; Bn < NB; ++Bn) {
    tc.dN[Bn][0] = q.dNdX[Bn][0];
    tc.dN[Bn][1] = q.dNdX[Bn][1];
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < 2; ++i)
        for (int J = 0; J < 2; ++J)
          tc.T[i][J][2 * Bn + k] =
              w * (A4[i][J][k][0] * q.dNdX[Bn][0] + A4[i][J][k][1] * q.dNdX[Bn][1]);
  }
}

/// \brief K += the tangent shares of NP points (1 or 2), each entry row[b] += N_A,J T_iJ[b]
/// point after point, in one pass over the rows: with two points half the loads and stores of
/// K, and the sums those of one point after the other, bit for bit. Upper triangles from column
/// 2A for Symmetric (its (2A+1, 2A) entry lies below the diagonal and finish() overwrites it),
/// or whole rows. (Pairs of rows sharing the loads of T as well measured no faster.)
template <int NB, bool Symmetric, int NP>
KOKKOS_INLINE_FUNCTION void add_tangent(const TangentColumns<NB>* const* tc,
                                        ElementMatrix<NB, Symmetric>& Ke) {
  static_assert(NP == 1 || NP == 2, "one or two points per pass");
  constexpr int nd = 2 * NB;
  const TangentColumns<NB>& a = *tc[0];
  const TangentColumns<NB>& c = *tc[NP - 1];
  for (int A = 0; A < NB; ++A) {
    const int first = Symmetric ? 2 * A : 0;
    const double a0 = a.dN[A][0], a1 = a.dN[A][1], c0 = c.dN[A][0], c1 = c.dN[A][1];
    for (int i = 0; i < 2; ++i) {
      double* row = Ke.K + (2 * A + i) * nd;
      const double *ta0 = a.T[i][0], *ta1 = a.T[i][1], *tc0 = c.T[i][0], *tc1 = c.T[i][1];
      if constexpr (NP == 1) {
        for (int b = first; b < nd; ++b) row[b] += a0 * ta0[b] + a1 * ta1[b];
      } else {
        for (int b = first; b < nd; ++b)
          row[b] = (row[b] + (a0 * ta0[b] + a1 * ta1[b])) + (c0 * tc0[b] + c1 * tc1[b]);
      }
    }
  }
}

/// \brief An element's points' tangent shares, added to Ke two at a time (add_tangent): add()
/// per point, flush() after the last.
template <int NB, bool Symmetric>
struct TangentPairs {
  TangentColumns<NB> tc[2];
  int pending = 0;
  KOKKOS_INLINE_FUNCTION void add(const MechanicsPoint<NB>& q, const double F[2][2],
                                  const double Sv[3], const double (*Dm)[3],
                                  ElementMatrix<NB, Symmetric>& Ke) {
    tangent_columns<NB>(q, F, Sv, Dm, tc[pending]);
    if (++pending < 2) return;
    const TangentColumns<NB>* both[2] = {&tc[0], &tc[1]};
    add_tangent<NB, Symmetric, 2>(both, Ke);
    pending = 0;
  }
  KOKKOS_INLINE_FUNCTION void flush(ElementMatrix<NB, Symmetric>& Ke) {
    if (pending == 0) return;
    const TangentColumns<NB>* one[1] = {&tc[0]};
    add_tangent<NB, Symmetric, 1>(one, Ke);
    pending = 0;
  }
};

/// \brief Add the point's contribution to the element residual (mechanics_residual) and, when
/// Ke is not null, to the tangent K = ∫ B_Aᵀ 𝔻 B_B + δ_ik ∇N_A·S∇N_B (tangent_columns,
/// add_tangent; call Ke->finish() after the last point), given the material's second
/// Piola–Kirchhoff stress S and tangent 𝔻 (Voigt 11, 22, 12) at F.
template <int NB, bool Symmetric = true>
KOKKOS_INLINE_FUNCTION void mechanics_point(const MechanicsPoint<NB>& q, const double F[2][2],
                                            const double Sv[3], const double (*Dm)[3], double* Re,
                                            ElementMatrix<NB, Symmetric>* Ke) {
  mechanics_residual<NB>(q, F, Sv, Re);
  if (Ke == nullptr) return;
  TangentColumns<NB> tc;
  tangent_columns<NB>(q, F, Sv, Dm, tc);
  const TangentColumns<NB>* one[1] = {&tc};
  add_tangent<NB, Symmetric, 1>(one, *Ke);
}

}  // namespace slipscale::element
