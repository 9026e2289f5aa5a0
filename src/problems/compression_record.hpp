#pragma once
/// \file compression_record.hpp
/// \brief What the compression problem records per load step and for the run (plain data, no
/// Tpetra: the output writers of io/ read it).

#include <string>
#include <vector>

#include "assembly/body_material.hpp"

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

}  // namespace slipscale::problems
