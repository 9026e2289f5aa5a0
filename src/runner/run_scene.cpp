/// \file run_scene.cpp
/// \brief One scene run into its output directory: the problem, the writers that follow it and
/// the end-of-run files.
#include "runner/run_scene.hpp"

#include "assembly/tpetra_types.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "homogenization/averages.hpp"
#include "io/checkpoint.hpp"
#include "io/output_dir.hpp"
#include "io/resolved_scene.hpp"
#include "io/results_table.hpp"
#include "io/run_files.hpp"
#include "io/step_writers.hpp"
#include "io/summary.hpp"
#include "problems/compression.hpp"
#include "problems/field_frames.hpp"
#include "problems/sliding.hpp"
#include "util/profile.hpp"
#include "util/raw_mpi.hpp"
#include "util/stop_signal.hpp"

namespace slipscale::runner {

namespace {

using io::Scene;
using CommPtr = Teuchos::RCP<const Teuchos::Comm<int>>;

/// Rank 0 prepares the output directory and writes the resolved scene and a `running`
/// summary; every rank learns whether that worked (a collective call).
bool start_outputs(const Scene& scene, const RunOptions& opt, const io::RunStatus& status,
                   const Teuchos::Comm<int>& comm) {
  int ok = 1;
  if (comm.getRank() == 0) {
    try {
      io::prepare_output_dir(opt.out, opt.force);
      io::write_atomically(opt.out + "/scene.yaml", io::resolved_scene_yaml(scene, opt.header));
      io::write_summary(scene, status, opt.out + "/summary.json");
    } catch (const std::exception& e) {
      std::cerr << "slipscale: " << e.what() << "\n";
      ok = 0;
    }
  }
  Teuchos::broadcast(comm, 0, Teuchos::outArg(ok));
  return ok != 0;
}

/// How a run ended (rank 0): the status for its final summary; the reason printed if it failed.
io::RunStatus ended(io::RunStatus status, bool converged, const std::string& message, bool console,
                    bool interrupted = false) {
  status.status = converged ? "finished" : interrupted ? "interrupted" : "failed";
  status.failure = message;
  if (!converged && console) std::cerr << "slipscale: " << message << "\n";
  return status;
}

/// Where the results table goes: stdout, or OUT/results.txt.
class ResultsStream {
 public:
  ResultsStream(const RunOptions& opt) {
    if (!opt.console) file_.open(opt.out + "/results.txt");
  }
  std::ostream& get() { return file_.is_open() ? file_ : std::cout; }

 private:
  std::ofstream file_;
};

/// On the console, where the outputs are and the plot of them (drivers/`script`).
int shown(const RunOptions& opt, const char* script, const char* png) {
  if (!opt.console) return 0;
  std::cout << "outputs in " << opt.out << "\n";
  io::plot(script, opt.out, png);
  return 0;
}

int run_compression(const Scene& scene, CommPtr comm, const RunOptions& opt, io::RunStatus status) {
  const bool root = comm->getRank() == 0;
  std::unique_ptr<io::CompressionWriter> writer;
  if (root)
    writer = std::make_unique<io::CompressionWriter>(opt.out + "/series.csv",
                                                     scene.loading.ramp_time * scene.T0,
                                                     scene.loading.ramp_steps, scene.sample.length);
  auto on_step = [&](const problems::CompressionStep& st) {
    if (writer) writer->step(st);
  };
  const auto r = problems::run_compression(scene, comm, false, on_step);
  io::write_timings(*comm, opt.out);
  io::write_profile(*comm, opt.out, opt.profile && opt.console);
  status.peak_rss_mb = util::peak_rss_mb(*comm);
  if (!root) return r.converged ? 0 : 1;
  io::write_compression_summary(scene, ended(status, r.converged, r.message, opt.console), &r,
                                opt.out + "/summary.json");
  if (!r.converged) return 1;
  ResultsStream results(opt);
  io::print_compression_results(scene, r, results.get());
  return shown(opt, "plot_compression.py", "compression.png");
}

/// One run of the sliding test; the step writers follow the loop on rank 0: series.csv and
/// newton.log flushed step by step, so a run that stops keeps what it did. Checkpoints go to
/// OUT/checkpoint.h5, field frames to OUT/fields/ when the scene asks for them.
homogenization::SlidingResult sliding_once(const Scene& scene, CommPtr comm, const RunOptions& opt,
                                           const io::CheckpointData* restart = nullptr) {
  io::Observers observers;
  std::unique_ptr<io::SeriesCsv> csv;
  std::unique_ptr<io::NewtonLog> newton_log;
  io::ProgressLine progress;
  const bool append = restart != nullptr;
  if (comm->getRank() == 0) {
    const homogenization::AveragingSetup setup{scene.loading.pressure, scene.loading.velocity,
                                               scene.T0, 0.0, 0.0};
    csv = std::make_unique<io::SeriesCsv>(opt.out, setup, scene.outputs.temperature_jump, append);
    newton_log = std::make_unique<io::NewtonLog>(opt.out + "/newton.log", scene.T0, append);
    observers.add(*csv);
    observers.add(*newton_log);
    if (opt.console) observers.add(progress);
  }
  problems::RunControl control;
  control.checkpoint = io::checkpoint_path(opt.out);
  control.scene_content = io::scene_content(scene);
  control.restart = restart;
  std::unique_ptr<problems::FieldFrames> fields;
  if (scene.fields.interval > 0.0) {
    fields = std::make_unique<problems::FieldFrames>(scene, comm, opt.out, restart);
    control.fields = fields.get();
  }
  return problems::run_sliding(scene, comm, &observers, control);
}

/// The self-consistent temperature jump (paper §4.3): with h̄ᶜ given, θ̄⁽¹⁾ = θ̄⁽²⁾ + ϑ̄_c
/// depends on the result. Whole runs from ϑ̄_c = 0, each with θ̄⁽¹⁾ from the one before (the
/// scene re-read with material.slave.temperature_C set), until ϑ̄_c changes by less than the
/// tolerance; the last run's outputs stay.
homogenization::SlidingResult self_consistent(const Scene& scene, CommPtr comm,
                                              const RunOptions& opt, io::RunStatus& status) {
  const double theta2_C = scene.materials[1].theta - 273.15;
  const auto& th = scene.thermal;
  double jump = 0.0;
  homogenization::SlidingResult r;
  for (int k = 1; k <= th.self_consistent_iterations; ++k) {
    std::vector<std::string> sets = scene.overrides;
    std::ostringstream t;
    t.precision(17);
    t << theta2_C + jump;
    sets.push_back("thermal.self_consistent_tolerance=0");
    sets.push_back("material.slave.temperature_C=" + t.str());
    if (opt.console && comm->getRank() == 0)
      std::cout << "self-consistent run " << k << ": theta1 = theta2 + " << jump << " K\n";
    r = sliding_once(io::read_scene(scene.origin, sets), comm, opt);
    if (!r.converged) return r;
    const double next = r.averages.at("theta_c_macro");
    status.self_consistent_jumps.push_back(next);
    const bool done = std::abs(next - jump) < th.self_consistent_tolerance;
    jump = next;
    if (done) {
      status.self_consistent_converged = true;
      return r;
    }
  }
  r.converged = false;
  r.message = "self-consistent temperature jump: no convergence in " +
              std::to_string(th.self_consistent_iterations) + " runs (last change " +
              std::to_string(status.self_consistent_jumps.size() > 1
                                 ? status.self_consistent_jumps.back() -
                                       status.self_consistent_jumps.end()[-2]
                                 : jump) +
              " K, tolerance " + std::to_string(th.self_consistent_tolerance) + " K)";
  return r;
}

int run_sliding(const Scene& scene, CommPtr comm, const RunOptions& opt, io::RunStatus status,
                const io::CheckpointData* restart) {
  const bool root = comm->getRank() == 0;
  if (root && opt.console) std::cout << io::modeled_lines(scene);
  util::catch_stop_signals();
  const auto r = scene.thermal.self_consistent_tolerance > 0.0
                     ? self_consistent(scene, comm, opt, status)
                     : sliding_once(scene, comm, opt, restart);
  io::write_timings(*comm, opt.out);
  io::write_profile(*comm, opt.out, opt.profile && opt.console);
  status.peak_rss_mb = util::peak_rss_mb(*comm);
  const int failed = r.interrupted ? 128 + util::stop_signal() : 1;
  if (!root) return r.converged ? 0 : failed;
  io::write_sliding_summary(scene,
                            ended(status, r.converged, r.message, opt.console, r.interrupted), &r,
                            opt.out + "/summary.json");
  if (!r.converged) return failed;
  ResultsStream results(opt);
  if (!status.self_consistent_jumps.empty()) {
    results.get() << "self-consistent theta_c: " << status.self_consistent_jumps.size()
                  << " runs, theta_c_macro per run:";
    for (double j : status.self_consistent_jumps) results.get() << " " << j;
    results.get() << " K\n";
  }
  io::print_sliding_results(scene, r, results.get());
  results.get() << "  peak memory (resident, largest rank): " << status.peak_rss_mb << " MB\n";
  for (const std::string& w : io::sliding_warnings(r)) results.get() << "warning: " << w << "\n";
  return shown(opt, "plot_sliding.py", "sliding.png");
}

/// A restart's checkpoint, read and checked (collective), and the step files cut back to it
/// (rank 0); null, with the reason on stderr, when it cannot be used: nothing is written then.
std::unique_ptr<io::CheckpointData> restart_point(const Scene& scene, const RunOptions& opt,
                                                  const Teuchos::Comm<int>& comm) {
  std::string refused;
  if (scene.problem != "sliding")
    refused =
        "--restart: only the sliding test writes checkpoints (this scene: " + scene.problem + ")";
  else if (scene.thermal.self_consistent_tolerance > 0.0)
    refused = "--restart: not with the self-consistent iteration (whole runs; rerun it)";
  std::unique_ptr<io::CheckpointData> c;
  if (refused.empty()) {
    try {
      c = std::make_unique<io::CheckpointData>(io::read_checkpoint(
          util::raw_mpi(comm), io::checkpoint_path(opt.out), io::scene_content(scene)));
    } catch (const std::exception& e) {
      refused = e.what();
    }
  }
  // The step files must be there, at least as long as at the checkpoint (rank 0 checks).
  if (refused.empty() && comm.getRank() == 0)
    for (const auto& [name, size] : c->file_sizes) {
      std::error_code ec;
      const auto now = std::filesystem::file_size(opt.out + "/" + name, ec);
      if (ec || now < static_cast<std::uintmax_t>(size))
        refused = "--restart: '" + opt.out + "/" + name + "' is " +
                  (ec ? "missing" : "shorter than at the checkpoint") +
                  ": the directory does not hold the run the checkpoint was written in";
    }
  int ok = refused.empty() ? 1 : 0;
  Teuchos::broadcast(comm, 0, Teuchos::outArg(ok));
  if (!ok) {
    if (comm.getRank() == 0) std::cerr << "slipscale: " << refused << "\n";
    return nullptr;
  }
  if (comm.getRank() == 0)
    for (const auto& [name, size] : c->file_sizes)
      std::filesystem::resize_file(opt.out + "/" + name, static_cast<std::uintmax_t>(size));
  return c;
}

}  // namespace

int run_scene(const Scene& scene, CommPtr comm, const RunOptions& opt) {
  const bool root = comm->getRank() == 0;
  util::start_profile();
  io::RunStatus status;
  status.ranks = comm->getSize();
  status.started_utc = io::utc_now();
  std::unique_ptr<io::CheckpointData> restart;
  if (opt.restart) {
    restart = restart_point(scene, opt, *comm);
    if (!restart) return 1;
    status.restarted_after_steps.push_back(restart->steps);
    if (root) io::write_summary(scene, status, opt.out + "/summary.json");
  } else if (!start_outputs(scene, opt, status, *comm)) {
    return 1;
  }
  if (root && opt.console)
    std::cout << "slipscale: scene '" << scene.name << "' (" << scene.problem << "), "
              << comm->getSize() << " rank(s), Kokkos " << ExecSpace::name() << " x"
              << ExecSpace().concurrency() << ", outputs in " << opt.out << "\n";
  try {
    return scene.problem == "sliding" ? run_sliding(scene, comm, opt, status, restart.get())
                                      : run_compression(scene, comm, opt, status);
  } catch (const std::exception& e) {
    if (root) {
      if (opt.console) std::cerr << "\nslipscale: run failed: " << e.what() << "\n";
      status.status = "failed";
      status.failure = e.what();
      try {
        io::write_summary(scene, status, opt.out + "/summary.json");
      } catch (const std::exception&) {  // the reason is printed; the summary stays `running`
      }
    }
    return 1;
  }
}

}  // namespace slipscale::runner
