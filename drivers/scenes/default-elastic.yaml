# The default sample with elastic bodies (mu_ov = 0): no viscous state, no viscous dissipation
# (the same mechanics as unilateral-elastic, plus the thermal phase: its temperature jump is
# smaller than the viscoelastic default's).
name: default-elastic
problem: sliding
roughness: {type: unilateral}
material:
  slave:  {mu_oe: 5.0, mu_ov: 0.0}
  master: {mu_ov: 0.0}
contact: {friction: 0.2}
solver:
  # as unilateral-elastic: no halving (13 without the last four keys, 1 without the watchdog)
  newton: {relative_tolerance: 1.0e-8, retry_lifted: true, reversal_step: true,
           ramp_force_limit: 1.2, reject_contact_free: true,
           watchdog: true}
outputs: {temperature_jump: true}
