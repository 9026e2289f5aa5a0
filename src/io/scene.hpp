#pragma once
/// \file scene.hpp
/// \brief YAML scene files: validated against a schema (unknown keys, wrong types and
/// out-of-range values are errors naming the key, the value and what is allowed), defaults
/// filled in, converted to a Teuchos::ParameterList and to the typed Scene.

#include <Teuchos_ParameterList.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "assembly/body_material.hpp"
#include "contact/contact_options.hpp"
#include "geometry/sample.hpp"
#include "thermal/thermal_options.hpp"

namespace slipscale::io {

/// \brief Any problem with a scene file; the message names the key, value and what is allowed.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief A validated scene.
struct Scene {
  std::string name;
  std::string problem;  ///< what `slipscale run` computes
  geometry::SampleSpec sample;
  std::vector<assembly::BodyMaterial> materials;  ///< [0] slave, [1] master
  double pressure = 1.0;                          ///< t̄_N (MPa)
  double velocity = 10.0;                         ///< v̄_T (m/s)
  double T0 = 1.0;                                ///< T₀ = L₀/v̄_T (µs)
  double ramp_time = 1.0;                         ///< duration of the compression ramp (µs)
  int ramp_steps = 20;
  double drag_time = 10.0;        ///< dragging time (µs)
  double time_step = 0.01;        ///< dragging Δt (µs)
  double average_start = 5.0;     ///< t₀ of the averages, dragging time (µs)
  double average_duration = 5.0;  ///< T_avg (µs)
  contact::ContactOptions contact;
  thermal::ThermalOptions thermal;  ///< used when want_temperature_jump
  bool want_friction = true, want_partitioning = true, want_temperature_jump = false;
  Teuchos::ParameterList linear_solver;  ///< passed to solvers::LinearSolver
  int newton_max_iterations = 25;
  double newton_relative_tolerance = 1e-10;
  double newton_absolute_tolerance = 1e-12;
  bool newton_line_search = true;
  int newton_max_cutbacks = 4;
  int newton_continuation_iterations = 300;  ///< pseudo-transient fallback at the smallest step
  double newton_stabilization = 1e-3;        ///< first stabilization factor (last resort); 0 = off
  double newton_max_stabilization = 1.0;
  double newton_forcing = 0.0;        ///< inexact Newton: η_k = min(1e-6, forcing ‖R_k‖/scale)
  Teuchos::ParameterList parameters;  ///< the whole validated scene with defaults
};

/// \brief Read, override (`key.path=value` strings, as `--set` gives them) and validate.
Scene read_scene(const std::string& path, const std::vector<std::string>& overrides = {});
/// \brief The same from YAML text (tests; `origin` names it in messages).
Scene parse_scene(const std::string& yaml_text, const std::string& origin,
                  const std::vector<std::string>& overrides = {});
/// \brief Human-readable list of every key with its type, default and allowed values.
std::string scene_schema_help();

}  // namespace slipscale::io
