name: channel_rigid
description: >
  Uniform open-channel flow over a rigid no-slip bed, periodic in x, driven by a bed slope S:
  gravity tilted by theta_s = atan(S), g = 9.81 (sin theta_s, -cos theta_s) m/s^2 (mobile-bed
  issue, section 2a). Depth h = 0.1 m over a domain 0.4 m (4 h) long; S = 0.002970 gives the
  bed stress rho g h S = 2.91 Pa, the Shields number 0.1 of the paper's sand (d50 = 1.8 mm,
  2650 kg/m^3). The water starts at the depth-mean velocity of the rough-wall log law,
  U = (u*/kappa) (ln(h / z_0) - 1 + z_0 / h) = 0.7245 m/s, z_0 = k_s / 30, with
  u* = sqrt(g h S) = 0.054 m/s and k_s = 2.5 d50 = 4.5 mm (post/channel.py);
  benchmarks/channel_flow.py measures what develops. The wall function of
  sph/turbulence.py has no roughness length: k_s enters only the comparison.
domain: {x_min: 0.0, x_max: 0.4, z_min: -0.05, z_max: 0.2, periodic_x: true}
gravity: [0.029135, -9.809957]
resolution: {dx: 0.0125, h_over_dx: 1.5}
sound_speed: {velocity_scale: 1.014, mach: 0.1}   # the surface velocity of the log law, 0.8 m/s, and above
materials:
  water: {phase: water, density: 1000.0, viscosity: 1.0e-6}
fluid:
  - {material: water, rectangle: [0.0, 0.0, 0.4, 0.1], velocity: [0.7245, 0.0]}
walls:
  - {rectangle: [0.0, -0.0375, 0.4, 0.0]}       # 3 rows at dx = 12.5 mm (2h)
turbulence:
  model: k_epsilon
  velocity_scale: 0.7245
  length_scale: 0.041            # kappa h: the log layer's length at the surface
  initial_intensity: 0.0745      # u*/U: k = 1.5 u*^2 at the start
  max_mixing_length: 0.041       # kappa h
numerics: {wall_slip: no_slip}
output: {end_time: 60.0, interval: 1.0, log_every: 500, fields: [nu, dudz, strain_rate]}
