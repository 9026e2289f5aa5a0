#pragma once
/// \file sliding.hpp
/// \brief The micromechanical sliding test (DESIGN.md §1.3, §1.6, §1.8; paper §3, §4, §6):
/// compression ramp without slip, then dragging of the slave's outer face at v̄_T over the
/// periodically embedded master; each accepted step's mechanical phase, thermal phase (when
/// ϑ̄_c is requested) and macroscopic measures; their time averages.

#include <string>

#include "assembly/tpetra_types.hpp"
#include "homogenization/sliding_record.hpp"
#include "io/checkpoint.hpp"
#include "io/observer.hpp"
#include "io/scene.hpp"

namespace slipscale::problems {

using homogenization::SlidingResult;
using homogenization::SlidingStep;

class FieldFrames;

/// \brief What a run keeps beside its results (none by default): checkpoints to continue from
/// (scene.checkpoint says when; always at the end and at SIGINT/SIGTERM once
/// util::catch_stop_signals is in effect) and field frames (scene.fields).
struct RunControl {
  std::string checkpoint;                       ///< the checkpoint file; "" none
  std::string scene_content;                    ///< the scene it records (io::scene_content)
  const io::CheckpointData* restart = nullptr;  ///< continue from this checkpoint
  FieldFrames* fields = nullptr;                ///< field output; none when null
};

/// \brief Run the sliding test of a scene. A failed step restores its start and is halved (at
/// most fallbacks.max_cutbacks times in a row, stepping::StepController), then the run stops
/// with the reason in `message`, the steps done kept. The observer (if any) sees the run start,
/// every accepted step, the loop's notes and the result.
SlidingResult run_sliding(const io::Scene& scene, Teuchos::RCP<const Comm> comm,
                          io::SlidingObserver* observer = nullptr, const RunControl& control = {});

}  // namespace slipscale::problems
