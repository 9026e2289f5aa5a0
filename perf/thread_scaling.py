#!/usr/bin/env python3
"""Thread scaling of the OpenMP build: bench_assembly's element assembly (elastic and
viscoelastic default sample) and a shortened default scene (0.5 T0 of dragging, both phases)
at 1 ... N threads, each beside the speed-up of a plain FMA loop (BM_FmaLoop) at the same
thread count. The FMA loop measures what the machine gives (two vCPUs that share one core give
about one core together), so the kernels' figure is their speed-up over the FMA loop's.

usage: python3 perf/thread_scaling.py [--build build-omp] [--threads 1,2] [--serial build]
The Serial build (--serial) runs the same scene once, for the one-thread overhead.
"""
import argparse
import json
import os
import re
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BENCHES = ["BM_FmaLoop", "BM_Assembly/4/15/9", "BM_AssemblyViscoelastic/1"]  # /1: with the tangent


def env_for(threads):
    return dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_PROC_BIND="spread",
                OMP_PLACES="threads", OPENBLAS_NUM_THREADS="1")


def bench(build, threads):
    out = subprocess.run(
        [os.path.join(build, "perf", "bench_assembly"),
         "--benchmark_filter=^(" + "|".join(re.escape(b) for b in BENCHES) + ")(/real_time)?$",
         "--benchmark_format=json", "--benchmark_min_time=0.5"],
        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, env=env_for(threads),
        check=True).stdout
    res = {}
    for b in json.loads(out)["benchmarks"]:
        name = b["name"].replace("/real_time", "")
        res[name] = b["real_time"] * {"ms": 1e-3, "us": 1e-6, "ns": 1e-9}[b["time_unit"]]
    return res


def scene(build, threads, work):
    out = os.path.join(work, "scene-%s-%d" % (os.path.basename(build), threads))
    cmd = [os.path.join(build, "drivers", "slipscale"), "run",
           os.path.join(ROOT, "drivers", "scenes", "default.yaml"), "--out", out, "--force",
           "--set", "loading.drag_time=0.5", "--set", "averaging.start=0", "--set",
           "averaging.duration=0.5", "--set", "fields.interval=0"]
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True,
                   env=env_for(threads))
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    return s["wall_seconds"], s["averages"]["k_m"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build-omp"))
    ap.add_argument("--serial", default=os.path.join(ROOT, "build"))
    ap.add_argument("--threads", default="1,%d" % os.cpu_count())
    a = ap.parse_args()
    counts = [int(t) for t in a.threads.split(",")]
    rows = {t: bench(a.build, t) for t in counts}
    with tempfile.TemporaryDirectory() as work:
        runs = {t: scene(a.build, t, work) for t in counts}
        serial = scene(a.serial, 1, work) if a.serial else None
    base = counts[0]
    print("| threads | " + " | ".join("%s ms" % b for b in BENCHES) +
          " | default 0.5 T0 s | FMA speed-up | assembly speed-up (elastic, visco) / FMA's |"
          " scene speed-up / FMA's |")
    print("|---" * (len(BENCHES) + 5) + "|")
    for t in counts:
        r = rows[t]
        fma = rows[base]["BM_FmaLoop"] / r["BM_FmaLoop"]
        el = rows[base]["BM_Assembly/4/15/9"] / r["BM_Assembly/4/15/9"]
        ve = rows[base]["BM_AssemblyViscoelastic/1"] / r["BM_AssemblyViscoelastic/1"]
        sc = runs[base][0] / runs[t][0]
        print("| %d | %s | %.2f | %.2f | %.2f, %.2f | %.2f |" % (
            t, " | ".join("%.2f" % (1e3 * r[b]) for b in BENCHES), runs[t][0], fma, el / fma,
            ve / fma, sc / fma))
    if serial:
        print("Serial build, same scene: %.2f s; OpenMP at %d thread(s) %.2f s: %+.1f %%; "
              "k_m %.15g (Serial) vs %.15g" % (serial[0], base, runs[base][0],
                                               100 * (runs[base][0] / serial[0] - 1), serial[1],
                                               runs[base][1]))


if __name__ == "__main__":
    main()
