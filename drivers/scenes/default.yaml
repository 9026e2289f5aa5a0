# Default sample of the paper's Table 1 (DESIGN.md §1): unilateral cosine roughness on the
# slave, quartic B-splines, 15 x 9 elements per body, both bodies viscoelastic, t_N = 1 MPa
# (10 bar) ramped over 1 T0 in 20 steps, then 10 T0 of dragging at v_T = 10 m/s with dt = 0.01 T0;
# averages over dragging time [5, 10] T0, or over the last slip period once the response repeats
# (averaging.steady_tolerance: the run then stops after about 3.7 T0). Every output: k, gamma and, from the thermal phase
# (h_c = 1 W/mm^2 into the slave, k_c = 10), the macroscopic temperature jump.
name: default
problem: sliding
sample:
  length: 10.0          # L = L0 (µm)
  height: 6.0           # H = 0.6 L0
  slave:  {degree: 4, elements: [15, 9]}
  master: {degree: 4, elements: [15, 9]}
roughness:
  type: unilateral      # slave z = -sqrt(2) sigma cos(2 pi x / L0)
  wavelength: 10.0      # L0
  rms: 1.5              # sigma(1) = 3 L0 / 20
material:               # thermo-viscoelastic Ogden law of DESIGN.md §1.4, Table 1
  theta0_C: 20.0        # reference temperature
  slave:                # kappa = 12 mu; mu_ov = 5 mu_oe; eta = 1e-2 µs mu_ov (0.25 MPa µs, any velocity)
    mu_oe: 5.0
    damage: false
  master: {}            # mu_oe = slave / 8, the rest computed the same way
loading:
  pressure: 1.0         # MPa
  velocity: 10.0        # m/s: T0 = L0 / v = 1 µs
  ramp_time: 1.0        # T0
  ramp_steps: 20
  drag_time: 10.0       # T0
  time_step: 0.01       # T0
averaging:              # T0 of dragging
  start: 5.0            # the paper's window [5, 10] T0 ...
  duration: 5.0
  steady_tolerance: 1.0e-6  # ... unless one slip period's averages repeat the period before's
                        # to 1e-6: dragging then stops, averages over that last period
contact:
  enforcement: augmented_lagrangian      # or penalty
  penalty: 1000.0       # eps_N = eps_T (MPa/µm)
  friction: 0.2         # k0
  tolerance: 1.0e-4     # µm: penetration / stick slip accepted by the augmented Lagrangian
  ramp_multiplier_trend: true  # each ramp step from the multipliers extrapolated from the last two
outputs: {friction: true, partitioning: true, temperature_jump: true}
thermal:
  k_theta0: 1.0         # W/(m K), both bodies
  k_c: 10.0             # contact conductance h_c = k_c p_N^a theta_c
  exponent: 1.0         # a
  heat_flux: 1.0        # h_c into the slave (W/mm^2)
solver:
  # linear: {type: ...} by default the faster of the banded LU (LAPACK; this sample, 780 dofs)
  # and KLU2 by the measured table (README, Linear solvers); or Belos GMRES + MueLu (default-amg.yaml)
  # periodic_predictor: from the third slip period on, each step predicted from the state one
  # period back (one Newton iteration a step once the response repeats; README "Performance")
  # reversal_step: a line-search trial that reverses a contact point's slip is first tried
  # shortened to where that point sticks; ramp_force_limit: the ramp's extrapolation shortened
  # to carry at most 1.2 x the load (the ramp: 148 -> 109 Newton iterations; README "Performance");
  # reject_contact_free: a line-search trial with no active contact point is rejected;
  # watchdog: a rejected full step is followed by the Newton step from it, taken if that
  # halves the residual (the elastic pairs' onset of gross slip; README "Running scenes")
  newton: {max_iterations: 25, relative_tolerance: 1.0e-8, periodic_predictor: true,
           reversal_step: true, ramp_force_limit: 1.2, reject_contact_free: true,
           watchdog: true}
fields: {interval: 0.5}  # a frame every 0.5 T0 in fields/ + fields.xdmf (ParaView; docs/fields.md)
checkpoint: {interval_seconds: 60}  # continue a stopped run with --restart (also at the end, SIGINT/SIGTERM)
