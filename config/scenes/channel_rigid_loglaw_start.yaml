name: channel_rigid_loglaw_start
description: >
  channel_rigid.yaml started from the rough-wall log law instead of a plug flow: the water in
  four blocks of 2 rows (at dx = 12.5 mm) at the log law's mean velocity over each block,
  u = (u*/kappa) ln(30 z / k_s) with u* = 0.054 m/s and k_s = 4.5 mm (0.563, 0.725, 0.794,
  0.838 m/s; depth mean 0.730 m/s). Everything else as channel_rigid.yaml. It checks that the
  developed channel does not depend on the start (measured: the same k and velocity as the
  plug start after 40 s; docs/verification.md, "Particle shifting").
domain: {x_min: 0.0, x_max: 0.4, z_min: -0.05, z_max: 0.2, periodic_x: true}
gravity: [0.029135, -9.809957]
resolution: {dx: 0.0125, h_over_dx: 1.5}
sound_speed: {velocity_scale: 1.014, mach: 0.1}   # the surface velocity of the log law, 0.8 m/s, and above
materials:
  water: {phase: water, density: 1000.0, viscosity: 1.0e-6}
fluid:
  - {material: water, rectangle: [0.0, 0.0000, 0.4, 0.0250], velocity: [0.5634, 0.0]}
  - {material: water, rectangle: [0.0, 0.0250, 0.4, 0.0500], velocity: [0.725, 0.0]}
  - {material: water, rectangle: [0.0, 0.0500, 0.4, 0.0750], velocity: [0.7935, 0.0]}
  - {material: water, rectangle: [0.0, 0.0750, 0.4, 0.1000], velocity: [0.8381, 0.0]}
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
