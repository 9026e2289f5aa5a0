#pragma once
// Test helpers: the coarse default sample as YAML text; run the sliding test of a scene given as
// YAML text, expecting it to converge.
#include <gtest/gtest.h>

#include <string>

#include "problems/sliding.hpp"

namespace slipscale::testing {

/// \brief The dragging time, averaging start and duration (T₀) and the steady-stop tolerance.
struct Drag {
  double time = 3.0, start = 1.5, duration = 1.5, steady_tolerance = 0.0;
};

/// \brief A coarse version of the default sample (cubic, 8 × 5 elements per body, viscoelastic
/// bodies, unilateral roughness, Δt = 0.02 T₀) with friction k0; `contact` more contact keys,
/// `extra` more YAML lines.
inline std::string coarse_default(double k0, Drag drag = {}, const std::string& contact = "",
                                  const std::string& extra = "") {
  return R"(
roughness: {type: unilateral}
sample:
  slave:  {degree: 3, elements: [8, 5]}
  master: {degree: 3, elements: [8, 5]}
loading: {ramp_steps: 10, drag_time: )" +
         std::to_string(drag.time) + R"(, time_step: 0.02}
averaging: {start: )" +
         std::to_string(drag.start) + ", duration: " + std::to_string(drag.duration) +
         ", steady_tolerance: " + std::to_string(drag.steady_tolerance) + R"(}
contact: {friction: )" +
         std::to_string(k0) + (contact.empty() ? "" : ", " + contact) + R"(}
solver: {newton: {relative_tolerance: 1.0e-8}}
)" + extra;
}

inline problems::SlidingResult run_sliding_yaml(const std::string& yaml) {
  auto comm = Tpetra::getDefaultComm();
  const auto scene = io::parse_scene(yaml, "test.yaml");
  auto r = problems::run_sliding(scene, comm, nullptr);
  EXPECT_TRUE(r.converged) << r.message;
  return r;
}

}  // namespace slipscale::testing
