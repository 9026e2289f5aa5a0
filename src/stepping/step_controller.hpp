#pragma once
/// \file step_controller.hpp
/// \brief Step cutback (DESIGN.md §7): a nominal step is advanced in substeps of 2^−level of
/// it; a failed attempt halves the substep (level + 1), at most max_cutbacks times beyond the
/// step's base level in a row, and the level stays for the rest of the nominal step. Shared by
/// the compression ramp and the sliding test.

#include <cmath>
#include <functional>
#include <string>

namespace slipscale::stepping {

/// \brief One attempt: its length as a fraction of the nominal step and whether it is the
/// smallest one allowed (where the fallbacks of solvers::FallbackOptions may be tried).
struct SubStep {
  double fraction = 1.0;  ///< 2^−level
  int level = 0;
  bool last_level = false;
  int failures_before = 0;  ///< failed attempts since the last accepted substep
};

/// \brief How a nominal step went.
struct StepOutcome {
  bool ok = true;
  int cutbacks = 0;     ///< failed attempts that were retried
  std::string failure;  ///< the last attempt's reason when !ok
};

class StepController {
 public:
  explicit StepController(int max_cutbacks) : max_cutbacks_(max_cutbacks) {}
  /// \brief Called with the reason of every failed attempt that is retried smaller.
  void on_cutback(std::function<void(const std::string&)> f) { on_cutback_ = std::move(f); }

  /// \brief Attempt substeps while `unfinished()`; `attempt(SubStep)` returns "" when it
  /// accepted the substep (and advanced the caller's state), else the reason it failed.
  template <class Unfinished, class Attempt>
  StepOutcome advance(int base_level, Unfinished unfinished, Attempt attempt) const {
    StepOutcome out;
    int level = base_level, since = 0;
    while (unfinished()) {
      const SubStep s{std::ldexp(1.0, -level), level, level == base_level + max_cutbacks_, since};
      const std::string failure = attempt(s);
      if (failure.empty()) {
        since = 0;
        continue;
      }
      if (++level > base_level + max_cutbacks_) {
        out.ok = false;
        out.failure = failure;
        return out;
      }
      ++since;
      ++out.cutbacks;
      if (on_cutback_) on_cutback_(failure);
    }
    return out;
  }

  int max_cutbacks() const { return max_cutbacks_; }

 private:
  int max_cutbacks_;
  std::function<void(const std::string&)> on_cutback_;
};

}  // namespace slipscale::stepping
