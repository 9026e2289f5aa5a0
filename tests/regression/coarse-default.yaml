# Regression scene: the default sample coarsened (cubic, 8 x 5 elements per body), both phases
# (mechanical and thermal), 2 T0 of dragging averaged over the second. Its SUMMARY line is
# compared with tests/regression/coarse-default.json (README, Verification).
name: coarse-default
roughness: {type: unilateral}
sample:
  slave:  {degree: 3, elements: [8, 5]}
  master: {degree: 3, elements: [8, 5]}
loading: {ramp_steps: 10, drag_time: 2.0, time_step: 0.02}
averaging: {start: 1.0, duration: 1.0}
contact: {friction: 0.2}
outputs: {friction: true, partitioning: true, temperature_jump: true}
solver:
  newton: {relative_tolerance: 1.0e-8}
