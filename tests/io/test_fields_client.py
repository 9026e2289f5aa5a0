"""The field output as a user opens it (issue 16; label client): the coarse unilateral pair
with the thermal phase and a frame every 0.1 T0, then
- h5py: one frame file per 0.1 T0 and the end (13 for 1.3 T0) with its attributes (scene, units,
  code version, step, time), every body grid complete (ny x nx points, all finite);
- the frame's control-point displacements equal the run's own (its final checkpoint's
  u_committed, written by another code path) exactly;
- equilibrium read off the fields: along the slave's top row of Gauss points, the
  Gauss-weighted means of sigma_yy and sigma_xy equal -t_N (the imposed pressure) and the
  step's macroscopic shear traction t_T from series.csv to 1 % (measured 0.15 % and 0.03 %:
  the row is not exactly straight). This checks the stress, its sign convention and the grid
  ordering together;
- ParaView (pvpython under xvfb-run, drivers/render_fields.py) opens fields.xdmf and renders the
  deformed sample coloured by the dissipation density: the PNG exists, more than 15 % of its
  pixels are not the background, and the sample shows more than 50 distinct colours (a colour
  map, not a flat grey: a field that failed to load renders flat);
- pvpython opens fields-slave_face.xdmf: the face curve has the contact pressure, and its mean
  over the curve is positive.

usage: python3 test_fields_client.py SLIPSCALE PVPYTHON XVFB_RUN SOURCE_DIR WORKDIR
"""
import csv
import os
import shutil
import subprocess
import sys

import h5py
import matplotlib.image
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from coarse_scene import fresh_workdir_with_coarse  # noqa: E402

exe, pvpython, xvfb, src, work = sys.argv[1:6]
failures = []


def check(cond, what):
    print(("ok    " if cond else "FAIL  ") + what, flush=True)
    if not cond:
        failures.append(what)


fresh_workdir_with_coarse(work, """outputs: {temperature_jump: true}
fields: {interval: 0.1}
""")
r = subprocess.run([exe, "run", "coarse.yaml", "--out", "out"], capture_output=True, text=True)
check(r.returncode == 0, f"run finished (exit {r.returncode})")

frames = sorted(os.listdir("out/fields"))
check(len(frames) == 13 and all(f.endswith(".h5") for f in frames),
      f"{len(frames)} frame files (13 expected: every 0.1 T0 of 1.3 T0)")
last = h5py.File("out/fields/" + frames[-1], "r")
for a in ("scene", "units", "code_version", "step", "time_us"):
    check(a in last.attrs, f"the frame file has the attribute '{a}'")
check(abs(last.attrs["t_over_T0"] - 1.3) < 1e-9, f"the last frame at t/T0 = 1.3")
nx, ny = 8 * 4, 5 * 4  # elements x Gauss points per direction (P + 1 = 4)
for b in ("slave", "master"):
    for name in ("x", "displacement", "sigma_xx", "sigma_yy", "sigma_xy", "von_mises_inplane",
                 "viscous_strain", "dissipation", "temperature"):
        v = last[b][name][()]
        check(v.shape[0] == nx * ny and np.all(np.isfinite(v)),
              f"{b}/{name}: {v.shape[0]} points, all finite")

ck = h5py.File("out/checkpoint.h5", "r")
u_fields, u_run = last["control_point_dofs/u"][()], ck["u_committed"][()]
check(u_fields.shape == u_run.shape and np.array_equal(u_fields, u_run),
      "control-point displacements equal the run's own (checkpoint u_committed)")

rows = list(csv.DictReader(open("out/series.csv")))
t_N, t_T = float(rows[-1]["pressure"]), float(rows[-1]["t_T"])
L = 10.0
_, w = np.polynomial.legendre.leggauss(4)
wx = np.tile(w / 2 * L / 8, 8)
top = ny - 1
syy = last["slave/sigma_yy"][()].reshape(ny, nx)[top]
sxy = last["slave/sigma_xy"][()].reshape(ny, nx)[top]
m_yy, m_xy = (syy * wx).sum() / L, (sxy * wx).sum() / L
check(abs(m_yy + t_N) <= 0.01 * t_N, f"mean sigma_yy along the slave's top row {m_yy:.6f} = -t_N "
      f"= {-t_N} to 1 % ({abs(m_yy + t_N) / t_N:.2e})")
check(abs(m_xy - t_T) <= 0.01 * abs(t_T), f"mean sigma_xy along the slave's top row {m_xy:.6f} "
      f"= t_T = {t_T:.6f} to 1 % ({abs(m_xy - t_T) / abs(t_T):.2e})")

png = os.path.join(work, "fields.png")
XVFB = [xvfb, "-a", "-s", "-screen 0 1280x1024x24"]  # GLX wants 24-bit colour
render = XVFB + [pvpython, os.path.join(src, "drivers", "render_fields.py"), "out", png]
r = subprocess.run(render, capture_output=True, text=True)
if r.returncode != 0 and "vtkXOpenGLRenderWindow" in r.stderr:
    # Once, under ctest -j beside MPI tests, the X connection to a fresh Xvfb failed: the
    # display server, not the files. Try once more on another display.
    print("render: no X connection (" + r.stderr.strip().splitlines()[-1][:120] + "); again")
    r = subprocess.run([xvfb, "-n", "131"] + render[2:], capture_output=True, text=True)
check(r.returncode == 0 and os.path.exists(png), f"pvpython rendered {png} (exit {r.returncode})"
      + ("" if r.returncode == 0 else r.stderr[-500:]))
if os.path.exists(png):
    img = matplotlib.image.imread(png)[:, :, :3]
    bg = img[0, 0]
    sample = np.any(np.abs(img - bg) > 1e-3, axis=2)
    colours = len(np.unique((img[sample] * 255).astype(int), axis=0))
    check(sample.mean() > 0.15, f"{100 * sample.mean():.0f} % of the pixels show the sample (> 15 %)")
    check(colours > 50, f"{colours} distinct colours on the sample (> 50: coloured by a field)")

probe = os.path.join(work, "face_probe.py")
open(probe, "w").write("""import sys
from paraview.simple import Xdmf3ReaderS, servermanager
from vtk.numpy_interface import dataset_adapter as dsa
r = Xdmf3ReaderS(FileName=[sys.argv[1]])
r.UpdatePipelineInformation()
r.UpdatePipeline(r.TimestepValues[-1])
d = dsa.WrapDataObject(servermanager.Fetch(r))
p = d.PointData["pressure"]
print("FACE", sum(a.shape[0] for a in p.Arrays), sum(float(a.mean()) for a in p.Arrays))
""")
r = subprocess.run(XVFB + [pvpython, probe, "out/fields-slave_face.xdmf"], capture_output=True,
                   text=True)
face = [l.split() for l in r.stdout.splitlines() if l.startswith("FACE")]
check(len(face) == 1 and int(face[0][1]) == 32 and float(face[0][2]) > 0,
      f"ParaView reads the slave face: {face[0][1:] if face else r.stderr[-300:]} (32 points, "
      "mean pressure > 0)")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
