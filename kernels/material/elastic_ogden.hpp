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
  double thermal = 0.0;  ///< κ_oe α_oe ϑ: thermal-expansion energy −3 κα ϑ ln J (DESIGN.md §1.4)

  /// \brief Stored energy per unit reference volume.
  template <class T>
  KOKKOS_INLINE_FUNCTION T energy(const T c[3]) const {
    const PlaneInvariants<T> inv(c);
    const T one = 1.0;
    using std::log;
    return kappa * psi_vol(inv.zeta) + mu * psi_dev(ogden, inv, one) -
           1.5 * thermal * log(inv.zeta);
  }

  struct Response {
    double psi;
    double S[3];     ///< (S₁₁, S₂₂, S₁₂)
    double D[3][3];  ///< δS = 𝔻 (δE₁₁, δE₂₂, 2δE₁₂)
  };

  /// \brief Energy, stress and tangent at c = (C₁₁, C₂₂, C₁₂), in closed form by the chain
  /// rule through the invariants (ζ, m, D): ψ = κΨ^vol(ζ) + μ Σ_p γ_p/β_p (ζ^{−β_p/6}(T_p + 1) −
  /// 3), T_p = tr(C^{β_p/2}) of the in-plane block. The tests check it against nested Sacado AD of
  /// energy() and against finite differences. Without `tangent`, r.D is left unset.
  KOKKOS_INLINE_FUNCTION void response(const double c[3], Response& r, bool tangent = true) const {
    const double zeta = c[0] * c[1] - c[2] * c[2];
    const double m = 0.5 * (c[0] + c[1]);
    const double h = 0.5 * (c[0] - c[1]);
    const double D = h * h + c[2] * c[2];
    // f(ζ, m, D) and its derivatives; index 0 = ζ, 1 = m, 2 = D.
    // −3κα ϑ ln J = −(3/2) κα ϑ ln ζ joins the volumetric part.
    const double lz = std::log(zeta), iz = 1.0 / zeta;
    double f = 0.25 * kappa * (zeta - lz - 1.0) - 1.5 * thermal * lz;
    double g[3] = {0.25 * kappa * (1.0 - iz) - 1.5 * thermal * iz, 0.0, 0.0};
    double H[3][3] = {
        {(0.25 * kappa + 1.5 * thermal) * (iz * iz), 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
    // Powers by one exp each from logarithms taken once for all terms.
    const TraceLogs logs = trace_logs(m, D);
    for (int p = 0; p < OgdenSeries::num_terms; ++p) {
      const double w = mu * ogden.gamma[p] / ogden.beta[p];
      const double a = -ogden.beta[p] / 6.0;
      const TracePower<double> t = trace_power_derivatives(m, D, 0.5 * ogden.beta[p], logs);
      const double za = std::exp(a * lz), za1 = a * za * iz, za2 = (a - 1) * za1 * iz;
      const double T1 = t.T0 + 1.0;
      f += w * (za * T1 - 3.0);
      g[0] += w * za1 * T1;
      g[1] += w * za * t.Tm;
      g[2] += w * za * t.TD;
      if (!tangent) continue;
      H[0][0] += w * za2 * T1;
      H[0][1] += w * za1 * t.Tm;
      H[0][2] += w * za1 * t.TD;
      H[1][1] += w * za * t.Tmm;
      H[1][2] += w * za * t.TmD;
      H[2][2] += w * za * t.TDD;
    }
    H[1][0] = H[0][1];
    H[2][0] = H[0][2];
    H[2][1] = H[1][2];
    // Gradients of the invariants with respect to c; their Hessians are constant.
    const double dinv[3][3] = {{c[1], c[0], -2.0 * c[2]}, {0.5, 0.5, 0.0}, {h, -h, 2.0 * c[2]}};
    double dpsi[3], d2psi[3][3];
    const double fs[3] = {2.0, 2.0, 1.0};  // ∂ψ/∂C₁₂ (C₁₂ = C₂₁ one variable) is twice the tensor's
    r.psi = f;
    for (int i = 0; i < 3; ++i) {
      dpsi[i] = g[0] * dinv[0][i] + g[1] * dinv[1][i] + g[2] * dinv[2][i];
      r.S[i] = fs[i] * dpsi[i];
    }
    if (!tangent) return;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        double v = 0.0;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) v += H[a][b] * dinv[a][i] * dinv[b][j];
        d2psi[i][j] = v;
      }
    }
    // ζ: [[0,1,0],[1,0,0],[0,0,−2]];  D: [[½,−½,0],[−½,½,0],[0,0,2]].
    d2psi[0][1] += g[0] - 0.5 * g[2];
    d2psi[1][0] += g[0] - 0.5 * g[2];
    d2psi[2][2] += -2.0 * g[0] + 2.0 * g[2];
    d2psi[0][0] += 0.5 * g[2];
    d2psi[1][1] += 0.5 * g[2];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.D[i][j] = fs[i] * fs[j] * d2psi[i][j];
  }
};

}  // namespace slipscale::material
