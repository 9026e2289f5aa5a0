#pragma once
/// \file scene_validator.hpp
/// \brief YAML → Teuchos::ParameterList against the scene schema: types, ranges and allowed
/// values checked, unknown keys refused, defaults filled in (io/ internal).

#include <Teuchos_ParameterList.hpp>
#include <string>

namespace YAML {
class Node;
}

namespace slipscale::io {

/// \brief Walk the YAML mapping `root` into `pl` (every error a SceneError naming `origin`, the
/// key, the value and what is allowed), then fill in the default of every key not given.
void validate_scene(const YAML::Node& root, const std::string& origin, Teuchos::ParameterList& pl);

}  // namespace slipscale::io
