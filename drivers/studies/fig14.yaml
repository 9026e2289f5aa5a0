# Fig. 14: the macroscopic effusivity γ̄⁽²⁾ and its split into the interface (γ̄⁽²⁾_F, friction)
# and bulk (γ̄⁽²⁾_V, viscous) contributions (6.4) against the contact pressure t̄_N and the glass
# transition temperature θ_g, for one random sample with both surface temperatures raised to
# θ₀ + 25. The sample: random roughness (Hurst 0.8, seed 1) of RMS σ⁽¹⁾/2 over one L₀ (the
# paper uses a larger one of Fig. 11; one L₀ keeps the study affordable here), 15 quartic
# elements per L₀; dragged 1.5 T₀ (the paper's choice for its random samples), averaged over its
# last T₀. Draw it with plot_fig14.py; a study of 9 cases.
study: fig14
scene: ../scenes/default.yaml
set:
  roughness.type: random
  roughness.rms: 0.75
  sample.length: 10.0
  sample.slave.elements: [15, 9]
  sample.master.elements: [15, 9]
  material.slave.temperature_C: 45.0
  material.master.temperature_C: 45.0
  loading.drag_time: 1.5
  averaging.start: 0.5
  averaging.duration: 1.0
zip:
  material.slave.theta_g_C: [-70.0, -50.0, -30.0]
  material.master.theta_g_C: [-70.0, -50.0, -30.0]
grid:
  loading.pressure: [0.5, 1.0, 2.0]
