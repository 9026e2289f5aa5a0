#pragma once
/// \file mortar_point.hpp
/// \brief One mortar integration point's plain data (DESIGN.md §1.5): the slave span of its
/// segment and the master span of its closest point, copied into the kernels. Shared by the
/// mechanical evaluation (mortar_contact.cpp) and the thermal contact (thermal_contact.cpp).

namespace slipscale::contact {

/// Local variables of one point: 2 (PS + 1) + 2 (PM + 1) with degrees up to 4.
constexpr int max_local = 20;

namespace detail {

/// Everything one integration point's integrand needs, in plain numbers.
struct MortarPoint {
  double knots_s[8], knots_m[8];
  double X[max_local];  // deformed slave then master control points (x, y), images unwrapped
  int loc[max_local];   // face-dof index of each local variable
  int node[5];          // slave face control point of each slave function
  double eta, weight, xi_start, xi_old;
};

}  // namespace detail

}  // namespace slipscale::contact
