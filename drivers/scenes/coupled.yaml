# The coupled variant (DESIGN.md §1.7, paper §6.3 / Fig. 10): the default sample, but the heat
# equation is transient (c0, backward Euler) with the viscous dissipation in the bulk and the
# frictional power on the surfaces (gamma1 = 0.5 each side) as heat sources, and every material
# point's parameters (f(theta), WLF viscosity, expansion) use the local temperature of the
# previous step. Its macroscopic response drifts with sliding time; the two-phase test's does
# not. The same boundary conditions as the two-phase OHP (h_c into the slave's outer face, the
# master's outer face at theta_ABP(2)). The compression ramp is the two-phase test's; the
# transient starts at the onset of dragging from the stationary field at full load.
name: coupled
problem: sliding
roughness: {type: unilateral}
outputs: {friction: true, partitioning: true, temperature_jump: true}
thermal:
  mode: coupled
  c0: 1.74
contact: {friction: 0.2}
solver:
  newton: {relative_tolerance: 1.0e-8, reversal_step: true,
           ramp_force_limit: 1.2, reject_contact_free: true,
           watchdog: true}
