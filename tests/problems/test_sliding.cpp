// The sliding test end to end on small samples (the flat interface: test_sliding_flat): with
// unilateral elastic roughness the response is periodic in the slip distance with period
// L (periodic embedding: the slave slides over more than 3 L of master images); the identities
// γ̄⁽¹⁾ + γ̄⁽²⁾ = 1 and k̄_d ≈ k̄_m hold; without microscopic friction the softer master takes the
// heat; with a soft penalty the augmented Lagrangian needs its penalty growth, and reaches the
// constrained solution of a stiff penalty.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "io/scene.hpp"
#include "run_sliding_scene.hpp"

namespace {

using namespace slipscale;

using slipscale::testing::run_sliding_yaml;

/// Runs a sliding scene and expects it to converge with no step halved.
void expect_no_cutback(const std::string& yaml) {
  const auto r = run_sliding_yaml(yaml);
  ASSERT_TRUE(r.converged) << r.message;
  int cutbacks = 0;
  for (const auto& s : r.steps) cutbacks += s.solver.cutbacks;
  EXPECT_EQ(cutbacks, 0);
}

TEST(Sliding, UnilateralElasticResponseIsPeriodicInTheSlipDistance) {
  // Elastic bodies, a periodic mesh moved by whole periods: after the start-up transient, k̄_m
  // repeats with period L in the slip distance, i.e. with period T₀ in dragging time.
  // Frictionless: with k₀ > 0 this coarse elastic pair has stick–slip snap-throughs on which
  // quasi-static Newton fails (the viscoelastic default regularizes them).
  const auto r = run_sliding_yaml(R"(
roughness: {type: unilateral}
sample:
  slave:  {degree: 3, elements: [10, 4]}
  master: {degree: 3, elements: [10, 4]}
material: {slave: {mu_oe: 5.0, mu_ov: 0.0}, master: {mu_ov: 0.0}}
loading: {ramp_steps: 10, drag_time: 4.0, time_step: 0.05}
averaging: {start: 2.0, duration: 2.0}
contact: {friction: 0.0}
solver: {newton: {relative_tolerance: 1.0e-10}}
)");
  ASSERT_FALSE(r.steps.empty());
  EXPECT_GT(r.steps.back().point.slip, 3.0 * 10.0);  // more than 3 L over the master's images
  // Compare k_m over the third and fourth periods, step by step (the same phase).
  std::vector<double> p3, p4;
  for (const auto& s : r.steps) {
    if (!s.point.dragging) continue;
    const double tau = s.point.t_drag;  // T₀ = 1
    if (tau > 2.0 + 1e-9 && tau <= 3.0 + 1e-9) p3.push_back(s.measures.k_m);
    if (tau > 3.0 + 1e-9 && tau <= 4.0 + 1e-9) p4.push_back(s.measures.k_m);
  }
  ASSERT_EQ(p3.size(), p4.size());
  ASSERT_FALSE(p3.empty());
  double diff = 0.0;
  for (size_t i = 0; i < p3.size(); ++i) diff = std::max(diff, std::abs(p3[i] - p4[i]));
  const double p2p3 =
      *std::max_element(p3.begin(), p3.end()) - *std::min_element(p3.begin(), p3.end());
  const double p2p4 =
      *std::max_element(p4.begin(), p4.end()) - *std::min_element(p4.begin(), p4.end());
  std::printf("k_m: mean %.6f, peak-to-peak %.6e / %.6e, max step difference %.3e\n",
              r.averages.at("k_m"), p2p3, p2p4, diff);
  // Periodic to round-off (measured: max step difference 1.5e-14, README).
  EXPECT_LT(std::abs(p2p3 - p2p4), 1e-12);
  EXPECT_LT(diff, 1e-12);
  EXPECT_GT(p2p3, 100 * diff);  // the roughness does modulate k_m within a period
  // Frictionless and elastic: nothing dissipates, the mean tangential force over a period
  // vanishes (the rough slave climbs and descends the same), k̄_m ≈ 0.
  EXPECT_NEAR(r.averages.at("k_m"), 0.0, 1e-3);
}

// A mild elastic frictional pair (issue 14: amplitude 0.5 µm, t̄_N = 0.1 MPa, k₀ = 0.2, the
// default sample otherwise): its contact spot spans four slave control points, and a predicted
// state that lifts the slave by more than λ/ε_N ≈ 1e-4 µm opens all of them, leaving the slave
// (held by contact alone) free to float: a singular tangent. It halved 96 times in 100 steps
// before the predictor lowered such a state rigidly until contact carries the load. Every step
// must now pass at the nominal Δt, in a few Newton iterations.
TEST(Sliding, MildElasticPairSlidesAtTheNominalStep) {
  const auto r = run_sliding_yaml(R"(
roughness: {type: unilateral, rms: 0.35355339}
material: {slave: {mu_oe: 5.0, mu_ov: 0.0}, master: {mu_ov: 0.0}}
loading: {pressure: 0.1, drag_time: 0.5, time_step: 0.01}
averaging: {start: 0.0, duration: 0.5}
contact: {friction: 0.2}
solver: {newton: {relative_tolerance: 1.0e-8}}
)");
  int cutbacks = 0, most = 0, nominal = 0;
  for (const auto& s : r.steps) {
    cutbacks += s.solver.cutbacks;
    if (!s.point.dragging || s.point.t_drag < 0.01 + 1e-9) continue;  // after the start-up
    nominal += std::abs(s.point.dt - 0.01) < 1e-12;
    most = std::max(most, s.solver.newton_its);
  }
  EXPECT_EQ(cutbacks, 0);
  EXPECT_EQ(nominal, 49);  // every step of (0.01, 0.5] T₀ at Δt = 0.01 T₀
  EXPECT_LE(most, 8) << "Newton iterations of the hardest dragging step (measured: 7)";
}

// The unilateral elastic pair of the paper's Fig. 6 (`unilateral-elastic`): every third step
// its extrapolated state lifted the slave (contact carrying about a quarter of the load), the
// first Newton step then pushed it down by some 6 µm along the nearly free vertical rigid mode,
// the line search failed and the step was halved, in every slip period (70 halvings in 2 T₀,
// (k̄_d − k̄_m)/k̄_m = −1.4e-3 over the second period). With solver.newton.retry_lifted such an
// attempt is retried from the rigidly balanced state first: after the onset of gross slip
// (halvings at t_drag = 0.295–0.355 T₀) every step passes at the nominal Δt, and an elastic
// pair dissipates all by friction, so over a whole slip period k̄_d = k̄_m (measured 1.2e-6).
// Without the key (checked) the first assertion fails at t_drag = 0.405 T₀ and every 0.03 T₀
// after, and the identity over [1, 2] T₀ is −1.4e-3.
TEST(Sliding, LiftedPredictionsRetriedBalancedSlideTheElasticPairAtTheNominalStep) {
  const auto r = run_sliding_yaml(R"(
roughness: {type: unilateral}
material: {slave: {mu_oe: 5.0, mu_ov: 0.0}, master: {mu_ov: 0.0}}
loading: {drag_time: 1.5}
averaging: {start: 0.5, duration: 1.0, steady_tolerance: 0.0}
contact: {friction: 0.2}
solver: {newton: {relative_tolerance: 1.0e-8, retry_lifted: true}}
)");
  int late = 0;
  for (const auto& s : r.steps)
    if (s.point.dragging && s.point.t_drag > 0.4) {
      EXPECT_EQ(s.solver.cutbacks, 0) << "t_drag " << s.point.t_drag;
      ++late;
    }
  EXPECT_EQ(late, 110);  // (0.4, 1.5] T₀ in steps of 0.01 T₀
  EXPECT_LT(std::abs(r.identities.at("k_d_vs_k_m")), 1e-5);
}

// The bilateral pair (regression scene coarse-bilateral, viscoelastic, k₀ = 0.2): the augmented
// Lagrangian leaves the edge points of its contact spots at the kink of ⟨λ − ε_N g̃/w⁰⟩, where
// Newton with the open branch's tangent pushes them into the penalty and back; the line search
// then finds a decrease only within 1e-7 of the full step and the step halved (steps 9, 9, 10,
// 34 and 44 of this window without the edge tangent, MortarContact::set_edge_tangent). With
// the edge tangent after a failed line search (solver.newton.edge_tangent), the window passes at
// the nominal steps.
TEST(Sliding, BilateralContactEdgesDoNotHalveTheStep) {
  const auto r = run_sliding_yaml(R"(
roughness: {type: bilateral, master_ratio: 7.5, master_harmonic: 3}
sample:
  slave:  {degree: 3, elements: [12, 5]}
  master: {degree: 3, elements: [12, 5]}
loading: {ramp_steps: 10, drag_time: 0.7, time_step: 0.02}
averaging: {start: 0.0, duration: 0.7}
contact: {friction: 0.2}
solver:
  newton: {relative_tolerance: 1.0e-8, edge_tangent: true}
)");
  int cutbacks = 0, nominal = 0;
  for (const auto& s : r.steps) {
    cutbacks += s.solver.cutbacks;
    if (s.point.dragging && s.point.t_drag > 0.02 + 1e-9)  // after the start-up
      nominal += std::abs(s.point.dt - 0.02) < 1e-12;
  }
  EXPECT_EQ(cutbacks, 0);
  EXPECT_EQ(nominal, 34);  // every step of (0.02, 0.7] T₀ at Δt = 0.02 T₀
}

// bilateral-swapped's first 1.75 T₀ of dragging (the default sample and step) at the nominal
// step, through two situations that used to halve it:
// - t_drag = 0.29 T₀: the augmented Lagrangian grows its penalty tenfold after an update that
//   did not reduce the violation fourfold, and Newton at the grown penalty fails (a point that
//   the stiffer penalty throws in and out of contact). That solve now goes back to the last
//   solve's state and penalty, and the Uzawa loop goes on without growth
//   (contact::enforce_contact);
// - t_drag = 1.73 T₀: the full Newton step presses two open points ε_N deep into the master
//   (their open branch's tangent does not hold them) and the line search fails. The edge
//   tangent now also holds the points that the rejected full step put in contact, until the
//   next full step (MortarContact::set_edge_tangent, newton.cpp).
// Without either change the test fails (checked): a dragging step is halved; without the first,
// no accepted step contains the failed solve either.
TEST(Sliding, BilateralSwappedDragsAtTheNominalStep) {
  const auto r = run_sliding_yaml(R"(
roughness: {type: bilateral, master_ratio: 7.5, master_harmonic: 3, swapped: true}
loading: {drag_time: 1.75}
averaging: {start: 0.0, duration: 1.75}
contact: {friction: 0.2}
outputs: {temperature_jump: false}
solver:
  newton: {relative_tolerance: 1.0e-8, edge_tangent: true}
)");
  ASSERT_TRUE(r.converged) << r.message;
  // An accepted step whose Newton solves include one that ended unconverged (its last residual
  // far above the tolerance, 1e-8 of the load's 2.6) is the failed solve at the grown penalty
  // that the Uzawa loop went on from: the first situation occurred and was recovered from.
  int dragging_cutbacks = 0, recovered = 0;
  for (const auto& s : r.steps) {
    if (!s.point.dragging) continue;
    dragging_cutbacks += s.solver.cutbacks;
    for (const auto& solve : s.solver.residual_norms) recovered += solve.back() > 1e-4;
  }
  EXPECT_EQ(dragging_cutbacks, 0);
  EXPECT_GE(recovered, 1);
}

// The elastic unilateral pair's ramp (the unilateral-elastic scene's 20 steps and one of
// dragging) passes at the nominal step, through two situations that used to halve it:
// - step 1: the full Newton step from the rigidly balanced state opens every contact point;
//   it lowered ‖R‖ and was accepted, and the next tangent was singular (the slave is held by
//   contact alone): the linear solve failed, twice. A state without an active contact point
//   is now not admissible (NonlinearProblem::admissible, solver.newton.reject_contact_free)
//   and the line search shortens the step;
// - steps 13 and 15: the two points beside the tip reverse their slip at every full step and
//   the line searches fail. The slip-reversal step (NewtonOptions::reversal_step) lands them
//   in their stick range.
// Without the first change step 1 halves twice; without the reversal step 13 halves twice and
// 15 once (both checked with the driver on this scene).
TEST(Sliding, ElasticPairRampsAtTheNominalStep) {
  expect_no_cutback(R"(
roughness: {type: unilateral}
material: {slave: {mu_oe: 5.0, mu_ov: 0.0}, master: {mu_ov: 0.0}}
loading: {drag_time: 0.05}
averaging: {start: 0.0, duration: 0.05}
contact: {friction: 0.2}
outputs: {temperature_jump: false}
solver:
  newton: {relative_tolerance: 1.0e-8, retry_lifted: true, reversal_step: true,
           ramp_force_limit: 1.2, reject_contact_free: true}
)");
}

// The elastic unilateral pair enters gross slip (t/T0 = 1.295, 0.295 T0 of dragging: the last
// point beside the tip that stuck starts to slip) at the nominal step. The step to t/T0 = 1.30
// starts from ‖R‖ = 0.03; its full Newton step slides the slave's contact face 0.1 µm along its
// own curved surface, which presses it into the master by the curvature (‖R‖ = 3.7, quadratic
// in the step), and the line search crept at steps of 1/32–1/64 for 25 iterations. The
// watchdog step (solver.newton.watchdog: the Newton step from the rejected full step) lands at
// ‖R‖ = 0.015. Without the watchdog that step halves once (checked with the driver and here).
TEST(Sliding, ElasticPairEntersGrossSlipAtTheNominalStep) {
  expect_no_cutback(R"(
roughness: {type: unilateral}
material: {slave: {mu_oe: 5.0, mu_ov: 0.0}, master: {mu_ov: 0.0}}
loading: {drag_time: 0.32}
averaging: {start: 0.0, duration: 0.32}
contact: {friction: 0.2}
outputs: {temperature_jump: false}
solver:
  newton: {relative_tolerance: 1.0e-8, retry_lifted: true, reversal_step: true,
           ramp_force_limit: 1.2, reject_contact_free: true, watchdog: true}
)");
}

// The damaging viscoelastic pair's ramp (the default-damage scene's 20 steps and one of
// dragging) passes at the nominal step. Its step 4 (t/T0 = 0.2) failed from the extrapolated
// state and from that state shifted to carry the load: both touch at the two points beside the
// asperity's tip, slipping outwards, with the two tip points (in stick at step 3) open, and
// Newton's steps from there were 2.5–13 µm long. The retry now starts from the last accepted
// state (solver.newton.retry_from_last), where the tip sticks; from there a full step presses
// the open points beside the tip into the master (the residual grows linearly along it), which
// the edge tangent (solver.newton.edge_tangent) counts as touching. Without either key step 4
// halves once (checked with the driver on this scene).
TEST(Sliding, DamagePairRampsAtTheNominalStep) {
  expect_no_cutback(R"(
roughness: {type: unilateral}
material:
  slave:  {mu_oe: 5.0, damage: true, damage_g_inf: 0.2, damage_alpha: 0.1}
  master: {damage: true, damage_g_inf: 0.2, damage_alpha: 0.1}
loading: {drag_time: 0.01}
averaging: {start: 0.0, duration: 0.01}
contact: {friction: 0.2}
outputs: {temperature_jump: false}
solver:
  newton: {relative_tolerance: 1.0e-8, reversal_step: true, ramp_force_limit: 1.2,
           reject_contact_free: true, retry_from_last: true, edge_tangent: true}
)");
}

using slipscale::testing::coarse_default;

TEST(Sliding, CoarseDefaultSatisfiesTheMacroscopicIdentities) {
  const auto r = run_sliding_yaml(coarse_default(0.2));
  ASSERT_FALSE(r.averages.empty());
  const auto& a = r.averages;
  std::printf("k_m %.6f k_d %.6f (k_d - k_m)/k_m %.3e gamma1 %.6f gamma2 %.6f\n", a.at("k_m"),
              a.at("k_d"), r.identities.at("k_d_vs_k_m"), a.at("gamma1"), a.at("gamma2"));
  // (3.15): friction from the reactions and from the dissipations agree to 2 % (README).
  EXPECT_LT(std::abs(r.identities.at("k_d_vs_k_m")), 0.02);
  // (3.27) in its two forms, F̄ = t̄_T v̄_T from the reactions and F̄ from the dissipations:
  // their ratio is k̄_d/k̄_m by definition, so this checks the reactions form's evaluation
  // against the (3.15) bound above, not new physics (its sum, gamma_sum, is printed only).
  EXPECT_NEAR(a.at("gamma1_reactions"), a.at("gamma1"), 0.02 * a.at("gamma1"));
  EXPECT_NEAR(a.at("gamma2_reactions"), a.at("gamma2"), 0.02 * a.at("gamma2"));
  std::printf("gamma1 (3.27)_1 %.6f (3.27)_2 %.6f; gamma_sum %.6f\n", a.at("gamma1_reactions"),
              a.at("gamma1"), r.identities.at("gamma_sum"));
  EXPECT_GT(a.at("k_m"), 0.2);  // roughness and hysteresis add to k₀
  int worst = 0;
  for (const auto& s : r.steps) worst = std::max(worst, s.solver.newton_its);
  std::printf("most Newton iterations in a step: %d\n", worst);
}

TEST(Sliding, WithoutMicroscopicFrictionTheSofterMasterTakesTheHeat) {
  // k₀ = 0: all dissipation is viscous, almost all of it in the softer master (γ̄⁽²⁾ > 0.95).
  const auto r = run_sliding_yaml(coarse_default(0.0));
  ASSERT_FALSE(r.averages.empty());
  const auto& a = r.averages;
  std::printf("k_m %.6f k_d %.6f gamma2 %.6f\n", a.at("k_m"), a.at("k_d"), a.at("gamma2"));
  EXPECT_NEAR(a.at("F_fric"), 0.0, 1e-12);
  EXPECT_GT(a.at("gamma2"), 0.95);
  EXPECT_GT(a.at("k_m"), 0.0);  // viscoelastic hysteresis alone resists sliding
  EXPECT_LT(std::abs(r.identities.at("k_d_vs_k_m")), 0.02);
}

// A soft penalty (ε_N = ε_T = 2 MPa/µm, of the order of the moduli): plain Uzawa updates cycle
// (a point in and out of contact, or between stick and slip) and stall above the tolerance;
// growing ε on stagnation (method of multipliers) closes the cycle, every accepted step meets the
// tolerance, and the result is the constrained solution a stiff penalty (1000 MPa/µm) reaches.
TEST(Sliding, PenaltyGrowthLetsASoftAugmentedLagrangianReachTheConstrainedSolution) {
  auto yaml = [](double eps, double growth) {
    return coarse_default(
        0.2, {0.4, 0.0, 0.4},
        "penalty: " + std::to_string(eps) + ", penalty_growth: " + std::to_string(growth));
  };
  {
    const auto scene = io::parse_scene(yaml(2.0, 1.0), "test.yaml");
    const auto r = problems::run_sliding(scene, Tpetra::getDefaultComm(), nullptr);
    EXPECT_FALSE(r.converged);
    EXPECT_NE(r.message.find("augmented Lagrangian: constraint violation"), std::string::npos)
        << r.message;
  }
  const auto soft = run_sliding_yaml(yaml(2.0, 10.0));
  const auto stiff = run_sliding_yaml(yaml(1000.0, 10.0));
  ASSERT_FALSE(soft.averages.empty());
  ASSERT_FALSE(stiff.averages.empty());
  double grown = 1.0;
  for (const auto& s : soft.steps) {
    EXPECT_LE(s.solver.violation, 1e-4) << "step " << s.point.step;
    grown = std::max(grown, s.solver.penalty_factor);
  }
  EXPECT_GE(grown, 10.0);
  const double km_soft = soft.averages.at("k_m"), km_stiff = stiff.averages.at("k_m");
  std::printf("k_m soft %.9f stiff %.9f, largest growth %g\n", km_soft, km_stiff, grown);
  EXPECT_LT(std::abs(km_soft - km_stiff), 1e-3 * km_stiff);
}

}  // namespace
