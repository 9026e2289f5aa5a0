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
      a["conducting_fraction"] += s.heat.contact_fraction * p.dt;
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

std::map<std::string, double> window_averages(const std::vector<SlidingStep>& steps,
                                              const AveragingSetup& setup, double from, double to) {
  Sums a = window(steps, setup, from, to);
  if (!a.empty()) partitioning(setup, a);
  return a;
}

void average(const AveragingSetup& setup, SlidingResult& r) {
  Sums a = window_averages(r.steps, setup, setup.start, setup.start + setup.duration);
  if (a.empty()) return;
  r.identities["k_d_vs_k_m"] = (a["k_d"] - a["k_m"]) / a["k_m"];  // (3.15)
  r.identities["gamma_sum"] = a["gamma1_reactions"] + a["gamma2_reactions"];
  if (a.count("h1")) r.identities["h_sum_vs_F"] = (a["h1"] + a["h2"] - a["F_bar"]) / a["F_bar"];
  a.erase("t_T");
  r.averages = a;
  running(r.steps, setup, r.running);
}

const std::vector<SeriesColumn>& series_columns() {
  using S = SlidingStep;
  using A = AveragingSetup;
  static const double nan = std::numeric_limits<double>::quiet_NaN();
  auto F = [](const S& s) { return s.measures.F_fric + s.measures.V1 + s.measures.V2; };
  auto gamma = [F](const S& s, double g, double V) {
    return s.point.dragging && F(s) > 0.0 ? (g * s.measures.F_fric + V) / F(s) : nan;
  };
  static const std::vector<SeriesColumn> columns = {
      {"step", "1", "accepted step", [](const S& s, const A&) { return s.point.step; }},
      {"t", "us", "time since the start of the compression ramp",
       [](const S& s, const A&) { return s.point.t; }},
      {"t_over_T0", "1", "t / T0, T0 = L0 / v_T",
       [](const S& s, const A& a) { return s.point.t / a.T0; }},
      {"pressure", "MPa", "applied pressure t_N (ramped, then constant)",
       [](const S& s, const A&) { return s.point.pressure; }},
      {"slip", "um", "imposed slip v_T (t - ramp time) of the slave's outer face",
       [](const S& s, const A&) { return s.point.slip; }},
      {"k_m", "1",
       "friction coefficient from the reactions t_T / t_N (6.1); empty without pressure",
       [](const S& s, const A&) {
         return s.point.pressure > 0 ? s.measures.t_T / s.point.pressure : nan;
       }},
      {"k_d", "1",
       "friction coefficient from the dissipation F / (t_N v_T) (6.2); empty before dragging",
       [F](const S& s, const A& a) {
         return s.point.dragging ? F(s) / (a.pressure * a.velocity) : nan;
       }},
      {"F_bar", "MPa m/s", "total dissipation per projected length <F> + <V1> + <V2> (3.15)",
       [F](const S& s, const A&) { return F(s); }},
      {"F_fric", "MPa m/s", "frictional dissipation per projected length <F>",
       [](const S& s, const A&) { return s.measures.F_fric; }},
      {"V1", "MPa m/s", "slave bulk (viscous + damage) dissipation per projected length",
       [](const S& s, const A&) { return s.measures.V1; }},
      {"V2", "MPa m/s", "master bulk (viscous + damage) dissipation per projected length",
       [](const S& s, const A&) { return s.measures.V2; }},
      {"gamma1", "1", "slave share of the dissipation (3.27), empty before dragging",
       [gamma](const S& s, const A&) { return gamma(s, gamma1_local, s.measures.V1); }},
      {"gamma2", "1", "master share of the dissipation (3.27), empty before dragging",
       [gamma](const S& s, const A&) { return gamma(s, 1.0 - gamma1_local, s.measures.V2); }},
      {"He1", "MPa m/s", "slave elastic heating term (5.14) per projected length",
       [](const S& s, const A&) { return s.measures.He1; }},
      {"Hv1", "MPa m/s", "slave viscous heating term (5.14) per projected length",
       [](const S& s, const A&) { return s.measures.Hv1; }},
      {"He2", "MPa m/s", "master elastic heating term (5.14) per projected length",
       [](const S& s, const A&) { return s.measures.He2; }},
      {"Hv2", "MPa m/s", "master viscous heating term (5.14) per projected length",
       [](const S& s, const A&) { return s.measures.Hv2; }},
      {"contact_fraction", "1", "active share of the slave's reference arc length (control points)",
       [](const S& s, const A&) { return s.measures.contact_fraction; }},
      {"max_penetration", "um", "largest penetration -g/w over the active control points",
       [](const S& s, const A&) { return s.measures.max_penetration; }},
      {"t_T", "MPa", "tangential traction <t_T> from the reactions of the slave's outer face",
       [](const S& s, const A&) { return s.measures.t_T; }},
      {"contact_t_T", "MPa", "tangential traction carried by the contact, sum t_A w_A / L",
       [](const S& s, const A&) { return s.measures.contact_t_T; }},
      {"normal_force", "MPa", "normal traction carried by the contact, sum p_A w_A / L",
       [](const S& s, const A&) { return s.measures.normal_force; }},
      {"newton_its", "1", "Newton iterations of the step",
       [](const S& s, const A&) { return s.solver.newton_its; }},
      {"linear_its", "1", "linear (Krylov) iterations of the step",
       [](const S& s, const A&) { return s.solver.linear_its; }},
      {"augmentations", "1", "augmented-Lagrangian multiplier updates of the step",
       [](const S& s, const A&) { return s.solver.augmentations; }},
      {"cutbacks", "1", "failed attempts (halvings) before the step was accepted",
       [](const S& s, const A&) { return s.solver.cutbacks; }},
      {"violation", "um", "last augmented-Lagrangian constraint violation",
       [](const S& s, const A&) { return s.solver.violation; }},
      {"penalty_factor", "1", "growth of the penalties the augmented Lagrangian needed",
       [](const S& s, const A&) { return s.solver.penalty_factor; }},
      {"stabilization", "1", "stabilization factor of a last-resort step (0: none)",
       [](const S& s, const A&) { return s.solver.stabilization; }},
      {"stabilization_force", "1", "stabilization force / external force",
       [](const S& s, const A&) { return s.measures.stabilization_force; }},
      {"stabilization_power", "MPa m/s", "power of the stabilization force per projected length",
       [](const S& s, const A&) { return s.measures.stabilization_power; }},
      {"theta_c_macro", "K", "macroscopic temperature jump <theta_OHP - theta_ABP>_e (4.1)",
       [](const S& s, const A&) { return s.heat.jump; }, true},
      {"theta_c_micro", "K", "mean temperature jump over the conducting contact",
       [](const S& s, const A&) { return s.heat.contact_jump; }, true},
      {"contact_heat", "W/mm^2", "heat conducted across the contact per projected length / L",
       [](const S& s, const A&) { return s.heat.contact_heat; }, true},
      {"conducting_fraction", "1",
       "share of the slave's current arc length that conducts in the thermal phase",
       [](const S& s, const A&) { return s.heat.contact_fraction; }, true},
      {"outflow", "W/mm^2", "heat leaving the master's outer face / L",
       [](const S& s, const A&) { return s.heat.outflow; }, true},
      {"heat_balance", "1", "(outflow + storage - supplied) / supplied of the thermal solve",
       [](const S& s, const A&) { return s.heat.balance; }, true},
      {"mean_theta_slave", "K", "volume-mean slave temperature",
       [](const S& s, const A&) { return s.heat.mean_slave; }, true},
      {"mean_theta_master", "K", "volume-mean master temperature",
       [](const S& s, const A&) { return s.heat.mean_master; }, true},
      {"heat_sources", "W/mm^2", "coupled variant: heat sources per projected length",
       [](const S& s, const A&) { return s.heat.sources; }, true},
      {"heat_storage", "W/mm^2", "transient modes: rate of stored heat per projected length",
       [](const S& s, const A&) { return s.heat.storage; }, true},
      {"thermal_linear_its", "1", "linear iterations of the thermal solve",
       [](const S& s, const A&) { return s.heat.linear_iterations; }, true}};
  return columns;
}

std::vector<std::pair<std::string, double>> step_quantities(const SlidingStep& s,
                                                            const AveragingSetup& setup) {
  std::vector<std::pair<std::string, double>> row;
  for (const SeriesColumn& c : series_columns())
    if (!c.thermal || s.thermal) row.emplace_back(c.name, c.value(s, setup));
  return row;
}

SolverTotals solver_totals(const SlidingResult& r) {
  SolverTotals t;
  double work = 0.0, dissipated = 0.0;
  for (const SlidingStep& st : r.steps) {
    const SolverStats& n = st.solver;
    const StepMeasures& m = st.measures;
    t.newton_total += n.newton_its;
    t.newton_max = std::max(t.newton_max, n.newton_its);
    t.linear_total += n.linear_its;
    t.cutbacks += n.cutbacks;
    t.penalty_grown_steps += n.penalty_factor > 1.0;
    t.penalty_factor_max = std::max(t.penalty_factor_max, n.penalty_factor);
    t.stabilized_steps += n.stabilization > 0.0;
    work += m.stabilization_power * st.point.dt;
    if (st.point.dragging) dissipated += (m.F_fric + m.V1 + m.V2) * st.point.dt;
  }
  t.steps = static_cast<int>(r.steps.size());
  t.stabilization_work_over_dissipation = dissipated > 0 ? work / dissipated : 0.0;
  return t;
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
