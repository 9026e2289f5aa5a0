#include "io/scene.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "io/scene_schema.hpp"
#include "io/scene_validator.hpp"

namespace slipscale::io {

namespace {

[[noreturn]] void fail(const Scene& s, const std::string& what) {
  throw SceneError("scene '" + s.name + "': " + what);
}

/// Apply one "a.b.c=value" override to the YAML tree; returns the key path.
std::string apply_override(YAML::Node root, const std::string& kv, const std::string& origin) {
  const std::string where = "scene '" + origin + "': --set '" + kv + "'";
  const size_t eq = kv.find('=');
  if (eq == std::string::npos || eq == 0) throw SceneError(where + ": expected key.path=value");
  const std::string path = kv.substr(0, eq);
  const std::string value = kv.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) {
    if (p.empty()) throw SceneError(where + ": empty part in the key path '" + path + "'");
    parts.push_back(p);
  }
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw SceneError(where + ": the value '" + value + "' is not valid YAML (" + e.msg + ")");
  }
  std::vector<YAML::Node> chain{root};
  std::string prefix;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    prefix += (i ? "." : "") + parts[i];
    YAML::Node child = chain.back()[parts[i]];
    if (!child.IsDefined() || child.IsNull())
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
    else if (!child.IsMap())
      throw SceneError(where + ": key '" + prefix + "' is not a mapping in the scene, so '" + path +
                       "' cannot be set");
    chain.push_back(chain.back()[parts[i]]);
  }
  chain.back()[parts.back()] = parsed;
  return path;
}

/// The dotted paths of every entry in a YAML mapping (maps and their leaves).
void given_paths(const YAML::Node& node, const std::string& parent, std::set<std::string>& out) {
  if (!node.IsMap()) return;
  for (const auto& kv : node) {
    const std::string path = (parent.empty() ? "" : parent + ".") + kv.first.as<std::string>();
    out.insert(path);
    given_paths(kv.second, path, out);
  }
}

/// Where each key's value came from: "--set", "file", or "default" (a key with a default)
/// or "computed" (one without: derived from other keys, see its help).
std::map<std::string, std::string> key_sources(const std::set<std::string>& in_file,
                                               const std::set<std::string>& from_set) {
  std::map<std::string, std::string> out;
  auto given = [](const std::set<std::string>& s, const std::string& path) {
    auto it = s.lower_bound(path);
    return it != s.end() && (*it == path || it->rfind(path + ".", 0) == 0);
  };
  for (const schema::Key& k : schema::scene_schema().keys()) {
    if (k.type == schema::Type::map) continue;
    bool set = false;
    for (const std::string& p : from_set) set = set || p == k.path || p.rfind(k.path + ".", 0) == 0;
    out[k.path] = set                      ? "--set"
                  : given(in_file, k.path) ? "file"
                  : k.def.empty()          ? "computed"
                                           : "default";
  }
  return out;
}

/// Every key's value into the scene, through the schema (in declaration order).
void apply_keys(const Teuchos::ParameterList& root, Scene& s) {
  for (const schema::Key& k : schema::scene_schema().keys()) {
    if (!k.apply) continue;
    const Teuchos::ParameterList* pl = &root;
    std::string rest = k.path;
    size_t dot;
    bool present = true;
    while (present && (dot = rest.find('.')) != std::string::npos) {
      present = pl->isSublist(rest.substr(0, dot));
      if (present) pl = &pl->sublist(rest.substr(0, dot));
      rest = rest.substr(dot + 1);
    }
    if (present && (pl->isParameter(rest))) k.apply(s, *pl, rest);
  }
}

/// T₀ of Table 1's defaults, L₀/v̄_T = 10 µm / (10 m/s) = 1 µs: the time in the default viscosity
/// η(θ₀) = 10⁻² T₀ μ_ov, fixed so that η is a material constant (DESIGN.md §1.4). Taken from the
/// scene's own L₀/v̄_T instead, it would rescale with the velocity: every time of a scene is in
/// T₀ too, so a velocity study would be self-similar and show no rate effect.
constexpr double viscosity_T0_us = 1.0;

/// The law of body b from its keys (DESIGN.md §1.4): the master's μ_oe defaults to the slave's
/// / 8, κ_oe = 12 μ_oe, μ_ov = 5 μ_oe, κ_ov = 12 μ_ov, η(θ₀) = 10⁻² µs μ_ov (Table 1 with its
/// T₀ = 1 µs; 0.25 MPa·µs for the default slave), θ̄ = θ₀.
assembly::BodyMaterial body_material(const Scene& s, int b) {
  const MaterialInput& in = s.material_input[b];
  const std::string pre = std::string("material.") + geometry::body_name(b) + ".";
  const double theta0 = s.theta0_C + 273.15;
  assembly::BodyMaterial bm;
  material::ThermoViscoelastic& m = bm.law;
  m.theta0 = theta0;
  m.mu_e = in.mu_oe.value_or(*s.material_input[0].mu_oe / 8.0);
  m.kappa_e = in.kappa_oe.value_or(12.0 * m.mu_e);
  m.mu_v = in.mu_ov.value_or(5.0 * m.mu_e);
  m.kappa_v = in.kappa_ov.value_or(12.0 * m.mu_v);
  m.eta0 = in.eta.value_or(1e-2 * viscosity_T0_us * m.mu_v);
  m.alpha = in.alpha;
  m.g_a = in.f_a;
  m.g_b = in.f_b;
  m.theta_g = in.theta_g_C + 273.15;
  m.damage = in.damage;
  m.damage_e.g_inf = m.damage_v.g_inf = in.damage_g_inf;
  m.damage_e.alpha = m.damage_v.alpha = in.damage_alpha;
  bm.theta = in.temperature_C.value_or(theta0 - 273.15) + 273.15;
  if (!(bm.theta > m.theta_g))
    fail(s, "key '" + pre + "temperature_C' = " + std::to_string(bm.theta - 273.15) +
                ": must lie above theta_g_C = " + std::to_string(m.theta_g - 273.15) + " (WLF)");
  if (m.viscous() && !(m.eta0 > 0.0))
    fail(s, "key '" + pre + "eta' must be positive for a viscous body");
  if (!(m.f(bm.theta) > 0.0))
    fail(s, "keys '" + pre + "f_a', '" + pre +
                "f_b' give a non-positive temperature factor f(θ̄); allowed: f(θ̄) > 0");
  return bm;
}

}  // namespace

bool banded_lu_by_table(long long nx, double rows, long long dofs) {
  const double ratio = 2.4 * 0.0808 * std::pow(double(nx), 1.169) * std::pow(rows, -1.292);
  return dofs <= banded_measured_dofs && ratio < 1.0;
}

namespace {

/// The mechanical system's dofs: per body 2 per control point, nx (periodic) × (ny + p).
long long mechanical_dofs(const Scene& s) {
  long long n = 0;
  for (const geometry::BodyMesh* m : {&s.sample.slave, &s.sample.master})
    n += 2LL * m->nx * (m->ny + m->degree);
  return n;
}

/// Without solver.linear.type, the fastest solver measured for the sample (README, "Linear
/// solvers": perf/linear_crossover.py, banded_lu_by_table): the banded LU factoring every
/// tangent where that is cheaper per Newton iteration than KLU2 reusing its factors, else KLU2
/// (Belos + MueLu was last at every measured size).
void default_linear_solver(Scene& s) {
  const auto& sl = s.sample.slave;
  const auto& ma = s.sample.master;
  const double rows = 0.5 * (sl.ny + sl.degree + ma.ny + ma.degree);
  const bool banded = banded_lu_by_table(std::max(sl.nx, ma.nx), rows, mechanical_dofs(s));
  s.linear_solver.set("type", banded ? "LAPACK" : "KLU2");
}

/// The thermal system (one dof per control point: half the mechanical count) by the same rule
/// without thermal.linear.type: the banded LU up to direct_dofs_limit dofs (the default scene's
/// 390: 0.46 ms a solve against KLU2's 2.1 ms, 1 T₀ measured back to back), else KLU2.
void default_thermal_solver(Scene& s) {
  Teuchos::ParameterList& tl = s.thermal.linear;
  if (!tl.isParameter("type"))
    tl.set("type", mechanical_dofs(s) / 2 <= direct_dofs_limit ? "LAPACK" : "KLU2");
}

/// The linear solver list: by size without a type (default_linear_solver); KLU2 reuses its
/// factors for up to 40 GMRES iterations by default (one KLU2 factorization of the default
/// sample costs ~70 iterations); Belos CG is refused with friction (non-symmetric tangent).
void check_linear_solver(Scene& s) {
  Teuchos::ParameterList& ls = s.linear_solver;
  if (!ls.isParameter("type")) default_linear_solver(s);
  const std::string lt = ls.get<std::string>("type");
  if (lt != "KLU2" && lt != "LAPACK" && lt != "Belos")
    fail(s, "key 'solver.linear.type' = " + lt + ": not allowed; allowed: LAPACK, KLU2, Belos");
  const char* key = "reuse factorization";
  if (lt == "KLU2" || lt == "LAPACK") {
    if (!ls.isParameter(key)) ls.set(key, lt == "KLU2" ? 40 : 0);
    if (!ls.isType<int>(key) || ls.get<int>(key) < 0) {
      std::ostringstream value;
      value << ls.getEntry(key).getAny();
      fail(s, "key 'solver.linear.reuse factorization' = " + value.str() +
                  ": not allowed; allowed: an integer >= 0 (GMRES iterations on earlier factors "
                  "before refactoring; 0 = factor every matrix)");
    }
  }
  if (s.problem == "sliding" && lt == "Belos" && s.contact.friction > 0) {
    const auto& bl = ls.sublist("Belos");
    const std::string method = bl.isParameter("method") ? bl.get<std::string>("method") : "CG";
    if (method.find("CG") != std::string::npos)
      fail(s, "key 'solver.linear.Belos.method' = " + method +
                  ": friction (contact.friction > 0) makes the tangent non-symmetric; allowed: "
                  "GMRES");
  }
}

/// The steady stop compares whole slip periods L/v̄_T: they must be whole numbers of steps.
void check_steady_stop(const Scene& s) {
  const double tol = s.averaging.steady_tolerance;
  if (!(tol > 0.0) || s.problem != "sliding") return;
  const double per_step = s.sample.length / s.loading.velocity / s.T0 / s.loading.time_step;
  if (std::abs(per_step - std::round(per_step)) > 1e-9 * per_step || std::round(per_step) < 1)
    fail(s, "key 'averaging.steady_tolerance' = " + schema::number_text(tol) +
                " compares whole slip periods L/v_T = " +
                schema::number_text(s.sample.length / s.loading.velocity / s.T0) +
                " T0, but 'loading.time_step' = " + schema::number_text(s.loading.time_step) +
                " T0 gives " + schema::number_text(per_step) +
                " steps per period; allowed: 0, or a time step that divides the slip period");
}

/// Checks across keys: outputs vs problem and thermal mode, conductivities, the averaging
/// window, periodic profiles and meshes.
void check_consistency(const Scene& s) {
  if (s.outputs.temperature_jump && s.problem != "sliding")
    fail(s,
         "key 'outputs.temperature_jump' = true needs problem: sliding (the thermal phase "
         "follows the sliding test's steps); problem is '" +
             s.problem + "'");
  if (s.thermal.coupled && !s.outputs.temperature_jump)
    fail(s,
         "key 'thermal.mode' = coupled needs the thermal phase: set "
         "'outputs.temperature_jump' = true");
  for (int b = 0; b < 2; ++b) {
    const double k = s.thermal.k_theta0 +
                     s.thermal.k_theta1 * (s.materials[b].theta - s.materials[b].law.theta0);
    if (s.outputs.temperature_jump && !(k > 0.0))
      fail(s, std::string("keys 'thermal.k_theta0', 'thermal.k_theta1' give the ") +
                  geometry::body_name(b) + " a conductivity " + std::to_string(k) +
                  " at its temperature θ̄; allowed: positive");
  }
  const auto& a = s.averaging;
  if (s.problem == "sliding" && a.start + a.duration > s.loading.drag_time * (1 + 1e-12))
    fail(s,
         "keys 'averaging.start' + 'averaging.duration' = " + std::to_string(a.start + a.duration) +
             " T0 exceed 'loading.drag_time' = " + std::to_string(s.loading.drag_time) +
             " T0; allowed: start + duration <= drag_time");
  check_steady_stop(s);
  const auto& r = s.sample.roughness;
  if (r.type == "unilateral" || r.type == "bilateral") {
    const double ratio = s.sample.length / r.wavelength;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1)
      fail(s, "key 'roughness.wavelength' = " + std::to_string(r.wavelength) +
                  ": must divide sample.length for a periodic profile; allowed: sample.length / "
                  "n, n = 1, 2, ...");
  }
  for (int b = 0; b < 2; ++b) {
    const geometry::BodyMesh& m = b == 0 ? s.sample.slave : s.sample.master;
    if (m.nx < m.degree + 1)
      fail(s,
           "key 'sample." + std::string(geometry::body_name(b)) + ".elements' = [" +
               std::to_string(m.nx) + ", " + std::to_string(m.ny) +
               "]: a periodic direction needs N_X >= degree + 1 = " + std::to_string(m.degree + 1));
  }
}

/// Nitsche's thermal contact is coercive for a stabilization c below the inverse trace bound
/// 1/P² of rectangular elements of the slave's degree P; scenes may set up to a quarter of it,
/// for curved and sheared elements (thermal/nitsche_contact.hpp).
void check_nitsche(const Scene& s) {
  const double c = s.thermal.nitsche_stabilization;
  const int P = s.sample.slave.degree;
  if (c > 0.0 && !(c < 1.0 / (4.0 * P * P)))
    fail(s, "key 'thermal.nitsche_stabilization' = " + schema::number_text(c) +
                " is unstable for the slave's degree " + std::to_string(P) +
                "; allowed: 0 (the default 1/(8P²)) or below 1/(4P²) = " +
                schema::number_text(1.0 / (4.0 * P * P)));
}

/// The self-consistent temperature jump sets θ̄⁽¹⁾ itself, on the stationary two-phase test
/// (needs the keys' sources: after they are known).
void check_self_consistent(const Scene& s) {
  if (s.thermal.self_consistent_tolerance > 0.0) {
    const std::string key = "key 'thermal.self_consistent_tolerance' = " +
                            std::to_string(s.thermal.self_consistent_tolerance);
    if (!s.outputs.temperature_jump || s.thermal.coupled || s.thermal.transient)
      fail(s, key +
                  " needs the stationary two-phase thermal phase: "
                  "'outputs.temperature_jump' = true and 'thermal.mode' = two_phase");
    const auto given = s.sources.find("material.slave.temperature_C");
    if (given != s.sources.end() && (given->second == "file" || given->second == "--set"))
      fail(s, key + " sets θ̄⁽¹⁾ = θ̄⁽²⁾ + ϑ̄_c itself: remove 'material.slave.temperature_C'");
  }
}

Scene to_scene(const Teuchos::ParameterList& p) {
  Scene s;
  s.parameters = p;
  apply_keys(p, s);
  s.T0 = s.sample.roughness.wavelength / s.loading.velocity;
  for (int b = 0; b < 2; ++b) s.materials.push_back(body_material(s, b));
  check_linear_solver(s);
  default_thermal_solver(s);
  check_consistency(s);
  check_nitsche(s);
  return s;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& origin,
                  const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SceneError("scene '" + origin + "': YAML syntax error: " + e.what());
  }
  if (root.IsNull())
    throw SceneError("scene '" + origin +
                     "': empty (no keys); a scene is a mapping of keys (`slipscale keys`); write "
                     "'{}' to run every default deliberately");
  if (!root.IsMap())
    throw SceneError("scene '" + origin + "': not a mapping of keys (`slipscale keys`)");
  std::set<std::string> in_file, from_set;
  given_paths(root, "", in_file);
  for (const std::string& o : overrides) from_set.insert(apply_override(root, o, origin));
  Teuchos::ParameterList pl("scene");
  validate_scene(root, origin, pl);
  if (!pl.isParameter("name")) {
    std::string stem = origin;
    const size_t slash = stem.find_last_of('/');
    if (slash != std::string::npos) stem = stem.substr(slash + 1);
    const size_t dot = stem.rfind('.');
    if (dot != std::string::npos && dot > 0) stem = stem.substr(0, dot);
    pl.set("name", stem);
  }
  Scene scene = to_scene(pl);
  scene.sources = key_sources(in_file, from_set);
  scene.overrides = overrides;
  scene.origin = origin;
  check_self_consistent(scene);
  return scene;
}

Scene read_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw SceneError("scene '" + path + "': is a directory, not a scene file");
  std::ifstream in(path);
  if (!in) throw SceneError("scene '" + path + "': cannot open the file for reading");
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_scene(buf.str(), path, overrides);
}

std::string scene_schema_help() {
  std::ostringstream s;
  for (const schema::Key& k : schema::scene_schema().keys()) {
    if (k.type == schema::Type::map) continue;
    s << "  " << k.path << " (" << schema::type_name(k.type) << ")";
    if (!k.def.empty()) s << " default " << k.def;
    if (k.type != schema::Type::verbatim) s << "; allowed: " << schema::range_text(k);
    if (!k.help.empty()) s << " — " << k.help;
    s << "\n";
  }
  return s.str();
}

}  // namespace slipscale::io
