#pragma once
/// \file checkpoint.hpp
/// \brief OUT/checkpoint.h5: everything a sliding run needs to continue exactly, written
/// collectively by every rank (parallel HDF5) and atomically (a temporary file, flushed to
/// disk, then renamed), so that a kill at any moment leaves the last good checkpoint.
///
/// Layout: attributes on "/" (format, scene content, ranks, next nominal step, accepted steps,
/// time, wall seconds, output file sizes, code version); per state section a dataset of the
/// ranks' blocks one after the other with its "_sizes"; "/checksum" the FNV-1a hash of each
/// rank's blocks (two 32-bit halves), checked when read.

#include <mpi.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace slipscale::io {

/// \brief A checkpoint cannot be used; the message names the file and why.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CheckpointData {
  std::string scene;          ///< the resolved scene's content (io::scene_content)
  int ranks = 1;              ///< the communicator's size it was written with
  long long next_step = 1;    ///< the nominal step to continue with
  long long steps = 0;        ///< accepted steps so far
  double time = 0.0;          ///< time reached (µs)
  double wall_seconds = 0.0;  ///< wall time spent so far
  std::map<std::string, long long> file_sizes;  ///< output files (rank 0's) at this point
  /// This rank's state, by section name (the same names on every rank).
  std::map<std::string, std::vector<double>> sections;
};

/// \brief The checkpoint file of a run's output directory.
std::string checkpoint_path(const std::string& dir);

/// \brief Write atomically (collective over comm). Throws CheckpointError.
void write_checkpoint(MPI_Comm comm, const std::string& path, const CheckpointData& data);

/// \brief Read and check against the run that wants to continue (collective): refused, with
/// CheckpointError naming the reason, when the file is missing, truncated or not a checkpoint,
/// was written for another scene or with another number of ranks, or fails its checksum.
CheckpointData read_checkpoint(MPI_Comm comm, const std::string& path,
                               const std::string& scene_content);

/// \brief Whether `path` holds a readable checkpoint of this scene written by `ranks` ranks
/// (this process alone reads it: a sweep's leader deciding whether a case resumes).
bool checkpoint_matches(const std::string& path, const std::string& scene_content, int ranks);

}  // namespace slipscale::io
