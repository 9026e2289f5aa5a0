#pragma once
/// \file elastic_ogden.hpp
/// \brief The elastic branch of DESIGN.md §1.4 at θ = θ₀ (f_e = 1, no damage):
/// ψ_e = κ_oe Ψ^vol(det b) + μ_oe Ψ^dev(b^iso) (5.6)–(5.7), plane strain (b₃₃ = 1).

#include "material/ogden.hpp"

namespace slipscale::material {

/// \brief Hyperelastic Ogden material point (device-callable).
///
/// Works in the in-plane right Cauchy–Green components c = (C₁₁, C₂₂, C₁₂): b and C share
/// eigenvalues, so ψ(b) = ψ(C). Second Piola–Kirchhoff stress S = 2 ∂ψ/∂C and the material
/// tangent 𝔻 = 4 ∂²ψ/∂C∂C, both in Voigt form (11, 22, 12) with the engineering shear
/// 2E₁₂ as the third strain, come from nested Sacado forward AD of the energy.
struct ElasticOgden {
  double mu = 5.0;      ///< μ_oe, small-strain shear modulus
  double kappa = 60.0;  ///< κ_oe, small-strain bulk modulus
  OgdenSeries ogden;

  /// \brief Stored energy per unit reference volume.
  template <class T>
  KOKKOS_INLINE_FUNCTION T energy(const T c[3]) const {
    const PlaneInvariants<T> inv(c);
    const T one = 1.0;
    return kappa * psi_vol(inv.zeta) + mu * psi_dev(ogden, inv, one);
  }

  struct Response {
    double psi;
    double S[3];     ///< (S₁₁, S₂₂, S₁₂)
    double D[3][3];  ///< δS = 𝔻 (δE₁₁, δE₂₂, 2δE₁₂)
  };

  /// \brief Energy, stress and tangent at c = (C₁₁, C₂₂, C₁₂).
  KOKKOS_INLINE_FUNCTION void response(const double c[3], Response& r) const {
    using Inner = Sacado::Fad::SFad<double, 3>;
    using Outer = Sacado::Fad::SFad<Inner, 3>;
    Outer x[3];
    for (int i = 0; i < 3; ++i) x[i] = Outer(3, i, Inner(3, i, c[i]));
    const Outer psi = energy(x);
    r.psi = psi.val().val();
    // ∂ψ/∂C₁₂ with C₁₂ = C₂₁ one variable is twice the symmetric-tensor derivative.
    const double fs[3] = {2.0, 2.0, 1.0};
    for (int i = 0; i < 3; ++i) {
      r.S[i] = fs[i] * psi.dx(i).val();
      for (int j = 0; j < 3; ++j) r.D[i][j] = fs[i] * fs[j] * psi.dx(i).dx(j);
    }
  }
};

}  // namespace slipscale::material
