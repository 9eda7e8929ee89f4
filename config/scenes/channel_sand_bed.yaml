name: channel_sand_bed
description: >
  Uniform open-channel flow over a flat bed of the paper's sand, periodic in x, driven by a
  bed slope S: gravity tilted by theta_s = atan(S), g = 9.81 (sin theta_s, -cos theta_s)
  m/s^2 (mobile-bed issue, sections 2b and 3). Water 0.1 m deep over a sand bed 0.05 m deep
  on a rigid no-slip bottom, 0.4 m (4 h) long. The default slope S = 0.002970 gives the bed
  stress rho g h S = 2.91 Pa, the Shields number theta = 0.1 of the sand (d50 = 1.8 mm,
  grains 2650 kg/m^3); benchmarks/channel_flow.py and benchmarks/bed_load.py set other slopes
  (theta = 0.02-0.4) and the matching start velocity, the depth-mean of the rough-wall log
  law (post/channel.py), k_s = 2.5 d50 = 4.5 mm (0.7245 m/s at theta = 0.1).
  The layers fit the lattice of dx = 12.5 mm (8 water rows, 4 sand rows) and of 5 mm.
domain: {x_min: 0.0, x_max: 0.4, z_min: -0.1, z_max: 0.2, periodic_x: true}
gravity: [0.029135, -9.809957]
resolution: {dx: 0.0125, h_over_dx: 1.5}
sound_speed: {velocity_scale: 1.014, mach: 0.1}   # above the surface velocity of the log law
materials:
  water: {phase: water, density: 1000.0, viscosity: 1.0e-6}
  # the paper's sand (Sect. 3.1) as a saturated bed of porosity 0.4: (1 - 0.4) 2650 + 0.4 1000
  # = 1990 kg/m^3; Eqs. 3-6 constants as printed, freezing of unyielded sediment above c2
  sand: {phase: sediment, density: 1990.0, cohesion: 10.0, friction_angle: 41.0,
         eta_max: 0.01, suspension_friction: 0.01, concentration_thresholds: [0.3, 0.6, 0.99],
         yield_pressure: effective, freeze_unyielded: true, freeze_above: c2}
fluid:
  - {material: sand, rectangle: [0.0, -0.05, 0.4, 0.0]}
  - {material: water, rectangle: [0.0, 0.0, 0.4, 0.1], velocity: [0.7245, 0.0]}
walls:
  - {rectangle: [0.0, -0.0875, 0.4, -0.05]}     # 3 rows at dx = 12.5 mm (2h)
turbulence:
  model: k_epsilon
  velocity_scale: 0.7245
  length_scale: 0.041            # kappa h: the log layer's length at the surface
  initial_intensity: 0.0745      # u*/U: k = 1.5 u*^2 at the start
  max_mixing_length: 0.041       # kappa h
numerics: {wall_slip: no_slip, density_diffusion_interface: same_phase}
output: {end_time: 60.0, interval: 1.0, log_every: 500,
         fields: [nu, dudz, strain_rate, conc, frozen]}
