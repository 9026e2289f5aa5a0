#pragma once
/// \file resolved_scene.hpp
/// \brief The resolved scene as YAML: every key of the schema with the value the run uses and,
/// as a comment, where it came from (file, --set, default, computed from other keys). It is a
/// scene file itself: `slipscale run OUT/scene.yaml` repeats the run.

#include <string>

#include "io/scene.hpp"

namespace slipscale::io {

std::string resolved_scene_yaml(const Scene& scene, const std::string& header_comment = "");

}  // namespace slipscale::io
