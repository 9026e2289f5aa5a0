// Continuum reference for the macroscopic temperature jump of Westergaard's wavy contact in
// partial contact (issue 12): westergaard_conduction.hpp gives the closed form of perfect
// contact (isothermal strips) and the Fourier–Galerkin solution with Westergaard's pressure and
// a finite conductance k_c p. Asserted: with k_c = 1e6 the Fourier solution is within 0.2 % of
// the closed form (the limit it must reach; measured 0.03 % at p*/2), and it is converged in
// the number of modes (N = 400 against 800, 1e-4) at k_c = 1e4, at t̄_N = p*/2 and p*/4. The
// closed form itself is checked by finite differences in docs/verification/constriction_fd.py.
// The finite-element runs of this scene against it are in docs/verification/constriction.md
// (not asserted here: the current nodal thermal contact does not converge, issue 12).
#include <gtest/gtest.h>

#include <cmath>

#include "westergaard_conduction.hpp"

namespace {

using namespace slipscale;

// E* of the pair (plane strain, 1/E* = Σ (1 − ν²)/E) with κ = 12 μ: slave μ = 5, master 5/8.
double p_star(double A, double lambda) {
  double inv = 0.0;
  for (double mu : {5.0, 0.625}) {
    const double k = 12.0 * mu;
    const double E = 9 * k * mu / (3 * k + mu), nu = (3 * k - 2 * mu) / (2 * (3 * k + mu));
    inv += (1 - nu * nu) / E;
  }
  return M_PI / inv * A / lambda;
}

TEST(Constriction, ContinuumReference) {
  for (double ratio : {0.5, 0.25}) {
    slipscale::testing::WavyConduction w;
    w.ratio = ratio;
    w.pressure = ratio * p_star(0.05 * std::sqrt(2.0), 10.0);
    w.k_c = 1e6;
    EXPECT_NEAR(w.jump(800), w.jump_perfect(), 2e-3 * w.jump_perfect()) << "ratio " << ratio;
    w.k_c = 1e4;
    EXPECT_NEAR(w.jump(400), w.jump(800), 1e-4 * w.jump(800)) << "ratio " << ratio;
  }
}

}  // namespace
