#pragma once
/// \file face_loads.hpp
/// \brief Loads on and resultants over a face of a body: the face integrals ∫N_i dx of its
/// control row, dead-load tractions (DESIGN.md §1.3: −t̄_N on the slave's outer face), the
/// same weights for a heat flux, and sums of nodal values over a face (reaction forces).

#include <vector>

#include "assembly/fe_system.hpp"
#include "geometry/face.hpp"

namespace slipscale::assembly {

/// \brief ∫ N_i dx over the period for every control point i of a face row (x = ξ, so the same
/// for both faces; Σ_i = L), by Gauss–Legendre with P + 1 points per span.
std::vector<double> face_weights(const geometry::Patch& p);

/// \brief Nodal forces of a dead-load traction (tx, ty) per unit projected length on face f of
/// body b: f_{A,c} = t_c ∫N_A dx (an owned vector of the mechanical system).
Teuchos::RCP<Vector> face_traction(const FESystem& sys, int b, geometry::Face f, double tx,
                                   double ty);

/// \brief Σ over the control points of face f of body b of component comp (of `dofs_per_node`)
/// of the owned vector v, all ranks: the resultant of the reaction forces there when v is an
/// unreduced residual.
double face_sum(const Discretization& d, const Comm& comm, const Vector& v, int b, geometry::Face f,
                int comp, int dofs_per_node = 2);

}  // namespace slipscale::assembly
