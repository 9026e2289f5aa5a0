#include "io/results_table.hpp"

#include <iomanip>
#include <ostream>

#include "homogenization/averages.hpp"

namespace slipscale::io {

namespace {

void solver_work(const homogenization::SlidingResult& r, std::ostream& os) {
  const homogenization::SolverTotals t = homogenization::solver_totals(r);
  os << "  Newton: " << t.newton_total << " iterations, at most " << t.newton_max << " in a step; "
     << t.cutbacks << " cutbacks";
  if (t.penalty_grown_steps)
    os << "; augmented Lagrangian: penalty grown in " << t.penalty_grown_steps << " steps (up to x"
       << t.penalty_factor_max << ")";
  if (t.stabilized_steps)
    os << "; stabilized (not in equilibrium) " << t.stabilized_steps
       << " steps, stabilization work / dissipated work " << t.stabilization_work_over_dissipation;
  os << "\n  time per phase (s):";
  for (const auto& [k, v] : r.timings) os << "  " << k << " " << v << ";";
  os << "\n";
}

/// How much of the time line was modeled: the steady stop's verdict.
void time_line(const Scene& scene, const homogenization::TimeLineOutcome& tl, std::ostream& os) {
  const double T0 = scene.T0;
  if (!(tl.steady_tolerance > 0.0)) return;
  os << "  time line: ";
  if (tl.steady)
    os << "steady state after " << tl.dragged / T0 << " T0 of dragging (the last slip period's "
       << "averages within " << tl.change << " of the period before, " << tl.change_output
       << "; tolerance " << tl.steady_tolerance << "): " << tl.skipped / T0 << " T0 ("
       << tl.skipped_steps << " steps) skipped\n";
  else if (!tl.not_periodic.empty())
    os << "full (steady-state stop not applied: " << tl.not_periodic << ")\n";
  else
    os << "full: no steady state within it (last period-to-period change "
       << (tl.change < 0 ? std::string("not checked: fewer than two slip periods")
                         : std::to_string(tl.change) + ", " + tl.change_output)
       << "; tolerance " << tl.steady_tolerance << ")\n";
}

}  // namespace

void print_sliding_results(const Scene& scene, const homogenization::SlidingResult& r,
                           std::ostream& os) {
  const auto a = homogenization::published(r.averages, scene.outputs.partitioning);
  const homogenization::TimeLineOutcome& tl = r.time_line;
  os << "\nresults: scene " << scene.name << ", t_N = " << scene.loading.pressure
     << " MPa, v_T = " << scene.loading.velocity << " m/s, " << r.num_dofs << " dofs, "
     << r.wall_seconds << " s\n"
     << "  averages over t/T0 in [" << tl.window_start / scene.T0 << ", "
     << (tl.window_start + tl.window_duration) / scene.T0 << "] of dragging\n";
  time_line(scene, tl, os);
  auto row = [&](const char* label, const char* key) {
    auto it = a.find(key);
    if (it == a.end()) return;
    os << "  " << std::left << std::setw(44) << label << std::right << std::setw(14)
       << std::setprecision(6) << it->second << "\n";
  };
  row("k_m   friction from reactions (6.1)", "k_m");
  row("k_d   friction from dissipation (6.2)", "k_d");
  row("<F>   frictional dissipation (MPa m/s)", "F_fric");
  row("<V1>  slave bulk dissipation", "V1");
  row("<V2>  master bulk dissipation", "V2");
  row("gamma1 (3.27)_2, F from the dissipations", "gamma1");
  row("  gamma1_F / gamma1_V (6.4)", "gamma1_F");
  row("", "gamma1_V");
  row("gamma2", "gamma2");
  row("  gamma2_F / gamma2_V", "gamma2_F");
  row("", "gamma2_V");
  row("gamma1 (3.27)_1, F = t_T v_T from the reactions", "gamma1_reactions");
  row("gamma2 (3.27)_1", "gamma2_reactions");
  row("<He1>, <Hv1> slave heating (5.14)", "He1");
  row("", "Hv1");
  row("<He2>, <Hv2> master heating", "He2");
  row("", "Hv2");
  row("contact fraction", "contact_fraction");
  row("max penetration (um)", "max_penetration");
  row("theta_c  macroscopic jump <theta_OHP - theta_ABP>_e (4.1) (K)", "theta_c_macro");
  row("<theta_c> microscopic jump over the contact (K)", "theta_c_micro");
  row("heat conducted across the contact", "contact_heat");
  row("h1, h2 heat into slave and master (3.26)", "h1");
  row("", "h2");
  const auto& id = r.identities;
  os << "  identities: (k_d - k_m)/k_m = " << id.at("k_d_vs_k_m")
     << ", gamma1 + gamma2 (3.27)_1 - 1 = " << id.at("gamma_sum") - 1.0;
  if (id.count("h_sum_vs_F")) os << ", (h1 + h2 - F)/F = " << id.at("h_sum_vs_F");
  os << "\n";
  solver_work(r, os);
  os << std::setprecision(15) << "SUMMARY scene=" << scene.name;
  for (const char* k :
       {"k_m", "k_d", "gamma1", "contact_fraction", "theta_c_macro", "theta_c_micro"})
    if (r.averages.count(k)) os << " " << k << "=" << r.averages.at(k);
  os << "\n";
}

void print_compression_results(const Scene& scene, const problems::CompressionResult& r,
                               std::ostream& os) {
  const auto& last = r.steps.back();
  const double rel = (last.master_mean_uy - r.master_uy_uniaxial) / r.master_uy_uniaxial;
  os.precision(10);
  os << "\nresults (t_N = " << scene.loading.pressure << " MPa, " << r.num_dofs << " dofs, "
     << r.wall_seconds << " s)\n"
     << "  slave  mean outer-face displacement u_y = " << last.slave_mean_uy << "\n"
     << "  master mean surface displacement    u_y = " << last.master_mean_uy
     << "  (exact homogeneous " << r.master_uy_uniaxial << ", rel. diff " << rel << ")\n"
     << "  <V> per length: slave " << last.integrals[0].viscous / scene.sample.length << ", master "
     << last.integrals[1].viscous / scene.sample.length << "\n"
     << std::setprecision(15) << "SUMMARY scene=" << scene.name
     << " slave_uy=" << last.slave_mean_uy << " master_uy=" << last.master_mean_uy << "\n";
}

}  // namespace slipscale::io
