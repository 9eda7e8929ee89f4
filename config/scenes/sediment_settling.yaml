name: sediment_settling
description: >
  A lump of 2 x 2 sediment particles of the paper's sand released at rest in still water, 0.3 m below the
  surface of a tank 0.3 m wide and 0.45 m deep: how fast a lump of sand that the flow has
  lifted off the bed sinks back (docs/granular.md, "Suspended sand"). A real grain of
  d50 = 1.8 mm at 2650 kg/m^3 sinks at w_s = 0.19 m/s (Ferguson & Church 2004); a lump of the
  model's saturated bed is a volume of those grains at porosity n = 0.4.
domain: {x_min: -0.05, x_max: 0.35, z_min: -0.05, z_max: 0.5}
gravity: [0.0, -9.81]
resolution: {dx: 0.0125, h_over_dx: 1.5}
# chosen: the fastest motion is the grain's settling or the water's gravity wave over the
# tank, sqrt(g 0.45) = 2.1 m/s; c = 21 m/s at Mach 0.1
sound_speed: {velocity_scale: 2.1, mach: 0.1}
materials:
  water: {phase: water, density: 1000.0, viscosity: 1.0e-6}
  sand: {phase: sediment, density: 1990.0}        # Eqs. 3-6 constants: paper defaults
fluid:
  # the sand block first: the water block leaves its lattice points to it
  - {material: sand, rectangle: [0.1375, 0.2875, 0.1625, 0.3125]}   # 2 x 2 particles at 12.5 mm
  - {material: water, rectangle: [0.0, 0.0, 0.3, 0.45]}
walls:
  - {tank: [0.0, 0.0, 0.3, 0.5], open_top: true}
output: {end_time: 1.5, interval: 0.05, log_every: 500}
