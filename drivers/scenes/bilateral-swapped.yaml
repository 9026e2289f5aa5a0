# Bilateral roughness with the profiles exchanged (Fig. 7): the long wave on the master, the
# short one on the slave.
name: bilateral-swapped
problem: sliding
roughness: {type: bilateral, master_ratio: 7.5, master_harmonic: 3, swapped: true}
contact: {friction: 0.2}
solver:
  newton: {relative_tolerance: 1.0e-8}
