#include "io/summary.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "homogenization/averages.hpp"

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

json running_json(const Scene& scene, const homogenization::RunningAverages& r) {
  json run;
  run["t_end_over_T0"] = r.t_end_over_T0;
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
  int max_newton = 0, total_newton = 0, total_linear = 0, cutbacks = 0, grown = 0, stabilized = 0;
  double max_factor = 1.0, stabilization_work = 0.0, dissipated = 0.0;
  for (const auto& st : r.steps) {
    const auto& n = st.solver;
    const auto& m = st.measures;
    grown += n.penalty_factor > 1.0;
    stabilized += n.stabilization > 0.0;
    stabilization_work += m.stabilization_power * st.point.dt;
    if (st.point.dragging) dissipated += (m.F_fric + m.V1 + m.V2) * st.point.dt;
    max_factor = std::max(max_factor, n.penalty_factor);
    max_newton = std::max(max_newton, n.newton_its);
    total_newton += n.newton_its;
    total_linear += n.linear_its;
    cutbacks += n.cutbacks;
  }
  return {{"steps", r.steps.size()},
          {"newton_total", total_newton},
          {"newton_max_per_step", max_newton},
          {"linear_total", total_linear},
          {"cutbacks", cutbacks},
          {"penalty_grown_steps", grown},
          {"penalty_factor_max", max_factor},
          {"stabilized_steps", stabilized},
          {"stabilization_work_over_dissipation",
           dissipated > 0 ? stabilization_work / dissipated : 0.0}};
}

}  // namespace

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

void write_sliding_summary(const Scene& scene, const homogenization::SlidingResult& r, int ranks,
                           const std::string& path) {
  json j;
  j["schema_version"] = summary_schema_version;
  j["scene"] = scene.name;
  j["problem"] = scene.problem;
  j["modeled"] = sliding_modeled(scene);
  j["averages"] = homogenization::published(r.averages, scene.outputs.partitioning);
  j["averaging_window_T0"] = {scene.averaging.start,
                              scene.averaging.start + scene.averaging.duration};
  j["identities"] = r.identities;
  j["identity_notes"] = {
      {"k_d_vs_k_m", "(k_d - k_m)/k_m, (3.15): friction from the reactions vs the dissipations"},
      {"gamma_sum",
       "gamma1 + gamma2 with F = t_T v_T from the reactions, (3.27)_1: = k_d/k_m; "
       "the averages' gamma1 + gamma2 (F from the dissipations) is 1 by construction"},
      {"h_sum_vs_F",
       "(h1 + h2 - F)/F, (3.25), h_c once as conducted across the contact and once "
       "as leaving the master: the thermal phase's energy balance"}};
  j["running_average"] = running_json(scene, r.running);
  j["iterations"] = iterations_json(r);
  j["timings"] = r.timings;
  j["wall_seconds"] = r.wall_seconds;
  j["dofs"] = r.num_dofs;
  j["ranks"] = ranks;
  j["converged"] = r.converged;
  if (!r.converged) j["failure"] = r.message;
  std::ofstream(path) << j.dump(2) << "\n";
}

void write_compression_summary(const Scene& scene, const problems::CompressionResult& r,
                               const std::string& path) {
  json j;
  j["schema_version"] = summary_schema_version;
  j["scene"] = scene.name;
  j["problem"] = scene.problem;
  j["modeled"] = {
      {"mechanics", "finite-strain thermo-viscoelasticity with damage (DESIGN.md §1.4)"},
      {"bodies", bodies_json(scene)},
      {"skipped",
       {{"contact", "bodies compressed separately"},
        {"thermal", "not part of the compression check (problem: sliding has it)"}}}};
  const auto& last = r.steps.empty() ? problems::CompressionStep{} : r.steps.back();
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
                  {"master_uy_uniaxial_exact", r.master_uy_uniaxial},
                  {"dofs", r.num_dofs}};
  j["converged"] = r.converged;
  if (!r.converged) j["failure"] = r.message;
  j["wall_seconds"] = r.wall_seconds;
  std::ofstream(path) << j.dump(2) << "\n";
}

}  // namespace slipscale::io
