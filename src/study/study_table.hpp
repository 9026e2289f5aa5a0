#pragma once
/// \file study_table.hpp
/// \brief DIR/study.csv: one row per case from its summary.json — the swept values, status,
/// whether this sweep ran it, wall time, the averages and identities, the failure reason.

#include <map>
#include <string>
#include <vector>

#include "study/study.hpp"

namespace slipscale::study {

/// \brief What a case directory's summary.json says (status "missing" without one).
struct CaseRow {
  std::string status = "missing", failure;
  double wall_seconds = 0.0;
  std::map<std::string, double> averages, identities;
};

CaseRow read_case(const std::string& dir);

struct StudyTable {
  int finished = 0, skipped = 0, failed = 0;
};

/// \brief Write out/study.csv (atomically); outcome per case: 1 run, 2 skipped (finished
/// earlier), 3 failed, 0 not reached.
StudyTable write_study_table(const Study& s, const std::vector<Case>& cases,
                             const std::vector<int>& outcome, const std::string& out);

}  // namespace slipscale::study
