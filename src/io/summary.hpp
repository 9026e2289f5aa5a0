#pragma once
/// \file summary.hpp
/// \brief OUT/summary.json, the stable interface that studies, plots and checks read
/// (DESIGN.md §4): `schema_version`, `scene`, `problem`, `modeled` (what physics ran, what was
/// skipped and why), `averages` (DESIGN.md §4 names, only what the scene's outputs publish),
/// `identities` with `identity_notes`, `running_average`, `iterations`, `timings`,
/// `wall_seconds`, `converged` (and `failure`).

#include <string>
#include <vector>

#include "homogenization/sliding_record.hpp"
#include "io/scene.hpp"
#include "problems/compression_record.hpp"

namespace slipscale::io {

/// \brief The version of summary.json's layout; raised whenever a key changes meaning or goes.
constexpr int summary_schema_version = 3;

/// \brief How the run stands: running, finished or failed (with the reason).
struct RunStatus {
  std::string status = "running";
  std::string failure;
  int ranks = 1;
  std::string started_utc;  ///< ISO 8601
  /// The self-consistent iteration (paper §4.3), when the scene asks for it: ϑ̄_c of each run
  /// (run k with θ̄⁽¹⁾ = θ̄⁽²⁾ + ϑ̄_c of run k − 1, run 1 with ϑ̄_c = 0), converged or not.
  std::vector<double> self_consistent_jumps;
  bool self_consistent_converged = false;
  /// Restarts (`run --restart`): the accepted steps of the checkpoint each continued from.
  std::vector<long long> restarted_after_steps;
  double peak_rss_mb = 0.0;  ///< at the end: the largest peak resident memory of a rank (MB)
};

/// \brief The current time in UTC, ISO 8601.
std::string utc_now();

/// \brief What a reader of the results should know: identities off by more than 2 %,
/// averages still moving over the last T₀ (more than 1e-3 relative) or not checkable (a window
/// under 2 T₀), stabilized (not equilibrated) steps.
std::vector<std::string> sliding_warnings(const homogenization::SlidingResult& r);

/// \brief What the scene modeled and skipped (summary.json's `modeled`) as JSON text, and as
/// lines for the log.
std::string modeled_lines(const Scene& scene);

/// \brief r null: the run has not produced results (status running, or failed before).
void write_sliding_summary(const Scene& scene, const RunStatus& status,
                           const homogenization::SlidingResult* r, const std::string& path);
void write_compression_summary(const Scene& scene, const RunStatus& status,
                               const problems::CompressionResult* r, const std::string& path);
/// \brief The summary of a run without results (starting, or failed before any), whatever
/// its problem.
void write_summary(const Scene& scene, const RunStatus& status, const std::string& path);

}  // namespace slipscale::io
