# A half-minute taste of the main job: the default scene (Table 1 sample, both phases) with 1.5 T0
# of dragging instead of ten, averaged over the last half T0. The response is steady about one T0
# after the drag onset, so k_m, gamma and theta_c come out close to the full default run's.
name: quick
roughness: {type: unilateral}
contact: {friction: 0.2}
loading: {drag_time: 1.5}
averaging: {start: 1.0, duration: 0.5}
outputs: {friction: true, partitioning: true, temperature_jump: true}
solver:
  newton: {relative_tolerance: 1.0e-8, reversal_step: true,
           ramp_force_limit: 1.2, reject_contact_free: true,
           watchdog: true}
