// Scene files: every shipped scene parses; bad input gives the intended message naming the key,
// the value and what is allowed; overrides apply.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "io/scene.hpp"

namespace {

using slipscale::io::parse_scene;
using slipscale::io::read_scene;
using slipscale::io::SceneError;

std::string message_of(const std::string& yaml) {
  try {
    parse_scene(yaml, "bad.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

void expect_contains(const std::string& s, const std::string& part) {
  EXPECT_NE(s.find(part), std::string::npos) << "message: " << s << "\nmissing: " << part;
}

TEST(Scene, DefaultsAndDerivedValues) {
  const auto s = parse_scene("{}", "dir/my-scene.yaml");
  EXPECT_EQ(s.name, "my-scene");
  EXPECT_EQ(s.sample.slave.degree, 4);
  EXPECT_EQ(s.sample.slave.nx, 15);
  EXPECT_EQ(s.sample.slave.ny, 9);
  // Table 1: μ_ov = 5 μ_oe, κ = 12 μ, master μ_oe / 8, η(θ₀) = 10⁻² T₀ μ_ov, T₀ = L₀/v̄_T = 1.
  const auto& m0 = s.materials[0].law;
  const auto& m1 = s.materials[1].law;
  EXPECT_DOUBLE_EQ(m0.mu_e, 5.0);
  EXPECT_DOUBLE_EQ(m0.kappa_e, 60.0);
  EXPECT_DOUBLE_EQ(m0.mu_v, 25.0);
  EXPECT_DOUBLE_EQ(m0.kappa_v, 300.0);
  EXPECT_DOUBLE_EQ(m1.mu_e, 5.0 / 8.0);
  EXPECT_DOUBLE_EQ(m1.kappa_e, 7.5);
  EXPECT_DOUBLE_EQ(m1.mu_v, 25.0 / 8.0);
  EXPECT_DOUBLE_EQ(s.T0, 1.0);
  EXPECT_DOUBLE_EQ(m0.eta0, 0.25);
  EXPECT_DOUBLE_EQ(m1.eta0, 0.25 / 8.0);
  EXPECT_DOUBLE_EQ(m0.theta0, 293.15);
  EXPECT_DOUBLE_EQ(s.materials[0].theta, 293.15);
  EXPECT_DOUBLE_EQ(m0.theta_g, 223.15);
  EXPECT_FALSE(m0.damage);
  // Without a type, by the table (README, Linear solvers; io::banded_lu_by_table): 780 dofs,
  // the banded LU factoring every tangent; 150 × 9 elements (10 L₀ at the same resolution,
  // 7800 dofs: the rule's ratio 2.5), KLU2 reusing its factors.
  EXPECT_EQ(s.linear_solver.get<std::string>("type"), "LAPACK");
  EXPECT_EQ(s.linear_solver.get<int>("reuse factorization"), 0);
  const auto big = parse_scene(
      "sample: {length: 100.0, slave: {elements: [150, 9]}, master: {elements: [150, 9]}}",
      "x.yaml");
  EXPECT_EQ(big.linear_solver.get<std::string>("type"), "KLU2");
  EXPECT_EQ(big.linear_solver.get<int>("reuse factorization"), 40);
  // The measured runs: the refined 3 L₀ sample (90 × 18 elements per body, 7920 dofs), the
  // banded LU (329 against KLU2's 480 ms an iteration, beyond the earlier 5280-dof limit); 6 L₀
  // at the default resolution (4680 dofs, the ratio 1.36), KLU2; 2 L₀ at four times the
  // resolution (120 × 36, 19200 dofs, the largest measured: one factorization 1.1 s against
  // KLU2's 7.3 s), the banded LU; 5 L₀ at twice it (150 × 18, 13200 dofs: 1.4 against 2.2 s a
  // factorization, too close for KLU2's reuse), KLU2; beyond the measured sizes (120 × 40, 21120
  // dofs), KLU2 though the ratio is 0.39.
  auto stack = [](double length, int nx, int ny) {
    const std::string e = "{elements: [" + std::to_string(nx) + ", " + std::to_string(ny) + "]}";
    return parse_scene("sample: {length: " + std::to_string(length) + ", slave: " + e +
                           ", master: " + e + "}",
                       "x.yaml")
        .linear_solver.get<std::string>("type");
  };
  EXPECT_EQ(stack(30.0, 90, 18), "LAPACK");
  EXPECT_EQ(stack(60.0, 90, 9), "KLU2");
  EXPECT_EQ(stack(20.0, 120, 36), "LAPACK");
  EXPECT_EQ(stack(50.0, 150, 18), "KLU2");
  EXPECT_EQ(stack(20.0, 120, 40), "KLU2");
  // DESIGN.md §1.5: k₀ = 0.2, augmented Lagrangian, ε_N = 1000 MPa/µm; §1.3: the time line.
  EXPECT_DOUBLE_EQ(s.contact.friction, 0.2);
  EXPECT_EQ(s.contact.enforcement, slipscale::contact::Enforcement::augmented_lagrangian);
  EXPECT_DOUBLE_EQ(s.contact.penalty, 1000.0);
  EXPECT_DOUBLE_EQ(s.loading.drag_time, 10.0);
  EXPECT_DOUBLE_EQ(s.loading.time_step, 0.01);
  EXPECT_DOUBLE_EQ(s.averaging.start, 5.0);
  EXPECT_EQ(s.fallbacks.max_cutbacks, 4);
  EXPECT_EQ(s.newton.max_iterations, 25);
}

TEST(Scene, TypoInAKey) {
  const auto m = message_of("sample: {lenght: 10}");
  expect_contains(m, "key 'sample.lenght'");
  expect_contains(m, "unknown key");
  expect_contains(m, "allowed here: length, height, slave, master");
}

TEST(Scene, NegativeModulus) {
  const auto m = message_of("material: {slave: {mu_oe: -5}}");
  expect_contains(m, "key 'material.slave.mu_oe' = -5");
  expect_contains(m, "out of range; allowed: > 0");
}

TEST(Scene, DegreeSeven) {
  const auto m = message_of("sample: {slave: {degree: 7}}");
  expect_contains(m, "key 'sample.slave.degree' = 7");
  expect_contains(m, "allowed: [1, 4]");
}

TEST(Scene, WrongTypes) {
  expect_contains(message_of("loading: {pressure: high}"),
                  "key 'loading.pressure' = high: not a number");
  expect_contains(message_of("sample: {master: {elements: [3]}}"),
                  "key 'sample.master.elements' = [3]: not a list of two integers");
  expect_contains(
      message_of("roughness: {type: fractal}"),
      "key 'roughness.type' = fractal: not allowed; allowed: flat, unilateral, bilateral, random");
  expect_contains(message_of("solver: {linear: {type: MUMPS}}"),
                  "key 'solver.linear.type' = MUMPS: not allowed; allowed: LAPACK, KLU2, Belos");
  expect_contains(message_of("solver: {newton: {line_search: maybe}}"),
                  "key 'solver.newton.line_search' = maybe: not true or false");
  expect_contains(message_of("solver: {linear: {type: KLU2, reuse factorization: -3}}"),
                  "key 'solver.linear.reuse factorization' = -3: not allowed; "
                  "allowed: an integer >= 0");
  expect_contains(message_of("solver: {linear: {type: KLU2, reuse factorization: often}}"),
                  "key 'solver.linear.reuse factorization' = often: not allowed");
  expect_contains(message_of("contact: {penalty_growth: 0.5}"),
                  "key 'contact.penalty_growth' = 0.5");
  expect_contains(message_of("solver: {newton: {stabilization: -1}}"),
                  "key 'solver.newton.stabilization' = -1");
  expect_contains(message_of("solver: {newton: {forcing: -0.1}}"),
                  "key 'solver.newton.forcing' = -0.1");
}

TEST(Scene, MaterialKeys) {
  const auto s = parse_scene(
      "material: {slave: {mu_ov: 0, temperature_C: 45, damage: true}, master: {eta: 0.5}}",
      "x.yaml");
  EXPECT_FALSE(s.materials[0].law.viscous());
  EXPECT_TRUE(s.materials[0].law.damage);
  EXPECT_DOUBLE_EQ(s.materials[0].theta, 318.15);
  EXPECT_DOUBLE_EQ(s.materials[1].law.eta0, 0.5);
  expect_contains(message_of("material: {master: {temperature_C: -60}}"),
                  "key 'material.master.temperature_C' = -60.0");
  expect_contains(message_of("material: {slave: {mu_ov: -1}}"),
                  "key 'material.slave.mu_ov' = -1: out of range; allowed: >= 0");
  expect_contains(message_of("material: {slave: {damage_g_inf: 2}}"),
                  "key 'material.slave.damage_g_inf' = 2: out of range; allowed: [0, 1]");
}

TEST(Scene, CrossKeyChecks) {
  expect_contains(message_of("roughness: {wavelength: 3.0}"), "key 'roughness.wavelength'");
  expect_contains(message_of("sample: {slave: {degree: 4, elements: [3, 3]}}"),
                  "needs N_X >= degree + 1 = 5");
}

TEST(Scene, MissingFileAndSyntaxError) {
  try {
    read_scene("/nonexistent/scene.yaml");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    expect_contains(e.what(), "scene '/nonexistent/scene.yaml': cannot open the file");
  }
  expect_contains(message_of("sample: [unclosed"), "YAML syntax error");
}

TEST(Scene, OverridesApplyAndAreValidated) {
  const auto s = parse_scene("{}", "x.yaml", {"loading.pressure=2.5", "sample.slave.degree=2"});
  EXPECT_DOUBLE_EQ(s.loading.pressure, 2.5);
  EXPECT_EQ(s.sample.slave.degree, 2);
  EXPECT_THROW(parse_scene("{}", "x.yaml", {"loading.presure=2.5"}), SceneError);
  EXPECT_THROW(parse_scene("{}", "x.yaml", {"loading.pressure"}), SceneError);
}

TEST(Scene, SolverSublistsPassVerbatim) {
  const auto s = parse_scene(
      "problem: compression\n"
      "solver: {linear: {type: Belos, MueLu: {\"smoother: type\": CHEBYSHEV, \"coarse: max size\": "
      "50}}}",
      "x.yaml");
  EXPECT_EQ(s.linear_solver.get<std::string>("type"), "Belos");
  EXPECT_EQ(s.linear_solver.sublist("MueLu").get<std::string>("smoother: type"), "CHEBYSHEV");
  EXPECT_EQ(s.linear_solver.sublist("MueLu").get<int>("coarse: max size"), 50);
}

TEST(Scene, FrictionWithConjugateGradientsIsAnErrorNamingTheKey) {
  // Coulomb friction makes the contact tangent non-symmetric: CG would silently misbehave.
  try {
    parse_scene("solver: {linear: {type: Belos, Belos: {method: CG}}}", "x.yaml");
    FAIL() << "CG with friction accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("solver.linear.Belos.method"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("GMRES"), std::string::npos);
  }
  EXPECT_NO_THROW(parse_scene(
      "contact: {friction: 0.0}\nsolver: {linear: {type: Belos, Belos: {method: CG}}}", "x.yaml"));
}

TEST(Scene, AveragingWindowMustLieInTheDraggingTime) {
  EXPECT_THROW(parse_scene("averaging: {start: 8.0, duration: 5.0}", "x.yaml"), SceneError);
  EXPECT_THROW(parse_scene("contact: {enforcement: lagrange}", "x.yaml"), SceneError);
}

TEST(Scene, SteadyStopNeedsWholeSlipPeriodsOfSteps) {
  // L = L₀ (one T₀ per slip period): Δt = 0.03 T₀ gives 33.3 steps per period.
  const auto m = message_of("averaging: {steady_tolerance: 1.0e-6}\nloading: {time_step: 0.03}");
  expect_contains(m, "key 'averaging.steady_tolerance' = 1e-06");
  expect_contains(m, "33.3");
  expect_contains(m, "allowed: 0, or a time step that divides the slip period");
  EXPECT_NO_THROW(parse_scene("averaging: {steady_tolerance: 1.0e-6}", "x.yaml"));
  // Two wavelengths per sample: the period is 2 T₀, 0.025 T₀ divides it.
  EXPECT_NO_THROW(parse_scene(
      "sample: {length: 20.0}\naveraging: {steady_tolerance: 1.0e-6}\nloading: {time_step: 0.025}",
      "x.yaml"));
  EXPECT_THROW(parse_scene("averaging: {steady_tolerance: -1}", "x.yaml"), SceneError);
}

TEST(Scene, ThermalKeys) {
  const auto s = parse_scene(
      "outputs: {temperature_jump: true}\nthermal: {k_c: 25.0, heat_flux: 2.0}", "x.yaml");
  EXPECT_TRUE(s.outputs.temperature_jump);
  EXPECT_EQ(s.thermal.k_c, 25.0);
  EXPECT_EQ(s.thermal.heat_flux, 2.0);
  EXPECT_EQ(s.thermal.k_theta0, 1.0);
  // The thermal phase follows the sliding test.
  EXPECT_THROW(parse_scene("problem: compression\noutputs: {temperature_jump: true}", "x.yaml"),
               SceneError);
  // A conductivity that is not positive at θ̄ names both keys.
  try {
    parse_scene(
        "outputs: {temperature_jump: true}\nthermal: {k_theta1: -1.0}\n"
        "material: {slave: {temperature_C: 30.0}}",
        "x.yaml");
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("thermal.k_theta1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_scene("thermal: {k_theta0: 0.0}", "x.yaml"), SceneError);
  // Nitsche's contact: the scheme by name, the stabilization below 1/(4P²) of the slave's P.
  EXPECT_TRUE(parse_scene("{}", "x.yaml").thermal.nodal_contact);
  EXPECT_FALSE(parse_scene("thermal: {contact_scheme: nitsche}", "x.yaml").thermal.nodal_contact);
  expect_contains(message_of("thermal: {contact_scheme: mortar}"),
                  "key 'thermal.contact_scheme' = mortar: not allowed; allowed:");
  EXPECT_EQ(parse_scene("thermal: {nitsche_stabilization: 0.015}", "x.yaml")
                .thermal.nitsche_stabilization,
            0.015);
  expect_contains(message_of("thermal: {nitsche_stabilization: 0.02}"),
                  "key 'thermal.nitsche_stabilization' = 0.02 is unstable for the slave's degree "
                  "4; allowed: 0 (the default 1/(8P²)) or below 1/(4P²) = 0.015625");
}

TEST(Scene, EveryShippedSceneParses) {
  const char* src = std::getenv("SLIPSCALE_SOURCE_DIR");
  ASSERT_NE(src, nullptr);
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(std::string(src) + "/drivers/scenes"))
    if (f.path().extension() == ".yaml") {
      EXPECT_NO_THROW(read_scene(f.path().string())) << f.path();
      ++n;
    }
  EXPECT_GE(n, 2);
}

}  // namespace
