# Bilateral roughness with elastic bodies (Fig. 7).
name: bilateral-elastic
problem: sliding
roughness: {type: bilateral, master_ratio: 7.5, master_harmonic: 3}
material:
  slave:  {mu_oe: 5.0, mu_ov: 0.0}
  master: {mu_ov: 0.0}
contact: {friction: 0.2}
solver:
  newton: {relative_tolerance: 1.0e-8}
