#pragma once
/// \file results_table.hpp
/// \brief The results a run prints at its end: a table of the published averages with the
/// paper's equation numbers, the identities, the solver's work and time per phase, and one
/// greppable `SUMMARY key=value ...` line (the regression tests read it).

#include <iosfwd>

#include "homogenization/sliding_record.hpp"
#include "io/scene.hpp"
#include "problems/compression_record.hpp"

namespace slipscale::io {

void print_sliding_results(const Scene& scene, const homogenization::SlidingResult& r,
                           std::ostream& os);
void print_compression_results(const Scene& scene, const problems::CompressionResult& r,
                               std::ostream& os);

}  // namespace slipscale::io
