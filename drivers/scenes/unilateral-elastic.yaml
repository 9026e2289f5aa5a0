# Unilateral cosine roughness on the slave, elastic bodies (Fig. 6): no bulk dissipation, so
# k_d = <F>/(t_N v_T); the roughness raises k_m above k0 (geometric contribution).
name: unilateral-elastic
problem: sliding
roughness: {type: unilateral}
material:
  slave:  {mu_oe: 5.0, mu_ov: 0.0}
  master: {mu_ov: 0.0}
contact: {friction: 0.2}
solver:
  # retry_lifted: a failed step whose extrapolated state lifted the slave (carrying less than
  # half the load) is retried from the rigidly balanced state before it is halved: 13 halvings
  # instead of 350, and k_d = k_m to 1e-6 instead of 1.4e-3; with the slip-reversal step and
  # the ramp's force-limited predictor 1, at the onset of gross slip, and with the watchdog
  # step none (README, Running scenes)
  newton: {relative_tolerance: 1.0e-8, retry_lifted: true, reversal_step: true,
           ramp_force_limit: 1.2, reject_contact_free: true,
           watchdog: true}
