#pragma once
/// \file point_law.hpp
/// \brief The contact law at one slave control point A (DESIGN.md §1.5; paper §2.2, §5.2):
/// normal pressure by the augmented Lagrangian (or pure penalty, λ = 0) and the Coulomb return
/// map of the tangential traction, on the mortar-weighted gap and slip normalized by the
/// reference mortar weight w_A⁰ (Alart & Curnier 1991; Laursen 2003, §5), the traction split
/// (2.8)–(2.9) with an Amontons–Coulomb slip criterion of constant k₀ (paper §5.2).
/// Device-callable.
///
///   normal:     p = ⟨λ_N − ε_N g̃/w⁰⟩, active where λ_N − ε_N g̃/w⁰ ≥ 0 (touching stays active);
///   tangential: trial τ = λ_T + ε_T s̃/w⁰; stick t = τ if |τ| ≤ k₀ p, else slip t = k₀ p sign τ.
/// The residual weights it returns are those of R = Σ_A (cg_A ∂g̃_A + cs_A ∂s̃_A) (cg = −p,
/// cs = t), and `sign` the slip direction that the slip branch of the tangent needs.

#include <Kokkos_Core.hpp>
#include <Kokkos_MathematicalFunctions.hpp>

namespace slipscale::contact {

/// \brief Contact state of a point: 0 open, 1 stick (or frictionless contact), 2 slip.
enum PointState : int { open = 0, stick = 1, slip = 2 };

/// \brief What the law gives at one point.
struct PointResponse {
  double pressure = 0.0;  ///< p ≥ 0 (force per unit slave length)
  double traction = 0.0;  ///< t (friction traction on the master; −t on the slave)
  double trial = 0.0;     ///< τ
  double sign = 0.0;      ///< sign τ on the slip branch, else 0
  double cg = 0.0;        ///< residual weight of ∂g̃ (−p where active)
  double cs = 0.0;        ///< residual weight of ∂s̃ (t)
  int state = open;
};

/// \brief The point law's parameters: effective penalties (the scene's times the penalty
/// factor of the augmented Lagrangian), k₀, and the length that scales the cone-tip test.
struct PointLaw {
  double eps_n = 1.0, eps_t = 1.0;
  double k0 = 0.0;
  double tip_length = 1.0;  ///< |τ| ≤ 1e-12 ε_T tip_length counts as the cone's tip

  KOKKOS_INLINE_FUNCTION bool friction() const { return k0 > 0.0; }

  /// \param lambda_n, lambda_t multipliers (normal, tangential) of the point
  /// \param gap_over_w, slip_over_w g̃/w⁰ and s̃/w⁰
  KOKKOS_INLINE_FUNCTION PointResponse evaluate(double lambda_n, double lambda_t, double gap_over_w,
                                                double slip_over_w) const {
    PointResponse r;
    const double p = lambda_n - eps_n * gap_over_w;
    r.pressure = p < 0.0 ? 0.0 : p;
    if (!(p >= 0.0)) return r;  // open
    r.cg = -p;
    r.state = stick;
    if (!friction()) return r;
    const double tau = lambda_t + eps_t * slip_over_w;
    r.trial = tau;
    const double size = Kokkos::Experimental::fabs(tau);
    // Stick inside the Coulomb cone; also at the cone's tip (p = 0, τ at round-off), where the
    // slip direction, and with it the slip branch's x–y coupling, would be round-off noise.
    if (size <= k0 * p || size <= 1e-12 * eps_t * tip_length) {
      r.traction = tau;
    } else {
      r.sign = tau > 0 ? 1.0 : -1.0;
      r.traction = k0 * p * r.sign;
      r.state = slip;
    }
    r.cs = r.traction;
    return r;
  }
};

}  // namespace slipscale::contact
