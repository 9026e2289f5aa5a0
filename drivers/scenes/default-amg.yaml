# The default sample solved by Belos GMRES preconditioned with MueLu smoothed aggregation
# (2 equations per node, rigid-body near-nullspace), the iterative alternative to the direct
# solvers (slower than both at every size measured up to 19200 dofs: README, Linear solvers).
# Friction makes the tangent non-symmetric: GMRES, not CG. GMRES to 1e-10 (Newton's tolerance is
# 1e-8): at 1e-12 it lost accuracy in six ramp steps, each then halved.
name: default-amg
problem: sliding
roughness: {type: unilateral}
contact: {friction: 0.2}
solver:
  linear:
    type: Belos
    reuse preconditioner: false
    Belos:
      method: GMRES
      Convergence Tolerance: 1.0e-10
      Maximum Iterations: 500
    MueLu:
      # MueLu keys contain colons: quote them.
      verbosity: none
      multigrid algorithm: sa
      "coarse: max size": 200
      "smoother: type": RELAXATION
      "smoother: params": {"relaxation: type": "Gauss-Seidel", "relaxation: sweeps": 2}
  newton: {relative_tolerance: 1.0e-8, reversal_step: true,
           ramp_force_limit: 1.2, reject_contact_free: true,
           watchdog: true}
