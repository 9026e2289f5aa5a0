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

#include <vector>

#include "assembly/tpetra_types.hpp"

namespace slipscale::stepping {

class Predictor {
 public:
  /// \brief u for a step of length dt (in the phase `dragging`) from the committed state.
  void predict(const Vector& u_committed, double dt, bool dragging, Vector& u) const;
  /// \brief Record an accepted step of length dt that started from u_before. The first step of
  /// the run (a rigid approach of the slave, no trend) and a change of phase clear the history.
  void accept(const Vector& u_before, double dt, bool dragging, bool first);
  void clear() { history_.clear(); }
  /// \brief The history as doubles (this rank's values), for a checkpoint.
  std::vector<double> save() const;
  /// \brief Back from save(); `map` is the displacement map of the run.
  void restore(const std::vector<double>& flat, Teuchos::RCP<const Map> map);

 private:
  struct PastState {
    Vector u;   ///< the state before an accepted step
    double dt;  ///< that step's length
  };
  std::vector<PastState> history_;  // newest first, at most 4
  bool previous_dragging_ = false;
};

}  // namespace slipscale::stepping
