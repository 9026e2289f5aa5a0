#pragma once
/// \file compression.hpp
/// \brief The compression problem run until contact exists: each body is compressed under the
/// scene's pressure, the slave bonded by its rough face to a rigid foundation of the same shape,
/// the master (flat or rough) clamped at its outer face with the pressure on its surface.

#include <functional>
#include <string>
#include <vector>

#include "assembly/tpetra_types.hpp"
#include "io/scene.hpp"
#include "problems/compression_record.hpp"

namespace slipscale::problems {

/// \brief Exact homogeneous response of a block in uniaxial strain F = diag(1, λ) under the
/// pressure history p_n with steps dt: one material point integrated with the same update as the
/// finite elements, λ_n from P₂₂ = −p_n by Newton. Returns λ_n.
std::vector<double> uniaxial_strain_history(const assembly::BodyMaterial& m,
                                            const std::vector<double>& pressures, double dt);
/// \brief One step of that history from λ_n = lam_old and the point's state (updated).
double uniaxial_strain_step(const assembly::BodyMaterial& m, double p, double dt,
                            material::ThermoViscoelastic::State& state, double lam_old);

/// \brief Ramp the pressure over loading.ramp_steps steps; Newton per step. A Newton failure
/// restores the last converged state and halves the step (pressure and time increment), at most
/// fallbacks.max_cutbacks times in a row (stepping::StepController); then the run stops with
/// the reason, the steps done so far kept. `on_step` (if given) sees every finished step as it
/// completes (the output writers).
CompressionResult run_compression(const io::Scene& scene, Teuchos::RCP<const Comm> comm,
                                  bool gather_displacement = false,
                                  const std::function<void(const CompressionStep&)>& on_step = {});

}  // namespace slipscale::problems
