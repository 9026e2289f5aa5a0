# Fig. 8, middle column: k̄_m, ϑ̄_c and γ̄⁽²⁾ of the default scene against the slip velocity,
# log-spaced over three decades, 0.3 to 300 m/s (the viscosity is a material constant, so the Deborah number
# τ v̄_T / L₀ moves with v̄_T: τ = η/μ_ov = 0.01 µs). The time line is shortened to 3 T₀ of
# dragging averaged over its last 2 T₀ (the default's averages are steady from about 1 T₀ after
# the drag onset); the paper's full time line: --set loading.drag_time=10
# --set averaging.start=5 --set averaging.duration=5.
study: fig8-velocity
scene: ../scenes/default.yaml
set: {loading.drag_time: 3.0, averaging.start: 1.0, averaging.duration: 2.0}
grid:
  loading.velocity: [0.3, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0]
