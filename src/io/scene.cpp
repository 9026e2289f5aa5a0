#include "io/scene.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace slipscale::io {

namespace {

enum class Type { real, integer, boolean, string, int_pair, map, verbatim };

/// One entry of the schema: a full dotted path and what it admits.
struct Key {
  std::string path;
  Type type;
  std::string def;  // default as YAML text ("" = none / computed)
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  std::vector<std::string> allowed;
  std::string help;
};

constexpr double inf = std::numeric_limits<double>::infinity();

std::vector<Key> base_schema();

/// The material keys of one body (DESIGN.md §1.4; master defaults derive from the slave's).
void add_body_material_keys(std::vector<Key>& keys, const std::string& body) {
  const std::string b = "material." + body;
  const bool slave = body == "slave";
  keys.push_back({b, Type::map, "", -inf, inf, false, {}, body + " material"});
  auto real = [&](const char* name, const char* def, double lo, double hi, bool lo_open,
                  const std::string& help) {
    keys.push_back({b + "." + name, Type::real, def, lo, hi, lo_open, {}, help});
  };
  real("mu_oe", slave ? "5.0" : "", 0, inf, true,
       slave ? "μ_oe (MPa)" : "μ_oe (MPa), default slave μ_oe / 8");
  real("kappa_oe", "", 0, inf, true, "κ_oe (MPa), default 12 μ_oe");
  real("mu_ov", "", 0, inf, false, "μ_ov (MPa), default 5 μ_oe; 0 makes the body elastic");
  real("kappa_ov", "", 0, inf, false, "κ_ov (MPa), default 12 μ_ov");
  real("eta", "", 0, inf, true, "η(θ₀) (MPa·µs), default 10⁻² T₀ μ_ov");
  real("alpha", "1.0e-5", 0, 1.0e-2, false, "linear thermal expansion α_ox (1/K)");
  real("f_a", "1.0", -inf, inf, false, "a of g(θ) = b (θ/θ₀)^a (A.2)");
  real("f_b", "0.0", -inf, inf, false, "b of g(θ) = b (θ/θ₀)^a (A.2)");
  real("theta_g_C", "-50.0", -273.15, inf, true, "glass transition θ_g (°C)");
  real("temperature_C", "", -273.15, inf, true, "θ̄ (°C), default θ₀");
  keys.push_back({b + ".damage",
                  Type::boolean,
                  "false",
                  -inf,
                  inf,
                  false,
                  {},
                  "Simo damage on both branches"});
  real("damage_g_inf", "0.2", 0, 1, false, "G∞");
  real("damage_alpha", "0.1", 0, inf, true, "α (√MPa)");
}

const std::vector<Key>& schema() {
  static const std::vector<Key> keys = [] {
    std::vector<Key> k = base_schema();
    add_body_material_keys(k, "slave");
    add_body_material_keys(k, "master");
    return k;
  }();
  return keys;
}

std::vector<Key> base_schema() {
  return {
      {"name", Type::string, "", -inf, inf, false, {}, "scene name (default: file stem)"},
      {"problem",
       Type::string,
       "sliding",
       -inf,
       inf,
       false,
       {"sliding", "compression"},
       "what `slipscale run` computes: the micromechanical sliding test (DESIGN.md §1.3, "
       "§1.6 step 1) or each body compressed alone"},
      {"sample", Type::map, "", -inf, inf, false, {}, "the two-body sample (DESIGN.md §1.2)"},
      {"sample.length", Type::real, "10.0", 0, inf, true, {}, "period L (µm)"},
      {"sample.height", Type::real, "6.0", 0, inf, true, {}, "height H of each body (µm)"},
      {"sample.slave", Type::map, "", -inf, inf, false, {}, "slave (upper) body mesh"},
      {"sample.slave.degree", Type::integer, "4", 1, 4, false, {}, "B-spline degree p"},
      {"sample.slave.elements",
       Type::int_pair,
       "[15, 9]",
       1,
       100000,
       false,
       {},
       "elements [N_X, N_Y]"},
      {"sample.master", Type::map, "", -inf, inf, false, {}, "master (lower) body mesh"},
      {"sample.master.degree", Type::integer, "4", 1, 4, false, {}, "B-spline degree p"},
      {"sample.master.elements",
       Type::int_pair,
       "[15, 9]",
       1,
       100000,
       false,
       {},
       "elements [N_X, N_Y]"},
      {"roughness", Type::map, "", -inf, inf, false, {}, "surface profiles (DESIGN.md §1.2)"},
      {"roughness.type",
       Type::string,
       "unilateral",
       -inf,
       inf,
       false,
       {"flat", "unilateral", "bilateral", "random"},
       "profile family"},
      {"roughness.wavelength", Type::real, "10.0", 0, inf, true, {}, "L₀ (µm)"},
      {"roughness.rms", Type::real, "1.5", 0, inf, false, {}, "σ⁽¹⁾ (µm)"},
      {"roughness.master_ratio", Type::real, "7.5", 0, inf, true, {}, "σ⁽¹⁾/σ⁽²⁾"},
      {"roughness.master_harmonic",
       Type::integer,
       "3",
       1,
       1000,
       false,
       {},
       "bilateral master wavelength L₀/n"},
      {"roughness.swapped",
       Type::boolean,
       "false",
       -inf,
       inf,
       false,
       {},
       "exchange slave and master profiles"},
      {"roughness.hurst", Type::real, "0.8", 0, 1, true, {}, "random: Hurst exponent"},
      {"roughness.shortest_wavelength_ratio",
       Type::real,
       "4.0",
       1,
       inf,
       false,
       {},
       "random: shortest wavelength L₀/ratio"},
      {"roughness.seed", Type::integer, "1", 0, 4.0e18, false, {}, "random: realization"},
      {"material", Type::map, "", -inf, inf, false, {}, "bulk material (DESIGN.md §1.4)"},
      {"material.theta0_C",
       Type::real,
       "20.0",
       -273.15,
       inf,
       true,
       {},
       "reference temperature θ₀ (°C)"},
      {"loading", Type::map, "", -inf, inf, false, {}, "macroscopic loading"},
      {"loading.pressure", Type::real, "1.0", 0, inf, false, {}, "t̄_N (MPa)"},
      {"loading.velocity",
       Type::real,
       "10.0",
       0,
       inf,
       true,
       {},
       "v̄_T (m/s = µm/µs); sets T₀ = L₀/v̄_T"},
      {"loading.ramp_time", Type::real, "1.0", 0, inf, true, {}, "compression ramp (T₀)"},
      {"loading.ramp_steps",
       Type::integer,
       "20",
       1,
       100000,
       false,
       {},
       "load steps of the compression ramp"},
      {"loading.drag_time", Type::real, "10.0", 0, inf, false, {}, "dragging time (T₀)"},
      {"loading.time_step", Type::real, "0.01", 0, inf, true, {}, "dragging time step Δt (T₀)"},
      {"averaging", Type::map, "", -inf, inf, false, {}, "time averages over dragging time"},
      {"averaging.start", Type::real, "5.0", 0, inf, false, {}, "t₀ (T₀ of dragging)"},
      {"averaging.duration", Type::real, "5.0", 0, inf, true, {}, "T_avg (T₀)"},
      {"contact", Type::map, "", -inf, inf, false, {}, "mortar contact (DESIGN.md §1.5)"},
      {"contact.enforcement",
       Type::string,
       "augmented_lagrangian",
       -inf,
       inf,
       false,
       {"augmented_lagrangian", "penalty"},
       "constraint enforcement"},
      {"contact.penalty", Type::real, "1000.0", 0, inf, true, {}, "ε_N (MPa/µm)"},
      {"contact.tangential_penalty",
       Type::real,
       "0.0",
       0,
       inf,
       false,
       {},
       "ε_T (MPa/µm); 0: the same as ε_N"},
      {"contact.friction", Type::real, "0.2", 0, inf, false, {}, "Coulomb coefficient k₀"},
      {"contact.tolerance",
       Type::real,
       "1.0e-4",
       0,
       inf,
       true,
       {},
       "augmented Lagrangian: largest penetration / stick slip accepted (µm)"},
      {"contact.max_augmentations",
       Type::integer,
       "50",
       1,
       10000,
       false,
       {},
       "augmented Lagrangian: multiplier updates per step before the step counts as failed"},
      {"contact.penalty_growth",
       Type::real,
       "10.0",
       1,
       1e6,
       false,
       {},
       "augmented Lagrangian: factor on ε_N, ε_T after an update that does not reduce the "
       "constraint violation fourfold (1: never)"},
      {"contact.max_penalty_factor",
       Type::real,
       "1000.0",
       1,
       1e12,
       false,
       {},
       "augmented Lagrangian: largest growth of ε_N, ε_T within a step"},
      {"contact.gauss_points",
       Type::integer,
       "0",
       0,
       8,
       false,
       {},
       "Gauss points per mortar segment; 0: min(p_s + p_m + 2, 8)"},
      {"outputs", Type::map, "", -inf, inf, false, {}, "what the run must deliver (§1.9)"},
      {"outputs.friction", Type::boolean, "true", -inf, inf, false, {}, "k̄_m, k̄_d"},
      {"outputs.partitioning", Type::boolean, "true", -inf, inf, false, {}, "γ̄⁽ˡ⁾ and split"},
      {"outputs.temperature_jump",
       Type::boolean,
       "false",
       -inf,
       inf,
       false,
       {},
       "ϑ̄_c (needs the thermal phase)"},
      {"thermal", Type::map, "", -inf, inf, false, {}, "thermal phase (DESIGN.md §1.5, §1.6)"},
      {"thermal.k_theta0",
       Type::real,
       "1.0",
       0,
       inf,
       true,
       {},
       "thermal conductivity k_θ0 at θ₀ (µW/(µm·K) = W/(m·K)), both bodies"},
      {"thermal.k_theta1",
       Type::real,
       "0.0",
       -inf,
       inf,
       false,
       {},
       "k_θ1: k = k_θ0 + k_θ1 (θ̄⁽ˡ⁾ − θ₀) (µW/(µm·K²))"},
      {"thermal.k_c",
       Type::real,
       "10.0",
       0,
       inf,
       false,
       {},
       "contact conductance coefficient k_c: hᶜ = k_c p_N^a ϑ_c"},
      {"thermal.exponent", Type::real, "1.0", 0, 10, false, {}, "a of p_N^a"},
      {"thermal.heat_flux",
       Type::real,
       "1.0",
       -inf,
       inf,
       false,
       {},
       "h̄ᶜ into the slave's outer face (µW/µm² = W/mm²); the master's outer face is held "
       "at θ_ABP⁽²⁾"},
      {"thermal.mode",
       Type::string,
       "two_phase",
       -inf,
       inf,
       false,
       {"two_phase", "two_phase_transient", "coupled"},
       "two_phase: stationary, frozen, never fed back (§1.6); two_phase_transient: the same "
       "with backward-Euler conduction (c0); coupled: transient with the dissipation as heat "
       "sources and the materials at the local temperature (§1.7)"},
      {"thermal.c0",
       Type::real,
       "1.74",
       0,
       inf,
       true,
       {},
       "heat capacity c₀ per reference volume (MPa/K), transient modes"},
      {"thermal.linear",
       Type::verbatim,
       "",
       -inf,
       inf,
       false,
       {},
       "LinearSolver parameters of the thermal system (KLU2 default; Belos CG + MueLu)"},
      {"solver", Type::map, "", -inf, inf, false, {}, "solvers"},
      {"solver.linear",
       Type::verbatim,
       "",
       -inf,
       inf,
       false,
       {},
       "LinearSolver parameters: type (KLU2 | Belos), Belos, MueLu sublists"},
      {"solver.newton", Type::map, "", -inf, inf, false, {}, "Newton's method"},
      {"solver.newton.max_iterations", Type::integer, "25", 1, 1000, false, {}, ""},
      {"solver.newton.relative_tolerance", Type::real, "1e-10", 0, 1, true, {}, ""},
      {"solver.newton.absolute_tolerance", Type::real, "1e-12", 0, inf, false, {}, ""},
      {"solver.newton.line_search", Type::boolean, "true", -inf, inf, false, {}, ""},
      {"solver.newton.forcing",
       Type::real,
       "0",
       0,
       1e3,
       false,
       {},
       "inexact Newton: an iterative linear solve (reuse factorization) stops at the relative "
       "residual min(1e-6, forcing |R|/scale); 0 (default) = every solve to 1e-12. Off by default: "
       "elastic pairs pass snap-throughs along a path that depends on it"},
      {"solver.newton.max_cutbacks",
       Type::integer,
       "4",
       0,
       30,
       false,
       {},
       "step halvings after a Newton failure before the run stops"},
      {"solver.newton.continuation_iterations",
       Type::integer,
       "300",
       0,
       100000,
       false,
       {},
       "pseudo-transient continuation iterations tried when Newton fails at the smallest step "
       "(snap-through of elastic pairs); 0 = off"},
      {"solver.newton.stabilization",
       Type::real,
       "1.0e-3",
       0,
       1e6,
       false,
       {},
       "last resort at the smallest step: the first factor c/k of the stabilization "
       "c (u - u_pred) (k: mean tangent diagonal), grown tenfold until Newton converges; 0 = off"},
      {"solver.newton.max_stabilization",
       Type::real,
       "1.0",
       0,
       1e6,
       false,
       {},
       "largest factor of the stabilization before the run stops"},
  };
}

const Key* find_key(const std::string& path) {
  for (const Key& k : schema())
    if (k.path == path) return &k;
  return nullptr;
}

std::string children_of(const std::string& parent) {
  std::string out;
  for (const Key& k : schema()) {
    const std::string prefix = parent.empty() ? "" : parent + ".";
    if (k.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = k.path.substr(prefix.size());
    if (rest.empty() || rest.find('.') != std::string::npos) continue;
    out += (out.empty() ? "" : ", ") + rest;
  }
  return out;
}

std::string type_name(Type t) {
  switch (t) {
    case Type::real:
      return "a number";
    case Type::integer:
      return "an integer";
    case Type::boolean:
      return "true or false";
    case Type::string:
      return "a string";
    case Type::int_pair:
      return "a list of two integers";
    case Type::map:
      return "a mapping";
    case Type::verbatim:
      return "a mapping";
  }
  return "";
}

std::string range_text(const Key& k) {
  std::ostringstream s;
  if (!k.allowed.empty()) {
    for (size_t i = 0; i < k.allowed.size(); ++i) s << (i ? ", " : "") << k.allowed[i];
    return s.str();
  }
  const bool has_lo = std::isfinite(k.lo), has_hi = std::isfinite(k.hi);
  if (has_lo && has_hi) {
    s << (k.lo_open ? "(" : "[") << k.lo << ", " << k.hi << "]";
  } else if (has_lo) {
    s << (k.lo_open ? "> " : ">= ") << k.lo;
  } else if (has_hi) {
    s << "<= " << k.hi;
  } else {
    s << type_name(k.type);
  }
  return s.str();
}

class Validator {
 public:
  explicit Validator(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& value,
                         const std::string& what) const {
    std::ostringstream msg;
    msg << "scene '" << origin_ << "': key '" << path << "'";
    if (!value.empty()) msg << " = " << value;
    msg << ": " << what;
    throw SceneError(msg.str());
  }

  static std::string text(const YAML::Node& n) {
    if (n.IsScalar()) return n.Scalar();
    YAML::Emitter e;
    e << YAML::Flow << n;
    return e.c_str();
  }

  double as_real(const Key& k, const YAML::Node& n) const {
    double v;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
      fail(k.path, text(n), "not " + type_name(Type::real) + "; allowed: " + range_text(k));
    check_range(k, n, v);
    return v;
  }

  long long as_integer(const Key& k, const YAML::Node& n) const {
    long long v;
    if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v))
      fail(k.path, text(n), "not an integer; allowed: " + range_text(k));
    check_range(k, n, static_cast<double>(v));
    return v;
  }

  void check_range(const Key& k, const YAML::Node& n, double v) const {
    const bool bad = v < k.lo || v > k.hi || (k.lo_open && v == k.lo);
    if (bad) fail(k.path, text(n), "out of range; allowed: " + range_text(k));
  }

  /// Walk a mapping node at `parent`, converting into pl.
  void walk(const YAML::Node& node, const std::string& parent, Teuchos::ParameterList& pl) {
    if (!node.IsMap()) fail(parent.empty() ? "(top level)" : parent, text(node), "not a mapping");
    for (const auto& kv : node) {
      const std::string name = kv.first.as<std::string>();
      const std::string path = parent.empty() ? name : parent + "." + name;
      const Key* k = find_key(path);
      if (k == nullptr) fail(path, "", "unknown key; allowed here: " + children_of(parent));
      convert(*k, name, kv.second, pl);
    }
  }

  void convert(const Key& k, const std::string& name, const YAML::Node& n,
               Teuchos::ParameterList& pl) {
    switch (k.type) {
      case Type::map:
        walk(n, k.path, pl.sublist(name));
        break;
      case Type::verbatim:
        if (!n.IsMap()) fail(k.path, text(n), "not a mapping");
        verbatim(n, k.path, pl.sublist(name));
        break;
      case Type::real:
        pl.set(name, as_real(k, n));
        break;
      case Type::integer: {
        const long long v = as_integer(k, n);
        if (k.path == "roughness.seed")
          pl.set(name, v);
        else
          pl.set(name, static_cast<int>(v));
        break;
      }
      case Type::boolean: {
        bool v;
        if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
          fail(k.path, text(n), "not true or false");
        pl.set(name, v);
        break;
      }
      case Type::string: {
        if (!n.IsScalar()) fail(k.path, text(n), "not a string");
        const std::string v = n.Scalar();
        if (!k.allowed.empty() &&
            std::find(k.allowed.begin(), k.allowed.end(), v) == k.allowed.end())
          fail(k.path, v, "not allowed; allowed: " + range_text(k));
        pl.set(name, v);
        break;
      }
      case Type::int_pair: {
        if (!n.IsSequence() || n.size() != 2)
          fail(k.path, text(n),
               "not a list of two integers; allowed: [N_X, N_Y], each " + range_text(k));
        Teuchos::Array<int> a(2);
        for (int i = 0; i < 2; ++i) a[i] = static_cast<int>(as_integer(k, n[i]));
        pl.set(name, a);
        break;
      }
    }
  }

  /// Solver sublists: passed through with scalar type inference.
  void verbatim(const YAML::Node& n, const std::string& path, Teuchos::ParameterList& pl) {
    for (const auto& kv : n) {
      const std::string name = kv.first.as<std::string>();
      const YAML::Node& v = kv.second;
      if (v.IsMap()) {
        verbatim(v, path + "." + name, pl.sublist(name));
      } else if (v.IsScalar()) {
        long long i;
        double d;
        bool b;
        if (YAML::convert<long long>::decode(v, i))
          pl.set(name, static_cast<int>(i));
        else if (YAML::convert<double>::decode(v, d))
          pl.set(name, d);
        else if (YAML::convert<bool>::decode(v, b))
          pl.set(name, b);
        else
          pl.set(name, v.Scalar());
      } else {
        fail(path + "." + name, text(v), "solver parameters must be scalars or mappings");
      }
    }
  }

  /// Fill defaults of every key not given.
  void defaults(Teuchos::ParameterList& root) {
    for (const Key& k : schema()) {
      if (k.def.empty() || k.type == Type::map) continue;
      Teuchos::ParameterList* pl = &root;
      std::string rest = k.path;
      size_t dot;
      while ((dot = rest.find('.')) != std::string::npos) {
        pl = &pl->sublist(rest.substr(0, dot));
        rest = rest.substr(dot + 1);
      }
      if (!pl->isParameter(rest)) convert(k, rest, YAML::Load(k.def), *pl);
    }
  }

 private:
  std::string origin_;
};

/// Apply one "a.b.c=value" override to the YAML tree.
void apply_override(YAML::Node root, const std::string& kv, const std::string& origin) {
  const size_t eq = kv.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("scene '" + origin + "': --set '" + kv + "': expected key.path=value");
  const std::string path = kv.substr(0, eq);
  const std::string value = kv.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node child = chain.back()[parts[i]];
    if (!child.IsDefined() || child.IsNull())
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
    chain.push_back(chain.back()[parts[i]]);
  }
  chain.back()[parts.back()] = YAML::Load(value);
}

Scene to_scene(const Teuchos::ParameterList& p0) {
  Teuchos::ParameterList p = p0;
  Scene s;
  s.parameters = p;
  s.name = p.get<std::string>("name");
  s.problem = p.get<std::string>("problem");
  auto& sp = p.sublist("sample");
  s.sample.length = sp.get<double>("length");
  s.sample.height = sp.get<double>("height");
  for (int b = 0; b < 2; ++b) {
    auto& bl = sp.sublist(b == 0 ? "slave" : "master");
    geometry::BodyMesh& m = b == 0 ? s.sample.slave : s.sample.master;
    m.degree = bl.get<int>("degree");
    const auto e = bl.get<Teuchos::Array<int>>("elements");
    m.nx = e[0];
    m.ny = e[1];
  }
  auto& rp = p.sublist("roughness");
  geometry::RoughnessSpec& r = s.sample.roughness;
  r.type = rp.get<std::string>("type");
  r.wavelength = rp.get<double>("wavelength");
  r.rms = rp.get<double>("rms");
  r.master_ratio = rp.get<double>("master_ratio");
  r.master_harmonic = rp.get<int>("master_harmonic");
  r.swapped = rp.get<bool>("swapped");
  r.hurst = rp.get<double>("hurst");
  r.shortest_wavelength_ratio = rp.get<double>("shortest_wavelength_ratio");
  r.seed = static_cast<std::uint64_t>(rp.get<long long>("seed"));
  s.pressure = p.sublist("loading").get<double>("pressure");
  s.velocity = p.sublist("loading").get<double>("velocity");
  s.T0 = r.wavelength / s.velocity;
  s.ramp_time = p.sublist("loading").get<double>("ramp_time") * s.T0;
  auto& mp = p.sublist("material");
  const double theta0 = mp.get<double>("theta0_C") + 273.15;
  const double slave_mu = mp.sublist("slave").get<double>("mu_oe");
  for (const char* body : {"slave", "master"}) {
    auto& bp = mp.sublist(body);
    const std::string pre = std::string("material.") + body + ".";
    assembly::BodyMaterial bm;
    material::ThermoViscoelastic& m = bm.law;
    m.theta0 = theta0;
    m.mu_e = bp.get<double>("mu_oe", slave_mu / 8.0);
    m.kappa_e = bp.get<double>("kappa_oe", 12.0 * m.mu_e);
    m.mu_v = bp.get<double>("mu_ov", 5.0 * m.mu_e);
    m.kappa_v = bp.get<double>("kappa_ov", 12.0 * m.mu_v);
    m.eta0 = bp.get<double>("eta", 1e-2 * s.T0 * m.mu_v);
    m.alpha = bp.get<double>("alpha");
    m.g_a = bp.get<double>("f_a");
    m.g_b = bp.get<double>("f_b");
    m.theta_g = bp.get<double>("theta_g_C") + 273.15;
    m.damage = bp.get<bool>("damage");
    m.damage_e.g_inf = m.damage_v.g_inf = bp.get<double>("damage_g_inf");
    m.damage_e.alpha = m.damage_v.alpha = bp.get<double>("damage_alpha");
    bm.theta = bp.get<double>("temperature_C", theta0 - 273.15) + 273.15;
    if (!(bm.theta > m.theta_g))
      throw SceneError("scene '" + s.name + "': key '" + pre +
                       "temperature_C' = " + std::to_string(bm.theta - 273.15) +
                       ": must lie above theta_g_C = " + std::to_string(m.theta_g - 273.15) +
                       " (WLF)");
    if (m.viscous() && !(m.eta0 > 0.0))
      throw SceneError("scene '" + s.name + "': key '" + pre +
                       "eta' must be positive for a viscous body");
    if (!(m.f(bm.theta) > 0.0))
      throw SceneError("scene '" + s.name + "': keys '" + pre + "f_a', '" + pre +
                       "f_b' give a non-positive temperature factor f(θ̄); allowed: f(θ̄) > 0");
    s.materials.push_back(bm);
  }
  s.ramp_steps = p.sublist("loading").get<int>("ramp_steps");
  s.drag_time = p.sublist("loading").get<double>("drag_time") * s.T0;
  s.time_step = p.sublist("loading").get<double>("time_step") * s.T0;
  s.average_start = p.sublist("averaging").get<double>("start") * s.T0;
  s.average_duration = p.sublist("averaging").get<double>("duration") * s.T0;
  {
    auto& cp = p.sublist("contact");
    s.contact.enforcement = cp.get<std::string>("enforcement") == "penalty"
                                ? contact::Enforcement::penalty
                                : contact::Enforcement::augmented_lagrangian;
    s.contact.penalty = cp.get<double>("penalty");
    s.contact.tangential_penalty = cp.get<double>("tangential_penalty");
    s.contact.friction = cp.get<double>("friction");
    s.contact.tolerance = cp.get<double>("tolerance");
    s.contact.max_augmentations = cp.get<int>("max_augmentations");
    s.contact.penalty_growth = cp.get<double>("penalty_growth");
    s.contact.max_penalty_factor = cp.get<double>("max_penalty_factor");
    s.contact.gauss_points = cp.get<int>("gauss_points");
    auto& op = p.sublist("outputs");
    s.want_friction = op.get<bool>("friction");
    s.want_partitioning = op.get<bool>("partitioning");
    s.want_temperature_jump = op.get<bool>("temperature_jump");
    if (s.want_temperature_jump && s.problem != "sliding")
      throw SceneError("scene '" + s.name +
                       "': key 'outputs.temperature_jump' = true needs problem: sliding (the "
                       "thermal phase follows the sliding test's steps); problem is '" +
                       s.problem + "'");
    auto& tp = p.sublist("thermal");
    s.thermal.k_theta0 = tp.get<double>("k_theta0");
    s.thermal.k_theta1 = tp.get<double>("k_theta1");
    s.thermal.k_c = tp.get<double>("k_c");
    s.thermal.exponent = tp.get<double>("exponent");
    s.thermal.heat_flux = tp.get<double>("heat_flux");
    s.thermal.linear = tp.sublist("linear");
    s.thermal.coupled = tp.get<std::string>("mode") == "coupled";
    s.thermal.transient = tp.get<std::string>("mode") == "two_phase_transient";
    s.thermal.c0 = tp.get<double>("c0");
    if (s.thermal.coupled && !s.want_temperature_jump)
      throw SceneError("scene '" + s.name +
                       "': key 'thermal.mode' = coupled needs the thermal phase: set "
                       "'outputs.temperature_jump' = true");
    for (int b = 0; b < 2; ++b) {
      const double k = s.thermal.k_theta0 +
                       s.thermal.k_theta1 * (s.materials[b].theta - s.materials[b].law.theta0);
      if (s.want_temperature_jump && !(k > 0.0))
        throw SceneError("scene '" + s.name +
                         "': keys 'thermal.k_theta0', 'thermal.k_theta1' give " + "the " +
                         (b == 0 ? "slave" : "master") + " a conductivity " + std::to_string(k) +
                         " at its temperature θ̄; allowed: positive");
    }
    if (s.problem == "sliding" && s.average_start + s.average_duration > s.drag_time * (1 + 1e-12))
      throw SceneError("scene '" + s.name + "': keys 'averaging.start' + 'averaging.duration' = " +
                       std::to_string((s.average_start + s.average_duration) / s.T0) +
                       " T0 exceed 'loading.drag_time' = " + std::to_string(s.drag_time / s.T0) +
                       " T0; allowed: start + duration <= drag_time");
  }
  s.linear_solver = p.sublist("solver").sublist("linear");
  if (!s.linear_solver.isParameter("type")) s.linear_solver.set("type", "KLU2");
  const std::string lt = s.linear_solver.get<std::string>("type");
  if (lt != "KLU2" && lt != "Belos")
    throw SceneError("scene '" + s.name + "': key 'solver.linear.type' = " + lt +
                     ": not allowed; allowed: KLU2, Belos");
  if (lt == "KLU2") {
    // GMRES on the factors of an earlier tangent, at most this many iterations, before a new
    // factorization (0: factor every tangent). Default 40 (one KLU2 factorization of the default
    // sample costs ~70 iterations).
    const char* key = "reuse factorization";
    if (!s.linear_solver.isParameter(key)) s.linear_solver.set(key, 40);
    if (!s.linear_solver.isType<int>(key) || s.linear_solver.get<int>(key) < 0) {
      std::ostringstream value;
      value << s.linear_solver.getEntry(key).getAny();
      throw SceneError("scene '" + s.name +
                       "': key 'solver.linear.reuse factorization' = " + value.str() +
                       ": not allowed; allowed: an integer >= 0 (GMRES iterations on earlier "
                       "factors before refactoring; 0 = factor every matrix)");
    }
  }
  if (s.problem == "sliding" && lt == "Belos" && p.sublist("contact").get<double>("friction") > 0) {
    const auto& bl = s.linear_solver.sublist("Belos");
    const std::string method = bl.isParameter("method") ? bl.get<std::string>("method") : "CG";
    if (method.find("CG") != std::string::npos)
      throw SceneError("scene '" + s.name + "': key 'solver.linear.Belos.method' = " + method +
                       ": friction (contact.friction > 0) makes the tangent non-symmetric; " +
                       "allowed: GMRES");
  }
  auto& np = p.sublist("solver").sublist("newton");
  s.newton_max_iterations = np.get<int>("max_iterations");
  s.newton_relative_tolerance = np.get<double>("relative_tolerance");
  s.newton_absolute_tolerance = np.get<double>("absolute_tolerance");
  s.newton_line_search = np.get<bool>("line_search");
  s.newton_forcing = np.get<double>("forcing");
  s.newton_max_cutbacks = np.get<int>("max_cutbacks");
  s.newton_continuation_iterations = np.get<int>("continuation_iterations");
  s.newton_stabilization = np.get<double>("stabilization");
  s.newton_max_stabilization = np.get<double>("max_stabilization");
  // Cross-key consistency.
  if (r.type == "unilateral" || r.type == "bilateral") {
    const double ratio = s.sample.length / r.wavelength;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1)
      throw SceneError("scene '" + s.name +
                       "': key 'roughness.wavelength' = " + std::to_string(r.wavelength) +
                       ": must divide sample.length for a periodic profile; allowed: " +
                       "sample.length / n, n = 1, 2, ...");
  }
  for (int b = 0; b < 2; ++b) {
    const geometry::BodyMesh& m = b == 0 ? s.sample.slave : s.sample.master;
    if (m.nx < m.degree + 1)
      throw SceneError(
          "scene '" + s.name + "': key 'sample." + std::string(b == 0 ? "slave" : "master") +
          ".elements' = [" + std::to_string(m.nx) + ", " + std::to_string(m.ny) +
          "]: a periodic direction needs N_X >= degree + 1 = " + std::to_string(m.degree + 1));
  }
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
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  for (const std::string& o : overrides) apply_override(root, o, origin);
  Validator v(origin);
  Teuchos::ParameterList pl("scene");
  v.walk(root, "", pl);
  v.defaults(pl);
  if (!pl.isParameter("name")) {
    std::string stem = origin;
    const size_t slash = stem.find_last_of('/');
    if (slash != std::string::npos) stem = stem.substr(slash + 1);
    const size_t dot = stem.rfind('.');
    if (dot != std::string::npos && dot > 0) stem = stem.substr(0, dot);
    pl.set("name", stem);
  }
  return to_scene(pl);
}

Scene read_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw SceneError("scene '" + path + "': cannot open the file for reading");
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_scene(buf.str(), path, overrides);
}

std::string scene_schema_help() {
  std::ostringstream s;
  for (const Key& k : schema()) {
    if (k.type == Type::map) continue;
    s << "  " << k.path << " (" << type_name(k.type) << ")";
    if (!k.def.empty()) s << " default " << k.def;
    if (k.type != Type::verbatim) s << "; allowed: " << range_text(k);
    if (!k.help.empty()) s << " — " << k.help;
    s << "\n";
  }
  return s.str();
}

}  // namespace slipscale::io
