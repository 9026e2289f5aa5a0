#pragma once
/// \file sweep.hpp
/// \brief `slipscale sweep STUDY.yaml` (docs/studies.md): the cases of a study run on MPI
/// sub-communicators of ranks_per_case ranks, each group taking the next case from a shared
/// counter (MPI one-sided fetch-and-add) as it finishes one; resumable (finished cases of the
/// same resolved scene are skipped), failure-isolated (a failed case is recorded, the rest go
/// on); DIR/study.csv gathers every case's summary.

#include <Teuchos_Comm.hpp>
#include <Teuchos_RCP.hpp>

#include "io/command_line.hpp"

namespace slipscale::study {

/// \brief The sweep command, collective over comm. Exit status: 0 every case finished, 1 a
/// case failed or the study is invalid.
int sweep_main(const io::CommandLine& cl, Teuchos::RCP<const Teuchos::Comm<int>> comm);

}  // namespace slipscale::study
