#pragma once
/// \file mortar_segments.hpp
/// \brief 2D mortar segmentation (DESIGN.md §1.5): the slave's knot spans over one period are cut
/// at the projections of the master's knot points (all periodic images) onto the slave, so that
/// every segment lies within one slave span and faces one master span.

#include <vector>

#include "contact/surface_curve.hpp"

namespace slipscale::contact {

struct MortarSegment {
  double eta0, eta1;  ///< slave parameter interval, within [0, L)
  int slave_span;     ///< slave knot span containing it
  long master_span;   ///< master knot span (image index included: ξ ∈ [k h, (k+1) h))
};

/// \brief Segments of the slave period [0, L) against the master and its images.
std::vector<MortarSegment> mortar_segments(const SurfaceCurve& slave, const SurfaceCurve& master);

}  // namespace slipscale::contact
