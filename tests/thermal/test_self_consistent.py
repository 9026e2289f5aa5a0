"""The self-consistent temperature jump (issue 15, paper §4.3): with h̄ᶜ given and
thermal.self_consistent_tolerance > 0, slipscale repeats whole runs with θ̄⁽¹⁾ = θ̄⁽²⁾ + ϑ̄_c of
the run before, from ϑ̄_c = 0. Scene: the coarse default pair (cubic 8 × 5 per body), two-phase
thermal test with h̄ᶜ = 1.5 and k_c = 10. Asserted:
- it converges (measured: 4 runs, ϑ̄_c = 4.96487, 4.82217, 4.82361, 4.82359 K; the first run
  with θ̄⁽¹⁾ = θ̄⁽²⁾, so its ϑ̄_c differs from the converged one by 0.14 K: the jump does feed back);
- the fixed point: a plain run with θ̄⁽¹⁾ set to θ̄⁽²⁾ + the converged ϑ̄_c gives that ϑ̄_c back
  to the tolerance 1e-4 K (measured 1.5e-7 K), and its k̄_m equals the converged run's to 1e-6
  (measured 4e-8);
- a scene that sets material.slave.temperature_C as well is refused, naming both keys.

usage: python3 test_self_consistent.py SLIPSCALE WORKDIR
"""
import json
import os
import shutil
import subprocess
import sys

exe, work = sys.argv[1], sys.argv[2]
failures = []


def check(cond, what):
    print(("ok    " if cond else "FAIL  ") + what)
    if not cond:
        failures.append(what)


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
os.chdir(work)
tol = 1e-4
open("sc.yaml", "w").write(f"""name: sc
roughness: {{type: unilateral}}
sample:
  slave:  {{degree: 3, elements: [8, 5]}}
  master: {{degree: 3, elements: [8, 5]}}
loading: {{ramp_steps: 10, drag_time: 0.3, time_step: 0.02}}
averaging: {{start: 0.1, duration: 0.2}}
contact: {{friction: 0.2}}
outputs: {{temperature_jump: true}}
thermal: {{heat_flux: 1.5, k_c: 10.0, self_consistent_tolerance: {tol}}}
solver: {{newton: {{relative_tolerance: 1.0e-8}}}}
""")


def run(out, *sets):
    args = [exe, "run", "sc.yaml", "--out", out]
    for s in sets:
        args += ["--set", s]
    return subprocess.run(args, capture_output=True, text=True)


r = run("sc")
check(r.returncode == 0, f"the self-consistent run finishes ({r.stderr.strip()[-200:]})")
summary = json.load(open("sc/summary.json"))
sc = summary["self_consistent"]
jumps = sc["theta_c_macro_per_run"]
print("theta_c_macro per run:", jumps)
check(sc["converged"] and abs(jumps[-1] - jumps[-2]) < tol, "converged to the tolerance")
check(abs(jumps[0] - jumps[-1]) > 10 * tol, "the jump feeds back (first run differs)")
theta = jumps[-1]
check(abs(summary["averages"]["theta_c_macro"] - theta) == 0.0, "the averages are the last run's")
theta2 = 20.0  # θ₀ = 20 °C, the master's default θ̄⁽²⁾
r = run("plain", "thermal.self_consistent_tolerance=0",
        f"material.slave.temperature_C={theta2 + theta!r}")
plain = json.load(open("plain/summary.json"))["averages"]
d = abs(plain["theta_c_macro"] - theta)
check(r.returncode == 0 and d < tol, f"fixed point: the plain run gives theta_c back ({d:.2e} K)")
dk = abs(plain["k_m"] - summary["averages"]["k_m"]) / summary["averages"]["k_m"]
check(dk < 1e-6, f"and the same k_m ({dk:.2e})")
r = run("both", "material.slave.temperature_C=30")
check(r.returncode == 1 and "self_consistent_tolerance" in r.stderr
      and "material.slave.temperature_C" in r.stderr, f"refused: {r.stderr.strip()}")
print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
