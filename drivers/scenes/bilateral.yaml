# Bilateral roughness (Fig. 7): the master carries a cosine of wavelength L0/3 and RMS
# sigma(1)/7.5 besides the slave's; viscoelastic bodies. The edge tangent after a failed line
# search (solver.newton.edge_tangent) and the periodic predictor (the contact spot's jumps from
# one master bump to the next recur every slip period), the slip-reversal step and the ramp's
# force-limited predictor: no halving in 10 T0 of dragging (29 before the first two, 3 before
# the last two; README, Running scenes).
name: bilateral
problem: sliding
roughness: {type: bilateral, master_ratio: 7.5, master_harmonic: 3}
contact: {friction: 0.2}
solver:
  newton: {relative_tolerance: 1.0e-8, edge_tangent: true, periodic_predictor: true,
           reversal_step: true, ramp_force_limit: 1.2, reject_contact_free: true,
           watchdog: true}
