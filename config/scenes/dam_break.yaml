name: dam_break
description: >
  2-D dam break on a dry bed: water column of width a = 0.1 m and height 2a released at t = 0
  against a back wall (Martin & Moyce 1952; Koshizuka & Oka 1996). The tank is 8a long, so the
  surge front does not reach the far wall before T = t sqrt(2 g / a) = 3.
domain: {x_min: -0.02, x_max: 0.82, z_min: -0.02, z_max: 1.0}   # room for splashes over the open tank
gravity: [0.0, -9.81]
resolution: {dx: 0.0025, h_over_dx: 1.5}       # 40 particles across a
sound_speed: {velocity_scale: 1.98, mach: 0.1}  # sqrt(2 g 2a): largest surge speed
materials:
  water: {phase: water, density: 1000.0, viscosity: 1.0e-6}
fluid:
  - {material: water, rectangle: [0.0, 0.0, 0.1, 0.2], initial_pressure: released_at_x_max}
walls:
  - {tank: [0.0, 0.0, 0.8, 0.4], open_top: true}
# wall_contact radial (not the default normal): measured at a/40 over T 0.5-2.5 against the
# independent interFoam front (shared reference, slip walls), radial 1.8 % RMS (max 2.9 %),
# normal 3.5 % RMS (max 6.2 %, the front further ahead); against Martin & Moyce 15.4 % and
# 17.2 % RMS. The radial force's drag on the sliding tip is not physical, so this choice keeps
# the measured agreement, not a better model of the wall (docs/t21_scour.md, wall contact)
numerics: {method: paper, xsph: 0.01, density_diffusion: 0.1, wall_slip: free_slip,
           wall_contact: radial}
output: {end_time: 0.4, interval: 0.01, log_every: 50}
