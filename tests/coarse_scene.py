"""The coarse unilateral pair the script tests run (cubic B-splines, 8 x 5 elements per body,
10 ramp steps and 15 dragging steps of 0.02 T0, k0 = 0.2), written into a fresh work directory.
"""
import os
import shutil

COARSE = """name: coarse
roughness: {type: unilateral}
sample:
  slave:  {degree: 3, elements: [8, 5]}
  master: {degree: 3, elements: [8, 5]}
loading: {ramp_steps: 10, drag_time: 0.3, time_step: 0.02}
averaging: {start: 0.1, duration: 0.2}
contact: {friction: 0.2}
solver: {newton: {relative_tolerance: 1.0e-8}}
"""


def fresh_workdir_with_coarse(work, extra=""):
    """Empty `work`, enter it and write coarse.yaml: COARSE and the `extra` YAML lines."""
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    os.chdir(work)
    with open("coarse.yaml", "w") as f:
        f.write(COARSE + extra)
