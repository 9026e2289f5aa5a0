"""The command line a user can trust (issue 13): every bad call ends in one line naming the
cause, with exit status 1 (2 for usage) and an output directory that holds nothing that looks
like a result; help, version and check work without running; an earlier run is never mixed
with a new one; a run writes its resolved scene first and says how it ended.

usage: test_cli.py SLIPSCALE SOURCE_DIR WORK_DIR
"""
import json
import os
import shutil
import subprocess
import sys

exe, src, work = sys.argv[1], sys.argv[2], sys.argv[3]
scenes = os.path.join(src, "drivers", "scenes")
compression = os.path.join(scenes, "compression.yaml")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
os.chdir(work)
RESULT_FILES = {"summary.json", "series.csv", "sliding.png", "compression.png", "newton.log"}
failures = []


def run(*args):
    p = subprocess.run([exe, *args], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def check(name, cond, detail=""):
    print(("ok   " if cond else "FAIL ") + name + ("" if cond else ": " + detail))
    if not cond:
        failures.append(name)


def refused(name, args, rc_expected, message, out_dir=None):
    rc, out, err = run(*args)
    lines = [l for l in err.splitlines() if l.strip()]
    check(name + ": exit status", rc == rc_expected, f"rc {rc}, stderr {err!r}")
    check(name + ": one line naming the cause", len(lines) == 1 and message in lines[0],
          f"stderr {err!r}")
    check(name + ": no abort trace", "Abort" not in err and "backtrace" not in err.lower())
    if out_dir is not None:
        held = set(os.listdir(out_dir)) if os.path.isdir(out_dir) else set()
        check(name + ": nothing that looks like a result", not (held & RESULT_FILES),
              f"{out_dir} holds {sorted(held)}")


# Aborts before: a --set value that is not YAML, a --set below a scalar, --out at a file,
# under a file, in an unwritable place.
refused("--set with bad YAML", ["run", compression, "--set", "loading.pressure=[1", "--out", "o1"],
        1, "--set 'loading.pressure=[1': the value '[1' is not valid YAML", "o1")
refused("--set below a scalar", ["run", compression, "--set", "problem.x=1", "--out", "o2"], 1,
        "key 'problem' is not a mapping", "o2")
open("afile", "w").write("x")
refused("--out is a file", ["run", compression, "--out", "afile"], 1,
        "output directory 'afile': 'afile' is a file")
refused("--out under a file", ["run", compression, "--out", "afile/sub"], 1,
        "'afile' is a file, not a directory")
refused("--out unwritable", ["run", compression, "--out", "/proc/slipscale-test"], 1,
        "output directory '/proc/slipscale-test': cannot be created")
# Silent accepts before: an empty file, a comment-only file, a directory, duplicate keys.
open("empty.yaml", "w").write("")
open("comment.yaml", "w").write("# nothing but a comment\n")
os.makedirs("adir", exist_ok=True)
open("dup.yaml", "w").write("loading: {pressure: 1.0}\nloading: {pressure: 2.0}\n")
open("dup2.yaml", "w").write("loading: {pressure: 1.0, pressure: 2.0}\n")
refused("empty file", ["run", "empty.yaml", "--out", "o3"], 1, "scene 'empty.yaml': empty", "o3")
refused("comment-only file", ["run", "comment.yaml", "--out", "o4"], 1, "empty (no keys)", "o4")
refused("directory", ["run", "adir", "--out", "o5"], 1, "is a directory, not a scene file", "o5")
refused("duplicate key", ["run", "dup.yaml", "--out", "o6"], 1,
        "key 'loading': given twice", "o6")
refused("duplicate nested key", ["run", "dup2.yaml", "--out", "o7"], 1,
        "key 'loading.pressure': given twice", "o7")
# Usage errors: exit 2, before any work.
refused("unknown option", ["run", compression, "--outt", "x"], 2, "unknown option '--outt'")
refused("unknown command", ["runn", compression], 2, "unknown command 'runn'")
refused("missing scene", ["run"], 2, "'run' needs a scene file")
refused("--out without a value", ["run", compression, "--out"], 2, "'--out' needs a value")

# Help, version and check do no work and write nothing.
for args in (["--help"], ["help"], ["run", "--help"], ["help", "run"], ["check", "--help"]):
    rc, out, err = run(*args)
    check("help " + " ".join(args), rc == 0 and out.startswith("usage: slipscale") and not err,
          f"rc {rc} err {err!r}")
rc, out, err = run("run", "--help")
check("run --help lists exit statuses and outputs", "Exit status" in out and "scene.yaml" in out)
rc, out, err = run("--version")
check("--version", rc == 0 and out.startswith("slipscale "), out)
rc, out, err = run("check", compression, "--set", "loading.pressure=2.0")
check("check: exit 0", rc == 0, err)
check("check: the overridden key and its source", "pressure: 2  # --set" in out, out[:400])
check("check: a default and its source", "penalty: 1000  # default" in out, out[:400])
check("check: runs nothing", not os.path.exists("results"))

# A run: options in any order, the resolved scene first, a finished summary.
rc, out, err = run("--out", "runs/c", "run", "--set", "loading.ramp_steps=3", compression)
check("run with options before the scene", rc == 0, err)
held = set(os.listdir("runs/c")) if os.path.isdir("runs/c") else set()
check("run writes scene.yaml and summary.json", {"scene.yaml", "summary.json", "series.csv"} <= held,
      str(sorted(held)))
s = json.load(open("runs/c/summary.json"))
check("summary: finished, versioned, dated",
      s.get("status") == "finished" and s.get("schema_version", 0) >= 3 and
      s.get("code_version", "").startswith("slipscale") and s.get("started_utc", "").endswith("Z"),
      str({k: s.get(k) for k in ("status", "schema_version", "code_version", "started_utc")}))
check("summary: inputs with sources",
      s["inputs"]["keys"]["loading"]["ramp_steps"] == 3 and
      s["inputs"]["sources"]["loading.ramp_steps"] == "--set" and
      s["inputs"]["overrides"] == ["loading.ramp_steps=3"], json.dumps(s["inputs"])[:300])
check("summary: units", s["units"].get("pressure") == "MPa", str(s.get("units")))
rc2, out2, err2 = run("run", "--out", "runs/c", compression)
check("reused --out is refused", rc2 == 1 and "is not empty" in err2 and "--force" in err2, err2)
check("the earlier run is untouched", json.load(open("runs/c/summary.json")) == s)
rc3, out3, err3 = run("run", "--force", "--out", "runs/c", compression)
s3 = json.load(open("runs/c/summary.json"))
check("--force replaces the earlier run", rc3 == 0 and s3["inputs"]["overrides"] == [], err3)
# --profile: the timer tree on stdout and in profile.txt, the element assembly inside the run's
# root timer; the peak memory in the summary; only `run` takes it.
rc5, out5, err5 = run("run", "--force", "--profile", "--out", "runs/c", compression)
tree = open("runs/c/profile.txt").read() if os.path.isfile("runs/c/profile.txt") else ""
check("--profile prints the timer tree and writes profile.txt",
      rc5 == 0 and "profile (runs/c/profile.txt)" in out5 and tree.startswith("slipscale:") and
      "|   slipscale: element assembly:" in tree and tree in out5, tree[:400] or err5)
rss = json.load(open("runs/c/summary.json")).get("peak_rss_MB", 0)
check("summary: peak memory", 10 < rss < 10000, str(rss))
refused("--profile with check", ["check", compression, "--profile"], 2,
        "'check' takes no --profile (only run does)")
# Without --out, --set goes to its own directory, not results/<scene>.
rc4, out4, err4 = run("run", compression, "--set", "loading.ramp_steps=2")
dirs = sorted(os.listdir("results")) if os.path.isdir("results") else []
check("--set without --out: its own directory", rc4 == 0 and len(dirs) == 1 and
      dirs[0].startswith("compression-"), str(dirs))

# A run that fails says so: exit 1, the reason on one line and in summary.json (status failed).
rc, out, err = run("run", compression, "--out", "runs/fail", "--set", "solver.newton.max_iterations=1",
                   "--set", "solver.newton.max_cutbacks=0")
s = json.load(open("runs/fail/summary.json"))
check("failed run: exit 1 and the reason", rc == 1 and "Newton failed" in err, err)
check("failed run: summary status failed with the reason",
      s["status"] == "failed" and "Newton failed" in s.get("failure", ""), str(s.get("status")))
# Sanity: an averaging window inside the start-up transient is finished but warned about.
open("transient.yaml", "w").write("""roughness: {type: flat}
sample:
  slave:  {degree: 2, elements: [6, 2]}
  master: {degree: 3, elements: [5, 2]}
material: {slave: {mu_oe: 5.0, mu_ov: 0.0}, master: {mu_ov: 0.0}}
loading: {ramp_steps: 2, drag_time: 0.3, time_step: 0.1}
averaging: {start: 0.0, duration: 0.1}
contact: {friction: 0.3}
""")
rc, out, err = run("run", "transient.yaml", "--out", "runs/transient")
s = json.load(open("runs/transient/summary.json"))
warned = [w for w in s.get("warnings", []) if "(k_d - k_m)/k_m" in w]
check("transient window: finished with a warning in summary.json", rc == 0 and warned,
      str(s.get("warnings")))
check("transient window: the warning in the log", "warning: (k_d - k_m)/k_m" in out, out[-500:])

print(f"{len(failures)} failed" if failures else "all passed")
sys.exit(1 if failures else 0)
