#pragma once
/// \file step_writers.hpp
/// \brief The writers that follow the sliding test's step loop (observers, rank 0 only):
/// OUT/series.csv (one row per accepted step, flushed as it goes), OUT/newton.log (the residual
/// norms of every Newton solve) and the progress line on the terminal.

#include <chrono>
#include <fstream>
#include <string>

#include "homogenization/averages.hpp"
#include "io/observer.hpp"

namespace slipscale::io {

/// \brief series.csv: the columns of homogenization::series_columns; an undefined value
/// (k_m without pressure, k_d and γ before dragging) is an empty field. Beside it
/// series_columns.csv: name, unit and meaning of every column.
class SeriesCsv : public SlidingObserver {
 public:
  /// \brief `append`: continue a restarted run's file (already truncated to its checkpoint).
  SeriesCsv(const std::string& dir, const homogenization::AveragingSetup& setup, bool thermal,
            bool append = false);
  void accepted(const homogenization::SlidingStep& s) override;
  void file_sizes(std::map<std::string, long long>& sizes) override;

 private:
  std::string path_;
  std::ofstream out_;
  homogenization::AveragingSetup setup_;
  bool header_ = false;
};

/// \brief newton.log: "step t/T0: [ ‖R‖ … ] …", one bracket per Newton solve of the step.
class NewtonLog : public SlidingObserver {
 public:
  NewtonLog(const std::string& path, double T0, bool append = false);
  void accepted(const homogenization::SlidingStep& s) override;
  void file_sizes(std::map<std::string, long long>& sizes) override;

 private:
  std::string path_;
  std::ofstream out_;
  double T0_;
};

/// \brief The run's header line and notes on stdout, and a progress line: rewritten in place on
/// a terminal (stderr), every 100 steps otherwise (stdout).
class ProgressLine : public SlidingObserver {
 public:
  ProgressLine();
  void started(const RunHeader& h) override;
  void accepted(const homogenization::SlidingStep& s) override;
  void note(const std::string& line) override;
  void finished(const homogenization::SlidingResult&) override;

 private:
  bool tty_;
  bool open_line_ = false;
  RunHeader header_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace slipscale::io
