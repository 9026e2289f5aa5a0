"""Thread-count independence of a driver's one-line summary (OpenMP build).

usage: check_threads.py RTOL -- COMMAND ...

Runs COMMAND with OMP_NUM_THREADS=1 and with OMP_NUM_THREADS=2 and compares every numeric
value of the two SUMMARY lines: |a - b| <= RTOL |a| + 1e-15. The sums that threads scatter
(element assembly by colour, mortar integrals by util::ordered_scatter) are summed in the same
order at every thread count, so the two runs follow the same path even in a scene whose path
turns round-off into differences far above it (coarse-bilateral). What is left differs within
Newton's tolerance: the residual norms are reduced per thread, which can move a converged
iterate (measured 1.1e-12 on k_m; with atomic scatter, 1.2e-4: another path). README,
Verification.
"""
import os
import sys

from check_summary import run_summary


def summary(cmd, threads):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_PROC_BIND="false")
    got = run_summary(cmd, env, f"check_threads ({threads} thread(s))")
    if got is None:
        raise SystemExit(1)
    return got


def main(argv):
    sep = argv.index("--")
    rtol, cmd = float(argv[0]), argv[sep + 1:]
    one, two = summary(cmd, 1), summary(cmd, 2)
    bad = 0
    for k, a in sorted(one.items()):
        if not isinstance(a, float):
            continue
        b = two.get(k)
        ok = isinstance(b, float) and abs(a - b) <= rtol * abs(a) + 1e-15
        diff = abs(a - b) if isinstance(b, float) else float("nan")
        print(f"  {k:20s} 1 thread {a: .15e}  2 threads {b if b is not None else 'missing'}"
              f"  diff {diff:.2e}  {'ok' if ok else 'FAIL'}")
        bad += 0 if ok else 1
    print(f"check_threads: {bad} value(s) differ by more than rtol {rtol:g}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
