#pragma once
/// \file face.hpp
/// \brief The faces of a patch and which of them the sample's bodies meet at (DESIGN.md §1.2):
/// the slave (body 0, upper) carries its rough surface on its bottom face, the master (body 1,
/// lower) on its top face; the other face of each body is its outer face, where the boundary
/// conditions of §1.3 act.

namespace slipscale::geometry {

/// \brief A face of a patch: η = 0 (bottom) or η = 1 (top).
enum class Face { bottom = 0, top = 1 };

/// \brief The bodies of the sample.
enum Body : int { slave = 0, master = 1 };

/// \brief The name of body b in scene keys and outputs.
constexpr const char* body_name(int b) {
  return b == slave ? "slave" : "master";
}

/// \brief The face of body b that touches the other body.
constexpr Face contact_face(int b) {
  return b == slave ? Face::bottom : Face::top;
}
/// \brief The face of body b away from the interface (loads, prescribed motion, heat flux).
constexpr Face outer_face(int b) {
  return b == slave ? Face::top : Face::bottom;
}

}  // namespace slipscale::geometry
