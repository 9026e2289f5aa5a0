#pragma once
/// \file field_frames.hpp
/// \brief The sliding test's field frames (scene key fields.interval; docs/fields.md): when
/// to write one, and what goes into it, gathered from the model at an accepted step for
/// io::FieldFile. Per body, on the structured grid of its Gauss points (where the material
/// history lives): deformed position, displacement, Cauchy stress and its in-plane von Mises
/// measure, viscous strain, damage maxima, dissipation density, the thermal phase's
/// temperature. Along the slave's contact face (P+1 points per element): contact pressure,
/// tangential traction, slip rate, state and conductance, interpolated from the control points
/// by the face's B-splines. And the control-point displacements and temperatures.

#include <memory>
#include <string>
#include <vector>

#include "assembly/tpetra_types.hpp"
#include "homogenization/sliding_record.hpp"
#include "io/checkpoint.hpp"
#include "io/scene.hpp"

namespace slipscale::io {
class FieldFile;
struct FieldGrid;
}  // namespace slipscale::io

namespace slipscale::problems {

namespace detail {
struct SlidingModel;
}

class FieldFrames {
 public:
  /// \param restart continue the fields of a restarted run (frames after it are dropped)
  FieldFrames(const io::Scene& scene, Teuchos::RCP<const Comm> comm, const std::string& dir,
              const io::CheckpointData* restart);
  ~FieldFrames();
  /// \brief Whether the accepted step ending at t (µs) gets a frame: the first at or after each
  /// multiple of the interval, and the end of the time line.
  bool due(double t) const;
  /// \brief The mechanical fields at u (before the thermal phase and the commit of the step p).
  /// The slave's positions are drawn over the master: moved back by the whole periods L it has
  /// slid (an exact periodic image); its displacements are the true ones.
  void collect(detail::SlidingModel& m, const Vector& u, const homogenization::StepPoint& p);
  /// \brief Write the frame (collective), with the thermal phase's temperatures if it ran.
  void write(detail::SlidingModel& m, const Vector& u, const homogenization::StepPoint& p);
  /// \brief For a checkpoint: when the next frame is due.
  std::vector<double> save() const { return {next_}; }
  void restore(const std::vector<double>& flat);

 private:
  io::FieldGrid body_grid(detail::SlidingModel& m, const Vector& u, double dt, int b,
                          double shift) const;
  void face_grid(detail::SlidingModel& m, const Vector& u, double dt, double shift,
                 io::FieldGrid& g) const;
  const io::Scene& scene_;
  Teuchos::RCP<const Comm> comm_;
  double interval_, end_;
  double next_ = 0.0;
  std::unique_ptr<io::FieldFile> file_;
  std::vector<io::FieldGrid> grids_;
};

}  // namespace slipscale::problems
