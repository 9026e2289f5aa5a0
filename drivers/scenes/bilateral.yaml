# Bilateral roughness (Fig. 7): the master carries a cosine of wavelength L0/3 and RMS
# sigma(1)/7.5 besides the slave's; viscoelastic bodies. The edge tangent after a failed line
# search (solver.newton.edge_tangent): 8 halvings in the first 3 T0 of dragging instead of 55
# (README, Scenes).
name: bilateral
problem: sliding
roughness: {type: bilateral, master_ratio: 7.5, master_harmonic: 3}
contact: {friction: 0.2}
solver:
  newton: {relative_tolerance: 1.0e-8, edge_tangent: true}
