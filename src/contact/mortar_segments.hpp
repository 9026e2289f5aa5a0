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
  double xi_mid;      ///< master parameter of the segment midpoint's closest point
};

/// \brief Segments of the slave period [0, L) against the master and its images.
/// `extra_cuts` (slave parameters in [0, L)) are added, e.g. where the closest-point map of the
/// configuration at the step start crosses master knots (the slip integrand's kinks).
std::vector<MortarSegment> mortar_segments(const SurfaceCurve& slave, const SurfaceCurve& master,
                                           const std::vector<double>& extra_cuts = {});
/// \brief Slave parameters in [0, L) whose closest master point is a master knot: where the slave
/// crosses the master's normal line at each knot (all images facing the slave period).
std::vector<double> master_knot_crossings(const SurfaceCurve& slave, const SurfaceCurve& master);

}  // namespace slipscale::contact
