#include "io/checkpoint_records.hpp"

#include "util/flat_state.hpp"

namespace slipscale::io {

namespace {

using homogenization::SlidingStep;

/// Every field of a record, in one order for both directions: f(reference) per field.
template <class Step, class Real, class Int, class Norms>
void fields(Step& s, Real real, Int integer, Norms norms) {
  auto& p = s.point;
  integer(p.step);
  real(p.t), real(p.t_drag), real(p.dt), real(p.pressure), real(p.slip);
  auto& m = s.measures;
  for (auto* x : {&m.t_T, &m.k_m, &m.F_fric, &m.V1, &m.V2, &m.He1, &m.Hv1, &m.He2, &m.Hv2,
                  &m.contact_fraction, &m.max_penetration, &m.normal_force, &m.contact_t_T,
                  &m.stabilization_force, &m.stabilization_power})
    real(*x);
  auto& v = s.solver;
  integer(v.newton_its), integer(v.linear_its), integer(v.augmentations), integer(v.cutbacks);
  real(v.violation), real(v.penalty_factor), real(v.stabilization);
  real(v.stabilization_stiffness);
  norms(v.residual_norms);
  auto& h = s.heat;
  for (auto* x : {&h.jump, &h.contact_jump, &h.contact_heat, &h.outflow, &h.balance,
                  &h.theta_abp_slave, &h.theta_abp_master, &h.contact_fraction, &h.sources,
                  &h.storage, &h.mean_slave, &h.mean_master})
    real(*x);
  integer(h.linear_iterations);
}

}  // namespace

std::vector<double> pack_steps(const std::vector<SlidingStep>& steps) {
  util::FlatWriter w;
  w.put(static_cast<double>(steps.size()));
  for (SlidingStep s : steps) {
    w.put(s.point.dragging ? 1.0 : 0.0);
    w.put(s.thermal ? 1.0 : 0.0);
    fields(
        s, [&](double& x) { w.put(x); }, [&](int& i) { w.put(static_cast<double>(i)); },
        [&](std::vector<std::vector<double>>& n) {
          w.put(static_cast<double>(n.size()));
          for (const auto& solve : n) w.put(solve);
        });
  }
  return std::move(w.values());
}

std::vector<SlidingStep> unpack_steps(const std::vector<double>& flat) {
  util::FlatReader r(flat, "steps");
  std::vector<SlidingStep> steps(static_cast<size_t>(r.get()));
  for (SlidingStep& s : steps) {
    s.point.dragging = r.get() != 0.0;
    s.thermal = r.get() != 0.0;
    fields(
        s, [&](double& x) { x = r.get(); }, [&](int& i) { i = r.get_int(); },
        [&](std::vector<std::vector<double>>& n) {
          n.resize(static_cast<size_t>(r.get()));
          for (auto& solve : n) solve = r.get_vector();
        });
  }
  r.done();
  return steps;
}

}  // namespace slipscale::io
