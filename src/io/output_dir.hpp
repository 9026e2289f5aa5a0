#pragma once
/// \file output_dir.hpp
/// \brief A run's output directory that cannot mislead: chosen and checked before any work
/// (a file, a path under a file or an unwritable place is refused), never mixed with an earlier
/// run's outputs (refused unless --force, which removes them), and files written atomically.

#include <stdexcept>
#include <string>
#include <vector>

namespace slipscale::io {

/// \brief The output directory cannot be used; the message names it and why.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief The files a run writes (an earlier run's, when found in a directory).
const std::vector<std::string>& run_output_files();

/// \brief results/<name>, or results/<name>-<8 hex digits of the --set strings> when there
/// are any (so a run with overrides never overwrites the plain scene's results).
std::string default_output_dir(const std::string& scene_name,
                               const std::vector<std::string>& overrides);

/// \brief Create dir (and its parents) and check that a file can be written there. A directory
/// that is not empty is refused unless `force`; then the earlier run's files (run_output_files)
/// and its field frames (fields/) are removed. Throws OutputError.
void prepare_output_dir(const std::string& dir, bool force);

/// \brief Write text to path through a temporary file and a rename, so a reader sees the old
/// file or the new one, never a partial one. Throws OutputError.
void write_atomically(const std::string& path, const std::string& text);

}  // namespace slipscale::io
