#pragma once
/// \file compression.hpp
/// \brief The compression problem run until contact exists: each body is compressed under the
/// scene's pressure, the slave bonded by its rough face to a rigid foundation of the same shape,
/// the master (flat or rough) clamped at its outer face with the pressure on its surface.

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "assembly/tpetra_types.hpp"
#include "io/scene.hpp"

namespace slipscale::problems {

struct CompressionStep {
  double pressure = 0.0;
  int newton_iterations = 0;
  int linear_iterations = 0;
  double slave_mean_uy = 0.0;          ///< mean vertical displacement of the slave's outer face
  double master_mean_uy = 0.0;         ///< mean vertical displacement of the master's surface
  double master_uy_homogeneous = 0.0;  ///< exact value for a flat master (same time steps)
  int cutbacks = 0;                    ///< times the step was halved after a Newton failure
  std::vector<double> residual_norms;
  std::vector<assembly::BodyIntegrals> integrals;  ///< per body, at the end of the step
};

struct CompressionResult {
  bool converged = false;
  std::string message;
  std::vector<CompressionStep> steps;
  double master_uy_uniaxial = 0.0;  ///< exact uniaxial-strain value for a flat master, last step
  double wall_seconds = 0.0;
  long long num_dofs = 0;
  /// Final displacement in natural dof order (2 (body node offset + cp) + component), on every
  /// rank; filled when requested (for comparisons across rank counts and solvers).
  std::vector<double> displacement;
};

/// \brief Exact homogeneous response of a block in uniaxial strain F = diag(1, λ) under the
/// pressure history p_n with steps dt: one material point integrated with the same update as the
/// finite elements, λ_n from P₂₂ = −p_n by Newton. Returns λ_n.
std::vector<double> uniaxial_strain_history(const assembly::BodyMaterial& m,
                                            const std::vector<double>& pressures, double dt);
/// \brief One step of that history from λ_n = lam_old and the point's state (updated).
double uniaxial_strain_step(const assembly::BodyMaterial& m, double p, double dt,
                            material::ThermoViscoelastic::State& state, double lam_old);

/// \brief Ramp the pressure over scene.ramp_steps steps; Newton per step. A Newton failure
/// restores the last converged state and halves the step (pressure and time increment), at most
/// scene.newton_max_cutbacks times in a row; then the run stops with the reason, the steps done
/// so far kept. `on_step` (if given) sees every finished step as it completes (e.g. to write it).
CompressionResult run_compression(const io::Scene& scene, Teuchos::RCP<const Comm> comm,
                                  std::ostream* log, bool gather_displacement = false,
                                  const std::function<void(const CompressionStep&)>& on_step = {});

}  // namespace slipscale::problems
