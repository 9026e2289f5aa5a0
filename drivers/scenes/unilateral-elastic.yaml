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
  newton: {relative_tolerance: 1.0e-8}
