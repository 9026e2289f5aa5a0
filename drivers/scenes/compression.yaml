# Each body of the default sample compressed alone (problem: compression): the slave bonded by
# its rough face to a rigid foundation of the same shape, the master clamped; the master's mean
# surface displacement is checked against the exact homogeneous (uniaxial-strain) response.
name: compression
problem: compression
roughness: {type: unilateral}
loading: {pressure: 1.0, ramp_time: 1.0, ramp_steps: 5}
solver:
  newton: {max_iterations: 25, relative_tolerance: 1.0e-10}
