#pragma once
/// \file predictor.hpp
/// \brief The initial guess of a time step: extrapolation in time through the last accepted
/// states of the same phase (ramp or dragging).
///
/// Within the ramp linear extrapolation of the last two states; while dragging, where the last
/// steps had this step's length, Lagrange extrapolation on equal steps of order q ≤ 3 through
/// the last q + 1 states (coefficients 2, −1; 3, −3, 1; 4, −6, 4, −1), q chosen as the order
/// that would have predicted the last state best: in smooth sliding the contact zone travels
/// with the slip and each order cuts the predictor's residual about tenfold (default scene,
/// steady sliding: ‖R‖ 5.4 → 0.7 → 0.08 for q = 1, 2, 3, and 5 → 2 Newton iterations per
/// step), while after a snap-through (elastic pairs) a high order would extrapolate the jump.
/// The first step of each phase starts from the last state (at the onset of dragging that is a
/// sticking interface, from which Newton finds the stick/slip split more reliably than from a
/// rigidly shifted, fully slipping slave).
///
/// While dragging, one slip period P = L/v̄_T (set_period) after its start, the state one period
/// back is a further candidate: u_{n+1} ≈ u_n + (u(t_{n+1} − P) − u(t_n − P)), the step's
/// increment of one period before, exact once the response repeats (the slave then meets the
/// same master roughness at the same phase). It is taken where it would have predicted the last
/// state better than the best extrapolation order (the same test). In the default scene it wins
/// from the third period of dragging on (the first is the transient from sticking): the median
/// residual of a step's prediction falls from 0.24 to 6e-3 in the third period and to 1e-6 in
/// the fourth, and Newton iterations per step from 2.45 to 1.55 and 0.98. Accepted dragging states
/// of the last period and a few steps are kept for it (about P/Δt + 3 vectors).

#include <vector>

#include "assembly/tpetra_types.hpp"

namespace slipscale::stepping {

class Predictor {
 public:
  /// \brief The slip period P (the time of one sample length of slip); 0: no periodic candidate.
  void set_period(double period) { period_ = period; }
  /// \brief u for a step of length dt (in the phase `dragging`) from the committed state at
  /// time t_committed.
  void predict(const Vector& u_committed, double t_committed, double dt, bool dragging,
               Vector& u) const;
  /// \brief Record an accepted step of length dt that started from u_before and ended in u_after
  /// at time t_after. The first step of the run (a rigid approach of the slave, no trend) and a
  /// change of phase clear the history.
  void accept(const Vector& u_before, const Vector& u_after, double t_after, double dt,
              bool dragging, bool first);
  void clear() {
    history_.clear();
    periodic_.clear();
  }
  /// \brief The history as doubles (this rank's values), for a checkpoint.
  std::vector<double> save() const;
  /// \brief Back from save(); `map` is the displacement map of the run. A checkpoint of a version
  /// without the periodic states restores without them (the candidate returns a period later).
  void restore(const std::vector<double>& flat, Teuchos::RCP<const Map> map);

 private:
  struct PastState {
    Vector u;   ///< the state before an accepted step
    double dt;  ///< that step's length
  };
  struct TimedState {
    Vector u;  ///< an accepted dragging state
    double t;  ///< its time
  };
  /// The kept dragging state at time t (within 10⁻⁶ of the last step), or null.
  const Vector* state_at(double t, double dt) const;
  /// Whether the periodic candidate predicts u_committed better than `error`; then into u.
  bool periodic(const Vector& u_committed, double t_committed, double dt, double error,
                Vector& u) const;
  std::vector<PastState> history_;    // newest first, at most 4
  std::vector<TimedState> periodic_;  // oldest first: the last period's accepted dragging states
  double period_ = 0.0;
  bool previous_dragging_ = false;
};

}  // namespace slipscale::stepping
