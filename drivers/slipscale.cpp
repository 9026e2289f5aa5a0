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

#include <Tpetra_Core.hpp>

#include <iostream>

#include "io/command_line.hpp"
#include "io/output_dir.hpp"
#include "io/resolved_scene.hpp"
#include "io/scene.hpp"
#include "runner/run_scene.hpp"
#include "study/sweep.hpp"
#include "util/blas_threads.hpp"

namespace io = slipscale::io;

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
  // 2. MPI and Kokkos; one BLAS thread (util/blas_threads.hpp).
  Tpetra::ScopeGuard guard(&argc, &argv);
  slipscale::util::limit_blas_threads();
  auto comm = Tpetra::getDefaultComm();
  const bool root = comm->getRank() == 0;
  if (cl.command == "sweep") return slipscale::study::sweep_main(cl, comm);
  // 3. Read and validate the scene: errors end here, before any work or output.
  io::Scene scene;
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
  // 4. Run it into its output directory (checked before any work): the resolved scene and a
  //    `running` summary first, the writers following the run, the results and plots at the end.
  slipscale::runner::RunOptions opt;
  opt.out = !cl.restart.empty() ? cl.restart
            : cl.out.empty()    ? io::default_output_dir(scene.name, cl.sets)
                                : cl.out;
  opt.force = cl.force;
  opt.restart = !cl.restart.empty();
  opt.profile = cl.profile;
  opt.header = "the resolved scene of this run (" + io::version_text() + ")";
  return slipscale::runner::run_scene(scene, comm, opt);
}
