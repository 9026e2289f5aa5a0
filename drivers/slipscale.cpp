// slipscale — macroscopic thermomechanical sliding-contact response of soft rough interfaces
// by space–time homogenization (Temizer 2016, JMPS).
//
// This program runs one scene. Until contact exists (the next issues), the scene's problem is
// `compression`: each body of the two-body sample is compressed by the scene's pressure, the
// slave bonded at its rough face to a rigid foundation of the same shape, the master clamped
// at its outer face; the master's response is checked against the exact homogeneous
// (uniaxial-strain) response of one material point integrated with the same time steps.
//
//   slipscale run drivers/scenes/default.yaml
//   slipscale run drivers/scenes/default.yaml --out /tmp/r --set loading.pressure=2.0
//   mpiexec -n 2 slipscale run drivers/scenes/default.yaml --set solver.linear.type=Belos
//   slipscale keys            (every scene key with its default and allowed values)
//
// Writes OUT/series.csv (one row per load step), OUT/summary.json, OUT/timings.txt and, when
// Python with matplotlib is found, OUT/compression.png. OUT defaults to results/<scene name>.

#include <Teuchos_StackedTimer.hpp>
#include <Teuchos_TimeMonitor.hpp>
#include <Tpetra_Core.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/scene.hpp"
#include "problems/compression.hpp"

namespace {

int usage(std::ostream& os) {
  os << "usage: slipscale run SCENE.yaml [--out DIR] [--set key=value ...]\n"
        "       slipscale keys\n";
  return 2;
}

}  // namespace

int main(int argc, char* argv[]) {
  namespace fs = std::filesystem;
  using slipscale::io::SceneError;
  // 1. Parse the command line (before MPI/Kokkos, so a bad call does no work).
  if (argc >= 2 && std::string(argv[1]) == "keys") {
    std::cout << "scene keys:\n" << slipscale::io::scene_schema_help();
    return 0;
  }
  if (argc < 3 || std::string(argv[1]) != "run") return usage(std::cerr);
  const std::string scene_path = argv[2];
  std::string out_dir;
  std::vector<std::string> sets;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      out_dir = argv[++i];
    else if (a == "--set" && i + 1 < argc)
      sets.push_back(argv[++i]);
    else
      return usage(std::cerr);
  }

  // 2. MPI and Kokkos.
  Tpetra::ScopeGuard guard(&argc, &argv);
  auto comm = Tpetra::getDefaultComm();
  const bool root = comm->getRank() == 0;

  // 3. Read and validate the scene: errors end here, before any work or output.
  slipscale::io::Scene scene;
  try {
    scene = slipscale::io::read_scene(scene_path, sets);
  } catch (const SceneError& e) {
    if (root) std::cerr << "slipscale: " << e.what() << "\n";
    return 1;
  }
  if (out_dir.empty()) out_dir = "results/" + scene.name;
  if (root) {
    std::cout << "slipscale: scene '" << scene.name << "' (" << scene.problem << "), "
              << comm->getSize() << " rank(s), Kokkos " << slipscale::ExecSpace::name() << " x"
              << slipscale::ExecSpace().concurrency() << "\n";
  }

  // 4. Build the samples, assemble, solve the load ramp; series.csv is written (and flushed)
  //    step by step, so a run that stops keeps what it did.
  if (root) fs::create_directories(out_dir);
  std::ofstream csv;
  const double L = scene.sample.length;
  if (root) {
    csv.open(out_dir + "/series.csv");
    csv << "step,t,pressure,newton_its,linear_its,cutbacks,slave_mean_uy,master_mean_uy,"
           "master_uy_homogeneous,V1,V2,He1,Hv1,He2,Hv2\n";
    csv.precision(12);
  }
  int step = 0;
  auto write_step = [&](const slipscale::problems::CompressionStep& st) {
    ++step;
    if (!root) return;
    csv << step << "," << step * scene.ramp_time / scene.ramp_steps << "," << st.pressure << ","
        << st.newton_iterations << "," << st.linear_iterations << "," << st.cutbacks << ","
        << st.slave_mean_uy << "," << st.master_mean_uy << "," << st.master_uy_homogeneous << ","
        << st.integrals[0].viscous / L << "," << st.integrals[1].viscous / L << ","
        << st.integrals[0].heating_e / L << "," << st.integrals[0].heating_v / L << ","
        << st.integrals[1].heating_e / L << "," << st.integrals[1].heating_v / L << std::endl;
  };
  slipscale::problems::CompressionResult res;
  try {
    res = slipscale::problems::run_compression(scene, comm, root ? &std::cout : nullptr, false,
                                               write_step);
  } catch (const std::exception& e) {
    if (root) std::cerr << "slipscale: run failed: " << e.what() << "\n";
    return 1;
  }

  // 5. Write outputs (rank 0).
  if (root) {
    nlohmann::json j;
    j["scene"] = scene.name;
    j["problem"] = scene.problem;
    nlohmann::json bodies = nlohmann::json::array();
    for (size_t b = 0; b < scene.materials.size(); ++b) {
      const auto& m = scene.materials[b];
      bodies.push_back({{"body", b == 0 ? "slave" : "master"},
                        {"viscous", m.law.viscous()},
                        {"damage", m.law.damage},
                        {"theta_K", m.theta},
                        {"state", m.law.has_state() ? "C_v^-1 and damage maxima per point"
                                                    : "none (elastic, undamaged)"}});
    }
    j["modeled"] = {
        {"mechanics", "finite-strain thermo-viscoelasticity with damage (DESIGN.md §1.4)"},
        {"bodies", bodies},
        {"skipped",
         {{"contact", "not implemented yet: bodies compressed separately"},
          {"thermal", "not implemented yet"}}}};
    const auto& last =
        res.steps.empty() ? slipscale::problems::CompressionStep{} : res.steps.back();
    // Body integrals per unit projected length L at the end of the ramp.
    nlohmann::json per_body = nlohmann::json::array();
    for (const auto& I : last.integrals) {
      const double L = scene.sample.length;
      per_body.push_back({{"V", I.viscous / L},
                          {"D", I.damage / L},
                          {"He", I.heating_e / L},
                          {"Hv", I.heating_v / L},
                          {"psi", I.energy / L}});
    }
    j["results"] = {{"pressure", last.pressure},
                    {"body_integrals_per_length", per_body},
                    {"slave_mean_uy", last.slave_mean_uy},
                    {"master_mean_uy", last.master_mean_uy},
                    {"master_uy_uniaxial_exact", res.master_uy_uniaxial},
                    {"dofs", res.num_dofs}};
    j["converged"] = res.converged;
    if (!res.converged) j["failure"] = res.message;
    j["wall_seconds"] = res.wall_seconds;
    std::ofstream(out_dir + "/summary.json") << j.dump(2) << "\n";
  }
  {
    std::ostringstream timings;
    Teuchos::TimeMonitor::summarize(comm.ptr(), timings, false, true, false);
    if (root) std::ofstream(out_dir + "/timings.txt") << timings.str();
  }
  if (!res.converged) {
    if (root) std::cerr << "slipscale: " << res.message << "\n";
    return 1;
  }
  if (root) {
    const double rel =
        (res.steps.back().master_mean_uy - res.master_uy_uniaxial) / res.master_uy_uniaxial;
    std::cout.precision(10);
    std::cout << "\nresults (t_N = " << scene.pressure << " MPa, " << res.num_dofs << " dofs, "
              << res.wall_seconds << " s)\n"
              << "  slave  mean outer-face displacement u_y = " << res.steps.back().slave_mean_uy
              << "\n"
              << "  master mean surface displacement    u_y = " << res.steps.back().master_mean_uy
              << "  (exact homogeneous " << res.master_uy_uniaxial << ", rel. diff " << rel << ")\n"
              << "  <V> per length: slave "
              << res.steps.back().integrals[0].viscous / scene.sample.length << ", master "
              << res.steps.back().integrals[1].viscous / scene.sample.length << "\n"
              << std::setprecision(15) << "SUMMARY scene=" << scene.name
              << " slave_uy=" << res.steps.back().slave_mean_uy
              << " master_uy=" << res.steps.back().master_mean_uy << "\n"
              << "outputs in " << out_dir << "\n";
#ifdef SLIPSCALE_PYTHON
    const std::string cmd = std::string(SLIPSCALE_PYTHON) + " " + SLIPSCALE_PLOT_SCRIPT + " " +
                            out_dir + " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0)
      std::cout << "plot: " << out_dir << "/compression.png\n";
    else
      std::cout << "plot: skipped (" << SLIPSCALE_PYTHON << " could not run the plot script)\n";
#endif
  }
  return 0;
}
