#pragma once
// Continuum references for the macroscopic temperature jump of Westergaard's wavy contact
// (test_constriction.cpp): two half-planes of conductivities k₁, k₂ in contact over the strips
// |x| < a of period λ, heat h̄ crossing the interface.
//
// 1. Perfect contact (k_c → ∞), closed form. The contact strips are isothermal (for two flat
//    half-planes joined over the strips, θ₁ = T + φ/k₁ and θ₂ = T − φ(x, −y)/k₂ with one φ
//    harmonic in y > 0, φ = 0 on the strips and ∂φ/∂y = 0 on the gaps). For one half-plane the
//    conformal map of the periodic strip problem (Carslaw & Jaeger §16; the flux-tube constriction
//    of a 2D channel) gives far from the interface φ → h̄ (y + C) with
//      C = (λ/π) ln(1/sin(πa/λ)),   so   ϑ̄_c = h̄ (1/k₁ + 1/k₂) (λ/π) ln(1/sin(πa/λ)).
//    Checked independently by a finite-difference solution of the half-period mixed problem
//    (docs/verification/constriction_fd.py: 1.1068 at h = 0.025 against 1.1032 for h̄ = k = 1,
//    λ = 10, a = 2.5, first order in h) and by the Fourier solution below, which tends to it as
//    k_c grows (test ContinuumReference).
// 2. Finite conductance hᶜ = k_c p(x)^a ϑ_c with Westergaard's pressure
//      p(x) = 2 t̄_N cos(πx/λ)/s² √(s² − sin²(πx/λ)),  s² = sin²(πa/λ) = t̄_N/p*,
//    by Fourier–Galerkin: the interface flux q = h̄ + Σ qₙ cos κₙx (κₙ = 2πn/λ) makes the jump
//    J(x) = ϑ̄_c − (1/k₁ + 1/k₂) Σ qₙ cos(κₙx)/κₙ (each half-plane's surface response), and
//    q = H J with H = k_c p^a is imposed on cos κₘx, m = 0..N. The macroscopic jump (4.1) of two
//    thick samples is ϑ̄_c, the mean of J.
#include <Teuchos_LAPACK.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "basis/quadrature.hpp"

namespace slipscale::testing {

struct WavyConduction {
  double lambda = 10.0;   ///< period (µm)
  double ratio = 0.5;     ///< t̄_N / p* = sin²(πa/λ)
  double pressure = 1.0;  ///< t̄_N (MPa)
  double k_c = 1e4, exponent = 1.0;
  double k1 = 1.0, k2 = 1.0, heat_flux = 1.0;

  double half_width() const { return lambda / M_PI * std::asin(std::sqrt(ratio)); }
  double contact_fraction() const { return 2.0 * half_width() / lambda; }

  /// Perfect contact: the closed form of 1.
  double jump_perfect() const {
    return heat_flux * (1.0 / k1 + 1.0 / k2) * lambda / M_PI *
           std::log(1.0 / std::sin(M_PI * half_width() / lambda));
  }

  /// Finite conductance: Fourier–Galerkin of 2 with N modes.
  double jump(int N) const {
    const double a = half_width(), s2 = ratio, c = 1.0 / k1 + 1.0 / k2;
    // ⟨H cos κ_k x⟩ for k = 0..2N: x = a sin t (the √ edge becomes smooth in t), composite Gauss.
    const int panels = 4000, nq = 8;
    std::vector<double> Hk(2 * N + 1, 0.0);
    for (int e = 0; e < panels; ++e)
      for (int q = 0; q < nq; ++q) {
        double r, w;
        basis::gauss_legendre(nq, q, r, w);
        const double t = -0.5 * M_PI + M_PI * (e + r) / panels;
        const double wt = w * M_PI / panels;
        const double x = a * std::sin(t), dx = a * std::cos(t) * wt;
        const double sn = std::sin(M_PI * x / lambda);
        const double p = 2.0 * pressure * std::cos(M_PI * x / lambda) / s2 *
                         std::sqrt(std::max(s2 - sn * sn, 0.0));
        const double H = k_c * std::pow(p, exponent) * dx / lambda;
        for (int k = 0; k <= 2 * N; ++k) Hk[k] += H * std::cos(2.0 * M_PI * k * x / lambda);
      }
    // Unknowns (ϑ̄_c, q₁ … q_N); column-major for LAPACK.
    const int n = N + 1;
    std::vector<double> A(size_t(n) * n, 0.0), b(n, 0.0);
    auto at = [&](int i, int j) -> double& { return A[size_t(j) * n + i]; };
    auto kappa = [&](int m) { return 2.0 * M_PI * m / lambda; };
    at(0, 0) = Hk[0];
    for (int j = 1; j <= N; ++j) at(0, j) = -c / kappa(j) * Hk[j];
    b[0] = heat_flux;
    for (int m = 1; m <= N; ++m) {
      at(m, 0) = Hk[m];
      for (int j = 1; j <= N; ++j)
        at(m, j) = -c / kappa(j) * 0.5 * (Hk[std::abs(j - m)] + Hk[j + m]);
      at(m, m) -= 0.5;
    }
    std::vector<int> piv(n);
    int info = 0;
    Teuchos::LAPACK<int, double>().GESV(n, 1, A.data(), n, piv.data(), b.data(), n, &info);
    if (info != 0) throw std::runtime_error("WavyConduction: singular Fourier system");
    return b[0];
  }
};

}  // namespace slipscale::testing
