# Bilateral roughness with elastic bodies (Fig. 7, the case without viscous dissipation).
# Elastic bodies have no memory, so after the onset the response is periodic in the slip with
# period L (one T0 of dragging): 3 T0 of dragging averaged over the last two periods give the
# converged time averages (summary.json's running averages compare the two periods).
# The pair meets stick-slip snap-throughs that no quasi-static path crosses: Newton falls back
# to pseudo-transient continuation and, where that fails too, to the stabilized step
# (README, Newton's fallbacks); the results table counts those steps. About 4 min on one core
# of the development machine (248 s, 295 halvings, measured 2026-12-24).
name: bilateral-elastic
problem: sliding
roughness: {type: bilateral, master_ratio: 7.5, master_harmonic: 3}
material:
  slave:  {mu_oe: 5.0, mu_ov: 0.0}
  master: {mu_ov: 0.0}
contact: {friction: 0.2}
loading: {drag_time: 3.0}
averaging: {start: 1.0, duration: 2.0}
solver:
  newton: {relative_tolerance: 1.0e-8}
