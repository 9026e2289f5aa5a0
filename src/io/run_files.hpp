#pragma once
/// \file run_files.hpp
/// \brief The rest of a run's output directory: OUT/timings.txt (the Teuchos timer table, a
/// collective call), the plots drawn by drivers/ scripts, and the compression ramp's
/// series.csv and log table.

#include <fstream>
#include <string>

#include <Teuchos_Comm.hpp>
#include "problems/compression_record.hpp"

namespace slipscale::io {

/// \brief The Teuchos timers of the run into dir/timings.txt (collective; rank 0 writes).
void write_timings(const Teuchos::Comm<int>& comm, const std::string& dir);
/// \brief DIR/profile.txt: the tree of the run's timers (util/profile.hpp, collective), also
/// on stdout when `print` (run --profile).
void write_profile(const Teuchos::Comm<int>& comm, const std::string& dir, bool print);

/// \brief Run drivers/`script` on dir with the Python that has matplotlib (found at configure
/// time); says on stdout where the plot is, or that it was skipped.
void plot(const std::string& script, const std::string& dir, const std::string& png);

/// \brief The compression ramp's series.csv (one row per load step, flushed) and its log table
/// on stdout.
class CompressionWriter {
 public:
  CompressionWriter(const std::string& path, double ramp_time, int ramp_steps, double length);
  void step(const problems::CompressionStep& st);

 private:
  std::ofstream csv_;
  double ramp_time_, L_;
  int steps_, step_ = 0;
};

}  // namespace slipscale::io
