#pragma once
/// \file summary.hpp
/// \brief OUT/summary.json, the stable interface that studies, plots and checks read
/// (DESIGN.md §4): `schema_version`, `scene`, `problem`, `modeled` (what physics ran, what was
/// skipped and why), `averages` (DESIGN.md §4 names, only what the scene's outputs publish),
/// `identities` with `identity_notes`, `running_average`, `iterations`, `timings`,
/// `wall_seconds`, `converged` (and `failure`).

#include <string>

#include "homogenization/sliding_record.hpp"
#include "io/scene.hpp"
#include "problems/compression_record.hpp"

namespace slipscale::io {

/// \brief The version of summary.json's layout; raised whenever a key changes meaning or goes.
constexpr int summary_schema_version = 2;

/// \brief What the scene modeled and skipped (summary.json's `modeled`) as JSON text, and as
/// lines for the log.
std::string modeled_lines(const Scene& scene);

void write_sliding_summary(const Scene& scene, const homogenization::SlidingResult& r, int ranks,
                           const std::string& path);
void write_compression_summary(const Scene& scene, const problems::CompressionResult& r,
                               const std::string& path);

}  // namespace slipscale::io
