/// \file sweep.cpp
/// \brief Running a study's cases over MPI sub-communicators (sweep.hpp).
#include "study/sweep.hpp"

#include <mpi.h>
#include <yaml-cpp/yaml.h>
#include <Teuchos_CommHelpers.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "io/checkpoint.hpp"
#include "io/output_dir.hpp"
#include "io/resolved_scene.hpp"
#include "io/run_files.hpp"
#include "io/scene.hpp"
#include "runner/run_scene.hpp"
#include "study/study.hpp"
#include "study/study_table.hpp"
#include "util/raw_mpi.hpp"
#include "util/stop_signal.hpp"

namespace slipscale::study {

namespace {

using CommPtr = Teuchos::RCP<const Teuchos::Comm<int>>;

/// Shared counters on world rank 0 (next case to take, cases done, cases run), advanced with
/// MPI_Fetch_and_op under a passive-target epoch open for the whole sweep.
class SharedCounters {
 public:
  explicit SharedCounters(MPI_Comm world) {
    int rank = 0;
    MPI_Comm_rank(world, &rank);
    MPI_Win_allocate(rank == 0 ? 3 * sizeof(long) : 0, sizeof(long), MPI_INFO_NULL, world, &base_,
                     &win_);
    if (rank == 0) base_[0] = base_[1] = base_[2] = 0;
    MPI_Barrier(world);
    MPI_Win_lock_all(0, win_);
  }
  ~SharedCounters() {
    MPI_Win_unlock_all(win_);
    MPI_Win_free(&win_);
  }
  /// Add one to counter k; returns its value before.
  long take(int k) {
    const long one = 1;
    long before = 0;
    MPI_Fetch_and_op(&one, &before, MPI_LONG, 0, k, MPI_SUM, win_);
    MPI_Win_flush(0, win_);
    return before;
  }
  /// The value of counter k.
  long read(int k) {
    long value = 0;
    MPI_Fetch_and_op(nullptr, &value, MPI_LONG, 0, k, MPI_NO_OP, win_);
    MPI_Win_flush(0, win_);
    return value;
  }

 private:
  long* base_ = nullptr;
  MPI_Win win_;
};

/// Whether dir holds a finished run of this resolved scene.
bool finished_earlier(const std::string& dir, const std::string& scene_content) {
  namespace fs = std::filesystem;
  if (!fs::exists(dir + "/summary.json") || !fs::exists(dir + "/scene.yaml")) return false;
  try {
    const YAML::Node summary = YAML::LoadFile(dir + "/summary.json");
    if (!summary["status"] || summary["status"].as<std::string>() != "finished") return false;
    return YAML::Dump(YAML::LoadFile(dir + "/scene.yaml")) == scene_content;
  } catch (const YAML::Exception&) {
    return false;  // unreadable: run it again
  }
}

std::string duration(double s) {
  char buf[64];
  if (s < 120)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 7200)
    std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else
    std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}

std::string swept_text(const Case& c) {
  std::string t;
  for (const auto& [k, v] : c.swept) t += (t.empty() ? "" : " ") + k + "=" + v;
  return t;
}

/// Every case's scene, resolved and checked before anything runs.
std::vector<io::Scene> resolve_cases(const Study& s, const std::vector<Case>& cases) {
  std::vector<io::Scene> scenes;
  for (const Case& c : cases) {
    try {
      scenes.push_back(io::read_scene(s.scene, c.overrides));
    } catch (const io::SceneError& e) {
      throw StudyError("study '" + s.path + "': case " + c.id + " (" + swept_text(c) +
                       "): " + e.what());
    }
  }
  return scenes;
}

struct Progress {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  int total = 0;
};

/// One case on its group (collective over the group): skipped when finished earlier, else run.
/// Returns 1 run and finished, 2 skipped, 3 failed.
int one_case(const Study& s, const Case& c, const io::Scene& scene, const std::string& dir,
             const CommPtr& group, SharedCounters& counters, const Progress& p) {
  const bool leader = group->getRank() == 0;
  const std::string scene_now = io::scene_content(scene);
  int skip = leader && finished_earlier(dir, scene_now) ? 1 : 0;
  Teuchos::broadcast(*group, 0, Teuchos::outArg(skip));
  // A case stopped half-way (a signal, a kill) continues from its checkpoint.
  int resume = !skip && leader &&
               io::checkpoint_matches(io::checkpoint_path(dir), scene_now, group->getSize());
  Teuchos::broadcast(*group, 0, Teuchos::outArg(resume));
  int rc = 0;
  if (!skip) {
    runner::RunOptions opt;
    opt.out = dir;
    opt.force = !resume;
    opt.restart = resume;
    opt.console = false;
    opt.header = "case " + c.id + " of study '" + s.name + "' (" + io::version_text() + ")";
    rc = runner::run_scene(scene, group, opt);
  }
  if (!leader) return 0;
  const long done = counters.take(1) + 1;
  const long ran = skip ? counters.read(2) : counters.take(2) + 1;
  const CaseRow row = read_case(dir);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - p.start).count();
  std::string line = "[" + std::to_string(done) + "/" + std::to_string(p.total) + "] " + c.id +
                     " " + swept_text(c) + ": ";
  if (skip)
    line += "finished earlier, skipped";
  else
    line += row.status + (resume ? " (resumed from its checkpoint)" : "") + " in " +
            duration(row.wall_seconds) + (row.status == "finished" ? "" : " (" + row.failure + ")");
  if (ran > 0 && done < p.total) line += "; ETA " + duration(elapsed / ran * (p.total - done));
  std::cout << line << std::endl;
  return skip ? 2 : (rc == 0 ? 1 : 3);
}

/// The study directory: DIR/cases/ and DIR/study.yaml (the study as read), by rank 0.
void start_study_dir(const Study& s, const std::string& out) {
  std::filesystem::create_directories(out + "/cases");
  io::write_atomically(out + "/study.yaml",
                       "# study '" + s.path + "' as read by " + io::version_text() + "\n" + s.text);
}

/// The study and every case's scene, checked before anything runs (every rank reads them).
/// Throws StudyError (or the error of a derived key's value).
struct Loaded {
  Study study;
  std::vector<Case> cases;
  std::vector<io::Scene> scenes;
};

Loaded load(const io::CommandLine& cl, const Teuchos::Comm<int>& comm) {
  Loaded l;
  l.study = read_study(cl.scene, cl.sets);
  l.cases = expand_cases(l.study);
  l.scenes = resolve_cases(l.study, l.cases);
  if (comm.getSize() % l.study.ranks_per_case != 0)
    throw StudyError("study '" + l.study.path + "': key 'ranks_per_case' = " +
                     std::to_string(l.study.ranks_per_case) + " does not divide the " +
                     std::to_string(comm.getSize()) + " ranks; allowed: a divisor of them");
  return l;
}

/// Every group takes the next case from the shared counter until none is left; returns each
/// case's outcome (one_case), summed over the world.
std::vector<int> run_cases(const Loaded& l, const std::string& out, const CommPtr& comm) {
  const Study& s = l.study;
  const CommPtr group = comm->split(comm->getRank() / s.ranks_per_case, comm->getRank());
  std::vector<int> outcome(l.cases.size(), 0);
  {
    SharedCounters counters(util::raw_mpi(*comm));
    Progress progress;
    progress.total = static_cast<int>(l.cases.size());
    for (;;) {
      // SIGINT/SIGTERM: the running cases stop after a checkpoint, no new case starts.
      int stop = util::stop_signal();
      Teuchos::broadcast(*group, 0, Teuchos::outArg(stop));
      if (stop) break;
      long next = group->getRank() == 0 ? counters.take(0) : 0;
      Teuchos::broadcast(*group, 0, Teuchos::outArg(next));
      if (next >= static_cast<long>(l.cases.size())) break;
      const Case& c = l.cases[next];
      outcome[next] =
          one_case(s, c, l.scenes[next], out + "/cases/" + c.id, group, counters, progress);
    }
    comm->barrier();
  }
  std::vector<int> all(outcome.size(), 0);
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, static_cast<int>(outcome.size()), outcome.data(),
                     all.data());
  return all;
}

}  // namespace

int sweep_main(const io::CommandLine& cl, CommPtr comm) {
  const bool root = comm->getRank() == 0;
  Loaded l;
  try {
    l = load(cl, *comm);
  } catch (const std::exception& e) {
    if (root) std::cerr << "slipscale: " << e.what() << "\n";
    return 1;
  }
  const Study& s = l.study;
  const std::string out = cl.out.empty() ? "results/" + s.name : cl.out;
  int ok = 1;
  if (root) try {
      start_study_dir(s, out);
    } catch (const std::exception& e) {
      std::cerr << "slipscale: study directory '" << out << "': " << e.what() << "\n";
      ok = 0;
    }
  Teuchos::broadcast(*comm, 0, Teuchos::outArg(ok));
  if (!ok) return 1;
  if (root)
    std::cout << "slipscale: study '" << s.name << "': " << l.cases.size() << " cases of '"
              << s.scene << "', " << comm->getSize() / s.ranks_per_case << " at a time ("
              << s.ranks_per_case << " rank(s) each), outputs in " << out << std::endl;
  util::catch_stop_signals();
  const std::vector<int> outcome = run_cases(l, out, comm);
  int failed = 0;
  if (root) {
    const StudyTable table = write_study_table(s, l.cases, outcome, out);
    failed = table.failed;
    std::cout << "slipscale: study '" << s.name << "': " << l.cases.size() << " cases, "
              << table.finished << " finished (" << table.skipped << " of them earlier, skipped), "
              << table.failed << " failed; table " << out << "/study.csv\n";
    io::plot("plot_study.py", out, "study.png");
  }
  Teuchos::broadcast(*comm, 0, Teuchos::outArg(failed));
  if (util::stop_signal()) {
    if (root)
      std::cout << "slipscale: study stopped by " << util::signal_name(util::stop_signal())
                << "; rerun the same command to resume (stopped cases continue from their "
                   "checkpoints)\n";
    return 128 + util::stop_signal();
  }
  return failed > 0 ? 1 : 0;
}

}  // namespace slipscale::study
