# The default sample with elastic bodies (mu_ov = 0): no viscous state, no viscous dissipation.
name: default-elastic
problem: compression
roughness: {type: unilateral}
material:
  slave:  {mu_oe: 5.0, mu_ov: 0.0}
  master: {mu_ov: 0.0}
loading: {pressure: 1.0, ramp_time: 1.0, ramp_steps: 5}
