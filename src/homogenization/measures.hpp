#pragma once
/// \file measures.hpp
/// \brief The macroscopic measures of one accepted step of the sliding test (DESIGN.md §1.8):
/// per unit projected length L, ⟨t∥⁽¹⁾⟩ from the reactions of the slave's outer face and k_m
/// (6.1), the dissipations ⟨𝓕⟩ and ⟨V⁽ˡ⁾⟩ and the heating terms (5.14), the contact fraction,
/// penetration and forces; and the force and power of a stabilized step.

#include "assembly/fe_system.hpp"
#include "contact/mortar_contact.hpp"
#include "homogenization/sliding_record.hpp"

namespace slipscale::homogenization {

/// \brief Measures of a step whose contact has been committed (contact.commit(dt)): R is the
/// unreduced bulk residual at the converged u (its entries on the slave's outer face are the
/// reaction forces), the body integrals are those of the last assembly at u.
StepMeasures measure_step(const assembly::FESystem& sys, const Vector& R,
                          const contact::MortarContact& contact, double pressure);

/// \brief A stabilized step's force f = c (u − u_pred): ‖f‖/scale and the power f·(u − uₙ)/Δt
/// per length L (energy the damper took out of the step).
void measure_stabilization(const Vector& u, const Vector& u_pred, const Vector& u_committed,
                           double stiffness, double scale, double dt, double L, StepMeasures& m);

}  // namespace slipscale::homogenization
