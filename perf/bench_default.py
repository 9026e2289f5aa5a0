#!/usr/bin/env python3
"""The default scene as a benchmark: runs `slipscale run drivers/scenes/default.yaml` (both
phases) and prints its wall time, the time per phase, ms per Newton iteration, evaluations
(element assembly calls) per step and the peak resident memory, from the run's summary.json.

usage: python3 perf/bench_default.py [--slipscale BIN] [--full] [--out DIR] [--set k=v ...]
  --full   the paper's full time line (10 T0 of dragging, averages over [5, 10] T0): the
           steady-state stop off (averaging.steady_tolerance=0)
Run it on an idle machine; OMP_NUM_THREADS applies to an OpenMP build.
"""
import argparse
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--slipscale", default=os.path.join(ROOT, "build", "drivers", "slipscale"))
    ap.add_argument("--full", action="store_true")
    ap.add_argument("--out", default="/tmp/slipscale-bench-default")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--scene", default=os.path.join(ROOT, "drivers", "scenes", "default.yaml"),
                    help="the scene file (an older binary needs its own version of the default)")
    a = ap.parse_args()
    sets = list(a.set) + (["averaging.steady_tolerance=0"] if a.full else [])
    cmd = [a.slipscale, "run", a.scene, "--out", a.out, "--force"]
    for s in sets:
        cmd += ["--set", s]
    t0 = time.time()
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    elapsed = time.time() - t0
    if done.returncode != 0:
        sys.stderr.write(done.stdout[-4000:])
        sys.exit("bench_default: the run failed (exit %d)" % done.returncode)
    with open(os.path.join(a.out, "summary.json")) as f:
        s = json.load(f)
    it, tl, calls = s["iterations"], s.get("time_line", {}), s.get("timing_calls", {})
    evals = calls.get("element assembly and material update", 0)  # 0: an older slipscale
    wall = s["wall_seconds"]
    print("bench_default: %s (%s, %s)" % ("full time line" if a.full else "default scene",
                                          s.get("code_version", "?"), " ".join(sets) or "as shipped"))
    print("  wall time              %8.2f s (run loop; process %.2f s)" % (wall, elapsed))
    print("  time line              %s after %.3g T0 of dragging, %.3g T0 skipped" %
          (tl.get("stopped_by", "?"), tl.get("dragged_T0", float("nan")),
           tl.get("skipped_T0", float("nan"))))
    print("  steps %d, Newton iterations %d, cutbacks %d, evaluations %d" %
          (it["steps"], it["newton_total"], it["cutbacks"], evals))
    print("  ms per Newton iteration %7.2f" % (1e3 * wall / it["newton_total"]))
    print("  evaluations per step    %7.2f" % (evals / it["steps"]))
    print("  peak memory (RSS)       %7.1f MB" % s.get("peak_rss_MB", float("nan")))
    print("  time per phase (s, calls):")
    for k, v in sorted(s["timings"].items(), key=lambda kv: -kv[1]):
        print("    %-42s %8.2f  %6d  (%.1f ms each)" % (k, v, calls.get(k, 0),
                                                       1e3 * v / max(1, calls.get(k, 0))))
    am = s["averages"]
    print("  k_m %.15g k_d %.15g gamma1 %.15g theta_c %.15g" %
          (am["k_m"], am["k_d"], am["gamma1"], am.get("theta_c_macro", float("nan"))))


if __name__ == "__main__":
    main()
