"""Regression check of a driver's one-line summary (nalu-wind check_norms style).

usage: check_summary.py [--regenerate] REFERENCE.json -- COMMAND ...

Runs COMMAND, takes the line starting with 'SUMMARY', parses its key=value pairs and compares
every numeric value with REFERENCE.json (entries {"value", "rtol", "atol"}). --regenerate
rewrites the reference values deliberately (tolerances kept, defaults rtol 1e-8, atol 1e-12).
"""
import json
import subprocess
import sys


def parse(line):
    out = {}
    for tok in line.split()[1:]:
        k, _, v = tok.partition("=")
        try:
            out[k] = float(v)
        except ValueError:
            out[k] = v
    return out


def run_summary(cmd, env=None, who="check_summary"):
    """Runs cmd (echoing its output) and returns its last SUMMARY line parsed, or None with the
    reason printed."""
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
    sys.stdout.write(proc.stdout)
    sys.stderr.write(proc.stderr)
    if proc.returncode != 0:
        print(f"{who}: command failed with exit code {proc.returncode}")
        return None
    lines = [l for l in proc.stdout.splitlines() if l.startswith("SUMMARY")]
    if not lines:
        print(f"{who}: no SUMMARY line in the output")
        return None
    return parse(lines[-1])


def main(argv):
    regen = "--regenerate" in argv
    argv = [a for a in argv if a != "--regenerate"]
    sep = argv.index("--")
    ref_path, cmd = argv[0], argv[sep + 1:]
    got = run_summary(cmd)
    if got is None:
        return 1
    if regen:
        try:
            ref = json.load(open(ref_path))
        except FileNotFoundError:
            ref = {}
        for k, v in got.items():
            if isinstance(v, float):
                e = ref.get(k, {"rtol": 1e-8, "atol": 1e-12})
                e["value"] = v
                ref[k] = e
        json.dump(ref, open(ref_path, "w"), indent=2, sort_keys=True)
        print(f"check_summary: regenerated {ref_path}")
        return 0
    ref = json.load(open(ref_path))
    bad = 0
    for k, e in sorted(ref.items()):
        if k not in got:
            print(f"check_summary: {k} missing from the summary")
            bad += 1
            continue
        diff = abs(got[k] - e["value"])
        ok = diff <= e["atol"] + e["rtol"] * abs(e["value"])
        print(f"  {k:20s} {got[k]: .12e}  reference {e['value']: .12e}  diff {diff:.2e}"
              f"  {'ok' if ok else 'FAIL'}")
        bad += 0 if ok else 1
    print(f"{len(ref) - bad} passed, {bad} failed")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
