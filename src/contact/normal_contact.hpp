#pragma once
/// \file normal_contact.hpp
/// \brief Frictionless mortar normal contact between the slave's rough face (body 0, η = 0) and
/// the master's surface (body 1, η = 1), by the augmented Lagrangian method on the weighted gaps
/// (pure penalty with the multipliers held at zero), with the consistent tangent from nested
/// Sacado AD of the segment integrand (DESIGN.md §1.5).

#include <vector>

#include "assembly/fe_system.hpp"

namespace slipscale::contact {

/// \brief Per slave control point A: p_A = ⟨λ_A − ε g̃_A / w_A⁰⟩ (force per unit length of
/// the slave face, w_A⁰ the reference mortar weights), from the energy
/// Π = Σ_A w_A⁰/(2ε) ⟨λ_A − ε g̃_A/w_A⁰⟩²: R = −Σ_A p_A ∂g̃_A, K = Σ_active (ε/w⁰) ∂g̃∂g̃ᵀ − p ∂²g̃.
class NormalContact {
 public:
  NormalContact(const assembly::Discretization& d, Teuchos::RCP<const Map> owned_map,
                double penalty);

  /// \brief The face dofs (slave bottom row, master top row): the all-to-all graph block.
  static std::vector<GO> face_dofs(const assembly::Discretization& d);

  /// \brief Add the contact residual (and tangent) at u to the system's owned objects.
  void add(const Vector& u, assembly::FESystem& sys, Vector& R, bool with_matrix);
  /// \brief Uzawa update λ_A ← p_A; returns max |λ_new − λ_old|.
  double update_multipliers();
  const std::vector<double>& pressure() const { return pressure_; }
  /// \brief g̃_A / w_A⁰ of the last evaluation (negative: penetration).
  const std::vector<double>& normalized_gap() const { return gap_; }

 private:
  const assembly::Discretization& disc_;
  double penalty_;
  std::vector<GO> dofs_;
  Teuchos::RCP<const Map> face_map_;
  Teuchos::RCP<const Import> import_;
  std::vector<double> lambda_, weight0_, pressure_, gap_;
  std::vector<bool> active_;
};

}  // namespace slipscale::contact
