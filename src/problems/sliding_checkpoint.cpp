/// \file sliding_checkpoint.cpp
/// \brief The sliding test's state to and from a checkpoint (io/checkpoint.hpp): taken at the
/// end of a nominal step, where the step controller holds nothing, so that the restarted run
/// repeats the uninterrupted one exactly.
#include <Teuchos_CommHelpers.hpp>

#include <cstdlib>

#include "assembly/vector_values.hpp"
#include "io/checkpoint_records.hpp"
#include "problems/field_frames.hpp"
#include "problems/sliding_test.hpp"
#include "util/flat_state.hpp"
#include "util/raw_mpi.hpp"
#include "util/stop_signal.hpp"
#include "util/timers.hpp"

namespace slipscale::problems::detail {

namespace {

const std::vector<double>& section(const io::CheckpointData& c, const std::string& name) {
  const auto it = c.sections.find(name);
  if (it == c.sections.end())
    throw io::CheckpointError("checkpoint has no section '" + name + "' (another kind of run)");
  return it->second;
}

std::string history_name(int b) {
  return "history_" + std::to_string(b);
}

}  // namespace

int SlidingTest::checkpoint_due(int k, double wall_seconds) {
  if (control_.checkpoint.empty()) return 0;
  // Testing aid: SLIPSCALE_STOP_AFTER_STEP=k stops as a signal would, after nominal step k.
  static const char* stop_after = std::getenv("SLIPSCALE_STOP_AFTER_STEP");
  if (stop_after && k == std::atoi(stop_after)) return 2;
  const auto& opt = scene_.checkpoint;
  const bool by_count = opt.steps > 0 && k - last_checkpoint_step_ >= opt.steps;
  const bool by_time = opt.seconds > 0 && wall_seconds - last_checkpoint_wall_ >= opt.seconds;
  int local[2] = {util::stop_signal() != 0 ? 1 : 0, by_count || by_time ? 1 : 0}, global[2];
  Teuchos::reduceAll(*model_.sys.comm(), Teuchos::REDUCE_MAX, 2, local, global);
  return global[0] ? 2 : global[1];
}

void SlidingTest::checkpoint(int next_step, double wall_seconds) {
  util::ScopedTimer timer(util::Phase::checkpoint);
  io::CheckpointData d;
  d.scene = control_.scene_content;
  d.ranks = model_.sys.comm()->getSize();
  d.next_step = next_step;
  d.steps = state_.steps;
  d.time = state_.t_done;
  d.wall_seconds = wall_seconds;
  obs_->file_sizes(d.file_sizes);
  d.sections["loop"] = {state_.t_done, state_.t_attempt, static_cast<double>(state_.steps),
                        state_.first ? 1.0 : 0.0, state_.previous_stabilized ? 1.0 : 0.0};
  d.sections["u"] = assembly::local_values(state_.u);
  d.sections["u_committed"] = assembly::local_values(state_.u_committed);
  d.sections["predictor"] = state_.predictor.save();
  for (int b = 0; b < 2; ++b) d.sections[history_name(b)] = model_.sys.committed_values(b);
  const auto m = model_.contact.multipliers();
  util::FlatWriter contact;
  contact.put(m.normal), contact.put(m.tangential), contact.put(m.traction_old);
  contact.put(model_.contact.weight0());
  d.sections["contact"] = std::move(contact.values());
  util::FlatWriter trend;
  trend.put(state_.multiplier_trend.before), trend.put(state_.multiplier_trend.dt);
  d.sections["multiplier_trend"] = std::move(trend.values());
  if (model_.thermal) d.sections["thermal"] = model_.thermal->save_state();
  if (control_.fields) d.sections["fields"] = control_.fields->save();
  d.sections["linear_solver"] = model_.linear.save_state();
  d.sections["steps"] = io::pack_steps(out_.steps);
  io::write_checkpoint(util::raw_mpi(*model_.sys.comm()), control_.checkpoint, d);
  last_checkpoint_step_ = next_step - 1;
  last_checkpoint_wall_ = wall_seconds;
}

void SlidingTest::restore(const io::CheckpointData& c) {
  util::FlatReader loop(section(c, "loop"), "loop");
  state_.t_done = loop.get();
  state_.t_attempt = loop.get();
  state_.steps = loop.get_int();
  state_.first = loop.get() != 0.0;
  state_.previous_stabilized = loop.get() != 0.0;
  loop.done();
  assembly::set_local_values(state_.u, section(c, "u"), "u");
  assembly::set_local_values(state_.u_committed, section(c, "u_committed"), "u_committed");
  state_.predictor.restore(section(c, "predictor"), model_.sys.owned_map());
  model_.sys.restore_committed(state_.u_committed,
                               {section(c, history_name(0)), section(c, history_name(1))},
                               model_.prob.materials());
  util::FlatReader contact(section(c, "contact"), "contact");
  contact::MortarContact::Multipliers m;
  m.normal = contact.get_vector();
  m.tangential = contact.get_vector();
  m.traction_old = contact.get_vector();
  model_.contact.set_weight0(contact.get_vector());
  contact.done();
  model_.contact.set_multipliers(m);
  // A checkpoint without the trend (an earlier version) restores without it (one step without
  // the extrapolation).
  state_.multiplier_trend = {};
  if (c.sections.count("multiplier_trend")) {
    util::FlatReader trend(section(c, "multiplier_trend"), "multiplier_trend");
    state_.multiplier_trend.before = trend.get_vector();
    state_.multiplier_trend.dt = trend.get();
    trend.done();
  }
  if (model_.thermal) model_.thermal->restore_state(section(c, "thermal"));
  if (control_.fields) control_.fields->restore(section(c, "fields"));
  model_.linear.restore_state(section(c, "linear_solver"));
  out_.steps = io::unpack_steps(section(c, "steps"));
  // The coupled variant's materials see the temperatures of the last thermal step.
  if (model_.thermal && scene_.thermal.coupled && !out_.steps.empty() &&
      out_.steps.back().point.dragging)
    for (int b = 0; b < 2; ++b)
      model_.sys.set_point_temperatures(b, model_.thermal->point_temperatures(b));
  last_checkpoint_step_ = static_cast<int>(c.next_step) - 1;
  last_checkpoint_wall_ = c.wall_seconds;
}

}  // namespace slipscale::problems::detail
