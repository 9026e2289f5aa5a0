#pragma once
/// \file run_scene.hpp
/// \brief One scene run into its output directory (DESIGN.md §4), for `slipscale run` and for
/// each case of `slipscale sweep`: OUT/scene.yaml (the resolved scene) and a `running`
/// OUT/summary.json first, then OUT/series.csv with series_columns.csv (flushed step by step),
/// OUT/newton.log, OUT/timings.txt and the final summary (finished or failed, with the reason).

#include <Teuchos_Comm.hpp>
#include <Teuchos_RCP.hpp>

#include <string>

#include "io/scene.hpp"

namespace slipscale::runner {

struct RunOptions {
  std::string out;      ///< the output directory
  bool force = false;   ///< reuse a directory that holds an earlier run's outputs
  bool console = true;  ///< progress, results and warnings on stdout and the plot drawn; else
                        ///< the results table and warnings into OUT/results.txt, nothing shown
  std::string header;   ///< the first line of OUT/scene.yaml
  /// Continue the sliding run in `out` from OUT/checkpoint.h5 (`run --restart OUT`): refused
  /// unless it was written for this scene with as many ranks; series.csv and newton.log are cut
  /// back to the checkpoint and continued.
  bool restart = false;
  bool profile = false;  ///< the timer tree on stdout at the end (OUT/profile.txt always)
};

/// \brief How a run ended: 0 finished, 1 failed (the reason in OUT/summary.json and, on the
/// console, on stderr), 130 or 143 stopped by SIGINT or SIGTERM after writing a checkpoint
/// (status "interrupted"). Collective over comm; rank 0 writes.
int run_scene(const io::Scene& scene, Teuchos::RCP<const Teuchos::Comm<int>> comm,
              const RunOptions& opt);

}  // namespace slipscale::runner
