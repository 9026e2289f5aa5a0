#pragma once
/// \file scene.hpp
/// \brief A validated scene (DESIGN.md §2 inputs): YAML read and checked against the schema of
/// scene_schema.hpp (unknown keys, wrong types and out-of-range values are errors naming the
/// key, the value and what is allowed), defaults filled in, converted to the typed option
/// structs of the modules that use them.

#include <Teuchos_ParameterList.hpp>
#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "assembly/body_material.hpp"
#include "contact/contact_options.hpp"
#include "geometry/sample.hpp"
#include "solvers/newton_options.hpp"
#include "thermal/thermal_options.hpp"

namespace slipscale::io {

/// \brief Without thermal.linear.type, thermal systems of up to this many dofs are solved by the
/// banded LU, larger ones by KLU2 (not measured for the thermal system, which has no contact
/// block in its pattern: the mechanical table's tie along the sample length, 5 L₀ at the
/// default resolution, is at about 4000 dofs).
constexpr long long direct_dofs_limit = 4000;
/// \brief The largest mechanical system (dofs) whose factorizations perf/linear_crossover.py
/// --per-solve measured (2 L₀, refinement 4: 19200 dofs): the automatic choice of the banded LU
/// stays within it (its band storage and work grow as n · band and n · band²).
constexpr long long banded_measured_dofs = 19200;

/// \brief Whether the measurements of perf/linear_crossover.py (README, "Linear solvers") have
/// the banded LU faster than KLU2 reusing its factors, per Newton iteration, for a two-body
/// stack of `nx` elements along the sample (the wider body) and `rows` control rows per body
/// (the mean of the two). The time of one factorization + solve, banded LU over KLU2, fits
/// 0.0808 nx^1.169 rows^−1.292 (--per-solve, 15 samples of 780–19200 dofs, within 19 %: the
/// band holds P rows of 2 nx dofs and the contact's all-to-all face block, while KLU2's fill
/// grows with the depth). KLU2's reuse of its factors makes its time per Newton iteration 2.1–3.3
/// times lower than that (8 runs of 780–10560 dofs), 2.1–2.6 (2.4 in the middle) where the two
/// are within a factor 1.7 of each other. So the banded LU where 2.4 × 0.0808 nx^1.169 rows^−1.292
/// < 1 (nx < 4.07 rows^1.105: 4.6 L₀ at the default resolution, 4.1 L₀ at twice it) and the system
/// is within the measured sizes (banded_measured_dofs).
bool banded_lu_by_table(long long nx, double rows, long long dofs);

/// \brief Any problem with a scene file; the message names the key, value and what is allowed.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief The macroscopic loading and time line (DESIGN.md §1.3); times in T₀ = L₀/v̄_T.
struct LoadingOptions {
  double pressure = 1.0;    ///< t̄_N (MPa)
  double velocity = 10.0;   ///< v̄_T (m/s = µm/µs)
  double ramp_time = 1.0;   ///< compression ramp without slip (T₀)
  int ramp_steps = 20;      ///< its load steps
  double drag_time = 10.0;  ///< dragging time (T₀)
  double time_step = 0.01;  ///< dragging Δt (T₀)
};

/// \brief The time-average window (·)▽ over dragging time (T₀).
struct AveragingOptions {
  double start = 5.0;     ///< t₀
  double duration = 5.0;  ///< T_avg
  /// Stop dragging at a steady state: once the averages of every requested output over the
  /// last whole slip period L/v̄_T differ from those of the period before by less than this
  /// (relative); the averages are then those of the last period. 0: the fixed window above.
  double steady_tolerance = 0.0;
};

/// \brief What the run must deliver (DESIGN.md §1.9): the physics is built to match.
struct OutputRequest {
  bool friction = true;           ///< k̄_m, k̄_d
  bool partitioning = true;       ///< γ̄⁽ˡ⁾ and their split
  bool temperature_jump = false;  ///< ϑ̄_c: the thermal phase and the ABP
};

/// \brief Field output (OUT/fields/<step>.h5, OUT/fields.xdmf).
struct FieldOptions {
  double interval = 0.0;  ///< T₀ between frames; 0: none
};

/// \brief When OUT/checkpoint.h5 is written (also at the end and at SIGINT/SIGTERM).
struct CheckpointOptions {
  int steps = 0;           ///< every this many nominal steps; 0: not by count
  double seconds = 300.0;  ///< after this much wall time since the last; 0: not by time
};

/// \brief The material keys of one body as the scene gives them (°C; empty: computed, see the
/// schema's help), before they become its law (Scene::materials).
struct MaterialInput {
  std::optional<double> mu_oe, kappa_oe, mu_ov, kappa_ov, eta, temperature_C;
  double alpha = 1.0e-5;
  double f_a = 1.0, f_b = 0.0;
  double theta_g_C = -50.0;
  bool damage = false;
  double damage_g_inf = 0.2;
  double damage_alpha = 0.1;
};

/// \brief The slave's material keys by default: μ_oe = 5 MPa (Table 1), the rest computed.
inline MaterialInput slave_material_defaults() {
  MaterialInput m;
  m.mu_oe = 5.0;
  return m;
}

/// \brief A validated scene. Every key has its default here (the option structs' initializers)
/// and is declared once, with its range and help, in scene_schema.cpp.
struct Scene {
  std::string name;
  std::string problem = "sliding";  ///< what `slipscale run` computes: sliding | compression
  geometry::SampleSpec sample;
  double theta0_C = 20.0;  ///< θ₀ (°C)
  /// [0] slave (μ_oe = 5 MPa, Table 1), [1] master (moduli from the slave's, DESIGN.md §1.4)
  std::array<MaterialInput, 2> material_input = {slave_material_defaults(), MaterialInput{}};
  LoadingOptions loading;
  AveragingOptions averaging;
  contact::ContactOptions contact;
  OutputRequest outputs;
  thermal::ThermalOptions thermal;  ///< used when outputs.temperature_jump
  solvers::NewtonOptions newton;
  solvers::FallbackOptions fallbacks;
  Teuchos::ParameterList linear_solver;  ///< passed to solvers::LinearSolver
  FieldOptions fields;
  CheckpointOptions checkpoint;

  // Where it came from.
  std::string origin;                          ///< the file (or what parse_scene was told)
  std::vector<std::string> overrides;          ///< the --set strings, in order
  std::map<std::string, std::string> sources;  ///< key → file | --set | default | computed

  // Derived from the keys.
  double T0 = 1.0;                                ///< T₀ = L₀/v̄_T (µs)
  std::vector<assembly::BodyMaterial> materials;  ///< [0] slave, [1] master
  Teuchos::ParameterList parameters;              ///< the whole validated scene with defaults
};

/// \brief Read, override (`key.path=value` strings, as `--set` gives them) and validate.
Scene read_scene(const std::string& path, const std::vector<std::string>& overrides = {});
/// \brief The same from YAML text (tests; `origin` names it in messages).
Scene parse_scene(const std::string& yaml_text, const std::string& origin,
                  const std::vector<std::string>& overrides = {});
/// \brief Human-readable list of every key with its type, default and allowed values.
std::string scene_schema_help();

}  // namespace slipscale::io
