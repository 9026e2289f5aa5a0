#pragma once
/// \file thermo_viscoelastic.hpp
/// \brief Finite thermo-viscoelasticity with Mullins-type damage (paper §5.1, Appendix A;
/// DESIGN.md §1.4): standard-linear-solid split ψ = ψ_e(b, θ, G_e) + ψ_v(b_e, θ, G_v) (5.1),
/// Ogden deviatoric and Ψ^vol volumetric functions (A.1), temperature factor f(θ) (5.3), (A.2),
/// thermal expansion −3κα ϑ ln J, Reese–Govindjee viscous flow (A.4) by the exponential map,
/// WLF viscosity (A.7) and Simo damage (A.3). Device-callable.
///
/// Everything is written in material form on the in-plane components c = (C₁₁, C₂₂, C₁₂) of
/// C = FᵀF (C₃₃ = 1) and the viscous internal variable C_v⁻¹ = (V₁₁, V₂₂, V₁₂; V₃₃): b_e =
/// F C_v⁻¹ Fᵀ has the eigenvalues of C C_v⁻¹, and the exponential-map update of b_e is the
/// isotropic function b_e = α I + β b_e^tr, i.e. C_v⁻¹ = α C⁻¹ + β C_v,n⁻¹. The elastic
/// branch's stress comes from closed-form energy gradients, the viscous branch's from its
/// principal Kirchhoff stresses, coaxial with b_e^tr (S_v = g₀ C⁻¹ + g₁ C_v,n⁻¹); the algorithmic
/// tangent ∂S/∂C of the whole update (local Newton included, through its last Newton step in
/// Sacado arithmetic) from forward AD with three derivative directions.

#include <Sacado.hpp>
#include <cmath>
#include <type_traits>

#include "material/elastic_ogden.hpp"
#include "material/ogden.hpp"

namespace slipscale::material {

/// \brief Normalized energies of one branch and their gradients ∂/∂c at fixed C_v⁻¹:
/// Ψ^vol(ζ), Ψ^dev(b^iso) (A.1) and ln ζ, with ζ = det b and the in-plane eigenvalues of C V
/// (V = I, v₃₃ = 1 for the elastic branch).
template <class T>
struct BranchEnergy {
  T psi_vol, psi_dev;
  T g_vol[3], g_dev[3], g_ln[3];
};

template <class T, class TV>
KOKKOS_INLINE_FUNCTION BranchEnergy<T> branch_energy(const OgdenSeries& o, const T c[3],
                                                     const TV V[3], const TV& v33) {
  using std::log;
  using std::pow;
  BranchEnergy<T> e;
  const TV dV = V[0] * V[1] - V[2] * V[2];
  const T zeta2 = (c[0] * c[1] - c[2] * c[2]) * dV;
  const T zeta = zeta2 * v33;
  // Eigenvalues of M = C V: m ± √D with D = ((M₁₁ − M₂₂)/2)² + M₁₂ M₂₁ (no cancellation of
  // m² − det M near equal eigenvalues).
  const T M11 = c[0] * V[0] + c[2] * V[2], M22 = c[2] * V[2] + c[1] * V[1];
  const T M12 = c[0] * V[2] + c[2] * V[1], M21 = c[2] * V[0] + c[1] * V[2];
  const T m = 0.5 * (M11 + M22);
  T D = 0.25 * (M11 - M22) * (M11 - M22) + M12 * M21;
  if (Sacado::ScalarValue<T>::eval(D) < 0.0) D = 0.0 * D;  // round-off at equal eigenvalues
  const T dz2[3] = {dV * c[1], dV * c[0], -2.0 * dV * c[2]};
  const T dm[3] = {0.5 * V[0], 0.5 * V[1], V[2]};
  // Powers through logarithms computed once: x^e = exp(e ln x) (one exp per power, also for
  // the derivative parts in Sacado arithmetic). T_p = tr(M^s) and ∂T_p/∂(m, D) as in
  // trace_power_derivatives, first derivatives only.
  const T lz = log(zeta), lv = log(v33);
  e.psi_vol = 0.25 * (zeta - lz - 1.0);
  const double mv = Sacado::ScalarValue<T>::eval(m), Dv = Sacado::ScalarValue<T>::eval(D);
  const bool series = Dv < 1e-2 * mv * mv;
  T r = 0.0, l1 = 0.0, l2 = 0.0, lm = 0.0;
  if (series) {
    lm = log(m);
  } else {
    r = sqrt(D);
    l1 = log(m + r);
    l2 = log(m - r);
  }
  T fz = 0.0, fm = 0.0, fD = 0.0;  // ∂Ψ^dev/∂(ζ, m, D)
  e.psi_dev = 0.0;
  for (int p = 0; p < OgdenSeries::num_terms; ++p) {
    const double w = o.gamma[p] / o.beta[p];
    const double a = -o.beta[p] / 6.0, s = 0.5 * o.beta[p];
    T T0, Tm, TD;
    if (series) {
      // 2 Σ_k C(s,2k) m^{s−2k} D^k and its m, D derivatives (first order only), with as many
      // terms as x = D/m² needs for x^{K−1} < 1e-17 (at most 9: x < 1e-2).
      const double x = Dv / (mv * mv);
      const int K =
          x > 0.0 ? static_cast<int>(std::fmin(8.0, 1.0 + std::ceil(-17.0 / std::log10(x)))) : 1;
      T0 = 0.0, Tm = 0.0, TD = 0.0;
      double coef = 1.0;
      T mk = exp(s * lm), Dk = 1.0, Dk1 = 0.0;
      const T im = 1.0 / m, im2 = im * im;
      for (int k = 0; k <= K; ++k) {
        if (k > 0) coef *= (s - 2 * k + 2) * (s - 2 * k + 1) / ((2.0 * k - 1.0) * 2.0 * k);
        const T term = 2.0 * coef * mk;
        T0 += term * Dk;
        Tm += (s - 2 * k) * term * im * Dk;
        if (k >= 1) TD += k * term * Dk1;
        Dk1 = Dk;
        Dk *= D;
        mk *= im2;
      }
    } else {
      const T q1 = exp((s - 1.0) * l1), q2 = exp((s - 1.0) * l2);  // x^{s−1}
      T0 = q1 * (m + r) + q2 * (m - r);
      Tm = s * (q1 + q2);
      TD = s * (q1 - q2) / (2.0 * r);
    }
    const T za = exp(a * lz);
    const T sum = T0 + exp(s * lv);
    e.psi_dev += w * (za * sum - 3.0);
    fz += w * a * za / zeta * sum;
    fm += w * za * Tm;
    fD += w * za * TD;
  }
  const T dvol = 0.25 * (1.0 - 1.0 / zeta);
  for (int i = 0; i < 3; ++i) {
    const T dz = v33 * dz2[i];
    const T dD = 2.0 * m * dm[i] - dz2[i];
    e.g_vol[i] = dvol * dz;
    e.g_dev[i] = fz * dz + fm * dm[i] + fD * dD;
    e.g_ln[i] = dz / zeta;
  }
  return e;
}

/// \brief Simo (1987) damage function G(Ξ) = G∞ + (1 − G∞)(1 − e^{−Ξ/α})/(Ξ/α).
struct DamageModel {
  double g_inf = 0.2;  ///< G∞ₓ (Table 1)
  double alpha = 0.1;  ///< α (√MPa), DESIGN.md §1.4

  template <class T>
  KOKKOS_INLINE_FUNCTION T factor(const T& xi) const {
    using std::exp;
    const T x = xi / alpha;
    // (1 − e^{−x})/x, by its series near 0.
    T h;
    if (Sacado::ScalarValue<T>::eval(x) < 1e-4)
      h = 1.0 - 0.5 * x + x * x / 6.0;
    else
      h = (1.0 - exp(-x)) / x;
    return g_inf + (1.0 - g_inf) * h;
  }
};

/// \brief The viscous branch's exponential-map update at a point (A.4): the in-plane trial
/// eigenvalues x₁, x₂ of C C_v,n⁻¹ (their half sum m; x₁ = x₂ = m unless `separated`), the
/// principal logarithmic strains ε of the updated b_e (T = Fad: with their derivatives with
/// respect to c), and, in double at the local Newton's last iterate e: τ̂ = τ^dev/scale,
/// ∂τ̂/∂ε, Ψ̂ = Ψ^dev/scale and A⁻¹ = (I + k ∂τ̂/∂ε)⁻¹.
template <class T>
struct ViscousFlow {
  T x1, x2, m;
  bool separated;
  T eps[3];
  double e[3], tau[3], J[3][3], psi, Ainv[3][3];
};

/// \brief a, b of the isotropic function a I + b b_e^tr whose in-plane eigenvalues on the trial
/// eigenvalues x₁, x₂ (fl) are f₁, f₂: b = (f₁ − f₂)/(x₁ − x₂), a = (x₁ f₂ − x₂ f₁)/(x₁ − x₂);
/// at x₁ = x₂ the limit b = ∂(f₁ − f₂)/∂x₁ = Σ_B (∂f₁/∂ε_B − ∂f₂/∂ε_B) [A⁻¹]_B1 / (2 x₁) from
/// df_dε (in double: its derivatives dropped there) and a = ½(f₁ + f₂) − b m. Both the updated
/// b_e (f = e^{2ε}) and the viscous stress (f = τ) are such functions.
template <class T, class F>
KOKKOS_INLINE_FUNCTION void coaxial_coefficients(const ViscousFlow<T>& fl, const F& f1, const F& f2,
                                                 const double df_deps[2][3], F& a, F& b) {
  auto val = [](const T& x) { return Sacado::ScalarValue<T>::eval(x); };
  if (fl.separated) {
    if constexpr (std::is_same<F, double>::value) {
      const double x1 = val(fl.x1), x2 = val(fl.x2), id = 1.0 / (x1 - x2);
      b = (f1 - f2) * id;
      a = (x1 * f2 - x2 * f1) * id;
    } else {
      const F id = 1.0 / (fl.x1 - fl.x2);
      b = (f1 - f2) * id;
      a = (fl.x1 * f2 - fl.x2 * f1) * id;
    }
    return;
  }
  double d12 = 0.0;
  for (int B = 0; B < 3; ++B) d12 += (df_deps[0][B] - df_deps[1][B]) * fl.Ainv[B][0];
  const double limit = d12 / (2.0 * val(fl.x1));
  b = limit;
  if constexpr (std::is_same<F, double>::value)
    a = 0.5 * (f1 + f2) - limit * val(fl.m);
  else
    a = 0.5 * (f1 + f2) - limit * fl.m;
}

/// \brief Material parameters of one body (DESIGN.md §1.4, Table 1).
struct ThermoViscoelastic {
  double mu_e = 5.0, kappa_e = 60.0;  ///< elastic branch μ_oe, κ_oe (MPa)
  double mu_v = 25.0, kappa_v = 300.0;  ///< viscous branch μ_ov, κ_ov (MPa); μ_ov = 0: elastic body
  double alpha = 1e-5;                  ///< α_ox (1/K), both branches
  OgdenSeries ogden;
  double theta0 = 293.15;       ///< θ₀ (K)
  double g_a = 1.0, g_b = 0.0;  ///< g(θ) = b (θ/θ₀)^a (A.2)
  double eta0 = 0.25;           ///< η(θ₀) (MPa·µs): relaxation time η/μ_ov = 10⁻² T₀
  double theta_g = 223.15;      ///< θ_g (K)
  double wlf_c1 = 17.4, wlf_c2 = 51.6;
  bool damage = false;
  DamageModel damage_e, damage_v;

  KOKKOS_INLINE_FUNCTION bool viscous() const { return mu_v > 0.0; }

  /// \brief f(θ) = θ/θ₀ + g(θ) − g(θ₀) − ϑ g′(θ₀) (5.3) and f′(θ).
  /// Without g (b = 0, the default) f = θ/θ₀ exactly, and no power is taken (a point update's
  /// two pow calls otherwise).
  KOKKOS_INLINE_FUNCTION double f(double theta) const {
    const double r = theta / theta0;
    if (g_b == 0.0) return r;
    return r + g_b * (std::pow(r, g_a) - 1.0) - (theta - theta0) * g_b * g_a / theta0;
  }
  KOKKOS_INLINE_FUNCTION double df(double theta) const {
    if (g_b == 0.0) return 1.0 / theta0;
    const double r = theta / theta0;
    return 1.0 / theta0 + g_b * g_a / theta0 * (std::pow(r, g_a - 1.0) - 1.0);
  }
  /// \brief WLF shift log₁₀ a = −C₁ ϑ_g/(C₂ + ϑ_g), ϑ_g = θ − θ_g (A.7).
  KOKKOS_INLINE_FUNCTION double log10_shift(double theta) const {
    const double tg = theta - theta_g;
    return -wlf_c1 * tg / (wlf_c2 + tg);
  }
  /// \brief η(θ) = η(θ₀) a(θ)/a(θ₀); η₀ itself at θ₀ (the mechanical phase of an uncoupled
  /// test: there the shift is 0 and exp(0) = 1 exactly, so this only saves the exp).
  KOKKOS_INLINE_FUNCTION double eta(double theta) const {
    if (theta == theta0) return eta0;
    return eta0 * std::exp(2.302585092994046 * (log10_shift(theta) - log10_shift(theta0)));
  }

  /// \brief History at a point: C_v⁻¹ (identity at rest) and the damage maxima Ξ. A body
  /// that models neither viscosity nor damage keeps no state.
  struct State {
    double V[3] = {1.0, 1.0, 0.0};
    double v33 = 1.0;
    double xi_e = 0.0, xi_v = 0.0;
  };
  KOKKOS_INLINE_FUNCTION bool has_state() const { return viscous() || damage; }
  /// \brief Doubles of history a point stores: C_v⁻¹ (4) if viscous, Ξ_e, Ξ_v (2) if damaged.
  KOKKOS_INLINE_FUNCTION int state_size() const { return (viscous() ? 4 : 0) + (damage ? 2 : 0); }
  /// \brief Pack/unpack only what the body models (see state_size).
  KOKKOS_INLINE_FUNCTION void pack_state(const State& s, double* out) const {
    int k = 0;
    if (viscous()) out[k++] = s.V[0], out[k++] = s.V[1], out[k++] = s.V[2], out[k++] = s.v33;
    if (damage) out[k++] = s.xi_e, out[k++] = s.xi_v;
  }
  KOKKOS_INLINE_FUNCTION void unpack_state(const double* in, State& s) const {
    int k = 0;
    if (viscous()) s.V[0] = in[k++], s.V[1] = in[k++], s.V[2] = in[k++], s.v33 = in[k++];
    if (damage) s.xi_e = in[k++], s.xi_v = in[k++];
  }
  /// \brief Whether the algorithmic tangent is symmetric: not when a viscous branch is damaged
  /// (G_v depends on the updated C_v⁻¹, so 𝔻 gains a non-symmetric rank-one term).
  KOKKOS_INLINE_FUNCTION bool symmetric_tangent() const { return !(viscous() && damage); }

  struct Response {
    double psi;        ///< stored energy ψ_e + ψ_v (mechanical part)
    double S[3];       ///< (S₁₁, S₂₂, S₁₂)
    double D[3][3];    ///< algorithmic tangent δS = 𝔻 (δE₁₁, δE₂₂, 2δE₁₂)
    double viscous;    ///< 𝒱 = τ_v^dev : τ_v^dev / (2η) ≥ 0 (A.5)
    double damage;     ///< 𝒟 = −ψ̄_e Ġ_e − ψ̄_v Ġ_v ≥ 0 (A.6), backward difference
    double heating_e;  ///< H_e = −θ ∂τ_e/∂θ : d (5.14)
    double heating_v;  ///< H_v = −θ ∂τ_v/∂θ : d_e (5.14)
  };

  /// \brief The exponential-map flow in principal logarithmic elastic strains (A.4): solves
  /// ε = ε^tr − k τ^dev(ε), k = Δt/(2η), with τ^dev from the Ogden series and modulus
  /// `scale` = f G μ_ov, by Newton; the general 3D principal form (tests use it directly).
  KOKKOS_INLINE_FUNCTION void principal_flow(const double eps_trial[3], double k, double scale,
                                             double eps[3]) const {
    double tau[3], J[3][3];
    for (int a = 0; a < 3; ++a) eps[a] = eps_trial[a];
    for (int it = 0; it < 50; ++it) {
      deviatoric_tau(eps, scale, tau, J);
      double res[3], A[3][3], nrm = 0.0;
      for (int a = 0; a < 3; ++a) {
        res[a] = eps[a] - eps_trial[a] + k * tau[a];
        nrm += res[a] * res[a];
        for (int b = 0; b < 3; ++b) A[a][b] = (a == b) + k * J[a][b];
      }
      if (std::sqrt(nrm) < 1e-15) break;
      double Ainv[3][3];
      invert3(A, Ainv);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) eps[a] -= Ainv[a][b] * res[b];
    }
  }

  /// \brief Principal deviatoric Kirchhoff stress of the Ogden series at principal
  /// logarithmic strains ε, τ_A = scale Σ_p γ_p (E_pA − ⅓ Σ_i E_pi), and ∂τ_A/∂ε_B; with `psi`,
  /// also the energy scale Ψ^dev = scale Σ_p γ_p/β_p (Σ_i E_pi − 3) (A.1), whose ε-gradient τ is.
  KOKKOS_INLINE_FUNCTION void deviatoric_tau(const double eps[3], double scale, double tau[3],
                                             double J[3][3], double* psi = nullptr) const;

  /// \brief Inverse of a 3×3 matrix by cofactors (times 1/det: one division, not nine).
  KOKKOS_INLINE_FUNCTION static void invert3(const double A[3][3], double Ainv[3][3]) {
    const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
                       A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                       A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
    const double inv = 1.0 / det;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const int a1 = (b + 1) % 3, a2 = (b + 2) % 3, b1 = (a + 1) % 3, b2 = (a + 2) % 3;
        Ainv[a][b] = (A[a1][b1] * A[a2][b2] - A[a1][b2] * A[a2][b1]) * inv;
      }
  }

  /// \brief Stored energy at c for a given state (internal variables held fixed).
  KOKKOS_INLINE_FUNCTION double energy(const double c[3], double theta, const State& s) const {
    const double fth = f(theta), vth = theta - theta0;
    const double I[3] = {1.0, 1.0, 0.0}, one = 1.0;
    const BranchEnergy<double> be = branch_energy(ogden, c, I, one);
    const double Ge = damage ? damage_e.factor(s.xi_e) : 1.0;
    double psi = fth * (kappa_e * be.psi_vol + Ge * mu_e * be.psi_dev) -
                 1.5 * kappa_e * alpha * vth * std::log(c[0] * c[1] - c[2] * c[2]);
    if (viscous()) {
      const BranchEnergy<double> bv = branch_energy(ogden, c, s.V, s.v33);
      const double Gv = damage ? damage_v.factor(s.xi_v) : 1.0;
      const double zeta = (c[0] * c[1] - c[2] * c[2]) * (s.V[0] * s.V[1] - s.V[2] * s.V[2]) * s.v33;
      psi += fth * (kappa_v * bv.psi_vol + Gv * mu_v * bv.psi_dev) -
             1.5 * kappa_v * alpha * vth * std::log(zeta);
    }
    return psi;
  }

  /// \brief One time step at a point: c = C_{n+1}, c_old = C_n (for the rates of the heating
  /// terms), temperature θ, step Δt, committed state `old`; writes the trial state `next` and
  /// every constitutive output. tangent = false leaves r.D unset and skips the derivatives of
  /// the viscous branch (a residual-only evaluation; the other outputs are the same).
  KOKKOS_INLINE_FUNCTION void update(const double c[3], const double c_old[3], double theta,
                                     double dt, const State& old, State& next, Response& r,
                                     bool tangent = true) const;

  using Fad = Sacado::Fad::SFad<double, 3>;

 private:
  /// T = Fad: with the derivatives with respect to c; T = double: values only.
  template <class T>
  KOKKOS_INLINE_FUNCTION ViscousFlow<T> viscous_flow(const T c[3], const State& old,
                                                     double k) const;
  template <class T>
  KOKKOS_INLINE_FUNCTION void commit_viscous_state(const ViscousFlow<T>& fl, const double Ci[3],
                                                   const State& old, State& next) const;
  /// The viscous branch's share of update() (added into r).
  template <class T>
  KOKKOS_INLINE_FUNCTION void viscous_branch(const double cin[3], const double cdot[3],
                                             double theta, double fth, double dfth, double dt,
                                             const State& old, State& next, Response& r) const;
};

// ---------------------------------------------------------------------------------------------

/// τ_A^dev = scale Σ_p γ_p (E_pA − ⅓ Σ_i E_pi), E_pA = exp(β_p ε̄_A), and its Jacobian
/// ∂τ_A/∂ε_B, for principal logarithmic strains ε (ε̄ = ε − ⅓ Σ ε).
KOKKOS_INLINE_FUNCTION void ThermoViscoelastic::deviatoric_tau(const double eps[3], double scale,
                                                               double tau[3], double J[3][3],
                                                               double* psi) const {
  constexpr double third = 1.0 / 3.0;
  const double mean = (eps[0] + eps[1] + eps[2]) * third;
  for (int A = 0; A < 3; ++A) {
    tau[A] = 0.0;
    for (int B = 0; B < 3; ++B) J[A][B] = 0.0;
  }
  if (psi) *psi = 0.0;
  for (int p = 0; p < OgdenSeries::num_terms; ++p) {
    const double b = ogden.beta[p], sg = scale * ogden.gamma[p], sgb = sg * b;
    // ε̄₃ = −ε̄₁ − ε̄₂: E_p3 = 1/(E_p1 E_p2), two exps a term instead of three (the local
    // Newton's costliest part; equal to round-off, as ε̄ sums to zero only to round-off).
    double E[3];
    E[0] = std::exp(b * (eps[0] - mean));
    E[1] = std::exp(b * (eps[1] - mean));
    E[2] = 1.0 / (E[0] * E[1]);
    const double Em = (E[0] + E[1] + E[2]) * third;
    if (psi) *psi += sg / b * (3.0 * Em - 3.0);
    for (int A = 0; A < 3; ++A) {
      tau[A] += sg * (E[A] - Em);
      for (int B = 0; B < 3; ++B)
        J[A][B] += sgb * (E[A] * ((A == B) - third) - (E[B] - Em) * third);
    }
  }
}

/// Exponential-map update ε = ε^tr − Δt/(2η) τ^dev(ε) with k = Δt/(2η) (A.4), in principal
/// logarithmic strains of b_e: local Newton in double, then its last step in T, so that with
/// T = Fad ε carries exact derivatives with respect to c (dε/dc = A⁻¹ dε^tr/dc).
template <class T>
KOKKOS_INLINE_FUNCTION ViscousFlow<T> ThermoViscoelastic::viscous_flow(const T c[3],
                                                                       const State& old,
                                                                       double k) const {
  using std::log;
  using std::sqrt;
  auto val = [](const T& x) { return Sacado::ScalarValue<T>::eval(x); };
  ViscousFlow<T> fl;
  const double* Vn = old.V;
  // Trial eigenvalues of C C_v,n⁻¹ (in plane) and V₃₃.
  const T M11 = c[0] * Vn[0] + c[2] * Vn[2], M22 = c[2] * Vn[2] + c[1] * Vn[1];
  const T M12 = c[0] * Vn[2] + c[2] * Vn[1], M21 = c[2] * Vn[0] + c[1] * Vn[2];
  fl.m = 0.5 * (M11 + M22);
  const T D = 0.25 * (M11 - M22) * (M11 - M22) + M12 * M21;  // no m² − det cancellation
  fl.separated = val(D) > 1e-10 * val(fl.m) * val(fl.m);
  if (fl.separated) {
    const T r = sqrt(D);
    fl.x1 = fl.m + r;
    fl.x2 = fl.m - r;
  } else {
    fl.x1 = fl.m;  // coincident in-plane eigenvalues: the symmetric point
    fl.x2 = fl.m;
  }
  const T etr[3] = {0.5 * log(fl.x1), 0.5 * log(fl.x2), T(0.5 * std::log(old.v33))};
  // Local Newton in double, from the small-strain backward-Euler solution
  // ε^dev = ε^dev,tr / (1 + 2k) (τ^dev ≈ 2 ε^dev for the normalized series).
  const double mean_tr = (val(etr[0]) + val(etr[1]) + val(etr[2])) / 3.0;
  double* e = fl.e;
  for (int a = 0; a < 3; ++a) e[a] = mean_tr + (val(etr[a]) - mean_tr) / (1.0 + 2.0 * k);
  // Newton in double until ‖r‖ < 1e-9; the last step is the one taken in T below, which from
  // there lands within C‖r‖² ≈ 1e-17 of the root (quadratic rate), so no evaluation is spent
  // on confirming convergence (about one of three per point). τ̂, Ψ̂ and A⁻¹ stay those at e.
  double A[3][3];
  bool close = false;
  for (int it = 0; it < 50 && !close; ++it) {
    deviatoric_tau(e, 1.0, fl.tau, fl.J, &fl.psi);
    double res[3], nrm = 0.0;
    for (int a = 0; a < 3; ++a) {
      res[a] = e[a] - val(etr[a]) + k * fl.tau[a];
      nrm += res[a] * res[a];
    }
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) A[a][b] = (a == b) + k * fl.J[a][b];
    invert3(A, fl.Ainv);
    close = std::sqrt(nrm) < 1e-9;
    if (!close)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) e[a] -= fl.Ainv[a][b] * res[b];
  }
  if (!close) {  // iteration limit: τ̂, Ψ̂, A⁻¹ at the final iterate
    deviatoric_tau(e, 1.0, fl.tau, fl.J, &fl.psi);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) A[a][b] = (a == b) + k * fl.J[a][b];
    invert3(A, fl.Ainv);
  }
  // The last Newton step in T (τ̂, A⁻¹ at e): ε to round-off and, with T = Fad, the derivatives
  // dε/dc = A⁻¹ dε^tr/dc (A at e, within 1e-9 of the root: the tangent to that order).
  T res[3];
  for (int a = 0; a < 3; ++a) res[a] = e[a] - etr[a] + k * fl.tau[a];
  for (int a = 0; a < 3; ++a) {
    fl.eps[a] = e[a];
    for (int b = 0; b < 3; ++b) fl.eps[a] -= fl.Ainv[a][b] * res[b];
  }
  return fl;
}

KOKKOS_INLINE_FUNCTION void ThermoViscoelastic::update(const double cin[3], const double c_old[3],
                                                       double theta, double dt, const State& old,
                                                       State& next, Response& r,
                                                       bool tangent) const {
  const double fth = f(theta), dfth = df(theta), vth = theta - theta0;
  const double fs[3] = {2.0, 2.0, 1.0};  // S_i = fs_i ∂ψ/∂c_i (C₁₂ = C₂₁ one variable)
  // Ė contracted with a Voigt S: S : ½Ċ = ½ (S₁ ċ₁ + S₂ ċ₂ + 2 S₁₂ ċ₁₂).
  const double cdot[3] = {(cin[0] - c_old[0]) / dt, (cin[1] - c_old[1]) / dt,
                          (cin[2] - c_old[2]) / dt};
  auto power = [&](const double S[3]) {
    return 0.5 * (S[0] * cdot[0] + S[1] * cdot[1] + 2.0 * S[2] * cdot[2]);
  };
  next = old;
  r.viscous = r.damage = r.heating_v = 0.0;
  double dS_dtheta_e[3];
  // --- Elastic branch.
  if (!damage) {
    const ElasticOgden el{fth * mu_e, fth * kappa_e, ogden, kappa_e * alpha * vth};
    ElasticOgden::Response er;
    el.response(cin, er, tangent);
    r.psi = er.psi;
    for (int i = 0; i < 3; ++i) {
      r.S[i] = er.S[i];
      for (int j = 0; j < 3; ++j) r.D[i][j] = tangent ? er.D[i][j] : 0.0;
    }
    // ∂S_e/∂θ = f′ S_mech − 3κα C⁻¹, S_mech = (S_e − S_th)/f, S_th = −3κα ϑ C⁻¹.
    const double detC = cin[0] * cin[1] - cin[2] * cin[2];
    const double Ci[3] = {cin[1] / detC, cin[0] / detC, -cin[2] / detC};
    for (int i = 0; i < 3; ++i) {
      const double Sth = -3.0 * kappa_e * alpha * vth * Ci[i];
      dS_dtheta_e[i] = dfth / fth * (er.S[i] - Sth) - 3.0 * kappa_e * alpha * Ci[i];
    }
  } else {
    Fad c[3];
    for (int i = 0; i < 3; ++i) c[i] = Fad(3, i, cin[i]);
    const double I[3] = {1.0, 1.0, 0.0}, one = 1.0;
    const BranchEnergy<Fad> be = branch_energy(ogden, c, I, one);
    const Fad psibar = fth * mu_e * be.psi_dev;  // undamaged deviatoric energy (5.8)
    Fad xi = psibar.val() > 0.0 ? sqrt(2.0 * psibar) : Fad(0.0);
    if (xi.val() < old.xi_e) xi = old.xi_e;
    next.xi_e = xi.val();
    const Fad G = damage_e.factor(xi);
    r.psi = fth * kappa_e * be.psi_vol.val() + G.val() * psibar.val() -
            1.5 * kappa_e * alpha * vth * std::log(cin[0] * cin[1] - cin[2] * cin[2]);
    const double Gn = damage_e.factor(old.xi_e);
    r.damage += psibar.val() * (Gn - G.val()) / dt;
    for (int i = 0; i < 3; ++i) {
      const Fad S = fs[i] * (fth * kappa_e * be.g_vol[i] + G * fth * mu_e * be.g_dev[i] -
                             1.5 * kappa_e * alpha * vth * be.g_ln[i]);
      r.S[i] = S.val();
      for (int j = 0; j < 3; ++j) r.D[i][j] = S.dx(j) * fs[j];
      dS_dtheta_e[i] =
          fs[i] * (dfth * (kappa_e * be.g_vol[i].val() + G.val() * mu_e * be.g_dev[i].val()) -
                   1.5 * kappa_e * alpha * be.g_ln[i].val());
    }
  }
  r.heating_e = -theta * power(dS_dtheta_e);
  if (!viscous()) return;
  if (tangent)
    viscous_branch<Fad>(cin, cdot, theta, fth, dfth, dt, old, next, r);
  else
    viscous_branch<double>(cin, cdot, theta, fth, dfth, dt, old, next, r);
}

/// The viscous branch: flow with the damage factor of the last step (explicit in G_v), its
/// stress, tangent (T = Fad), energy, dissipation and heating; fth, dfth = f(θ), f′(θ).
///
/// The stress needs no energy gradient in c: τ_v = Σ_A τ_A n_A ⊗ n_A, τ_A = ∂ψ_v/∂ε_A, is
/// coaxial with b_e^tr = F C_v,n⁻¹ Fᵀ (the exponential map keeps its eigenvectors), so in plane
/// τ_v = g₀ I + g₁ b_e^tr with g₁ = (τ₁ − τ₂)/(x₁ − x₂), g₀ = (x₁ τ₂ − x₂ τ₁)/(x₁ − x₂) (their
/// limits at x₁ = x₂), and S_v = F⁻¹ τ_v F⁻ᵀ = g₀ C⁻¹ + g₁ C_v,n⁻¹ (= 2 ∂ψ_v/∂C at the updated
/// C_v⁻¹, which the tests check against energy()).
template <class T>
KOKKOS_INLINE_FUNCTION void ThermoViscoelastic::viscous_branch(const double cin[3],
                                                               const double cdot[3], double theta,
                                                               double fth, double dfth, double dt,
                                                               const State& old, State& next,
                                                               Response& r) const {
  using std::exp;
  using std::sqrt;
  constexpr bool with_derivatives = !std::is_same<T, double>::value;
  auto val = [](const T& x) { return Sacado::ScalarValue<T>::eval(x); };
  const double vth = theta - theta0;
  const double fs[3] = {2.0, 2.0, 1.0};  // 𝔻_ij = ∂S_i/∂c_j fs_j (δc = (2δE₁₁, 2δE₂₂, 2δE₁₂))
  const double eta_th = eta(theta);
  const double Gv_n = damage ? damage_v.factor(old.xi_v) : 1.0;
  const double scale = fth * Gv_n * mu_v;  // τ^dev = scale · Σ γ (E − ⅓ΣE)
  T c[3];
  for (int i = 0; i < 3; ++i) {
    if constexpr (with_derivatives)
      c[i] = T(3, i, cin[i]);
    else
      c[i] = cin[i];
  }
  const ViscousFlow<T> fl = viscous_flow(c, old, dt / (2.0 * eta_th) * scale);
  // τ̂ and Ψ̂ at the root, linearized from e (exact to O(|ε − e|²) ≈ 1e-18).
  T tau_hat[3], psi_hat = fl.psi;
  for (int a = 0; a < 3; ++a) {
    tau_hat[a] = fl.tau[a];
    for (int b = 0; b < 3; ++b) tau_hat[a] += fl.J[a][b] * (fl.eps[b] - fl.e[b]);
    psi_hat += fl.tau[a] * (fl.eps[a] - fl.e[a]);
  }
  const T idetC = 1.0 / (c[0] * c[1] - c[2] * c[2]);  // one division (in T: with derivatives)
  const T Cit[3] = {c[1] * idetC, c[0] * idetC, -c[2] * idetC};  // C⁻¹ (in plane)
  const double Ci[3] = {val(Cit[0]), val(Cit[1]), val(Cit[2])};
  commit_viscous_state(fl, Ci, old, next);
  const T psibar = fth * mu_v * psi_hat;  // undamaged deviatoric energy (5.8)
  T Gv = 1.0;
  if (damage) {
    T xi = val(psibar) > 0.0 ? T(sqrt(2.0 * psibar)) : T(0.0);
    if (val(xi) < old.xi_v) xi = old.xi_v;
    next.xi_v = val(xi);
    Gv = damage_v.factor(xi);
    r.damage += val(psibar) * (Gv_n - val(Gv)) / dt;
  }
  // Principal Kirchhoff stresses: G_v f μ_ov τ̂_A, and ∂/∂ε_A of f κ_ov Ψ^vol(ζ) − (3/2) κ_ov α ϑ
  // ln ζ, ln ζ = 2 Σ ε (the same for every A).
  const T lz = 2.0 * (fl.eps[0] + fl.eps[1] + fl.eps[2]);
  const T zeta = exp(lz);
  const T mod_dev = Gv * (fth * mu_v);
  const T tau_vol = 0.5 * fth * kappa_v * (zeta - 1.0) - 3.0 * kappa_v * alpha * vth;
  // τ_A = G_v f μ_ov τ̂_A + τ_vol: the coefficients of the deviatoric part, τ_vol added to g₀.
  const T tau_dev[2] = {mod_dev * tau_hat[0], mod_dev * tau_hat[1]};
  double dtau_deps[2][3];
  for (int A = 0; A < 2; ++A)
    for (int B = 0; B < 3; ++B) dtau_deps[A][B] = val(mod_dev) * fl.J[A][B];
  T g0, g1;
  coaxial_coefficients(fl, tau_dev[0], tau_dev[1], dtau_deps, g0, g1);
  g0 += tau_vol;
  for (int i = 0; i < 3; ++i) {
    const T S = g0 * Cit[i] + g1 * old.V[i];
    r.S[i] += val(S);
    if constexpr (with_derivatives)
      for (int j = 0; j < 3; ++j) r.D[i][j] += S.dx(j) * fs[j];
  }
  r.psi += fth * kappa_v * 0.25 * (val(zeta) - val(lz) - 1.0) + val(Gv) * val(psibar) -
           1.5 * kappa_v * alpha * vth * val(lz);
  // ∂S_v/∂θ at fixed C_v⁻¹ and G_v: the deviatoric part scales with f′/f, the volumetric and
  // thermal one is ½ f′ κ_ov (ζ − 1) − 3 κ_ov α (g₁ has no volumetric part).
  const double q = dfth / fth;
  const double h1 = q * val(g1);
  const double h0 = 0.5 * dfth * kappa_v * (val(zeta) - 1.0) - 3.0 * kappa_v * alpha +
                    q * (val(g0) - val(tau_vol));
  double dS_dtheta_v[3];
  for (int i = 0; i < 3; ++i) dS_dtheta_v[i] = h0 * Ci[i] + h1 * old.V[i];
  // 𝒱 from the converged principal deviatoric stresses τ = scale · τ̂ (the flow used Gv_n).
  double tau[3];
  for (int a = 0; a < 3; ++a) tau[a] = scale * val(tau_hat[a]);
  r.viscous = (tau[0] * tau[0] + tau[1] * tau[1] + tau[2] * tau[2]) / (2.0 * eta_th);
  // H_v = −θ (∂S_v/∂θ|_{C_v} : Ė − ∂τ_v/∂θ : τ_v^dev/(2η)); ∂τ^dev/∂θ = (f′/f) τ^dev.
  const double power_v =
      0.5 * (dS_dtheta_v[0] * cdot[0] + dS_dtheta_v[1] * cdot[1] + 2.0 * dS_dtheta_v[2] * cdot[2]);
  r.heating_v = -theta * (power_v - q * r.viscous);
}

/// The new C_v⁻¹ = α C⁻¹ + β C_v,n⁻¹, i.e. b_e = α I + β b_e^tr with the eigenvalues
/// y_A = e^{2ε_A} on x_A (coaxial_coefficients), and V₃₃ = e^{2ε₃}.
template <class T>
KOKKOS_INLINE_FUNCTION void ThermoViscoelastic::commit_viscous_state(const ViscousFlow<T>& fl,
                                                                     const double Ci[3],
                                                                     const State& old,
                                                                     State& next) const {
  auto val = [](const T& x) { return Sacado::ScalarValue<T>::eval(x); };
  const double y1 = std::exp(2.0 * val(fl.eps[0])), y2 = std::exp(2.0 * val(fl.eps[1]));
  const double dy_deps[2][3] = {{2.0 * y1, 0.0, 0.0}, {0.0, 2.0 * y2, 0.0}};
  double a, b;
  coaxial_coefficients(fl, y1, y2, dy_deps, a, b);
  for (int i = 0; i < 3; ++i) next.V[i] = a * Ci[i] + b * old.V[i];
  next.v33 = std::exp(2.0 * val(fl.eps[2]));
}

}  // namespace slipscale::material
