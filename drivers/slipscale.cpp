// slipscale — macroscopic thermomechanical sliding-contact response of soft rough interfaces
// by space–time homogenization (Temizer 2016, JMPS).
//
// This program runs one scene. Its problem is `sliding` (default): the purely mechanical
// micromechanical test of DESIGN.md §1.3/§1.6 step 1 — compression ramp, then dragging of the
// slave over the periodically embedded master with mortar frictional contact — reporting the
// macroscopic friction coefficient (k̄_m from reactions, k̄_d from dissipation), the dissipation
// partitioning γ̄⁽ˡ⁾ and its split, heating terms, contact fraction and penetration. Or
// `compression`: each body compressed alone, checked against the exact homogeneous response.
//
//   slipscale run drivers/scenes/default.yaml
//   slipscale run drivers/scenes/default.yaml --out /tmp/r --set loading.pressure=2.0
//   mpiexec -n 2 slipscale run drivers/scenes/default.yaml
//   slipscale keys            (every scene key with its default and allowed values)
//
// Writes OUT/series.csv (one row per time step, flushed as it goes), OUT/summary.json,
// OUT/newton.log (residual norms of every Newton solve), OUT/timings.txt and, when Python with
// matplotlib is found, a plot. OUT defaults to results/<scene name>.

#include <unistd.h>
#include <Teuchos_StackedTimer.hpp>
#include <Teuchos_TimeMonitor.hpp>
#include <Tpetra_Core.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/scene.hpp"
#include "problems/compression.hpp"
#include "problems/sliding.hpp"

namespace {

int usage(std::ostream& os) {
  os << "usage: slipscale run SCENE.yaml [--out DIR] [--set key=value ...]\n"
        "       slipscale keys\n";
  return 2;
}

/// What summary.json's `modeled.bodies` says of each body.
nlohmann::json bodies_json(const slipscale::io::Scene& scene) {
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
  return bodies;
}

/// The Teuchos timers of the run into OUT_DIR/timings.txt (a collective call).
void write_timings(const slipscale::Comm& comm, const std::string& out_dir) {
  std::ostringstream timings;
  Teuchos::TimeMonitor::summarize(Teuchos::ptrFromRef(comm), timings, false, true, false);
  if (comm.getRank() == 0) std::ofstream(out_dir + "/timings.txt") << timings.str();
}

/// Run a plot script of drivers/ on OUT_DIR with the Python that has matplotlib, if found.
void plot(const char* script, const std::string& out_dir, const char* png) {
#ifdef SLIPSCALE_PYTHON
  const std::string cmd = std::string(SLIPSCALE_PYTHON) + " " + SLIPSCALE_PLOT_DIR + "/" + script +
                          " " + out_dir + " > /dev/null 2>&1";
  if (std::system(cmd.c_str()) == 0)
    std::cout << "plot: " << out_dir << "/" << png << "\n";
  else
    std::cout << "plot: skipped (" << SLIPSCALE_PYTHON << " could not run the plot script)\n";
#else
  (void)script, (void)out_dir, (void)png;
#endif
}

int run_compression_scene(const slipscale::io::Scene& scene,
                          Teuchos::RCP<const slipscale::Comm> comm, const std::string& out_dir) {
  namespace fs = std::filesystem;
  const bool root = comm->getRank() == 0;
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
    const nlohmann::json bodies = bodies_json(scene);
    j["modeled"] = {
        {"mechanics", "finite-strain thermo-viscoelasticity with damage (DESIGN.md §1.4)"},
        {"bodies", bodies},
        {"skipped",
         {{"contact", "not implemented yet: bodies compressed separately"},
          {"thermal", "not part of the compression check (problem: sliding has it)"}}}};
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
  write_timings(*comm, out_dir);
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
    plot("plot_compression.py", out_dir, "compression.png");
  }
  return 0;
}

/// The sliding test: progress on a terminal, series.csv and newton.log as it goes, then
/// summary.json, the results table and the plot.
int run_sliding_scene(const slipscale::io::Scene& scene, Teuchos::RCP<const slipscale::Comm> comm,
                      const std::string& out_dir) {
  namespace fs = std::filesystem;
  using slipscale::problems::SlidingStep;
  const bool root = comm->getRank() == 0;
  if (root) fs::create_directories(out_dir);
  std::ofstream csv, nlog;
  const bool tty = isatty(STDERR_FILENO);
  const int total_steps =
      scene.ramp_steps +
      (scene.drag_time > 0 ? static_cast<int>(std::lround(scene.drag_time / scene.time_step)) : 0);
  if (root) {
    if (scene.want_temperature_jump)
      std::cout << "modeled: mechanical phase, then each step the thermal phase (stationary "
                   "conduction on the frozen configuration, contact conductance k_c p^a) with "
                   "the accompanying bar problem (outputs requested: friction"
                << (scene.want_partitioning ? ", partitioning" : "")
                << ", temperature_jump; h_c = " << scene.thermal.heat_flux
                << " into the slave, DESIGN.md §1.6)\n";
    else
      std::cout << "modeled: mechanical phase only (outputs requested: friction"
                << (scene.want_partitioning ? ", partitioning" : "")
                << "); thermal phase and accompanying bar problem skipped: no temperature output "
                   "requested (DESIGN.md §1.9, paper §4.3)\n";
    for (int b = 0; b < 2; ++b) {
      const auto& m = scene.materials[b].law;
      std::cout << "  " << (b == 0 ? "slave " : "master") << ": "
                << (m.viscous() ? "viscoelastic" : "elastic (no viscous state)")
                << (m.damage ? ", damage" : ", no damage state") << "\n";
    }
    csv.open(out_dir + "/series.csv");
    csv.precision(12);
    nlog.open(out_dir + "/newton.log");
    nlog << "# step t/T0: residual norms of each Newton solve (one solve per augmentation)\n";
    nlog.precision(3);
  }
  const auto start = std::chrono::steady_clock::now();
  auto on_step = [&](const SlidingStep& st) {
    if (!root) return;
    const auto row = slipscale::problems::step_row(st, scene);
    if (st.step == 1) {
      for (size_t i = 0; i < row.size(); ++i) csv << (i ? "," : "") << row[i].first;
      csv << "\n";
    }
    for (size_t i = 0; i < row.size(); ++i) csv << (i ? "," : "") << row[i].second;
    csv << std::endl;
    nlog << st.step << " " << st.t / scene.T0 << ":";
    for (const auto& solve : st.residual_norms) {
      nlog << " [";
      for (double r : solve) nlog << " " << std::scientific << r;
      nlog << " ]" << std::defaultfloat;
    }
    nlog << "\n";
    const double el =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double done = std::min(1.0, st.t / (scene.ramp_time + scene.drag_time));
    std::ostringstream line;
    line << std::fixed << std::setprecision(3) << "step " << st.step << "/" << total_steps
         << "  t/T0 " << st.t / scene.T0 << "  k_m " << std::setprecision(4) << st.k_m
         << "  newton " << st.newton_its << " (" << st.augmentations << " aug)  ETA "
         << std::setprecision(0) << (done > 0 ? el * (1 - done) / done : 0.0) << " s";
    if (tty)
      std::cerr << "\r" << line.str() << "   " << std::flush;
    else if (st.step % 100 == 0 || st.step == total_steps)
      std::cout << line.str() << "\n";
  };
  slipscale::problems::SlidingResult res;
  try {
    res = slipscale::problems::run_sliding(scene, comm, root ? &std::cout : nullptr, on_step);
  } catch (const std::exception& e) {
    if (root) std::cerr << "\nslipscale: run failed: " << e.what() << "\n";
    return 1;
  }
  if (root && tty) std::cerr << "\n";
  write_timings(*comm, out_dir);
  if (!root) return res.converged ? 0 : 1;
  // summary.json (DESIGN.md §4): a quantity that was not modeled is absent.
  nlohmann::json j;
  j["scene"] = scene.name;
  j["problem"] = scene.problem;
  const nlohmann::json bodies = bodies_json(scene);
  const auto& co = scene.contact;
  j["modeled"] = {
      {"mechanical_phase", "finite-strain thermo-viscoelastic bodies, mortar frictional contact"},
      {"bodies", bodies},
      {"contact",
       {{"enforcement", co.enforcement == slipscale::contact::Enforcement::penalty
                            ? "penalty"
                            : "augmented_lagrangian"},
        {"penalty", co.penalty},
        {"tangential_penalty", co.tangential_penalty > 0 ? co.tangential_penalty : co.penalty},
        {"friction_k0", co.friction},
        {"tolerance", co.tolerance}}},
  };
  if (scene.want_temperature_jump) {
    const auto& th = scene.thermal;
    j["modeled"]["thermal_phase"] = {
        {"kind", "stationary conduction on the frozen deformed configuration, ABP + OHP"},
        {"k_theta0", th.k_theta0},
        {"k_theta1", th.k_theta1},
        {"k_c", th.k_c},
        {"exponent", th.exponent},
        {"heat_flux", th.heat_flux},
        {"signs",
         "h_c > 0 flows from the slave into the master; jump = theta_slave - "
         "theta_master"}};
  } else {
    j["modeled"]["skipped"] = {
        {"thermal_phase",
         "no temperature output requested: mechanical phase only (DESIGN.md §1.9, paper §4.3)"}};
  }
  nlohmann::json avg;
  for (const auto& [k, v] : res.averages) {
    const bool partition = k.rfind("gamma", 0) == 0;
    if (partition && !scene.want_partitioning) continue;
    avg[k] = v;
  }
  j["averages"] = avg;
  j["averaging_window_T0"] = {scene.average_start / scene.T0,
                              (scene.average_start + scene.average_duration) / scene.T0};
  j["identities"] = res.identities;
  nlohmann::json run;
  run["t_end_over_T0"] = res.running_times;
  run["k_m"] = res.running_k_m;
  run["k_d"] = res.running_k_d;
  if (scene.want_partitioning) run["gamma1"] = res.running_gamma1;
  if (!res.running_jump.empty()) {
    run["theta_c"] = res.running_jump;
    const size_t n = res.running_jump.size();
    if (n >= 2)
      run["theta_c_last_T0_relative_change"] =
          (res.running_jump[n - 1] - res.running_jump[n - 2]) / res.running_jump[n - 1];
  }
  if (res.running_k_m.size() >= 2) {
    const size_t n = res.running_k_m.size();
    run["k_m_last_T0_relative_change"] =
        (res.running_k_m[n - 1] - res.running_k_m[n - 2]) / res.running_k_m[n - 1];
  }
  j["running_average"] = run;
  int max_newton = 0, total_newton = 0, total_linear = 0, cutbacks = 0, grown = 0, stabilized = 0;
  double max_factor = 1.0, stabilization_work = 0.0, dissipated = 0.0;
  for (const auto& st : res.steps) {
    grown += st.penalty_factor > 1.0;
    stabilized += st.stabilization > 0.0;
    stabilization_work += st.stabilization_power * st.dt;
    if (st.dragging) dissipated += (st.F_fric + st.V1 + st.V2) * st.dt;
    max_factor = std::max(max_factor, st.penalty_factor);
    max_newton = std::max(max_newton, st.newton_its);
    total_newton += st.newton_its;
    total_linear += st.linear_its;
    cutbacks += st.cutbacks;
  }
  j["iterations"] = {{"steps", res.steps.size()},
                     {"newton_total", total_newton},
                     {"newton_max_per_step", max_newton},
                     {"linear_total", total_linear},
                     {"cutbacks", cutbacks},
                     {"penalty_grown_steps", grown},
                     {"penalty_factor_max", max_factor},
                     {"stabilized_steps", stabilized},
                     {"stabilization_work_over_dissipation",
                      dissipated > 0 ? stabilization_work / dissipated : 0.0}};
  j["timings"] = res.timings;
  j["wall_seconds"] = res.wall_seconds;
  j["dofs"] = res.num_dofs;
  j["ranks"] = comm->getSize();
  j["converged"] = res.converged;
  if (!res.converged) j["failure"] = res.message;
  std::ofstream(out_dir + "/summary.json") << j.dump(2) << "\n";
  if (!res.converged) {
    std::cerr << "slipscale: " << res.message << "\n";
    return 1;
  }
  // The results table.
  std::cout << "\nresults: scene " << scene.name << ", t_N = " << scene.pressure
            << " MPa, v_T = " << scene.velocity << " m/s, " << res.num_dofs << " dofs, "
            << res.wall_seconds << " s\n"
            << "  averages over t/T0 in [" << scene.average_start / scene.T0 << ", "
            << (scene.average_start + scene.average_duration) / scene.T0 << "] of dragging\n";
  auto row = [&](const char* label, const char* key) {
    auto it = res.averages.find(key);
    if (it == res.averages.end()) return;
    if (std::string(key).rfind("gamma", 0) == 0 && !scene.want_partitioning) return;
    std::cout << "  " << std::left << std::setw(44) << label << std::right << std::setw(14)
              << std::setprecision(6) << it->second << "\n";
  };
  row("k_m   friction from reactions (6.1)", "k_m");
  row("k_d   friction from dissipation (6.2)", "k_d");
  row("<F>   frictional dissipation (MPa m/s)", "F_fric");
  row("<V1>  slave bulk dissipation", "V1");
  row("<V2>  master bulk dissipation", "V2");
  row("gamma1 (3.27)", "gamma1");
  row("  gamma1_F / gamma1_V (6.4)", "gamma1_F");
  row("", "gamma1_V");
  row("gamma2", "gamma2");
  row("  gamma2_F / gamma2_V", "gamma2_F");
  row("", "gamma2_V");
  row("<He1>, <Hv1> slave heating (5.14)", "He1");
  row("", "Hv1");
  row("<He2>, <Hv2> master heating", "He2");
  row("", "Hv2");
  row("contact fraction", "contact_fraction");
  row("max penetration (um)", "max_penetration");
  row("theta_c  macroscopic jump <theta_OHP - theta_ABP>_e (K)", "theta_c");
  row("<theta_c> microscopic jump over the contact (K)", "contact_jump");
  row("heat conducted across the contact", "contact_heat");
  std::cout << "  identities: (k_d - k_m)/k_m = " << res.identities["k_d_vs_k_m"]
            << ", gamma1 + gamma2 - 1 = " << res.identities["gamma_sum"] - 1.0;
  if (res.identities.count("heat_flux_sum"))
    std::cout << ", (h1 + h2 - F)/F = " << res.identities["heat_flux_sum"];
  std::cout << "\n"
            << "  Newton: " << total_newton << " iterations, at most " << max_newton
            << " in a step; " << cutbacks << " cutbacks";
  if (grown)
    std::cout << "; augmented Lagrangian: penalty grown in " << grown << " steps (up to x"
              << max_factor << ")";
  if (stabilized)
    std::cout << "; stabilized (not in equilibrium) " << stabilized
              << " steps, stabilization work / dissipated work "
              << (dissipated > 0 ? stabilization_work / dissipated : 0.0);
  std::cout << "\n  time per phase (s):";
  for (const auto& [k, v] : res.timings) std::cout << "  " << k << " " << v << ";";
  std::cout << "\n"
            << std::setprecision(15) << "SUMMARY scene=" << scene.name
            << " k_m=" << res.averages["k_m"] << " k_d=" << res.averages["k_d"]
            << " gamma1=" << res.averages["gamma1"]
            << " contact_fraction=" << res.averages["contact_fraction"];
  if (res.averages.count("theta_c"))
    std::cout << " theta_c=" << res.averages["theta_c"]
              << " contact_jump=" << res.averages["contact_jump"];
  std::cout << "\n"
            << "outputs in " << out_dir << "\n";
  plot("plot_sliding.py", out_dir, "sliding.png");
  return 0;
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

  const int rc = scene.problem == "sliding" ? run_sliding_scene(scene, comm, out_dir)
                                            : run_compression_scene(scene, comm, out_dir);
  return rc;
}
