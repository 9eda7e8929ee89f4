name: sediment_slope_50deg
description: >
  Submerged sediment slope of 50 deg, steeper than the friction angle phi = 41 deg
  (issue 5), under water 0.2 m deep. The bed is a flat layer 0.02 m thick over the whole
  tank, with a bank on it: flat top at z = 0.1 m from x = 0 to 0.06 m, face down at
  50 deg to its toe at x = 0.1271 m. Infinite-slope criterion for a cohesionless
  Mohr-Coulomb material: stable if and only if the slope angle is below phi (the cohesion
  chi = 10 Pa adds a critical height of 4 chi tan(45 + phi/2) / ((rho_b - rho_w) g) = 9 mm,
  below one particle). It must fail: its face flows towards the toe and flattens. The
  steep bank (60 deg) fails fast; this one, 9 deg above phi, checks that failure does not
  need a large excess over the friction angle.
domain: {x_min: -0.05, x_max: 0.45, z_min: -0.05, z_max: 0.3}
gravity: [0.0, -9.81]
resolution: {dx: 0.01, h_over_dx: 1.5}
sound_speed: {velocity_scale: 1.4, mach: 0.1}   # sqrt(g 0.2), fastest gravity wave
materials:
  water: {phase: water, density: 1000.0, viscosity: 1.0e-6}
  sand: {phase: sediment, density: 1990.0}        # saturated bed, porosity 0.4, grains 2650
fluid:
  - {material: sand, polygon: [[0.0, 0.0], [0.4, 0.0], [0.4, 0.02], [0.127128, 0.02],
                              [0.06, 0.1], [0.0, 0.1]]}
  - {material: water, rectangle: [0.0, 0.0, 0.4, 0.2]}
walls:
  - {tank: [0.0, 0.0, 0.4, 0.28], open_top: true}
output: {end_time: 1.5, interval: 0.1, log_every: 200}
