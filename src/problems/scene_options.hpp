#pragma once
/// \file scene_options.hpp
/// \brief Solver settings of a scene in the solvers' own option structs.

#include "io/scene.hpp"
#include "solvers/newton.hpp"

namespace slipscale::problems {

inline solvers::NewtonOptions newton_options(const io::Scene& scene) {
  solvers::NewtonOptions o;
  o.max_iterations = scene.newton_max_iterations;
  o.relative_tolerance = scene.newton_relative_tolerance;
  o.forcing = scene.newton_forcing;
  o.absolute_tolerance = scene.newton_absolute_tolerance;
  o.line_search = scene.newton_line_search;
  return o;
}

}  // namespace slipscale::problems
