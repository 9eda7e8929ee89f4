name: sediment_bed_still_water
description: >
  Flat sediment bed, 0.05 m thick, under 0.1 m of still water in a 0.2 m wide tank (issue 5).
  The bed must stay at rest: no particle moves more than 0.5 dx in 5 s, none leaves the bed;
  over 60 s both surfaces stay within 0.1 dx (benchmarks/bed_at_rest.py). The layers fit
  the lattices of dx = 12.5, 10 and 5 mm (4, 5 and 10 bed rows).
  The sediment is the paper's sand (d50 = 1.8 mm, grain density 2650 kg/m^3) as a saturated
  bed of porosity n = 0.4: bulk density (1 - n) 2650 + n 1000 = 1990 kg/m^3.
domain: {x_min: -0.05, x_max: 0.25, z_min: -0.05, z_max: 0.25}
gravity: [0.0, -9.81]
resolution: {dx: 0.01, h_over_dx: 1.5}
sound_speed: {velocity_scale: 1.25, mach: 0.1}   # sqrt(g (0.05 + 0.1)), fastest gravity wave
materials:
  water: {phase: water, density: 1000.0, viscosity: 1.0e-6}
  sand: {phase: sediment, density: 1990.0}        # Eqs. 3-6 constants: paper defaults
fluid:
  - {material: sand, rectangle: [0.0, 0.0, 0.2, 0.05]}
  - {material: water, rectangle: [0.0, 0.05, 0.2, 0.15]}
walls:
  - {tank: [0.0, 0.0, 0.2, 0.2], open_top: true}
output: {end_time: 5.0, interval: 0.5, log_every: 200}
