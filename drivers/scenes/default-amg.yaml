# The default sample solved by Belos GMRES preconditioned with MueLu smoothed aggregation
# (2 equations per node, rigid-body near-nullspace), the choice for large samples. Friction
# makes the tangent non-symmetric: GMRES, not CG.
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
      Convergence Tolerance: 1.0e-12
      Maximum Iterations: 500
    MueLu:
      # MueLu keys contain colons: quote them.
      verbosity: none
      multigrid algorithm: sa
      "coarse: max size": 200
      "smoother: type": RELAXATION
      "smoother: params": {"relaxation: type": "Gauss-Seidel", "relaxation: sweeps": 2}
  newton: {relative_tolerance: 1.0e-8}
