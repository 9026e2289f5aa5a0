#pragma once
/// \file field_file.hpp
/// \brief OUT/fields/<step>.h5 and OUT/fields.xdmf (docs/fields.md): frames of fields on
/// structured grids, one HDF5 file per frame written collectively from every rank (parallel
/// HDF5) under a temporary name and renamed when complete, so that a kill leaves every earlier
/// frame readable; and the XDMF that lets ParaView open the whole time series with no plug-in
/// (fields.xdmf the bodies, fields-slave_face.xdmf the contact face; ParaView's Xdmf3ReaderS).
/// The XDMF is rewritten (atomically, rank 0) after every frame.

#include <mpi.h>

#include <map>
#include <string>
#include <vector>

namespace slipscale::io {

/// \brief One field on a grid: `components` values per point, this rank's points.
struct FieldArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  ///< point by point
};

/// \brief A grid of one frame: ny × nx points in a structured layout (an XDMF 3DSMesh one
/// point thick), the points this rank holds (row-major indices) with their deformed position
/// "x" (3 components, z = 0) among the arrays; or plain data (nx points, ny = 0) that the XDMF does
/// not show (control points).
struct FieldGrid {
  std::string name;
  long long nx = 0, ny = 0;
  /// In an XDMF file of its own, OUT/fields-<name>.xdmf (ParaView colours a collection only by
  /// an array that every grid in it has: the slave face's contact fields go there).
  bool own_xdmf = false;
  std::vector<long long> my_points;
  std::vector<FieldArray> arrays;
};

class FieldFile {
 public:
  /// \param append continue a restarted run's frames: those after `keep_steps` accepted steps
  /// are removed (a new run removes them all). Collective.
  FieldFile(const std::string& dir, MPI_Comm comm, const std::string& scene_yaml,
            const std::string& code_version, bool append, long long keep_steps);
  ~FieldFile();
  /// \brief Collective: a frame at an accepted step (time in µs and in T₀).
  void write_frame(long long step, double time_us, double t_over_T0,
                   const std::vector<FieldGrid>& grids);
  int frames() const { return static_cast<int>(frames_.size()); }

 private:
  struct Frame {
    std::string file;  ///< relative to the output directory
    double time;
  };
  void write_xdmf() const;
  std::string xdmf_text(bool own, const std::string& name) const;
  std::string dir_;
  MPI_Comm comm_;
  int rank_ = 0;
  std::string scene_, version_;
  std::vector<Frame> frames_;
  std::vector<FieldGrid> layout_;  // names, sizes and arrays of the grids (values dropped)
};

}  // namespace slipscale::io
