#pragma once
/// \file observer.hpp
/// \brief Observers of the sliding test's step loop: the output writers (series.csv,
/// newton.log, the progress line) see the run start, every accepted step as it completes, the
/// notes the loop makes (cutbacks, the reason it stops) and the finished result. A new output is
/// a new observer.

#include <map>
#include <string>
#include <vector>

#include "homogenization/sliding_record.hpp"

namespace slipscale::io {

/// \brief What a run is about to do.
struct RunHeader {
  long long dofs = 0;
  int ramp_steps = 0, drag_steps = 0;  ///< nominal steps of the time line
  double drag_step_over_T0 = 0.0;
  double T0 = 1.0;
  double end_time = 0.0;  ///< of the time line (µs)
  std::string enforcement;
  double penalty = 0.0, friction = 0.0;
};

class SlidingObserver {
 public:
  virtual ~SlidingObserver() = default;
  virtual void started(const RunHeader&) {}
  virtual void accepted(const homogenization::SlidingStep&) {}
  /// \brief A line worth logging: a step cutback and its reason, why the run stops.
  virtual void note(const std::string&) {}
  virtual void finished(const homogenization::SlidingResult&) {}
  /// \brief A checkpoint is written: flush, and give the size of each file written so far (a
  /// restart truncates them to it, so that no row is missing or repeated).
  virtual void file_sizes(std::map<std::string, long long>&) {}
};

/// \brief Several observers as one (in order).
class Observers : public SlidingObserver {
 public:
  void add(SlidingObserver& o) { list_.push_back(&o); }
  void started(const RunHeader& h) override {
    for (auto* o : list_) o->started(h);
  }
  void accepted(const homogenization::SlidingStep& s) override {
    for (auto* o : list_) o->accepted(s);
  }
  void note(const std::string& line) override {
    for (auto* o : list_) o->note(line);
  }
  void finished(const homogenization::SlidingResult& r) override {
    for (auto* o : list_) o->finished(r);
  }
  void file_sizes(std::map<std::string, long long>& sizes) override {
    for (auto* o : list_) o->file_sizes(sizes);
  }

 private:
  std::vector<SlidingObserver*> list_;
};

}  // namespace slipscale::io
