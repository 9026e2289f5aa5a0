// Finite thermo-viscoelasticity with damage (DESIGN.md §1.4, §5): rest state, stress = energy
// derivative at fixed internal variables, algorithmic tangent = derivative of the updated stress,
// objectivity, V ≥ 0 and D ≥ 0 on random paths, G monotone, the exact finite-strain relaxation
// of an incompressible neo-Hookean Maxwell branch, the discrete small-strain decay, the standard
// linear solid's dissipation per cycle, and the WLF viscosity.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "material/kinematics.hpp"
#include "material/thermo_viscoelastic.hpp"

namespace {

using slipscale::material::ThermoViscoelastic;
using State = ThermoViscoelastic::State;
using Response = ThermoViscoelastic::Response;

ThermoViscoelastic make(bool damage) {
  ThermoViscoelastic m;
  m.damage = damage;
  m.g_b = 0.3;  // non-trivial temperature factor f(θ)
  m.g_a = 2.0;
  return m;
}

std::vector<std::array<double, 3>> random_path(int n, unsigned seed, double amp) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-amp, amp);
  std::vector<std::array<double, 3>> cs;
  double F[2][2] = {{1, 0}, {0, 1}};
  for (int k = 0; k < n; ++k) {
    for (auto& row : F)
      for (double& v : row) v += u(gen);
    if (F[0][0] * F[1][1] - F[0][1] * F[1][0] < 0.5)
      F[0][0] = F[1][1] = 1.0, F[0][1] = F[1][0] = 0.0;
    std::array<double, 3> c;
    slipscale::material::right_cauchy_green(F, c.data());
    cs.push_back(c);
  }
  return cs;
}

TEST(ThermoViscoelastic, RestStateHasZeroStressAndEnergy) {
  for (bool dmg : {false, true}) {
    const auto m = make(dmg);
    State s, n;
    Response r;
    const double c[3] = {1.0, 1.0, 0.0};
    m.update(c, c, m.theta0, 0.01, s, n, r);
    EXPECT_NEAR(r.psi, 0.0, 1e-14);
    for (double v : r.S) EXPECT_NEAR(v, 0.0, 1e-13);
    EXPECT_NEAR(r.viscous, 0.0, 1e-14);
    EXPECT_NEAR(r.damage, 0.0, 1e-14);
  }
}

TEST(ThermoViscoelastic, StressIsEnergyDerivativeAtFixedInternalVariables) {
  for (bool dmg : {false, true})
    for (double theta : {273.15, 293.15, 318.15}) {
      const auto m = make(dmg);
      State s;
      std::array<double, 3> cold{1.0, 1.0, 0.0};
      for (const auto& c : random_path(12, 3, 0.08)) {
        State n;
        Response r;
        m.update(c.data(), cold.data(), theta, 0.01, s, n, r);
        cold = c;
        // ψ(c) with C_v⁻¹ and the damage maxima of the updated state held fixed.
        const double h = 1e-6, fs[3] = {2.0, 2.0, 1.0};
        for (int j = 0; j < 3; ++j) {
          double cp[3] = {c[0], c[1], c[2]}, cm[3] = {c[0], c[1], c[2]};
          cp[j] += h;
          cm[j] -= h;
          const double fd = fs[j] * (m.energy(cp, theta, n) - m.energy(cm, theta, n)) / (2 * h);
          EXPECT_NEAR(r.S[j], fd, 1e-6 * std::max(1.0, std::abs(fd)))
              << "damage " << dmg << " θ " << theta << " j " << j;
        }
        EXPECT_NEAR(r.psi, m.energy(c.data(), theta, n), 1e-12 * std::max(1.0, std::abs(r.psi)));
        s = n;
      }
    }
}

TEST(ThermoViscoelastic, HeatingIsTheTemperatureDerivativeOfTheStressPower) {
  // H_e + H_v = −θ (∂S/∂θ|_state : Ė − (f′/f) 𝒱) (5.14), with ∂S/∂θ at the updated internal
  // variables from mixed central differences of energy() in c and θ (error ~1e-8 relative).
  for (bool dmg : {false, true})
    for (double theta : {273.15, 318.15}) {
      const auto m = make(dmg);
      State s;
      std::array<double, 3> cold{1.0, 1.0, 0.0};
      const double dt = 0.01;
      for (const auto& c : random_path(12, 9, 0.08)) {
        State n;
        Response r;
        m.update(c.data(), cold.data(), theta, dt, s, n, r);
        const double h = 1e-4, k = 1e-2, fs[3] = {2.0, 2.0, 1.0};
        double power = 0.0;  // ∂S/∂θ : Ė = ½ Σ_j (∂S/∂θ)_j ċ_j (the shear twice)
        for (int j = 0; j < 3; ++j) {
          double cp[3] = {c[0], c[1], c[2]}, cm[3] = {c[0], c[1], c[2]};
          cp[j] += h;
          cm[j] -= h;
          const double d2 = (m.energy(cp, theta + k, n) - m.energy(cm, theta + k, n) -
                             m.energy(cp, theta - k, n) + m.energy(cm, theta - k, n)) /
                            (4.0 * h * k);
          power += 0.5 * (j == 2 ? 2.0 : 1.0) * fs[j] * d2 * (c[j] - cold[j]) / dt;
        }
        const double q = m.df(theta) / m.f(theta);
        const double expected = -theta * (power - q * r.viscous);
        EXPECT_NEAR(r.heating_e + r.heating_v, expected, 1e-6 * std::max(1.0, std::abs(expected)))
            << "damage " << dmg << " θ " << theta;
        cold = c;
        s = n;
      }
    }
}

TEST(ThermoViscoelastic, AlgorithmicTangentIsDerivativeOfUpdatedStress) {
  for (bool dmg : {false, true})
    for (double theta : {273.15, 293.15, 318.15}) {
      const auto m = make(dmg);
      State s;
      std::array<double, 3> cold{1.0, 1.0, 0.0};
      for (const auto& c : random_path(10, 5, 0.08)) {
        State n;
        Response r;
        m.update(c.data(), cold.data(), theta, 0.01, s, n, r);
        const double h = 1e-6, fs[3] = {2.0, 2.0, 1.0};
        for (int j = 0; j < 3; ++j) {
          double cp[3] = {c[0], c[1], c[2]}, cm[3] = {c[0], c[1], c[2]};
          cp[j] += h;
          cm[j] -= h;
          State np, nm;
          Response rp, rm;
          // The stresses of the residual-only update (no derivatives carried).
          m.update(cp, cold.data(), theta, 0.01, s, np, rp, false);
          m.update(cm, cold.data(), theta, 0.01, s, nm, rm, false);
          for (int i = 0; i < 3; ++i) {
            // 𝔻 acts on (δE₁₁, δE₂₂, 2δE₁₂) = (½δc₁, ½δc₂, δc₁₂).
            const double fd = (rp.S[i] - rm.S[i]) / (2 * h) * fs[j];
            EXPECT_NEAR(r.D[i][j], fd, 1e-7 * std::max(1.0, std::abs(fd)))
                << "damage " << dmg << " θ " << theta << " (" << i << "," << j << ")";
          }
        }
        cold = c;
        s = n;
      }
    }
}

TEST(ThermoViscoelastic, ResidualOnlyUpdateGivesTheSameValues) {
  // The update without derivatives (tangent = false, the viscous branch in double) against the
  // one carrying them in Sacado arithmetic, along a strain path with history.
  for (bool dmg : {false, true}) {
    const auto m = make(dmg);
    State s;
    std::array<double, 3> cold{1.0, 1.0, 0.0};
    for (const auto& c : random_path(40, 11, 0.1)) {
      State n1, n2;
      Response r1, r2;
      m.update(c.data(), cold.data(), 305.0, 0.01, s, n1, r1, true);
      m.update(c.data(), cold.data(), 305.0, 0.01, s, n2, r2, false);
      auto near = [](double a, double b) { return std::abs(a - b) <= 1e-14 * (1.0 + std::abs(a)); };
      for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(near(r1.S[i], r2.S[i])) << r1.S[i] << " " << r2.S[i];
        EXPECT_TRUE(near(n1.V[i], n2.V[i]));
      }
      EXPECT_TRUE(near(n1.v33, n2.v33));
      EXPECT_TRUE(near(n1.xi_v, n2.xi_v));
      EXPECT_TRUE(near(r1.psi, r2.psi));
      EXPECT_TRUE(near(r1.viscous, r2.viscous));
      EXPECT_TRUE(near(r1.damage, r2.damage));
      EXPECT_TRUE(near(r1.heating_v, r2.heating_v));
      cold = c;
      s = n1;
    }
  }
}

TEST(ThermoViscoelastic, ObjectiveBecauseMaterialForm) {
  // Superposed rotations leave C, hence S, ψ, 𝒱, H unchanged, and rotate P = F S.
  const auto m = make(true);
  const double F[2][2] = {{1.1, 0.2}, {-0.05, 0.93}};
  const double th = 0.7;
  const double Q[2][2] = {{std::cos(th), -std::sin(th)}, {std::sin(th), std::cos(th)}};
  double QF[2][2];
  for (int i = 0; i < 2; ++i)
    for (int J = 0; J < 2; ++J) QF[i][J] = Q[i][0] * F[0][J] + Q[i][1] * F[1][J];
  double c1[3], c2[3];
  slipscale::material::right_cauchy_green(F, c1);
  slipscale::material::right_cauchy_green(QF, c2);
  State s, n1, n2;
  Response r1, r2;
  const double c0[3] = {1.0, 1.0, 0.0};
  m.update(c1, c0, 300.0, 0.01, s, n1, r1);
  m.update(c2, c0, 300.0, 0.01, s, n2, r2);
  EXPECT_NEAR(r1.psi, r2.psi, 1e-12);
  EXPECT_NEAR(r1.viscous, r2.viscous, 1e-10);
  EXPECT_NEAR(r1.heating_e, r2.heating_e, 1e-10);
  EXPECT_NEAR(r1.heating_v, r2.heating_v, 1e-10);
  double P1[2][2], P2[2][2];
  slipscale::material::first_piola(F, r1.S, P1);
  slipscale::material::first_piola(QF, r2.S, P2);
  for (int i = 0; i < 2; ++i)
    for (int J = 0; J < 2; ++J)
      EXPECT_NEAR(P2[i][J], Q[i][0] * P1[0][J] + Q[i][1] * P1[1][J], 1e-12);
}

TEST(ThermoViscoelastic, DissipationsAreNonNegativeAndDamageIsMonotone) {
  const auto m = make(true);
  State s;
  double Ge = 1.0, Gv = 1.0;
  std::array<double, 3> cold{1.0, 1.0, 0.0};
  for (const auto& c : random_path(300, 9, 0.06)) {
    State n;
    Response r;
    m.update(c.data(), cold.data(), 300.0, 0.01, s, n, r);
    cold = c;
    EXPECT_GE(r.viscous, 0.0);
    EXPECT_GE(r.damage, -1e-14);
    const double ge = m.damage_e.factor(n.xi_e), gv = m.damage_v.factor(n.xi_v);
    EXPECT_LE(ge, Ge + 1e-15);
    EXPECT_LE(gv, Gv + 1e-15);
    EXPECT_GE(ge, m.damage_e.g_inf);
    Ge = ge, Gv = gv;
    s = n;
  }
  EXPECT_LT(Ge, 1.0);  // the path does damage the material
  EXPECT_NEAR(m.damage_e.factor(1e6), m.damage_e.g_inf, 1e-6);
}

// u(t) of du/dt = −μ(u³ − 1)/(3η) from u(0) = λ: ∫ du/(u³−1) = −μt/(3η), with the
// antiderivative (1/6) ln((u−1)²/(u²+u+1)) − (1/√3) atan((2u+1)/√3), inverted by Newton.
double exact_branch_stretch(double lam, double mu, double eta, double t) {
  auto Fint = [](double u) {
    return std::log((u - 1) * (u - 1) / (u * u + u + 1)) / 6.0 -
           std::atan((2 * u + 1) / std::sqrt(3.0)) / std::sqrt(3.0);
  };
  const double target = Fint(lam) - mu * t / (3 * eta);
  double u = 1.0 + (lam - 1.0) * std::exp(-mu * t / eta);
  for (int it = 0; it < 100; ++it) {
    const double step = (Fint(u) - target) * (u * u * u - 1.0);  // F'(u) = 1/(u³ − 1)
    u -= step;
    if (std::abs(step) < 1e-15) break;
  }
  return u;
}

TEST(ThermoViscoelastic, ExactFiniteStrainRelaxationFirstOrderInTime) {
  // Incompressible neo-Hookean Maxwell branch (Ogden series γ = 1, β = 2) under a held
  // uniaxial stretch λ: the elastic stretch u of the branch follows the closed form.
  ThermoViscoelastic m;
  m.ogden.gamma[0] = 1.0, m.ogden.beta[0] = 2.0;
  for (int p = 1; p < 3; ++p) m.ogden.gamma[p] = 0.0, m.ogden.beta[p] = 1.0;
  const double mu = 2.0, eta = 0.5, lam = 1.6, T = 0.4;
  std::vector<double> errors;
  for (int nsteps : {50, 100, 200, 400}) {
    const double dt = T / nsteps;
    double eps[3] = {std::log(lam), -0.5 * std::log(lam), -0.5 * std::log(lam)};
    for (int k = 0; k < nsteps; ++k) {
      double next[3];
      m.principal_flow(eps, dt / (2 * eta), mu, next);  // total stretch held: trial = previous
      for (int a = 0; a < 3; ++a) eps[a] = next[a];
    }
    const double u_exact = exact_branch_stretch(lam, mu, eta, T);
    errors.push_back(std::abs(std::exp(eps[0]) - u_exact));
    // Branch stress: σ₁₁ − σ₂₂ = μ_n (u² − 1/u) for the incompressible neo-Hookean branch, so
    // it converges with u.
    double tau[3], J[3][3];
    m.deviatoric_tau(eps, mu, tau, J);
    const double u = std::exp(eps[0]);
    EXPECT_NEAR(tau[0] - tau[1], mu * (u * u - 1.0 / u), 1e-12);
    // Incompressible and symmetric in the lateral directions, by construction of the flow.
    EXPECT_NEAR(eps[0] + eps[1] + eps[2], 0.0, 1e-14);
    EXPECT_NEAR(eps[1], eps[2], 1e-14);
  }
  for (size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    EXPECT_NEAR(order, 1.0, 0.1) << "errors " << errors[i - 1] << " " << errors[i];
  }
  EXPECT_LT(errors.back(), 2e-3);
}

TEST(ThermoViscoelastic, DiscreteSmallStrainDecayIsExactBackwardEuler) {
  // ε_{n+1} = ε_n/(1 + Δt/τ), τ = η/μ_ov, for the deviatoric viscous strain at small strain.
  ThermoViscoelastic m;
  const double mu = 25.0, eta = 0.25, dt = 0.004, tau = eta / mu;
  double eps[3] = {1e-7, -1e-7, 0.0};
  for (int k = 0; k < 5; ++k) {
    double next[3];
    m.principal_flow(eps, dt / (2 * eta), mu, next);
    // μ·Σγβ/2 = μ(1 + 1.7e-6): the series normalization enters the small-strain modulus.
    double s = 0.0;
    for (int p = 0; p < 3; ++p) s += 0.5 * m.ogden.gamma[p] * m.ogden.beta[p];
    const double expected = eps[0] / (1.0 + dt * s / tau);
    EXPECT_NEAR(next[0], expected, 1e-6 * std::abs(expected));
    for (int a = 0; a < 3; ++a) eps[a] = next[a];
  }
}

TEST(ThermoViscoelastic, StandardLinearSolidDissipationPerCycle) {
  // Harmonic simple shear γ(t) = γ₀ sin ωt at ωτ = 1: dissipation per cycle and unit volume
  // π G″ γ₀², G″ = μ_ov ωτ/(1 + ω²τ²), after the transient.
  ThermoViscoelastic m;
  m.mu_e = 5.0, m.mu_v = 25.0, m.eta0 = 0.25;
  double s = 0.0;
  for (int p = 0; p < 3; ++p) s += 0.5 * m.ogden.gamma[p] * m.ogden.beta[p];
  const double muv = m.mu_v * s, tau = m.eta0 / muv, omega = 1.0 / tau, g0 = 1e-3;
  const int per_cycle = 4000, cycles = 6;
  const double dt = 2 * M_PI / omega / per_cycle;
  State st;
  double W = 0.0, cold[3] = {1.0, 1.0, 0.0};
  for (int k = 1; k <= per_cycle * cycles; ++k) {
    const double g = g0 * std::sin(omega * k * dt);
    const double F[2][2] = {{1.0, g}, {0.0, 1.0}};
    double c[3];
    slipscale::material::right_cauchy_green(F, c);
    State n;
    Response r;
    m.update(c, cold, m.theta0, dt, st, n, r);
    for (int i = 0; i < 3; ++i) cold[i] = c[i];
    if (k > per_cycle * (cycles - 1)) W += r.viscous * dt;
    st = n;
  }
  const double Gpp = muv * omega * tau / (1 + omega * omega * tau * tau);
  EXPECT_NEAR(W / (M_PI * Gpp * g0 * g0), 1.0, 0.01);
}

TEST(ThermoViscoelastic, WlfViscosity) {
  ThermoViscoelastic m;
  EXPECT_DOUBLE_EQ(m.eta(m.theta0), m.eta0);
  for (double theta : {253.15, 303.15, 343.15}) {
    const double tg = theta - m.theta_g, tg0 = m.theta0 - m.theta_g;
    const double expected = std::pow(10.0, -17.4 * tg / (51.6 + tg) + 17.4 * tg0 / (51.6 + tg0));
    EXPECT_NEAR(m.eta(theta) / m.eta0, expected, 1e-12 * expected);
  }
  EXPECT_GT(m.eta(273.15), m.eta(318.15));  // colder is more viscous
}

TEST(ThermoViscoelastic, TemperatureFactorAndElasticBody) {
  auto m = make(false);
  EXPECT_NEAR(m.f(m.theta0), 1.0, 1e-15);
  const double h = 1e-4;
  EXPECT_NEAR(m.df(310.0), (m.f(310.0 + h) - m.f(310.0 - h)) / (2 * h), 1e-9);
  EXPECT_NEAR(m.df(m.theta0), 1.0 / m.theta0, 1e-15);  // g′ terms cancel at θ₀
  m.mu_v = 0.0;  // elastic body: no viscous state evolves, no viscous dissipation
  State s, n;
  Response r;
  const double c[3] = {1.2, 0.9, 0.1}, c0[3] = {1.0, 1.0, 0.0};
  m.update(c, c0, 300.0, 0.01, s, n, r);
  EXPECT_FALSE(m.has_state());
  EXPECT_EQ(n.V[0], 1.0);
  EXPECT_EQ(r.viscous, 0.0);
}

}  // namespace

namespace {

TEST(ThermoViscoelastic, TangentSymmetricUnlessTheViscousBranchIsDamaged) {
  for (bool dmg : {false, true}) {
    auto m = make(dmg);
    double worst = 0.0;
    std::array<double, 3> cold{1.0, 1.0, 0.0};
    State s;
    for (const auto& c : random_path(50, 21, 0.08)) {
      State n;
      Response r;
      m.update(c.data(), cold.data(), 300.0, 0.01, s, n, r);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          worst = std::max(worst, std::abs(r.D[i][j] - r.D[j][i]) / std::abs(r.D[0][0]));
      cold = c;
      s = n;
    }
    EXPECT_EQ(m.symmetric_tangent(), !dmg);
    if (dmg)
      EXPECT_GT(worst, 1e-6);  // the rank-one damage term of the viscous branch
    else
      EXPECT_LT(worst, 1e-10);  // local-Newton round-off only
  }
}

}  // namespace
