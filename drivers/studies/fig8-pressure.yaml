# Fig. 8, left column: k̄_m, ϑ̄_c and γ̄⁽²⁾ of the default scene against the macroscopic contact
# pressure t̄_N (default 1 MPa = 10 bar). Time line shortened as in fig8-velocity.yaml.
study: fig8-pressure
scene: ../scenes/default.yaml
set: {loading.drag_time: 3.0, averaging.start: 1.0, averaging.duration: 2.0}
grid:
  loading.pressure: [0.25, 0.5, 1.0, 1.5, 2.0]
