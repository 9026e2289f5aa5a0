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
//   mpiexec -n 2 slipscale run drivers/scenes/default.yaml
//   slipscale keys            (every scene key with its default and allowed values)
//
// Writes OUT/series.csv (one row per time step, flushed as it goes), OUT/summary.json,
// OUT/newton.log (residual norms of every Newton solve), OUT/timings.txt and, when Python with
// matplotlib is found, a plot. OUT defaults to results/<scene name>.

#include <Tpetra_Core.hpp>

#include <filesystem>
#include <iostream>

#include "homogenization/averages.hpp"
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

struct CommandLine {
  std::string command, scene_path, out_dir;
  std::vector<std::string> sets;
};

int usage(std::ostream& os) {
  os << "usage: slipscale run SCENE.yaml [--out DIR] [--set key=value ...]\n"
        "       slipscale keys\n";
  return 2;
}

/// `run SCENE [--out DIR] [--set k=v]...` or `keys`; false on a malformed call.
bool parse(int argc, char* argv[], CommandLine& cl) {
  if (argc < 2) return false;
  cl.command = argv[1];
  if (cl.command == "keys") return argc == 2;
  if (cl.command != "run" || argc < 3) return false;
  cl.scene_path = argv[2];
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      cl.out_dir = argv[++i];
    else if (a == "--set" && i + 1 < argc)
      cl.sets.push_back(argv[++i]);
    else
      return false;
  }
  return true;
}

int run_compression(const Scene& scene, Teuchos::RCP<const Comm> comm, const std::string& out) {
  namespace io = slipscale::io;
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
  if (root) io::write_compression_summary(scene, r, out + "/summary.json");
  io::write_timings(*comm, out);
  if (!r.converged) {
    if (root) std::cerr << "slipscale: " << r.message << "\n";
    return 1;
  }
  if (root) {
    io::print_compression_results(scene, r, std::cout);
    std::cout << "outputs in " << out << "\n";
    io::plot("plot_compression.py", out, "compression.png");
  }
  return 0;
}

int run_sliding(const Scene& scene, Teuchos::RCP<const Comm> comm, const std::string& out) {
  namespace io = slipscale::io;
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
    csv = std::make_unique<io::SeriesCsv>(out + "/series.csv", setup);
    newton_log = std::make_unique<io::NewtonLog>(out + "/newton.log", scene.T0);
    observers.add(*csv);
    observers.add(*newton_log);
    observers.add(progress);
  }
  const auto r = slipscale::problems::run_sliding(scene, comm, &observers);
  io::write_timings(*comm, out);
  if (!root) return r.converged ? 0 : 1;
  io::write_sliding_summary(scene, r, comm->getSize(), out + "/summary.json");
  if (!r.converged) {
    std::cerr << "slipscale: " << r.message << "\n";
    return 1;
  }
  io::print_sliding_results(scene, r, std::cout);
  std::cout << "outputs in " << out << "\n";
  io::plot("plot_sliding.py", out, "sliding.png");
  return 0;
}

}  // namespace

int main(int argc, char* argv[]) {
  // 1. Parse the command line (before MPI/Kokkos, so a bad call does no work).
  CommandLine cl;
  if (!parse(argc, argv, cl)) return usage(std::cerr);
  if (cl.command == "keys") {
    std::cout << "scene keys:\n" << slipscale::io::scene_schema_help();
    return 0;
  }
  // 2. MPI and Kokkos.
  Tpetra::ScopeGuard guard(&argc, &argv);
  auto comm = Tpetra::getDefaultComm();
  const bool root = comm->getRank() == 0;
  // 3. Read and validate the scene: errors end here, before any work or output.
  Scene scene;
  try {
    scene = slipscale::io::read_scene(cl.scene_path, cl.sets);
  } catch (const slipscale::io::SceneError& e) {
    if (root) std::cerr << "slipscale: " << e.what() << "\n";
    return 1;
  }
  const std::string out = cl.out_dir.empty() ? "results/" + scene.name : cl.out_dir;
  if (root) {
    std::filesystem::create_directories(out);
    std::cout << "slipscale: scene '" << scene.name << "' (" << scene.problem << "), "
              << comm->getSize() << " rank(s), Kokkos " << slipscale::ExecSpace::name() << " x"
              << slipscale::ExecSpace().concurrency() << "\n";
  }
  // 4. Run the problem; its writers follow it; 5. summary, results and plots at the end.
  try {
    return scene.problem == "sliding" ? run_sliding(scene, comm, out)
                                      : run_compression(scene, comm, out);
  } catch (const std::exception& e) {
    if (root) std::cerr << "\nslipscale: run failed: " << e.what() << "\n";
    return 1;
  }
}
