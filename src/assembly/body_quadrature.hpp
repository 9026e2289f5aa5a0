#pragma once
/// \file body_quadrature.hpp
/// \brief Geometric factors of one body at its quadrature points, computed once per run and
/// stored in Kokkos views for the assembly kernels.

#include <Kokkos_Core.hpp>
#include <functional>

#include "assembly/discretization.hpp"

namespace slipscale::assembly {

/// \brief Basis values, reference gradients, weights and coordinates at every quadrature point
/// of the elements of one body that this rank assembles. Element-local index `l` runs over
/// those elements; `elements(l)` is the global element id.
struct BodyQuadrature {
  int body = 0;
  int degree = 1;
  int num_basis = 4;                   ///< (P+1)²
  int points = 4;                      ///< quadrature points per element
  Kokkos::View<int*> elements;         ///< (l)
  Kokkos::View<int**> nodes;           ///< (l, A) global nodes
  Kokkos::View<double***> N;           ///< (l, q, A)
  Kokkos::View<double****> dNdX;       ///< (l, q, A, J)
  Kokkos::View<double**> weight;       ///< (l, q) Gauss weight × det J
  Kokkos::View<double***> X;           ///< (l, q, J) reference coordinates
  Kokkos::View<double***> body_force;  ///< (l, q, i); extent 0 when there is none
  int num_elements() const { return static_cast<int>(elements.extent(0)); }
};

/// \brief Build the quadrature data of body b with `points_per_direction` Gauss points per
/// parametric direction (default P+1).
BodyQuadrature build_body_quadrature(const Discretization& d, int b, int points_per_direction = 0);

/// \brief Set the body force at every quadrature point from b(X, Y) -> (b_x, b_y).
void set_body_force(BodyQuadrature& q, const std::function<void(double, double, double*)>& force);

}  // namespace slipscale::assembly
