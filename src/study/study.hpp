#pragma once
/// \file study.hpp
/// \brief A study file (docs/studies.md): a base scene and its axes — a grid (cartesian
/// product), zipped lists (varied together), seeds, and keys derived from a swept one — expanded
/// into cases, each a list of scene overrides. Read and checked whole before any case runs; a
/// bad study gets a StudyError that names the key, the value and what is allowed.

#include <stdexcept>
#include <string>
#include <vector>

namespace slipscale::study {

class StudyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief One swept key and its values (each a YAML value in flow style: 10, [15, 9], true).
struct Axis {
  std::string key;
  std::vector<std::string> values;
};

/// \brief value(key) = round?(scale × value(from)); a list scale gives a list.
struct Derived {
  std::string key, from;
  std::vector<double> scale;
  bool list = false;   ///< scale was given as a list
  bool round = false;  ///< rounded to the nearest integer
};

struct Study {
  std::string name;
  std::string path;               ///< the study file
  std::string scene;              ///< the base scene, resolved against the study's folder
  std::vector<std::string> sets;  ///< key=value for every case (the study's `set`, then --set)
  std::vector<Axis> zip;          ///< equal lengths, varied together (one axis, outermost)
  std::vector<Axis> grid;         ///< the cartesian product, the last key varying fastest
  std::vector<Derived> derived;
  int ranks_per_case = 1;
  std::string text;  ///< the file as read
};

/// \brief One case: its index, directory name and swept values (key, value), and the overrides
/// that make its scene (the study's sets, then its swept and derived values).
struct Case {
  int index = 0;
  std::string id;                                          ///< c0001, ...
  std::vector<std::pair<std::string, std::string>> swept;  ///< swept and derived, in order
  std::vector<std::string> overrides;
};

/// \brief Read and check a study file; `sets` (key=value) apply to every case after the file's.
Study read_study(const std::string& path, const std::vector<std::string>& sets = {});

/// \brief Every case of the study, zipped axis outermost, then the grid in file order.
std::vector<Case> expand_cases(const Study& s);

/// \brief The names of the swept and derived keys, in the order of Case::swept.
std::vector<std::string> swept_keys(const Study& s);

}  // namespace slipscale::study
