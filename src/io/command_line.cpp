#include "io/command_line.hpp"

// Written at build time by cmake/SlipscaleVersion.cmake (version.cpp in the build tree).
extern const char* slipscale_git_version;
extern const char* slipscale_project_version;

namespace slipscale::io {

namespace {

const char* const commands[] = {"run", "sweep", "check", "keys", "help"};
const char* const command_list = "run, sweep, check, keys, help";

bool is_command(const std::string& s) {
  for (const char* c : commands)
    if (s == c) return true;
  return false;
}

}  // namespace

CommandLine parse_command_line(int argc, const char* const* argv) {
  CommandLine cl;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const std::string& option) {
      if (i + 1 >= argc) throw UsageError("option '" + option + "' needs a value");
      return std::string(argv[++i]);
    };
    if (a == "--help" || a == "-h") {
      cl.help = true;
    } else if (a == "--version") {
      cl.command = "version";
      return cl;
    } else if (a == "--out") {
      cl.out = value(a);
    } else if (a.rfind("--out=", 0) == 0) {
      cl.out = a.substr(6);
    } else if (a == "--set") {
      cl.sets.push_back(value(a));
    } else if (a.rfind("--set=", 0) == 0) {
      cl.sets.push_back(a.substr(6));
    } else if (a == "--force") {
      cl.force = true;
    } else if (a == "--profile") {
      cl.profile = true;
    } else if (a == "--restart") {
      cl.restart = value(a);
    } else if (a.rfind("--restart=", 0) == 0) {
      cl.restart = a.substr(10);
    } else if (a.size() > 1 && a[0] == '-') {
      throw UsageError("unknown option '" + a +
                       "'; allowed: --out DIR, --set key=value, "
                       "--force, --restart DIR, --profile, --help, --version");
    } else {
      positional.push_back(a);
    }
  }
  if (positional.empty()) {
    if (cl.help) {
      cl.command = "help";
      return cl;
    }
    throw UsageError(std::string("no command; allowed: ") + command_list);
  }
  cl.command = positional[0];
  if (!is_command(cl.command))
    throw UsageError("unknown command '" + cl.command + "'; allowed: " + command_list);
  if (cl.command == "help") {
    if (positional.size() > 2) throw UsageError("'help' takes at most one command");
    cl.topic = positional.size() == 2 ? positional[1] : "";
    if (!cl.topic.empty() && !is_command(cl.topic))
      throw UsageError("unknown command '" + cl.topic + "'; allowed: " + command_list);
    return cl;
  }
  if (cl.help) {
    cl.topic = cl.command;
    cl.command = "help";
    return cl;
  }
  const bool needs_scene = cl.command == "run" || cl.command == "check" || cl.command == "sweep";
  const std::string what = cl.command == "sweep" ? "study file" : "scene file";
  if (needs_scene && positional.size() != 2)
    throw UsageError(positional.size() < 2 ? "'" + cl.command + "' needs a " + what
                                           : "'" + cl.command + "' takes one " + what + ", got " +
                                                 std::to_string(positional.size() - 1));
  if (!needs_scene && positional.size() != 1)
    throw UsageError("'" + cl.command + "' takes no arguments, got '" + positional[1] + "'");
  if (needs_scene) cl.scene = positional[1];
  if (cl.command != "run" && cl.command != "sweep" && (!cl.out.empty() || cl.force))
    throw UsageError("'" + cl.command + "' takes no --out or --force (only run and sweep do)");
  if (cl.profile && cl.command != "run")
    throw UsageError("'" + cl.command + "' takes no --profile (only run does)");
  if (!cl.restart.empty() && cl.command != "run")
    throw UsageError("'" + cl.command + "' takes no --restart (only run does)");
  if (!cl.restart.empty() && (cl.force || (!cl.out.empty() && cl.out != cl.restart)))
    throw UsageError(
        "--restart DIR continues the run in DIR: no --force, and no --out other "
        "than DIR");
  if (cl.command == "sweep" && cl.force)
    throw UsageError("'sweep' takes no --force: it resumes, skipping finished cases");
  if (cl.command == "keys" && !cl.sets.empty()) throw UsageError("'keys' takes no --set");
  return cl;
}

std::string help_text(const std::string& command) {
  if (command == "run")
    return R"(usage: slipscale run SCENE.yaml [--out DIR] [--set key.path=value ...] [--force]
       slipscale run SCENE.yaml --restart DIR [--set key.path=value ...]

Runs one scene: the sliding test (problem: sliding) or the compression check.
  --out DIR        output directory (default results/<scene name>, or
                   results/<scene name>-<hash of the --set values> when there are --set)
  --set k.p=v      override a scene key (any number; `slipscale keys` lists them)
  --force          reuse a directory that holds an earlier run (its outputs are removed first)
  --profile        print the tree of the run's timers at the end (always in DIR/profile.txt)
  --restart DIR    continue the sliding run in DIR from DIR/checkpoint.h5 (same scene and
                   --set values, same number of ranks; refused otherwise, nothing written)
Writes, in DIR: scene.yaml (the resolved scene: every key, its value and where it came from,
first), summary.json (status running/finished/failed; averages, identities, inputs, units),
series.csv and series_columns.csv (one row per step; name, unit and meaning of each column),
newton.log, timings.txt, and a plot (sliding.png or compression.png); the sliding test also
checkpoint.h5 (keys checkpoint.*: at an interval, at the end, and at SIGINT/SIGTERM, after
which it stops) and, with fields.interval > 0, fields/*.h5 + fields.xdmf (open in ParaView).
Exit status: 0 finished, 1 failed (the reason is printed and in summary.json), 2 usage error,
130/143 stopped by SIGINT/SIGTERM after a checkpoint (status interrupted).
Options may come before or after the scene.
Examples:
  slipscale run drivers/scenes/default.yaml
  slipscale run drivers/scenes/default.yaml --set loading.drag_time=1 --set averaging.start=0 \
      --set averaging.duration=1 --out /tmp/quick
  mpiexec -n 2 slipscale run drivers/scenes/default-amg.yaml
)";
  if (command == "sweep")
    return R"(usage: [mpiexec -n N] slipscale sweep STUDY.yaml [--out DIR] [--set key.path=value ...]

Runs a study: the cases of a base scene over its axes (a grid, zipped lists, seeds, derived
keys), each into DIR/cases/<case>/ (scene.yaml, summary.json, series.csv, ...), on MPI
sub-communicators of ranks_per_case ranks (default 1) that take the next case as they finish.
Every case's scene is resolved and checked before any runs. Writes DIR/study.csv (one row per
case: swept values, status, wall time, averages, identities) and DIR/study.yaml (the study as
read). Resumable: a rerun skips each case whose directory holds a finished summary of the same
resolved scene. A case that fails is recorded with its reason; the others go on.
  --out DIR        study directory (default results/<study name>)
  --set k.p=v      override a scene key in every case (before the study's axes)
Exit status: 0 every case finished, 1 some failed (counted in the last line), 2 usage error.
Study file: see docs/studies.md. Example:
  mpiexec -n 2 slipscale sweep drivers/studies/fig8-velocity.yaml
)";
  if (command == "check")
    return R"(usage: slipscale check SCENE.yaml [--set key.path=value ...]

Validates the scene (and the --set overrides) and prints the resolved scene — every key with its
value and where it came from (file, default, --set) — without running anything.
Exit status: 0 valid, 1 invalid (the message names the key, the value and what is allowed),
2 usage error.
)";
  if (command == "keys")
    return R"(usage: slipscale keys

Lists every scene key with its type, default, allowed values and meaning. Exit status 0.
)";
  return R"(usage: slipscale COMMAND [options]

slipscale computes the macroscopic thermomechanical sliding-contact response of soft rough
interfaces (friction coefficient, temperature jump, heat partitioning) by space-time
homogenization over a two-body micromechanical sample (Temizer 2016, JMPS).

Commands:
  run SCENE.yaml [--out DIR] [--set k=v ...] [--force]   run a scene
  sweep STUDY.yaml [--out DIR] [--set k=v ...]           run a study (cases over MPI)
  check SCENE.yaml [--set k=v ...]                       validate and print the resolved scene
  keys                                                   list every scene key
  help [COMMAND]                                         this text, or a command's
Options: --help (also after a command), --version.
Exit status: 0 success, 1 failure (named in one line), 2 usage error.
)";
}

std::string git_version() {
  return slipscale_git_version;
}

std::string version_text() {
  return std::string("slipscale ") + slipscale_project_version + " (" + slipscale_git_version + ")";
}

}  // namespace slipscale::io
