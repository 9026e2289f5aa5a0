// The scene schema: every key of a scene file, once (DESIGN.md §1, §4). `slipscale keys` prints
// this list; the defaults are the option structs' initializers (io/scene.hpp and the modules'
// *_options.hpp).
#include <type_traits>

#include "io/scene_schema.hpp"

namespace slipscale::io::schema {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
using geometry::BodyMesh;
using geometry::RoughnessSpec;
using geometry::SampleSpec;

void sample_keys(Schema& s) {
  s.text("name", "scene name (default: file stem)",
         [](Scene& c, const std::string& v) { c.name = v; });
  s.choice("problem", Scene().problem, {"sliding", "compression"},
           "what `slipscale run` computes: the micromechanical sliding test (DESIGN.md §1.3, "
           "§1.6 step 1) or each body compressed alone",
           [](Scene& c, const std::string& v) { c.problem = v; });
  s.section("sample", "the two-body sample (DESIGN.md §1.2)");
  s.real("sample.length", field(&Scene::sample, &SampleSpec::length), positive(), "period L (µm)");
  s.real("sample.height", field(&Scene::sample, &SampleSpec::height), positive(),
         "height H of each body (µm)");
  for (const char* body : {"slave", "master"}) {
    const std::string b = std::string("sample.") + body;
    auto mesh = body[0] == 's' ? &SampleSpec::slave : &SampleSpec::master;
    s.section(b,
              std::string(body) + (body[0] == 's' ? " (upper) body mesh" : " (lower) body mesh"));
    s.integer(b + ".degree", field(&Scene::sample, mesh, &BodyMesh::degree), between(1, 4),
              "B-spline degree p");
    const BodyMesh d = Scene().sample.*mesh;
    s.int_pair(b + ".elements", {d.nx, d.ny}, between(1, 100000), "elements [N_X, N_Y]",
               [mesh](Scene& c, int nx, int ny) {
                 (c.sample.*mesh).nx = nx;
                 (c.sample.*mesh).ny = ny;
               });
  }
}

void roughness_keys(Schema& s) {
  auto r = [](auto member) { return field(&Scene::sample, &SampleSpec::roughness, member); };
  s.section("roughness", "surface profiles (DESIGN.md §1.2)");
  s.choice("roughness.type", Scene().sample.roughness.type,
           {"flat", "unilateral", "bilateral", "random"}, "profile family",
           [](Scene& c, const std::string& v) { c.sample.roughness.type = v; });
  s.real("roughness.wavelength", r(&RoughnessSpec::wavelength), positive(), "L₀ (µm)");
  s.real("roughness.rms", r(&RoughnessSpec::rms), non_negative(), "σ⁽¹⁾ (µm)");
  s.real("roughness.master_ratio", r(&RoughnessSpec::master_ratio), positive(), "σ⁽¹⁾/σ⁽²⁾");
  s.integer("roughness.master_harmonic", r(&RoughnessSpec::master_harmonic), between(1, 1000),
            "bilateral master wavelength L₀/n");
  s.boolean("roughness.swapped", r(&RoughnessSpec::swapped), "exchange slave and master profiles");
  s.real("roughness.hurst", r(&RoughnessSpec::hurst), above(0, 1), "random: Hurst exponent");
  s.real("roughness.shortest_wavelength_ratio", r(&RoughnessSpec::shortest_wavelength_ratio),
         between(1, inf), "random: shortest wavelength L₀/ratio");
  s.wide_integer("roughness.seed",
                 {[](const Scene& c) { return static_cast<long long>(c.sample.roughness.seed); },
                  [](Scene& c, const long long& v) {
                    c.sample.roughness.seed = static_cast<std::uint64_t>(v);
                  }},
                 between(0, 4.0e18), "random: realization");
}

/// The material keys of one body (DESIGN.md §1.4; master defaults derive from the slave's).
void body_material_keys(Schema& s, int body) {
  const bool slave = body == 0;
  const std::string b = std::string("material.") + geometry::body_name(body);
  s.section(b, std::string(geometry::body_name(body)) + " material");
  auto optional = [body](std::optional<double> MaterialInput::*m) {
    return [body, m](Scene& c, double v) { c.material_input[body].*m = v; };
  };
  auto given = [body](auto MaterialInput::*m) {
    using T = std::remove_reference_t<decltype(MaterialInput().*m)>;
    return Field<T>{[body, m](const Scene& c) { return c.material_input[body].*m; },
                    [body, m](Scene& c, const T& v) { c.material_input[body].*m = v; }};
  };
  if (slave)  // the slave's μ_oe has the Table 1 default; the master's follows it
    s.real(b + ".mu_oe",
           Field<double>{[](const Scene& c) { return *c.material_input[0].mu_oe; },
                         [](Scene& c, const double& v) { c.material_input[0].mu_oe = v; }},
           positive(), "μ_oe (MPa)");
  else
    s.real(b + ".mu_oe", optional(&MaterialInput::mu_oe), positive(),
           "μ_oe (MPa), default slave μ_oe / 8");
  s.real(b + ".kappa_oe", optional(&MaterialInput::kappa_oe), positive(),
         "κ_oe (MPa), default 12 μ_oe");
  s.real(b + ".mu_ov", optional(&MaterialInput::mu_ov), non_negative(),
         "μ_ov (MPa), default 5 μ_oe; 0 makes the body elastic");
  s.real(b + ".kappa_ov", optional(&MaterialInput::kappa_ov), non_negative(),
         "κ_ov (MPa), default 12 μ_ov");
  s.real(b + ".eta", optional(&MaterialInput::eta), positive(),
         "η(θ₀) (MPa·µs), default 10⁻² µs × μ_ov (Table 1, T₀ = 1 µs), whatever the velocity");
  s.real(b + ".alpha", given(&MaterialInput::alpha), between(0, 1.0e-2),
         "linear thermal expansion α_ox (1/K)");
  s.real(b + ".f_a", given(&MaterialInput::f_a), any(), "a of g(θ) = b (θ/θ₀)^a (A.2)");
  s.real(b + ".f_b", given(&MaterialInput::f_b), any(), "b of g(θ) = b (θ/θ₀)^a (A.2)");
  s.real(b + ".theta_g_C", given(&MaterialInput::theta_g_C), above(-273.15),
         "glass transition θ_g (°C)");
  s.real(b + ".temperature_C", optional(&MaterialInput::temperature_C), above(-273.15),
         "θ̄ (°C), default θ₀");
  s.boolean(b + ".damage", given(&MaterialInput::damage), "Simo damage on both branches");
  s.real(b + ".damage_g_inf", given(&MaterialInput::damage_g_inf), between(0, 1), "G∞");
  s.real(b + ".damage_alpha", given(&MaterialInput::damage_alpha), positive(), "α (√MPa)");
}

void loading_keys(Schema& s) {
  auto l = [](auto member) { return field(&Scene::loading, member); };
  s.section("material", "bulk material (DESIGN.md §1.4)");
  s.real("material.theta0_C",
         {[](const Scene& c) { return c.theta0_C; },
          [](Scene& c, const double& v) { c.theta0_C = v; }},
         above(-273.15), "reference temperature θ₀ (°C)");
  body_material_keys(s, 0);
  body_material_keys(s, 1);
  s.section("loading", "macroscopic loading");
  s.real("loading.pressure", l(&LoadingOptions::pressure), non_negative(), "t̄_N (MPa)");
  s.real("loading.velocity", l(&LoadingOptions::velocity), positive(),
         "v̄_T (m/s = µm/µs); sets T₀ = L₀/v̄_T");
  s.real("loading.ramp_time", l(&LoadingOptions::ramp_time), positive(), "compression ramp (T₀)");
  s.integer("loading.ramp_steps", l(&LoadingOptions::ramp_steps), between(1, 100000),
            "load steps of the compression ramp");
  s.real("loading.drag_time", l(&LoadingOptions::drag_time), non_negative(), "dragging time (T₀)");
  s.real("loading.time_step", l(&LoadingOptions::time_step), positive(),
         "dragging time step Δt (T₀)");
  s.section("averaging", "time averages over dragging time");
  s.real("averaging.start", field(&Scene::averaging, &AveragingOptions::start), non_negative(),
         "t₀ (T₀ of dragging)");
  s.real("averaging.duration", field(&Scene::averaging, &AveragingOptions::duration), positive(),
         "T_avg (T₀)");
  s.real("averaging.steady_tolerance",
         field(&Scene::averaging, &AveragingOptions::steady_tolerance), between(0.0, 0.1),
         "stop dragging once the averages of the requested outputs over the last slip period "
         "L/v̄_T differ from the period before by less than this (relative); averages then over "
         "the last period; 0: the fixed window start, duration");
}

void contact_keys(Schema& s) {
  using contact::ContactOptions;
  auto c = [](auto member) { return field(&Scene::contact, member); };
  s.section("contact", "mortar contact (DESIGN.md §1.5)");
  s.choice("contact.enforcement", contact::enforcement_name(Scene().contact.enforcement),
           {"augmented_lagrangian", "penalty"}, "constraint enforcement",
           [](Scene& sc, const std::string& v) {
             sc.contact.enforcement = v == contact::enforcement_name(contact::Enforcement::penalty)
                                          ? contact::Enforcement::penalty
                                          : contact::Enforcement::augmented_lagrangian;
           });
  s.real("contact.penalty", c(&ContactOptions::penalty), positive(), "ε_N (MPa/µm)");
  s.real("contact.tangential_penalty", c(&ContactOptions::tangential_penalty), non_negative(),
         "ε_T (MPa/µm); 0: the same as ε_N");
  s.real("contact.friction", c(&ContactOptions::friction), non_negative(),
         "Coulomb coefficient k₀");
  s.real("contact.tolerance", c(&ContactOptions::tolerance), positive(),
         "augmented Lagrangian: largest penetration / stick slip accepted (µm)");
  s.integer("contact.max_augmentations", c(&ContactOptions::max_augmentations), between(1, 10000),
            "augmented Lagrangian: multiplier updates per step before the step counts as failed");
  s.real("contact.penalty_growth", c(&ContactOptions::penalty_growth), between(1, 1e6),
         "augmented Lagrangian: factor on ε_N, ε_T after an update that does not reduce the "
         "constraint violation fourfold (1: never)");
  s.real("contact.max_penalty_factor", c(&ContactOptions::max_penalty_factor), between(1, 1e12),
         "augmented Lagrangian: largest growth of ε_N, ε_T within a step");
  s.integer("contact.gauss_points", c(&ContactOptions::gauss_points), between(0, 8),
            "Gauss points per mortar segment; 0: min(p_s + p_m + 2, 8)");
  s.boolean("contact.ramp_multiplier_trend", c(&ContactOptions::ramp_multiplier_trend),
            "augmented Lagrangian: each ramp step starts from the normal multipliers extrapolated "
            "linearly in time from the last two steps (one augmentation a step where the "
            "pressures grow with the load; the default scene sets it). Off by default: the ramp's "
            "end state moves within contact.tolerance, and elastic pairs' snap-throughs then "
            "land differently from period to period");
  s.section("outputs", "what the run must deliver (§1.9)");
  s.boolean("outputs.friction", field(&Scene::outputs, &OutputRequest::friction), "k̄_m, k̄_d");
  s.boolean("outputs.partitioning", field(&Scene::outputs, &OutputRequest::partitioning),
            "γ̄⁽ˡ⁾ and split");
  s.boolean("outputs.temperature_jump", field(&Scene::outputs, &OutputRequest::temperature_jump),
            "ϑ̄_c (needs the thermal phase)");
}

void thermal_keys(Schema& s) {
  using thermal::ThermalOptions;
  auto t = [](auto member) { return field(&Scene::thermal, member); };
  s.section("thermal", "thermal phase (DESIGN.md §1.5, §1.6)");
  s.real("thermal.k_theta0", t(&ThermalOptions::k_theta0), positive(),
         "thermal conductivity k_θ0 at θ₀ (µW/(µm·K) = W/(m·K)), both bodies");
  s.real("thermal.k_theta1", t(&ThermalOptions::k_theta1), any(),
         "k_θ1: k = k_θ0 + k_θ1 (θ̄⁽ˡ⁾ − θ₀) (µW/(µm·K²))");
  s.real("thermal.k_c", t(&ThermalOptions::k_c), non_negative(),
         "contact conductance coefficient k_c: hᶜ = k_c p_N^a ϑ_c");
  s.real("thermal.exponent", t(&ThermalOptions::exponent), between(0, 10), "a of p_N^a");
  s.real("thermal.heat_flux", t(&ThermalOptions::heat_flux), any(),
         "h̄ᶜ into the slave's outer face (µW/µm² = W/mm²); the master's outer face is held "
         "at θ_ABP⁽²⁾");
  s.choice("thermal.contact_scheme", Scene().thermal.nodal_contact ? "nodal" : "nitsche",
           {"nitsche", "nodal"},
           "nitsche: the Robin condition q = k_c p^a ϑ_c by Nitsche's method at the mortar "
           "integration points in contact (interpolated pressure > 0, gap closed to "
           "contact.tolerance or to the spot's own gap oscillation; robust as k_c grows); "
           "nodal: the conductance per active slave control point on its mortar-weighted jump",
           [](Scene& c, const std::string& v) { c.thermal.nodal_contact = v == "nodal"; });
  s.real("thermal.nitsche_stabilization", t(&ThermalOptions::nitsche_stabilization),
         between(0, 1.0),
         "c of Nitsche's stabilization length s = c h_n/k (h_n: the slave element's thickness "
         "normal to the face), below 1/(4P²) of the slave's degree P (coercive below 1/P² on "
         "rectangular elements); 0: 1/(8P²)");
  s.choice("thermal.mode", thermal::mode_name(Scene().thermal),
           {"two_phase", "two_phase_transient", "coupled"},
           "two_phase: stationary, frozen, never fed back (§1.6); two_phase_transient: the same "
           "with backward-Euler conduction (c0); coupled: transient with the dissipation as heat "
           "sources and the materials at the local temperature (§1.7)",
           [](Scene& c, const std::string& v) {
             c.thermal.coupled = v == "coupled";
             c.thermal.transient = v == "two_phase_transient";
           });
  s.real("thermal.c0", t(&ThermalOptions::c0), positive(),
         "heat capacity c₀ per reference volume (MPa/K), transient modes");
  s.real("thermal.self_consistent_tolerance", t(&ThermalOptions::self_consistent_tolerance),
         non_negative(),
         "0: θ̄⁽¹⁾ as given; > 0: θ̄⁽¹⁾ = θ̄⁽²⁾ + ϑ̄_c made self-consistent (paper §4.3) by whole "
         "runs repeated from ϑ̄_c = 0 until ϑ̄_c changes by less than this (K)");
  s.integer("thermal.self_consistent_iterations", t(&ThermalOptions::self_consistent_iterations),
            between(1, 100), "the most runs of the self-consistent iteration");
  s.verbatim("thermal.linear",
             "LinearSolver parameters of the thermal system; without a type the banded LU "
             "(LAPACK) up to 4000 dofs, else KLU2; or Belos CG + MueLu",
             [](Scene& c, const Teuchos::ParameterList& p) { c.thermal.linear = p; });
}

/// The opt-in keys of Newton's path through the non-smooth contact (edge tangent, predictors,
/// retries, slip-reversal step): each changes only how a solve gets to its solution.
void newton_path_keys(Schema& s) {
  using solvers::NewtonOptions;
  auto n = [](auto member) { return field(&Scene::newton, member); };
  s.boolean("solver.newton.edge_tangent", n(&NewtonOptions::edge_tangent),
            "after a failed line search, go on until the next full step with a tangent that "
            "counts as touching the contact points within contact.tolerance of touching and "
            "those the rejected full step put in contact (the residual is unchanged): the "
            "contact-edge kink of the augmented Lagrangian; bilateral scenes use it. Off by "
            "default: elastic pairs' snap-throughs then land differently from period to period");
  s.boolean("solver.newton.periodic_predictor", n(&NewtonOptions::periodic_predictor),
            "while dragging, also predict each step from the state one slip period L/v_T back "
            "(where that would have predicted the last step best): one Newton iteration a step "
            "once the response repeats. Off by default: elastic pairs' snap-throughs then land "
            "differently from period to period");
  s.boolean("solver.newton.retry_lifted", n(&NewtonOptions::retry_lifted),
            "a failed attempt from a predicted state carrying less than half the load (the "
            "extrapolation lifted the slave) is retried once from the rigidly balanced state "
            "before the step is halved (one carrying more than twice the load always is); "
            "unilateral-elastic sets it. Off by default: the elastic pair of "
            "test_sliding_periodic then lands its snap-throughs on alternate branches");
  s.boolean("solver.newton.retry_from_last", n(&NewtonOptions::retry_from_last),
            "every failed attempt is retried once, before the step is halved, from the last "
            "accepted state shifted rigidly until contact carries the load (instead of from the "
            "extrapolation so shifted, and only where retry_lifted or a predicted force over "
            "twice the load asks for a retry); default-damage sets it with edge_tangent");
  s.boolean("solver.newton.reversal_step", n(&NewtonOptions::reversal_step),
            "line search: a trial step along which a slipping contact point reverses its slip "
            "is first tried shortened to where that point sticks; the default scene sets it. "
            "Off by default: elastic pairs' snap-throughs then land differently from period "
            "to period");
  s.boolean("solver.newton.reject_contact_free", n(&NewtonOptions::reject_contact_free),
            "the line search rejects a trial state in which no contact point is active (the "
            "slave, held by contact alone, would be free and the tangent singular); the default "
            "scene sets it. Off by default: bilateral-elastic's snap-throughs then take another "
            "path, on which it stopped");
  s.boolean("solver.newton.watchdog", n(&NewtonOptions::watchdog),
            "where the line search rejects the full Newton step, first try the Newton step "
            "from that trial point (its tangent is already evaluated) and take the point it "
            "reaches if it halves the residual; the shipped sliding scenes set it. Off by "
            "default: elastic pairs' snap-throughs then land differently from period to period");
  s.real("solver.newton.ramp_force_limit", n(&NewtonOptions::ramp_force_limit), non_negative(),
         "the ramp's predictor: where the linear extrapolation's contact force exceeds this "
         "multiple of the load, the extrapolation is shortened to carry that much; the default "
         "scene sets 1.2 (with reversal_step). 0 (default) = off");
}

void solver_keys(Schema& s) {
  using solvers::FallbackOptions;
  using solvers::NewtonOptions;
  auto n = [](auto member) { return field(&Scene::newton, member); };
  auto f = [](auto member) { return field(&Scene::fallbacks, member); };
  s.section("solver", "solvers");
  s.verbatim("solver.linear",
             "LinearSolver parameters: type (LAPACK | KLU2 | Belos; without it by the measured "
             "sizes, README 'Linear solvers': the banded LU for samples up to about 4 L0 long "
             "and 19200 dofs, else KLU2), Belos, MueLu sublists",
             [](Scene& c, const Teuchos::ParameterList& p) { c.linear_solver = p; });
  s.section("solver.newton", "Newton's method");
  s.integer("solver.newton.max_iterations", n(&NewtonOptions::max_iterations), between(1, 1000),
            "");
  s.real("solver.newton.relative_tolerance", n(&NewtonOptions::relative_tolerance), above(0, 1),
         "");
  s.real("solver.newton.absolute_tolerance", n(&NewtonOptions::absolute_tolerance), non_negative(),
         "");
  s.boolean("solver.newton.line_search", n(&NewtonOptions::line_search), "");
  s.real("solver.newton.forcing", n(&NewtonOptions::forcing), between(0, 1e3),
         "inexact Newton: an iterative linear solve (reuse factorization) stops at the relative "
         "residual min(1e-6, forcing |R|/scale); 0 (default) = every solve to 1e-12. Off by "
         "default: elastic pairs pass snap-throughs along a path that depends on it");
  newton_path_keys(s);
  s.integer("solver.newton.max_cutbacks", f(&FallbackOptions::max_cutbacks), between(0, 30),
            "step halvings after a Newton failure before the run stops");
  s.integer("solver.newton.continuation_iterations", f(&FallbackOptions::continuation_iterations),
            between(0, 100000),
            "pseudo-transient continuation iterations tried when Newton fails at the smallest "
            "step (snap-through of elastic pairs); 0 = off");
  s.real("solver.newton.stabilization", f(&FallbackOptions::stabilization), between(0, 1e6),
         "last resort at the smallest step: the first factor c/k of the stabilization "
         "c (u - u_pred) (k: mean tangent diagonal), grown tenfold until Newton converges; 0 = "
         "off");
  s.real("solver.newton.max_stabilization", f(&FallbackOptions::max_stabilization), between(0, 1e6),
         "largest factor of the stabilization before the run stops");
}

void output_keys(Schema& s) {
  s.section("fields",
            "field frames in OUT/fields/ + OUT/fields.xdmf for ParaView (docs/fields.md)");
  s.real("fields.interval", field(&Scene::fields, &FieldOptions::interval), non_negative(),
         "time between field frames (T₀); a frame at the first accepted step at or after each "
         "multiple of it, and at the end; 0 = no fields");
  s.section("checkpoint", "OUT/checkpoint.h5, to continue with --restart OUT (docs/fields.md)");
  s.integer("checkpoint.interval_steps", field(&Scene::checkpoint, &CheckpointOptions::steps),
            between(0, 100000000), "a checkpoint every this many nominal steps; 0 = none by count");
  s.real("checkpoint.interval_seconds", field(&Scene::checkpoint, &CheckpointOptions::seconds),
         non_negative(),
         "a checkpoint when this much wall time has passed since the last; 0 = none by time. "
         "Also always at the end and at SIGINT/SIGTERM");
}

}  // namespace

const Schema& scene_schema() {
  static const Schema schema = [] {
    Schema s;
    sample_keys(s);
    roughness_keys(s);
    loading_keys(s);
    contact_keys(s);
    thermal_keys(s);
    solver_keys(s);
    output_keys(s);
    return s;
  }();
  return schema;
}

}  // namespace slipscale::io::schema
