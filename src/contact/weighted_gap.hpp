#pragma once
/// \file weighted_gap.hpp
/// \brief Mortar-weighted normal gaps per slave control point (DESIGN.md §1.5):
/// g̃_A = ∫_Γ N_A g_N dΓ and the mortar weights w_A = ∫_Γ N_A dΓ over the deformed slave face,
/// integrated segment by segment with Gauss rules, g_N = (x_s − x_m)·n_m at the closest master
/// point (positive when separated).

#include <vector>

#include "contact/mortar_segments.hpp"

namespace slipscale::contact {

struct WeightedGaps {
  std::vector<double> gap;     ///< g̃_A, one per slave face control point
  std::vector<double> weight;  ///< w_A = ∫ N_A dΓ (> 0: B-splines are non-negative)
};

WeightedGaps weighted_gaps(const SurfaceCurve& slave, const SurfaceCurve& master,
                           const std::vector<MortarSegment>& segments, int gauss_points);

}  // namespace slipscale::contact
