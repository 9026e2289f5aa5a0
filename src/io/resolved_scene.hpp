#pragma once
/// \file resolved_scene.hpp
/// \brief The resolved scene as YAML: every key of the schema with the value the run uses and,
/// as a comment, where it came from (file, --set, default, computed from other keys). It is a
/// scene file itself: `slipscale run OUT/scene.yaml` repeats the run.

#include <string>

#include "io/scene.hpp"

namespace slipscale::io {

std::string resolved_scene_yaml(const Scene& scene, const std::string& header_comment = "");

/// \brief The resolved scene's content: its YAML re-emitted without comments (what a resumed
/// case or a restart compares).
std::string scene_content(const Scene& scene);
/// \brief The same of a YAML text (a case directory's scene.yaml).
std::string yaml_content(const std::string& yaml);

}  // namespace slipscale::io
