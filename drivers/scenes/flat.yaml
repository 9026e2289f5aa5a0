# Flat interface, elastic bodies (Fig. 6 reference case): the slave slides on the flat master in
# gross slip everywhere, so k_m = k_d = k0 exactly and all dissipation is frictional.
name: flat
problem: sliding
roughness: {type: flat}
material:
  slave:  {mu_oe: 5.0, mu_ov: 0.0}
  master: {mu_ov: 0.0}
contact: {friction: 0.2}
solver:
  newton: {relative_tolerance: 1.0e-8}
