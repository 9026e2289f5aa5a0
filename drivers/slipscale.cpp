// slipscale — macroscopic thermomechanical sliding-contact response of soft rough interfaces
// by space–time homogenization (Temizer 2016, JMPS).
//
// This program runs one scene. Its problem is `sliding` (default): the micromechanical test of
// DESIGN.md §1.3 and §1.6 — compression ramp, then dragging of the slave over the periodically
// embedded master with mortar frictional contact, and when the temperature jump is requested
// the thermal phase of every step — reporting the macroscopic friction coefficient (k̄_m from
// reactions, k̄_d from dissipation), the dissipation partitioning γ̄⁽ˡ⁾ and its split, the
// temperature jump ϑ̄_c, heating terms, contact fraction and penetration. Or `compression`:
// each body compressed alone, checked against the exact homogeneous response.
//
//   slipscale run drivers/scenes/default.yaml
//   slipscale run drivers/scenes/default.yaml --out /tmp/r --set loading.pressure=2.0
//   slipscale check drivers/scenes/default.yaml       (the resolved scene, nothing run)
//   mpiexec -n 2 slipscale run drivers/scenes/default.yaml
//   slipscale keys            (every scene key with its default and allowed values)
//   slipscale help run        (options, outputs, exit codes)
//
// Writes OUT/scene.yaml first (the resolved scene), OUT/summary.json (status running, then
// finished or failed), OUT/series.csv with series_columns.csv (one row per time step, flushed as
// it goes), OUT/newton.log, OUT/timings.txt and, when Python with matplotlib is found, a plot.

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>

#include <iostream>

#include "homogenization/averages.hpp"
#include "io/command_line.hpp"
#include "io/output_dir.hpp"
#include "io/resolved_scene.hpp"
#include "io/results_table.hpp"
#include "io/run_files.hpp"
#include "io/scene.hpp"
#include "io/step_writers.hpp"
#include "io/summary.hpp"
#include "problems/compression.hpp"
#include "problems/sliding.hpp"

namespace {

using slipscale::Comm;
using slipscale::io::Scene;
namespace io = slipscale::io;

/// Rank 0 prepares the output directory and writes the resolved scene and a `running`
/// summary; every rank learns whether that worked (a collective call).
bool start_outputs(const Scene& scene, const io::CommandLine& cl, const std::string& out,
                   const io::RunStatus& status, const Comm& comm) {
  int ok = 1;
  if (comm.getRank() == 0) {
    try {
      io::prepare_output_dir(out, cl.force);
      io::write_atomically(out + "/scene.yaml",
                           io::resolved_scene_yaml(scene, "the resolved scene of this run (" +
                                                              io::version_text() + ")"));
      io::write_summary(scene, status, out + "/summary.json");
    } catch (const std::exception& e) {
      std::cerr << "slipscale: " << e.what() << "\n";
      ok = 0;
    }
  }
  Teuchos::broadcast(comm, 0, Teuchos::outArg(ok));
  return ok != 0;
}

/// How a run ended (rank 0): the status for its final summary; the reason printed if it failed.
io::RunStatus ended(io::RunStatus status, bool converged, const std::string& message) {
  status.status = converged ? "finished" : "failed";
  status.failure = message;
  if (!converged) std::cerr << "slipscale: " << message << "\n";
  return status;
}

int run_compression(const Scene& scene, Teuchos::RCP<const Comm> comm, const std::string& out,
                    io::RunStatus status) {
  const bool root = comm->getRank() == 0;
  std::unique_ptr<io::CompressionWriter> writer;
  if (root)
    writer = std::make_unique<io::CompressionWriter>(out + "/series.csv",
                                                     scene.loading.ramp_time * scene.T0,
                                                     scene.loading.ramp_steps, scene.sample.length);
  auto on_step = [&](const slipscale::problems::CompressionStep& st) {
    if (writer) writer->step(st);
  };
  const auto r = slipscale::problems::run_compression(scene, comm, false, on_step);
  io::write_timings(*comm, out);
  if (!root) return r.converged ? 0 : 1;
  io::write_compression_summary(scene, ended(status, r.converged, r.message), &r,
                                out + "/summary.json");
  if (!r.converged) return 1;
  io::print_compression_results(scene, r, std::cout);
  std::cout << "outputs in " << out << "\n";
  io::plot("plot_compression.py", out, "compression.png");
  return 0;
}

int run_sliding(const Scene& scene, Teuchos::RCP<const Comm> comm, const std::string& out,
                io::RunStatus status) {
  const bool root = comm->getRank() == 0;
  // The step writers follow the loop on rank 0: series.csv and newton.log flushed step by
  // step, so a run that stops keeps what it did.
  io::Observers observers;
  std::unique_ptr<io::SeriesCsv> csv;
  std::unique_ptr<io::NewtonLog> newton_log;
  io::ProgressLine progress;
  if (root) {
    std::cout << io::modeled_lines(scene);
    const slipscale::homogenization::AveragingSetup setup{
        scene.loading.pressure, scene.loading.velocity, scene.T0, 0.0, 0.0};
    csv = std::make_unique<io::SeriesCsv>(out, setup, scene.outputs.temperature_jump);
    newton_log = std::make_unique<io::NewtonLog>(out + "/newton.log", scene.T0);
    observers.add(*csv);
    observers.add(*newton_log);
    observers.add(progress);
  }
  const auto r = slipscale::problems::run_sliding(scene, comm, &observers);
  io::write_timings(*comm, out);
  if (!root) return r.converged ? 0 : 1;
  io::write_sliding_summary(scene, ended(status, r.converged, r.message), &r,
                            out + "/summary.json");
  if (!r.converged) return 1;
  io::print_sliding_results(scene, r, std::cout);
  for (const std::string& w : io::sliding_warnings(r)) std::cout << "warning: " << w << "\n";
  std::cout << "outputs in " << out << "\n";
  io::plot("plot_sliding.py", out, "sliding.png");
  return 0;
}

}  // namespace

int main(int argc, char* argv[]) {
  // 1. Parse the command line (before MPI/Kokkos, so a bad call does no work).
  io::CommandLine cl;
  try {
    cl = io::parse_command_line(argc, argv);
  } catch (const io::UsageError& e) {
    std::cerr << "slipscale: " << e.what() << " (see 'slipscale help')\n";
    return 2;
  }
  if (cl.command == "help") {
    std::cout << io::help_text(cl.topic);
    return 0;
  }
  if (cl.command == "version") {
    std::cout << io::version_text() << "\n";
    return 0;
  }
  if (cl.command == "keys") {
    std::cout << "scene keys:\n" << io::scene_schema_help();
    return 0;
  }
  // 2. MPI and Kokkos.
  Tpetra::ScopeGuard guard(&argc, &argv);
  auto comm = Tpetra::getDefaultComm();
  const bool root = comm->getRank() == 0;
  // 3. Read and validate the scene: errors end here, before any work or output.
  Scene scene;
  try {
    scene = io::read_scene(cl.scene, cl.sets);
  } catch (const io::SceneError& e) {
    if (root) std::cerr << "slipscale: " << e.what() << "\n";
    return 1;
  }
  if (cl.command == "check") {
    if (root) std::cout << io::resolved_scene_yaml(scene, "scene '" + scene.name + "': valid");
    return 0;
  }
  // 4. The output directory, checked before any work: the resolved scene and a `running`
  //    summary first.
  const std::string out = cl.out.empty() ? io::default_output_dir(scene.name, cl.sets) : cl.out;
  io::RunStatus status;
  status.ranks = comm->getSize();
  status.started_utc = io::utc_now();
  if (!start_outputs(scene, cl, out, status, *comm)) return 1;
  if (root)
    std::cout << "slipscale: scene '" << scene.name << "' (" << scene.problem << "), "
              << comm->getSize() << " rank(s), Kokkos " << slipscale::ExecSpace::name() << " x"
              << slipscale::ExecSpace().concurrency() << ", outputs in " << out << "\n";
  // 5. Run the problem; its writers follow it; the summary, results and plots at the end.
  try {
    return scene.problem == "sliding" ? run_sliding(scene, comm, out, status)
                                      : run_compression(scene, comm, out, status);
  } catch (const std::exception& e) {
    if (root) {
      std::cerr << "\nslipscale: run failed: " << e.what() << "\n";
      status.status = "failed";
      status.failure = e.what();
      try {
        io::write_summary(scene, status, out + "/summary.json");
      } catch (const std::exception&) {  // the reason is printed; the summary stays `running`
      }
    }
    return 1;
  }
}
