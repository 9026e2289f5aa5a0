#pragma once
/// \file body_material.hpp
/// \brief The constitutive law of one body and the temperature at which its parameters are
/// evaluated (explicit enforcement θ̄⁽ˡ⁾, paper §4.2), and the body integrals of the pointwise
/// thermodynamic outputs.

#include "material/thermo_viscoelastic.hpp"

namespace slipscale::assembly {

struct BodyMaterial {
  material::ThermoViscoelastic law;
  double theta = 293.15;  ///< θ̄ (K)
};

/// \brief Integrals over a body's reference volume of the last assembly's point outputs.
struct BodyIntegrals {
  double viscous = 0.0;    ///< ∫ 𝒱
  double damage = 0.0;     ///< ∫ 𝒟
  double heating_e = 0.0;  ///< ∫ H_e
  double heating_v = 0.0;  ///< ∫ H_v
  double energy = 0.0;     ///< ∫ ψ (mechanical)
};

}  // namespace slipscale::assembly
