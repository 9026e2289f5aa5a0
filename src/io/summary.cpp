#include "io/summary.hpp"

#include <cmath>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "homogenization/averages.hpp"
#include "io/command_line.hpp"
#include "io/output_dir.hpp"
#include "io/scene_schema.hpp"

namespace slipscale::io {

namespace {

using nlohmann::json;

json bodies_json(const Scene& scene) {
  json bodies = json::array();
  for (size_t b = 0; b < scene.materials.size(); ++b) {
    const auto& m = scene.materials[b];
    bodies.push_back({{"body", geometry::body_name(static_cast<int>(b))},
                      {"viscous", m.law.viscous()},
                      {"damage", m.law.damage},
                      {"theta_K", m.theta},
                      {"state", m.law.has_state() ? "C_v^-1 and damage maxima per point"
                                                  : "none (elastic, undamaged)"}});
  }
  return bodies;
}

json sliding_modeled(const Scene& scene) {
  const auto& co = scene.contact;
  json m = {
      {"mechanical_phase", "finite-strain thermo-viscoelastic bodies, mortar frictional contact"},
      {"bodies", bodies_json(scene)},
      {"contact",
       {{"enforcement", contact::enforcement_name(co.enforcement)},
        {"penalty", co.penalty},
        {"tangential_penalty", co.tangential_penalty > 0 ? co.tangential_penalty : co.penalty},
        {"friction_k0", co.friction},
        {"tolerance", co.tolerance}}}};
  if (scene.outputs.temperature_jump) {
    const auto& th = scene.thermal;
    m["thermal_phase"] = {
        {"kind", std::string(thermal::mode_name(th)) +
                     ": conduction on the frozen deformed configuration, ABP + OHP"},
        {"k_theta0", th.k_theta0},
        {"k_theta1", th.k_theta1},
        {"k_c", th.k_c},
        {"exponent", th.exponent},
        {"heat_flux", th.heat_flux},
        {"signs",
         "h_c > 0 flows from the slave into the master; jump = theta_slave - theta_master"}};
  } else {
    m["skipped"] = {{"thermal_phase",
                     "no temperature output requested: mechanical phase only "
                     "(DESIGN.md §1.9, paper §4.3)"}};
  }
  return m;
}

/// The running averages, their ends on the run's clock (t/T₀ since the ramp start).
json running_json(const Scene& scene, const homogenization::RunningAverages& r) {
  json run;
  std::vector<double> t_end;
  for (double t : r.t_end_over_T0) t_end.push_back(scene.loading.ramp_time + t);
  run["t_end_over_T0"] = t_end;
  run["k_m"] = r.k_m;
  run["k_d"] = r.k_d;
  if (scene.outputs.partitioning) run["gamma1"] = r.gamma1;
  auto last_change = [](const std::vector<double>& v) {
    const size_t n = v.size();
    return (v[n - 1] - v[n - 2]) / v[n - 1];
  };
  if (!r.theta_c_macro.empty()) {
    run["theta_c_macro"] = r.theta_c_macro;
    if (r.theta_c_macro.size() >= 2)
      run["theta_c_macro_last_T0_relative_change"] = last_change(r.theta_c_macro);
  }
  if (r.k_m.size() >= 2) run["k_m_last_T0_relative_change"] = last_change(r.k_m);
  return run;
}

json iterations_json(const homogenization::SlidingResult& r) {
  const homogenization::SolverTotals t = homogenization::solver_totals(r);
  return {{"steps", t.steps},
          {"newton_total", t.newton_total},
          {"newton_max_per_step", t.newton_max},
          {"linear_total", t.linear_total},
          {"cutbacks", t.cutbacks},
          {"penalty_grown_steps", t.penalty_grown_steps},
          {"penalty_factor_max", t.penalty_factor_max},
          {"stabilized_steps", t.stabilized_steps},
          {"stabilization_work_over_dissipation", t.stabilization_work_over_dissipation}};
}

json list_json(const Teuchos::ParameterList& pl) {
  json j = json::object();
  for (auto it = pl.begin(); it != pl.end(); ++it) {
    const std::string& name = pl.name(it);
    const Teuchos::ParameterEntry& e = pl.entry(it);
    if (e.isList())
      j[name] = list_json(pl.sublist(name));
    else if (e.isType<double>())
      j[name] = e.getValue<double>(nullptr);
    else if (e.isType<int>())
      j[name] = e.getValue<int>(nullptr);
    else if (e.isType<long long>())
      j[name] = e.getValue<long long>(nullptr);
    else if (e.isType<bool>())
      j[name] = e.getValue<bool>(nullptr);
    else if (e.isType<std::string>())
      j[name] = e.getValue<std::string>(nullptr);
    else if (e.isType<Teuchos::Array<int>>())
      j[name] = e.getValue<Teuchos::Array<int>>(nullptr).toVector();
    else {
      std::ostringstream v;
      v << e.getAny(false);
      j[name] = v.str();
    }
  }
  return j;
}

/// The units of every average and per-step quantity (DESIGN.md §1.1).
json units_json() {
  json u;
  for (const auto& c : homogenization::series_columns()) u[c.name] = c.unit;
  for (const char* k : {"gamma1_F", "gamma1_V", "gamma2_F", "gamma2_V", "gamma1_reactions",
                        "gamma2_reactions", "k_d_vs_k_m", "gamma_sum", "h_sum_vs_F"})
    u[k] = "1";
  u["h1"] = u["h2"] = "W/mm^2";
  u["time"] = "us";
  u["length"] = "um";
  u["stress"] = "MPa";
  u["velocity"] = "m/s";
  u["temperature"] = "K (scene keys ending in _C: degrees Celsius)";
  return u;
}

/// What every summary.json starts with: the run's identity, inputs, units and clock.
json header_json(const Scene& scene, const RunStatus& st) {
  json j;
  j["schema_version"] = summary_schema_version;
  j["status"] = st.status;
  if (!st.failure.empty()) j["failure"] = st.failure;
  j["scene"] = scene.name;
  j["problem"] = scene.problem;
  j["code_version"] = version_text();
  j["started_utc"] = st.started_utc;
  j["ranks"] = st.ranks;
  if (!st.restarted_after_steps.empty()) j["restarted_after_steps"] = st.restarted_after_steps;
  if (st.peak_rss_mb > 0.0) j["peak_rss_MB"] = st.peak_rss_mb;
  if (!st.self_consistent_jumps.empty())
    j["self_consistent"] = {
        {"runs", st.self_consistent_jumps.size()},
        {"theta_c_macro_per_run", st.self_consistent_jumps},
        {"converged", st.self_consistent_converged},
        {"tolerance_K", scene.thermal.self_consistent_tolerance},
        {"note",
         "run k has theta1 = theta2 + theta_c_macro of run k-1 (run 1: theta1 = theta2); the "
         "averages and series are those of the last run"}};
  j["inputs"] = {{"file", scene.origin},
                 {"overrides", scene.overrides},
                 {"keys", list_json(scene.parameters)},
                 {"solver_linear", list_json(scene.linear_solver)},
                 {"sources", scene.sources}};
  j["units"] = units_json();
  const double ramp = scene.loading.ramp_time;
  j["clock"] = {
      {"convention", "t is the time since the start of the compression ramp; T0 = L0/v_T = " +
                         schema::number_text(scene.T0) +
                         " us; dragging starts at t/T0 = " + schema::number_text(ramp) +
                         " (the scene's averaging keys count dragging time)"},
      {"T0_us", scene.T0},
      {"drag_start_t_over_T0", ramp}};
  return j;
}

/// How much of the scene's time line the run modeled (T0 of dragging), and why it stopped.
json time_line_json(const Scene& scene, const homogenization::TimeLineOutcome& tl) {
  const double T0 = scene.T0;
  json j;
  j["stopped_by"] = tl.steady ? "steady_state" : "end_of_time_line";
  j["steady_tolerance"] = tl.steady_tolerance;
  j["slip_period_T0"] = tl.period / T0;
  j["dragged_T0"] = tl.dragged / T0;
  j["skipped_T0"] = tl.skipped / T0;
  j["skipped_steps"] = tl.skipped_steps;
  if (tl.change >= 0.0) {
    j["last_period_change"] = tl.change;
    j["last_period_change_output"] = tl.change_output;
  }
  if (!tl.not_periodic.empty()) j["steady_stop_not_applied"] = tl.not_periodic;
  j["note"] =
      "steady_state: the averages of every requested output over the last slip period "
      "L/v_T differed from those of the period before by less than steady_tolerance "
      "(relative); the averages are over that last period";
  return j;
}

}  // namespace

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return buf;
}

std::vector<std::string> sliding_warnings(const homogenization::SlidingResult& r) {
  std::vector<std::string> w;
  auto pct = [](double x) { return schema::number_text(std::round(x * 1e4) / 1e2) + " %"; };
  const auto& id = r.identities;
  if (id.count("k_d_vs_k_m") && !(std::abs(id.at("k_d_vs_k_m")) <= 0.02))
    w.push_back("(k_d - k_m)/k_m = " + pct(id.at("k_d_vs_k_m")) +
                " exceeds 2 %: friction from the reactions and from the dissipations disagree "
                "(is the averaging window inside the start-up transient?)");
  if (id.count("h_sum_vs_F") && !(std::abs(id.at("h_sum_vs_F")) <= 0.02))
    w.push_back("(h1 + h2 - F)/F = " + pct(id.at("h_sum_vs_F")) + " exceeds 2 %");
  const auto& km = r.running.k_m;
  if (r.time_line.steady)
    ;  // settled: the steady stop compared whole periods
  else if (km.size() < 2)
    w.push_back(
        "the averaging window is shorter than 2 T0: whether the averages have settled "
        "is not checked");
  else if (!(std::abs((km.back() - km[km.size() - 2]) / km.back()) <= 1e-3))
    w.push_back("the running average of k_m still moves by " +
                pct((km.back() - km[km.size() - 2]) / km.back()) +
                " over the last T0 of the window: the averages have not settled");
  const int stabilized = homogenization::solver_totals(r).stabilized_steps;
  if (stabilized > 0)
    w.push_back(std::to_string(stabilized) +
                " steps were stabilized (not in equilibrium; summary iterations.stabilization_"
                "work_over_dissipation says how much)");
  return w;
}

std::string modeled_lines(const Scene& scene) {
  std::ostringstream s;
  const std::string outputs =
      std::string("friction") + (scene.outputs.partitioning ? ", partitioning" : "");
  if (scene.outputs.temperature_jump)
    s << "modeled: mechanical phase, then each step the thermal phase ("
      << thermal::mode_name(scene.thermal)
      << ": conduction on the frozen configuration, contact conductance k_c p^a) with the "
         "accompanying bar problem (outputs requested: "
      << outputs << ", temperature_jump; h_c = " << scene.thermal.heat_flux
      << " into the slave, DESIGN.md §1.6)\n";
  else
    s << "modeled: mechanical phase only (outputs requested: " << outputs
      << "); thermal phase and accompanying bar problem skipped: no temperature output "
         "requested (DESIGN.md §1.9, paper §4.3)\n";
  for (int b = 0; b < 2; ++b) {
    const auto& m = scene.materials[b].law;
    s << "  " << (b == 0 ? "slave " : "master") << ": "
      << (m.viscous() ? "viscoelastic" : "elastic (no viscous state)")
      << (m.damage ? ", damage" : ", no damage state") << "\n";
  }
  return s.str();
}

void write_sliding_summary(const Scene& scene, const RunStatus& status,
                           const homogenization::SlidingResult* r, const std::string& path) {
  json j = header_json(scene, status);
  j["modeled"] = sliding_modeled(scene);
  const double ramp = scene.loading.ramp_time;
  double a0 = scene.averaging.start, a1 = a0 + scene.averaging.duration;
  if (r != nullptr && r->converged) {
    a0 = r->time_line.window_start / scene.T0;
    a1 = a0 + r->time_line.window_duration / scene.T0;
  }
  j["averaging_window_t_over_T0"] = {ramp + a0, ramp + a1};
  j["averaging_window_drag_T0"] = {a0, a1};
  if (r != nullptr && r->converged) j["time_line"] = time_line_json(scene, r->time_line);
  if (r != nullptr) {
    j["averages"] = homogenization::published(r->averages, scene.outputs.partitioning);
    j["identities"] = r->identities;
    j["identity_notes"] = {
        {"k_d_vs_k_m", "(k_d - k_m)/k_m, (3.15): friction from the reactions vs the dissipations"},
        {"gamma_sum",
         "gamma1 + gamma2 with F = t_T v_T from the reactions, (3.27)_1: = "
         "k_d/k_m; the averages' gamma1 + gamma2 (F from the dissipations) is 1 by "
         "construction"},
        {"h_sum_vs_F",
         "(h1 + h2 - F)/F, (3.25), h_c once as conducted across the contact and "
         "once as leaving the master: the thermal phase's energy balance"}};
    j["warnings"] = r->converged ? sliding_warnings(*r) : std::vector<std::string>{};
    j["running_average"] = running_json(scene, r->running);
    j["iterations"] = iterations_json(*r);
    j["timings"] = r->timings;
    j["timing_calls"] = r->timing_calls;
    j["wall_seconds"] = r->wall_seconds;
    j["dofs"] = r->num_dofs;
  }
  write_atomically(path, j.dump(2) + "\n");
}

void write_compression_summary(const Scene& scene, const RunStatus& status,
                               const problems::CompressionResult* r, const std::string& path) {
  json j = header_json(scene, status);
  j["modeled"] = {
      {"mechanics", "finite-strain thermo-viscoelasticity with damage (DESIGN.md §1.4)"},
      {"bodies", bodies_json(scene)},
      {"skipped",
       {{"contact", "bodies compressed separately"},
        {"thermal", "not part of the compression check (problem: sliding has it)"}}}};
  if (r != nullptr) {
    const auto& last = r->steps.empty() ? problems::CompressionStep{} : r->steps.back();
    const double L = scene.sample.length;
    json per_body = json::array();
    for (const auto& I : last.integrals)
      per_body.push_back({{"V", I.viscous / L},
                          {"D", I.damage / L},
                          {"He", I.heating_e / L},
                          {"Hv", I.heating_v / L},
                          {"psi", I.energy / L}});
    j["results"] = {{"pressure", last.pressure},
                    {"body_integrals_per_length", per_body},
                    {"slave_mean_uy", last.slave_mean_uy},
                    {"master_mean_uy", last.master_mean_uy},
                    {"master_uy_uniaxial_exact", r->master_uy_uniaxial},
                    {"dofs", r->num_dofs}};
    j["wall_seconds"] = r->wall_seconds;
  }
  write_atomically(path, j.dump(2) + "\n");
}

void write_summary(const Scene& scene, const RunStatus& status, const std::string& path) {
  if (scene.problem == "sliding")
    write_sliding_summary(scene, status, nullptr, path);
  else
    write_compression_summary(scene, status, nullptr, path);
}

}  // namespace slipscale::io
