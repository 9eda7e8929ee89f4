name: t21_rigid_flat_bed
description: >
  The hydraulics of experiment T21 (Ben Meftah & Mossa 2006; De Padova et al. 2022, Sect. 3.1,
  Table 1) without the sand: the geometry of config/scenes/t21_scour.yaml with the sand bed and
  the sill replaced by a rigid wall at the crest level z = 0 (the original bed), so that the
  scene has no sediment phase and runs no sediment code. Critical inflow over the crest,
  h1 = h_c = 0.048 m at U_c = 0.686 m/s (q = 0.0329 m^2/s); the outlet at x = 1.2 m holds
  h2 = 0.056 m above the original bed. It isolates the inflow and outflow buffers and the bed
  slope from the bed physics (issue 23, Sect. 1).
  The bed slope S0 = 0.0086 (paper Sect. 3.1) is a tilted gravity, not a sloped geometry:
  on a flat bed the tailwater's specific energy E(h2) = h2 + (q/h2)^2/2g = 0.0736 m exceeds
  the critical inflow's 1.5 h_c = 0.0720 m, so no steady flow reaches h2 without the drop of
  S0 L = 10 mm over the 1.2 m; in the bed's frame the flume's slope is the downstream
  component of gravity, g sin(theta) with tan(theta) = S0. Chosen over a sloped wall because
  the bed, the crest and the buffers stay horizontal in the model's frame: the buffers'
  hydrostatic pressure and every depth (outlet law, tailgate, post.depth) are measured
  normal to the bed from one bed elevation, and the mobile-bed scene can take the same
  gravity without tilting its sand lattice. The normal component g cos(theta) differs from
  |g| by 4e-5 (the buffers use |g|).
domain: {x_min: -0.15, x_max: 1.35, z_min: -0.06, z_max: 0.34}   # T21's length; 0.34 m of air
# S0 = 0.0086: g (sin theta, -cos theta), tan theta = S0, g = 9.81 m/s^2
gravity: [0.08436, -9.80964]
resolution: {dx: 0.01, h_over_dx: 1.5}
sound_speed: {velocity_scale: 2.0, mach: 0.1}   # as t21_scour.yaml
materials:
  water: {phase: water, density: 1000.0, viscosity: 1.0e-6}
fluid:
  # as t21_scour.yaml: the discharge q everywhere, h_c at U_c over the crest, h2 at
  # q / h2 = 0.588 m/s downstream
  - {material: water, rectangle: [-0.05, 0.0, 0.0, 0.048], velocity: [0.686, 0.0]}
  - {material: water, rectangle: [0.0, 0.0, 1.2, 0.056], velocity: [0.588, 0.0]}
walls:
  - {polyline: [[-0.15, 0.0], [1.35, 0.0]]}      # the crest level, inlet to outlet
inflow:
  - {x: -0.05, bed: 0.0, depth: 0.048, velocity: 0.686, regulation: net_discharge}
outflow:
  # the outlet of t21_scour.yaml: the strip's u continued layer by layer (by_height)
  - {x: 1.2, bed: 0.0, depth: 0.056, velocity: hold_depth, velocity_profile: by_height}
turbulence:
  model: k_epsilon
  velocity_scale: 0.686          # U_c
  length_scale: 0.00336          # 0.07 h_c, the inflow mixing length
  initial_intensity: 0.01        # the paper: 1 % at the inlet
numerics: {wall_slip: no_slip}
output:
  end_time: 30.0
  interval: 0.25                 # the outlet depth check averages snapshots over 5 s windows
  log_every: 50
