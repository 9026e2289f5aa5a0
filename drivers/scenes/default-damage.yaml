# The default sample with Simo (Mullins-type) damage on both branches of both bodies
# (G_inf = 0.2, alpha = 0.1 sqrt(MPa)).
name: default-damage
problem: compression
roughness: {type: unilateral}
material:
  slave:  {mu_oe: 5.0, damage: true, damage_g_inf: 0.2, damage_alpha: 0.1}
  master: {damage: true, damage_g_inf: 0.2, damage_alpha: 0.1}
loading: {pressure: 1.0, ramp_time: 1.0, ramp_steps: 5}
