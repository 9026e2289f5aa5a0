# The default sample without microscopic friction (k0 = 0, Fig. 6): all macroscopic friction is
# viscoelastic hysteresis, dissipated in the (softer) master mostly, so gamma2 -> 1.
name: default-k0-zero
problem: sliding
roughness: {type: unilateral}
material:
  slave:  {mu_oe: 5.0}
  master: {}
contact: {friction: 0.0}
solver:
  newton: {relative_tolerance: 1.0e-8, reversal_step: true,
           ramp_force_limit: 1.2, reject_contact_free: true,
           watchdog: true}
