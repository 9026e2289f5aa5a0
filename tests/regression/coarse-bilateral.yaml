# Regression scene: bilateral roughness (Fig. 7) on a coarse sample (cubic, 12 x 5 elements per
# body), mechanical phase only, 2 T0 of dragging averaged over the second. Its SUMMARY line is
# compared with tests/regression/coarse-bilateral.json (README, Verification). With the edge
# tangent after a failed line search (4 halvings; 25 without; 7 before the edge tangent also
# held the points that the rejected full step put in contact).
name: coarse-bilateral
roughness: {type: bilateral, master_ratio: 7.5, master_harmonic: 3}
sample:
  slave:  {degree: 3, elements: [12, 5]}
  master: {degree: 3, elements: [12, 5]}
loading: {ramp_steps: 10, drag_time: 2.0, time_step: 0.02}
averaging: {start: 1.0, duration: 1.0}
contact: {friction: 0.2}
solver:
  newton: {relative_tolerance: 1.0e-8, edge_tangent: true}
