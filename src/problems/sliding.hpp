#pragma once
/// \file sliding.hpp
/// \brief The micromechanical sliding test (DESIGN.md §1.3, §1.6, §1.8; paper §3, §4, §6):
/// compression ramp without slip, then dragging of the slave's outer face at v̄_T over the
/// periodically embedded master; each accepted step's mechanical phase, thermal phase (when
/// ϑ̄_c is requested) and macroscopic measures; their time averages.

#include "assembly/tpetra_types.hpp"
#include "homogenization/sliding_record.hpp"
#include "io/observer.hpp"
#include "io/scene.hpp"

namespace slipscale::problems {

using homogenization::SlidingResult;
using homogenization::SlidingStep;

/// \brief Run the sliding test of a scene. A failed step restores its start and is halved (at
/// most fallbacks.max_cutbacks times in a row, stepping::StepController), then the run stops
/// with the reason in `message`, the steps done kept. The observer (if any) sees the run start,
/// every accepted step, the loop's notes and the result.
SlidingResult run_sliding(const io::Scene& scene, Teuchos::RCP<const Comm> comm,
                          io::SlidingObserver* observer = nullptr);

}  // namespace slipscale::problems
