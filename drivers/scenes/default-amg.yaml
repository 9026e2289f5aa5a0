# The default sample solved by Belos CG preconditioned with MueLu smoothed aggregation
# (2 equations per node, rigid-body near-nullspace), the choice for large samples.
name: default-amg
problem: compression
roughness: {type: unilateral}
loading: {pressure: 1.0, ramp_steps: 5}
solver:
  linear:
    type: Belos
    reuse preconditioner: false
    Belos:
      method: CG
      Convergence Tolerance: 1.0e-12
      Maximum Iterations: 500
    MueLu:
      # MueLu keys contain colons: quote them.
      verbosity: none
      multigrid algorithm: sa
      "coarse: max size": 200
      "smoother: type": CHEBYSHEV
