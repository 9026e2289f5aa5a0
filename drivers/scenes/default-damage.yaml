# The default sample with Simo (Mullins-type) damage on both branches of both bodies
# (DESIGN.md §1.4; Fig. 6): the damage dissipation counts in <V>.
name: default-damage
problem: sliding
roughness: {type: unilateral}
material:
  slave:  {mu_oe: 5.0, damage: true, damage_g_inf: 0.2, damage_alpha: 0.1}
  master: {damage: true, damage_g_inf: 0.2, damage_alpha: 0.1}
contact: {friction: 0.2}
solver:
  # retry_from_last with edge_tangent: ramp step 4 failed from the extrapolation (tip open,
  # the points beside it slipping outwards); retried from the last state it passes at the
  # nominal step, where it used to be halved once (README, Running scenes)
  newton: {relative_tolerance: 1.0e-8, reversal_step: true,
           ramp_force_limit: 1.2, reject_contact_free: true,
           retry_from_last: true, edge_tangent: true, watchdog: true}
