#include "stepping/predictor.hpp"

#include <cmath>
#include <limits>

#include "assembly/vector_values.hpp"
#include "util/flat_state.hpp"

namespace slipscale::stepping {

namespace {

/// Lagrange extrapolation on equal steps of order q (1–3): out = (1 + q) newest + Σ_j c_qj
/// older[j] with c = (−1); (−3, 1); (−6, 4, −1).
template <class State>
void extrapolate(int q, const Vector& newest, const State* older, Vector& out) {
  static const double c[3][3] = {{-1.0, 0.0, 0.0}, {-3.0, 1.0, 0.0}, {-6.0, 4.0, -1.0}};
  out.update(1.0 + q, newest, 0.0);
  for (int j = 0; j < q; ++j) out.update(c[q - 1][j], older[j].u, 1.0);
}

}  // namespace

void Predictor::predict(const Vector& u_committed, double t_committed, double dt, bool dragging,
                        Vector& u) const {
  u.assign(u_committed);
  if (history_.empty() || dragging != previous_dragging_) return;
  auto equal = [&](int j, double h) { return std::abs(history_[j].dt - h) <= 1e-9 * h; };
  const int n = static_cast<int>(history_.size());
  int q = 0;                           // orders usable for this step
  const int q_max = dragging ? 3 : 1;  // the ramp's contact zone grows in jumps
  while (q < n && q < q_max && equal(q, dt)) ++q;
  if (q == 0) {
    const double r = std::min(1.0, dt / history_[0].dt);  // never amplify after a cutback
    u.update(-r, history_[0].u, 1.0 + r);
    return;
  }
  // Order test on the last state: predict u_n from history[0..k] (equal steps).
  int best = 1;
  double best_error = std::numeric_limits<double>::infinity();
  Vector trial(u.getMap());
  for (int k = 1; k <= q && k < n; ++k) {
    bool ok_steps = true;
    for (int j = 0; j <= k; ++j) ok_steps = ok_steps && equal(j, history_[0].dt);
    if (!ok_steps) break;
    extrapolate(k, history_[0].u, &history_[1], trial);
    trial.update(-1.0, u_committed, 1.0);
    const double e = trial.norm2();
    if (e < best_error) best_error = e, best = k;
  }
  if (dragging && periodic(u_committed, t_committed, dt, best_error, u)) return;
  extrapolate(best, u_committed, &history_[0], u);
}

const Vector* Predictor::state_at(double t, double dt) const {
  for (auto it = periodic_.rbegin(); it != periodic_.rend(); ++it)
    if (std::abs(it->t - t) <= 1e-6 * dt) return &it->u;
  return nullptr;
}

bool Predictor::periodic(const Vector& u_committed, double t_committed, double dt, double error,
                         Vector& u) const {
  if (!(period_ > 0.0)) return false;
  const double dt_last = history_[0].dt;
  const Vector* next = state_at(t_committed + dt - period_, dt);            // u(t_{n+1} − P)
  const Vector* now = state_at(t_committed - period_, dt);                  // u(t_n − P)
  const Vector* last = state_at(t_committed - dt_last - period_, dt_last);  // u(t_{n−1} − P)
  if (!next || !now || !last) return false;
  // The same test as the orders': u_n ≈ u_{n−1} + (u(t_n − P) − u(t_{n−1} − P)).
  Vector trial(history_[0].u, Teuchos::Copy);
  trial.update(1.0, *now, -1.0, *last, 1.0);
  trial.update(-1.0, u_committed, 1.0);
  if (!(trial.norm2() < error)) return false;
  u.assign(u_committed);
  u.update(1.0, *next, -1.0, *now, 1.0);
  return true;
}

void Predictor::accept(const Vector& u_before, const Vector& u_after, double t_after, double dt,
                       bool dragging, bool first) {
  if (first || dragging != previous_dragging_) {
    history_.clear();
    periodic_.clear();
  }
  if (!first) {
    if (history_.size() == 4) history_.pop_back();
    history_.insert(history_.begin(), {Vector(u_before, Teuchos::Copy), dt});
  }
  if (dragging && period_ > 0.0) {
    // Kept: back to one period and two steps before the newest (what the next lookups need).
    periodic_.push_back({Vector(u_after, Teuchos::Copy), t_after});
    size_t drop = 0;
    while (drop < periodic_.size() && periodic_[drop].t < t_after - period_ - 2.5 * dt) ++drop;
    periodic_.erase(periodic_.begin(), periodic_.begin() + static_cast<long>(drop));
  }
  previous_dragging_ = dragging;
}

std::vector<double> Predictor::save() const {
  util::FlatWriter w;
  w.put(previous_dragging_ ? 1.0 : 0.0);
  w.put(static_cast<double>(history_.size()));
  for (const PastState& p : history_) {
    w.put(p.dt);
    w.put(assembly::local_values(p.u));
  }
  w.put(static_cast<double>(periodic_.size()));
  for (const TimedState& p : periodic_) {
    w.put(p.t);
    w.put(assembly::local_values(p.u));
  }
  return std::move(w.values());
}

void Predictor::restore(const std::vector<double>& flat, Teuchos::RCP<const Map> map) {
  util::FlatReader r(flat, "predictor");
  previous_dragging_ = r.get() != 0.0;
  const int n = r.get_int();
  history_.clear();
  for (int j = 0; j < n; ++j) {
    PastState p{Vector(map), r.get()};
    assembly::set_local_values(p.u, r.get_vector(), "predictor");
    history_.push_back(std::move(p));
  }
  periodic_.clear();
  if (!r.at_end()) {
    const int m = r.get_int();
    for (int j = 0; j < m; ++j) {
      TimedState p{Vector(map), r.get()};
      assembly::set_local_values(p.u, r.get_vector(), "predictor");
      periodic_.push_back(std::move(p));
    }
  }
  r.done();
}

}  // namespace slipscale::stepping
