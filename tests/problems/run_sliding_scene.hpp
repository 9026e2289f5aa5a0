#pragma once
// Test helper: run the sliding test of a scene given as YAML text, expecting it to converge.
#include <gtest/gtest.h>

#include <string>

#include "problems/sliding.hpp"

namespace slipscale::testing {

inline problems::SlidingResult run_sliding_yaml(const std::string& yaml) {
  auto comm = Tpetra::getDefaultComm();
  const auto scene = io::parse_scene(yaml, "test.yaml");
  auto r = problems::run_sliding(scene, comm, nullptr);
  EXPECT_TRUE(r.converged) << r.message;
  return r;
}

}  // namespace slipscale::testing
