#pragma once
/// \file command_line.hpp
/// \brief The command line of `slipscale` (DESIGN.md §4): commands `run`, `check`, `keys`,
/// `help`, options in any order, `--help` for the program and each command, `--version`.
/// Parsed before MPI and Kokkos start, so a bad call does no work.

#include <stdexcept>
#include <string>
#include <vector>

namespace slipscale::io {

/// \brief A malformed call; the message names the option or argument (exit status 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CommandLine {
  std::string command;            ///< run | check | keys | help | version
  std::string scene;              ///< the scene file (run, check)
  std::string topic;              ///< help: the command asked about ("" = the program)
  std::string out;                ///< --out DIR ("" = the default directory)
  std::vector<std::string> sets;  ///< every --set key=value, in order
  bool force = false;             ///< --force: reuse a directory that holds an earlier run
  std::string restart;            ///< --restart DIR: continue the run in DIR
  bool help = false;              ///< --help: print the command's help and exit 0
  bool profile = false;           ///< --profile: print the timer tree at the end (run)
};

/// \brief Parse argv (without touching it). Throws UsageError.
CommandLine parse_command_line(int argc, const char* const* argv);

/// \brief The help text of a command ("" = the program).
std::string help_text(const std::string& command);

/// \brief "slipscale <version> (<git commit>)".
std::string version_text();
/// \brief The git commit the program was built from (`git describe --always --dirty`).
std::string git_version();

}  // namespace slipscale::io
