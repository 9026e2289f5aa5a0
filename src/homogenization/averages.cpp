#include "homogenization/averages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slipscale::homogenization {

namespace {

using Sums = std::map<std::string, double>;

/// ∫ (·) dt / T over the dragging steps inside [from, to] (dragging time), with F̄, k̄_m, k̄_d.
Sums window(const std::vector<SlidingStep>& steps, const AveragingSetup& setup, double from,
            double to) {
  const double eps = 1e-9 * setup.T0;
  Sums a;
  double T = 0.0, pen = 0.0;
  for (const SlidingStep& s : steps) {
    const StepPoint& p = s.point;
    if (!p.dragging || p.t_drag - p.dt < from - eps || p.t_drag > to + eps) continue;
    const StepMeasures& m = s.measures;
    T += p.dt;
    a["t_T"] += m.t_T * p.dt;
    a["F_fric"] += m.F_fric * p.dt;
    a["V1"] += m.V1 * p.dt;
    a["V2"] += m.V2 * p.dt;
    a["He1"] += m.He1 * p.dt;
    a["Hv1"] += m.Hv1 * p.dt;
    a["He2"] += m.He2 * p.dt;
    a["Hv2"] += m.Hv2 * p.dt;
    a["contact_fraction"] += m.contact_fraction * p.dt;
    if (s.thermal) {
      a["theta_c_macro"] += s.heat.jump * p.dt;
      a["theta_c_micro"] += s.heat.contact_jump * p.dt;
      a["contact_heat"] += s.heat.contact_heat * p.dt;
      a["outflow"] += s.heat.outflow * p.dt;
    }
    pen = std::max(pen, m.max_penetration);
  }
  if (T <= 0.0) return Sums{};
  for (auto& kv : a) kv.second /= T;
  a["max_penetration"] = pen;
  const double F = a["F_fric"] + a["V1"] + a["V2"];  // (3.15)
  a["F_bar"] = F;
  a["k_m"] = a["t_T"] / setup.pressure;              // (6.1)
  a["k_d"] = F / (setup.pressure * setup.velocity);  // (6.2)
  return a;
}

/// γ̄⁽ˡ⁾ in both forms of (3.27), the split (6.4) and h̄⁽ˡ⁾ (3.26).
void partitioning(const AveragingSetup& setup, Sums& a) {
  const double F = a["F_bar"], F_reactions = a["t_T"] * setup.velocity;
  const double g1 = gamma1_local, g2 = 1.0 - gamma1_local;
  a["gamma1_F"] = g1 * a["F_fric"] / F;
  a["gamma1_V"] = a["V1"] / F;
  a["gamma2_F"] = g2 * a["F_fric"] / F;
  a["gamma2_V"] = a["V2"] / F;
  a["gamma1"] = a["gamma1_F"] + a["gamma1_V"];  // (3.27)₂, split (6.4)
  a["gamma2"] = a["gamma2_F"] + a["gamma2_V"];
  a["gamma1_reactions"] = (g1 * a["F_fric"] + a["V1"]) / F_reactions;  // (3.27)₁
  a["gamma2_reactions"] = (g2 * a["F_fric"] + a["V2"]) / F_reactions;
  if (a.count("theta_c_macro")) {
    a["h1"] = a["contact_heat"] + a["gamma1"] * F;  // (3.26)
    a["h2"] = -a["outflow"] + a["gamma2"] * F;
  }
}

void running(const std::vector<SlidingStep>& steps, const AveragingSetup& setup,
             RunningAverages& run) {
  const double t0 = setup.start, t1 = setup.start + setup.duration, eps = 1e-9 * setup.T0;
  run = RunningAverages{};
  for (double c = t0 + setup.T0; c <= t1 + eps; c += setup.T0) {
    auto w = window(steps, setup, t0, c);
    if (w.empty()) continue;
    run.t_end_over_T0.push_back(c / setup.T0);
    run.k_m.push_back(w["k_m"]);
    run.k_d.push_back(w["k_d"]);
    run.gamma1.push_back((gamma1_local * w["F_fric"] + w["V1"]) / w["F_bar"]);
    if (w.count("theta_c_macro")) run.theta_c_macro.push_back(w["theta_c_macro"]);
  }
}

}  // namespace

void average(const AveragingSetup& setup, SlidingResult& r) {
  Sums a = window(r.steps, setup, setup.start, setup.start + setup.duration);
  if (a.empty()) return;
  partitioning(setup, a);
  r.identities["k_d_vs_k_m"] = (a["k_d"] - a["k_m"]) / a["k_m"];  // (3.15)
  r.identities["gamma_sum"] = a["gamma1_reactions"] + a["gamma2_reactions"];
  if (a.count("h1")) r.identities["h_sum_vs_F"] = (a["h1"] + a["h2"] - a["F_bar"]) / a["F_bar"];
  a.erase("t_T");
  r.averages = a;
  running(r.steps, setup, r.running);
}

std::vector<std::pair<std::string, double>> step_quantities(const SlidingStep& s,
                                                            const AveragingSetup& setup) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const StepPoint& p = s.point;
  const StepMeasures& m = s.measures;
  const SolverStats& n = s.solver;
  const double F = m.F_fric + m.V1 + m.V2;
  const double g1 = gamma1_local, g2 = 1.0 - gamma1_local;
  const bool drag = p.dragging && F > 0.0;
  std::vector<std::pair<std::string, double>> row = {
      {"step", p.step},
      {"t", p.t},
      {"t_over_T0", p.t / setup.T0},
      {"pressure", p.pressure},
      {"slip", p.slip},
      {"k_m", p.pressure > 0 ? m.t_T / p.pressure : nan},
      {"k_d", p.dragging ? F / (setup.pressure * setup.velocity) : nan},
      {"F_bar", F},
      {"F_fric", m.F_fric},
      {"V1", m.V1},
      {"V2", m.V2},
      {"gamma1", drag ? (g1 * m.F_fric + m.V1) / F : nan},
      {"gamma2", drag ? (g2 * m.F_fric + m.V2) / F : nan},
      {"He1", m.He1},
      {"Hv1", m.Hv1},
      {"He2", m.He2},
      {"Hv2", m.Hv2},
      {"contact_fraction", m.contact_fraction},
      {"max_penetration", m.max_penetration},
      {"t_T", m.t_T},
      {"contact_t_T", m.contact_t_T},
      {"normal_force", m.normal_force},
      {"newton_its", n.newton_its},
      {"linear_its", n.linear_its},
      {"augmentations", n.augmentations},
      {"cutbacks", n.cutbacks},
      {"violation", n.violation},
      {"penalty_factor", n.penalty_factor},
      {"stabilization", n.stabilization},
      {"stabilization_force", m.stabilization_force},
      {"stabilization_power", m.stabilization_power}};
  if (!s.thermal) return row;
  const thermal::ThermalStep& h = s.heat;
  row.insert(row.end(), {{"theta_c_macro", h.jump},
                         {"theta_c_micro", h.contact_jump},
                         {"contact_heat", h.contact_heat},
                         {"outflow", h.outflow},
                         {"heat_balance", h.balance},
                         {"mean_theta_slave", h.mean_slave},
                         {"mean_theta_master", h.mean_master},
                         {"heat_sources", h.sources},
                         {"heat_storage", h.storage},
                         {"thermal_linear_its", h.linear_iterations}});
  return row;
}

std::map<std::string, double> published(const std::map<std::string, double>& averages,
                                        bool partitioning) {
  std::map<std::string, double> out;
  for (const auto& [k, v] : averages) {
    const bool partition = k.rfind("gamma", 0) == 0 || k == "h1" || k == "h2";
    if (partition && !partitioning) continue;
    out[k] = v;
  }
  return out;
}

}  // namespace slipscale::homogenization
