// The thermal phase on a rough, sliding interface (coarse default sample, viscoelastic): every
// solve balances its energy (heat in = heat across the contact = heat out, stationary, no
// sources) to solver precision, and the paper's Fig. 6(c) observation: as k_c grows the
// microscopic jump ⟨ϑ_c⟩ vanishes like 1/k_c while the macroscopic jump ϑ̄_c of the rough
// interface tends to a finite limit (constriction of the heat flow through the contact spots).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../problems/run_sliding_scene.hpp"

namespace {

using namespace slipscale;
using slipscale::testing::run_sliding_yaml;

std::string coarse(double k_c, const char* scheme = "nodal") {
  return std::string("thermal: {contact_scheme: ") + scheme +
         ", heat_flux: 1.5, k_c: " + std::to_string(k_c) + R"(}

roughness: {type: unilateral}
sample:
  slave:  {degree: 3, elements: [8, 5]}
  master: {degree: 3, elements: [8, 5]}
loading: {ramp_steps: 10, drag_time: 0.3, time_step: 0.02}
averaging: {start: 0.1, duration: 0.2}
contact: {friction: 0.2}
outputs: {temperature_jump: true}
solver: {newton: {relative_tolerance: 1.0e-8}}
)";
}

void every_solve_balances(const char* scheme) {
  const auto r = run_sliding_yaml(coarse(10.0, scheme));
  const double h = 1.5;
  ASSERT_FALSE(r.steps.empty());
  for (const auto& s : r.steps) {
    ASSERT_TRUE(s.thermal);
    EXPECT_LT(std::abs(s.heat.balance), 1e-11) << "t " << s.point.t;  // heat out = h̄ᶜ
    EXPECT_NEAR(s.heat.contact_heat, h, 1e-11 * h)
        << "t " << s.point.t;  // all of it crosses the contact
    EXPECT_GT(s.heat.jump, 0.0);
    EXPECT_GT(s.heat.contact_jump, 0.0);
  }
  // (3.25) as it reads in the stationary two-phase test: the heat conducted across the contact
  // (mortar conductance × jump) equals the heat leaving the master's outer face (reactions),
  // averaged; the dissipative parts of h̄⁽ˡ⁾ cancel by construction.
  EXPECT_LT(std::abs(r.identities.at("h_sum_vs_F")), 1e-11);
}

TEST(ThermalPhase, EveryThermalSolveBalancesItsEnergy) {
  every_solve_balances("nodal");
}

// Nitsche's interface terms vanish for a uniform test function: the heat leaving the slave
// enters the master exactly here too.
TEST(ThermalPhase, EveryNitscheSolveBalancesItsEnergy) {
  every_solve_balances("nitsche");
}

TEST(ThermalPhase, LargeConductanceLimit) {
  // (k_c ≫ k/ℓ makes the system ill-conditioned: its energy balance holds to ~κ·ε only, so it
  // is checked above at the default k_c.)
  const auto r4 = run_sliding_yaml(coarse(1e4));
  const auto r5 = run_sliding_yaml(coarse(1e5));
  const double c4 = r4.averages.at("theta_c_micro"), c5 = r5.averages.at("theta_c_micro");
  const double j4 = r4.averages.at("theta_c_macro"), j5 = r5.averages.at("theta_c_macro");
  std::printf("k_c 1e4: theta_c %.6f, <theta_c> %.3e;  k_c 1e5: theta_c %.6f, <theta_c> %.3e\n", j4,
              c4, j5, c5);
  // The mechanics does not see k_c: the same contact in both runs (to round-off).
  EXPECT_NEAR(r4.averages.at("k_m"), r5.averages.at("k_m"), 1e-12 * r5.averages.at("k_m"));
  // ⟨ϑ_c⟩ k_c → const (the contact spots' conductance resistance 1/(k_c p) scales out) ...
  EXPECT_NEAR(c4 * 1e4, c5 * 1e5, 0.05 * c5 * 1e5);
  // ... while ϑ̄_c converges to a finite value far above the microscopic jump.
  EXPECT_NEAR(j4, j5, 0.01 * j5);
  EXPECT_GT(j5, 100.0 * c5);
}

// Nitsche's thermal contact as k_c grows: the Robin condition tends to continuity of θ on the
// conducting set, which the method imposes consistently (no constraint per control point or per
// integration point that could lock, docs/verification/constriction.md): ϑ̄_c converges.
// Measured on this scene: 2.5668, 2.5654 K at k_c = 1e5, 1e6 (0.05 %); the same interface
// imposed by a pointwise penalty fell by 0.3–0.5 K per decade. Asserted: 0.2 %, and the same
// contact for the mechanics.
TEST(ThermalPhase, NitscheLargeConductanceLimitConverges) {
  const auto r5 = run_sliding_yaml(coarse(1e5, "nitsche"));
  const auto r6 = run_sliding_yaml(coarse(1e6, "nitsche"));
  const double j5 = r5.averages.at("theta_c_macro"), j6 = r6.averages.at("theta_c_macro");
  std::printf("Nitsche: k_c 1e5: theta_c %.6f;  k_c 1e6: theta_c %.6f\n", j5, j6);
  EXPECT_NEAR(r5.averages.at("k_m"), r6.averages.at("k_m"), 1e-12 * r6.averages.at("k_m"));
  EXPECT_NEAR(j5, j6, 2e-3 * j6);
  EXPECT_GT(j6, 0.0);
}

}  // namespace

namespace {

TEST(ThermalPhase, CoupledVariantHeatsUpAndBalancesSourcesAndStorage) {
  std::string yaml = coarse(10.0);
  yaml += "\n";
  // Appending a second 'thermal' map would repeat a key: rebuild the scene with mode coupled.
  const std::string from = "thermal: {";
  yaml.replace(yaml.find(from), from.size(), "thermal: {mode: coupled, ");
  const auto coupled = run_sliding_yaml(yaml);
  const auto two_phase = run_sliding_yaml(coarse(10.0));
  ASSERT_FALSE(coupled.steps.empty());
  double previous = 0.0;
  int heated = 0;
  for (const auto& s : coupled.steps) {
    // Energy: h̄ᶜ + sources = outflow + storage, to solver precision, every step.
    EXPECT_LT(std::abs(s.heat.balance), 1e-10) << "t " << s.point.t;
    if (!s.point.dragging) continue;
    EXPECT_GT(s.heat.sources, 0.0);  // viscous + frictional dissipation
    if (previous > 0.0 && s.heat.mean_master > previous) ++heated;
    previous = s.heat.mean_master;
  }
  // The master warms under its share of the dissipation while the slave's heat flows through.
  EXPECT_GE(heated, 10);
  // The materials see the local temperature: the response differs from the two-phase test's
  // (same sample and loading) ...
  EXPECT_GT(std::abs(coupled.averages.at("k_m") - two_phase.averages.at("k_m")), 1e-6);
  // ... whose thermal phase never feeds back: its mechanics equals the mechanical-only run (to
  // round-off, as above; the coupled run differs by percents).
  std::string mech = coarse(10.0);
  mech.replace(mech.find("outputs: {temperature_jump: true}"), 33, "outputs: {}");
  const auto mech_only = run_sliding_yaml(mech);
  EXPECT_NEAR(two_phase.averages.at("k_m"), mech_only.averages.at("k_m"),
              1e-12 * mech_only.averages.at("k_m"));
  std::printf("k_m: coupled %.8f, two-phase %.8f, mechanical only %.8f\n",
              coupled.averages.at("k_m"), two_phase.averages.at("k_m"),
              mech_only.averages.at("k_m"));
}

}  // namespace
