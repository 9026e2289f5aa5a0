# Fig. 8, right column: k̄_m, ϑ̄_c and γ̄⁽²⁾ of the default scene against the master's macroscopic
# surface temperature θ̄⁽²⁾ (default θ₀ = 20 °C; the slave stays at θ₀). Every temperature-
# dependent parameter of the master is evaluated there (paper §4.2): mainly its viscosity, by
# the WLF shift with θ_g = −50 °C. Time line shortened as in fig8-velocity.yaml.
study: fig8-temperature
scene: ../scenes/default.yaml
set: {loading.drag_time: 3.0, averaging.start: 1.0, averaging.duration: 2.0}
grid:
  material.master.temperature_C: [0.0, 10.0, 20.0, 30.0, 40.0, 50.0]
