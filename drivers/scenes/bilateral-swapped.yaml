# Bilateral roughness with the profiles exchanged (Fig. 7): the long wave on the master, the
# short one on the slave. The edge tangent after a failed line search, as in bilateral.yaml
# (solver.newton.edge_tangent), the slip-reversal step and the ramp's force-limited predictor:
# no halving in 10 T0 of dragging (57 before the edge tangent, 2 before the last two; README,
# Running scenes). The periodic predictor is not set: with it the scene halved 6 times instead
# of 4 (measured before the edge tangent held the points that the rejected full step put in
# contact).
name: bilateral-swapped
problem: sliding
roughness: {type: bilateral, master_ratio: 7.5, master_harmonic: 3, swapped: true}
contact: {friction: 0.2}
solver:
  newton: {relative_tolerance: 1.0e-8, edge_tangent: true, reversal_step: true,
           ramp_force_limit: 1.2, reject_contact_free: true}
