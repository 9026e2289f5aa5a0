#pragma once
/// \file checkpoint_records.hpp
/// \brief The sliding test's accepted-step records as doubles for a checkpoint, and back: every
/// field of homogenization::SlidingStep, so that the averages of a restarted run are those of
/// the uninterrupted one.

#include <vector>

#include "homogenization/sliding_record.hpp"

namespace slipscale::io {

std::vector<double> pack_steps(const std::vector<homogenization::SlidingStep>& steps);
/// \brief Throws std::runtime_error when the values do not form whole records.
std::vector<homogenization::SlidingStep> unpack_steps(const std::vector<double>& flat);

}  // namespace slipscale::io
