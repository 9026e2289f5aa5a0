#include "io/step_writers.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace slipscale::io {

namespace {

std::ios::openmode mode(bool append) {
  return append ? std::ios::out | std::ios::app : std::ios::out | std::ios::trunc;
}

/// The size of a file once its stream is flushed.
long long flushed_size(std::ofstream& out, const std::string& path) {
  out.flush();
  std::error_code ec;
  const auto n = std::filesystem::file_size(path, ec);
  return ec ? 0 : static_cast<long long>(n);
}

}  // namespace

SeriesCsv::SeriesCsv(const std::string& dir, const homogenization::AveragingSetup& setup,
                     bool thermal, bool append)
    : path_(dir + "/series.csv"), out_(path_, mode(append)), setup_(setup) {
  out_.precision(12);
  if (append) {
    header_ = flushed_size(out_, path_) > 0;
    return;
  }
  std::ofstream columns(dir + "/series_columns.csv");
  columns << "name,unit,meaning\n";
  for (const auto& c : homogenization::series_columns())
    if (!c.thermal || thermal) columns << c.name << "," << c.unit << ",\"" << c.meaning << "\"\n";
}

void SeriesCsv::accepted(const homogenization::SlidingStep& s) {
  const auto row = homogenization::step_quantities(s, setup_);
  if (!header_) {
    for (size_t i = 0; i < row.size(); ++i) out_ << (i ? "," : "") << row[i].first;
    out_ << "\n";
    header_ = true;
  }
  for (size_t i = 0; i < row.size(); ++i) {
    if (i) out_ << ",";
    if (std::isfinite(row[i].second)) out_ << row[i].second;
  }
  out_ << std::endl;
}

void SeriesCsv::file_sizes(std::map<std::string, long long>& sizes) {
  sizes["series.csv"] = flushed_size(out_, path_);
}

NewtonLog::NewtonLog(const std::string& path, double T0, bool append)
    : path_(path), out_(path, mode(append)), T0_(T0) {
  out_.precision(3);
  if (append) return;
  out_ << "# step t/T0: residual norms of each Newton solve (one solve per augmentation)\n";
}

void NewtonLog::file_sizes(std::map<std::string, long long>& sizes) {
  sizes["newton.log"] = flushed_size(out_, path_);
}

void NewtonLog::accepted(const homogenization::SlidingStep& s) {
  out_ << s.point.step << " " << s.point.t / T0_ << ":";
  for (const auto& solve : s.solver.residual_norms) {
    out_ << " [";
    for (double r : solve) out_ << " " << std::scientific << r;
    out_ << " ]" << std::defaultfloat;
  }
  out_ << std::endl;
}

ProgressLine::ProgressLine() : tty_(isatty(STDERR_FILENO)) {}

void ProgressLine::started(const RunHeader& h) {
  header_ = h;
  start_ = std::chrono::steady_clock::now();
  std::cout << "sliding test: " << h.dofs << " dofs, ramp " << h.ramp_steps << " steps, dragging "
            << h.drag_steps << " steps of " << h.drag_step_over_T0 << " T0, contact "
            << (h.enforcement == "penalty" ? "penalty" : "augmented Lagrangian") << " (eps_N "
            << h.penalty << ", k0 " << h.friction << ")\n";
}

void ProgressLine::accepted(const homogenization::SlidingStep& s) {
  const double el =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double done = header_.end_time > 0 ? std::min(1.0, s.point.t / header_.end_time) : 1.0;
  std::ostringstream line;
  line << std::fixed << std::setprecision(3) << "step " << s.point.step << "  t/T0 "
       << s.point.t / header_.T0 << " of " << header_.end_time / header_.T0 << "  k_m "
       << std::setprecision(4) << s.measures.k_m << "  newton " << s.solver.newton_its << " ("
       << s.solver.augmentations << " aug)  ETA " << std::setprecision(0)
       << (done > 0 ? el * (1 - done) / done : 0.0) << " s";
  if (tty_) {
    std::cerr << "\r" << line.str() << "   " << std::flush;
    open_line_ = true;
  } else if (s.point.step % 100 == 0 || done >= 1.0) {
    std::cout << line.str() << "\n";
  }
}

void ProgressLine::note(const std::string& line) {
  if (open_line_) std::cerr << "\n";
  open_line_ = false;
  std::cout << line << "\n";
}

void ProgressLine::finished(const homogenization::SlidingResult&) {
  if (open_line_) std::cerr << "\n";
  open_line_ = false;
}

}  // namespace slipscale::io
