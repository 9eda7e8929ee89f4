name: hydraulic_jump
description: >
  Classic hydraulic jump on a horizontal bed. Inflow h1 = 0.03 m at U1 = 1.899 m/s
  (Fr1 = U1 / sqrt(g h1) = 3.5); outlet depth h2 = h1/2 (sqrt(1 + 8 Fr1^2) - 1) = 0.1342 m
  (Belanger). The deep block starts at x = 0.45 m; the tailgate of the outflow buffer then
  holds the toe at x = 0.4 m (depth threshold (h1 + h2) / 2), as a flume operator would, so
  the outlet depth that holds the jump is a result to compare with Belanger. Free-slip bed:
  the Belanger momentum balance assumes no bed shear, and the wall contact force acts along
  the wall normal (wall_contact: normal; along the pair it dragged the water with 4 % of the
  inflow momentum flux). The upstream end is closed by a wall
  so that a splash over the inlet cannot leave the domain.
domain: {x_min: -0.15, x_max: 2.2, z_min: -0.05, z_max: 0.4}
gravity: [0.0, -9.81]
resolution: {dx: 0.005, h_over_dx: 1.5}
sound_speed: {velocity_scale: 1.899, mach: 0.1}
materials:
  water: {phase: water, density: 1000.0, viscosity: 1.0e-6}
fluid:
  - {material: water, rectangle: [0.0, 0.0, 0.45, 0.03], velocity: [1.899, 0.0]}
  - {material: water, rectangle: [0.45, 0.0, 2.0, 0.1342], velocity: [0.4245, 0.0]}
walls:
  - {polyline: [[-0.1, 0.2], [-0.1, 0.0], [2.2, 0.0]]}
inflow:
  - {x: 0.0, bed: 0.0, depth: 0.03, velocity: 1.899}
outflow:
  - {x: 2.0, bed: 0.0, depth: 0.1342,
     tailgate: {toe_at: 0.4, toe_depth: 0.0821, gain: 0.05, reset_time: 2.0}}
turbulence: {model: k_epsilon, velocity_scale: 1.899, length_scale: 0.0021, initial_intensity: 0.01}
numerics: {wall_slip: free_slip, wall_contact: normal}
output: {end_time: 10.0, interval: 0.1, log_every: 50}
