name: t21_scour
description: >
  Experiment T21 (Ben Meftah & Mossa 2006; De Padova et al. 2022, Sect. 3, Table 1, Fig. 2):
  local scour of a mobile sand bed downstream of a bed sill. The sill is a rigid block at the
  upstream end with its crest at the original bed level z = 0 and a vertical downstream face
  at x = 0; critical inflow over the crest, h1 = h_c = 0.048 m at U_c = 0.686 m/s
  (q = 0.0329 m^2/s); downstream a flat saturated sand bed with its surface at z = 0 from
  x = 0 to 1.2 m (the paper's 1.2 m domain), 0.2 m deep on a rigid bottom (measured need
  0.165 m: the measured z_s = 0.084 m, plus the 0.056 m below the bed surface from which sand
  moved more than 0.1 dx in the open bed over 0-180 s at 12.5 mm, plus 2 dx; along the sill
  face and the end wall sand moved from 0.131 m down, docs/t21_scour.md); the water leaves over a rigid end sill whose crest is
  the original bed level, as in a flume, so the sand cannot drain out; the outlet holds
  h2 = 0.056 m above the original bed (paper Sect. 3.1). Values the paper does not give are
  marked "chosen" with their reason. No constant is tuned towards the measured scour.
domain: {x_min: -0.15, x_max: 1.35, z_min: -0.26, z_max: 0.34}   # 1.2 m x 0.6 m plus buffers and walls
# the bed slope S0 = 0.0086 (paper Sect. 3.1) as a tilted gravity, g (sin theta, -cos theta),
# tan theta = S0 (as t21_rigid_flat_bed.yaml; docs/t21_scour.md, "The channel's hydraulics")
gravity: [0.08436, -9.80964]
resolution: {dx: 0.01, h_over_dx: 1.5}     # the paper: dx = 2 mm, h/dx = 1.5 (config/paper.yaml)
# chosen: the fastest water is the jet falling from the crest into the hole,
# sqrt(U_c^2 + 2 g (z_s + h2)) = 1.8 m/s; 2 m/s at Mach 0.1 gives c = 20 m/s, so that the
# density varies by under 1 % (as the rigid-bed sill scene)
sound_speed: {velocity_scale: 2.0, mach: 0.1}
materials:
  water: {phase: water, density: 1000.0, viscosity: 1.0e-6}
  # the paper's sand (Sect. 3.1): d50 = 1.8 mm, grains 2650 kg/m^3, chi = 10 Pa, phi = 41 deg,
  # eta_max = 0.01 m^2/s, c_f = 0.01, c1/c2/c3 = 0.3/0.6/0.99. Chosen: porosity n = 0.4 (a
  # loose uniform sand; not given), so the saturated bulk density is
  # (1 - n) 2650 + n 1000 = 1990 kg/m^3. The pressure in Eq. 4 is the effective pressure,
  # the pore water hydrostatic below the water pressure on the bed (sph/pore_pressure.py)
  # The bed options (none in the paper; each fixed on a benchmark with a known answer, the
  # paper's forms selectable with --set): Eq. 4 takes the submerged weight of the bed above
  # (yield_pressure: bed_depth; a bed at rest); the surface layer is held while the water's
  # stress on it is below the Shields stress (freeze_flow_test: shields; bed load in a
  # periodic channel); the sand's density comes from its number density (density_rule:
  # summation), so that a packing of the bed meets a pressure (the integrated density let
  # T21's top rows pack to Shepard sums of 1.3-1.6; a bed at rest stays), relaxed towards
  # it over 1 s (density_relaxation_time; set to it at every evaluation, the top row's
  # pressure scatters and the uniform channel misses the log law by 20 %, relaxed 3.8 %);
  # with the numerics below (docs/granular.md, docs/t21_scour.md, "Keeping water and sand
  # apart"). The surface layer that the Shields test releases is conveyed at Wong & Parker's
  # bed-load rate (surface_transport: bed_load; creep at eta_max, the paper's Eqs. 4-6, gave
  # a flux 3.5 times theirs at theta = 0.1 and proportional to dx^2; bed_load 0.98 and 0.96
  # times at dx = 12.5 and 5 mm; docs/granular.md, "Bed load of the surface layer").
  # The conveyed row's speed is corrected down its row's concentration gradient
  # (conveyed_spreading: 16, sph/bed_load.py): in the periodic channel the row's spacing is
  # otherwise unstable at theta = 0.2 / 0.4 and the bed fails (q* 0.61 / 0.27 times Wong &
  # Parker; with it 0.99 / 1.00; docs/granular.md, "The conveyed row's spacing").
  # A held surface particle's static test leaves out the push into the bed, which the grains
  # below carry (static_test: bed_contact, sph/rheology.py): with the whole |a| the channel's
  # bed broke up near the threshold, theta = 0.05, at 23 s (docs/granular.md, "The static test
  # at the bed surface").
  # The conveyed row slides along the tangent of the held bed beneath it (conveyed_path:
  # held_bed_tangent, sph/bed_load.py): along the water's near-bed direction its height
  # followed the water and its spacing, and a wave grew from the start at every dx (0.42 /
  # 0.69 / 4.2 per s at 12.5 / 10 / 5 mm, theta = 0.4); with it that wave is gone and the
  # channel's bed holds 68 / 65 / 50 s instead of 58 / 36 / 4.5 s (docs/granular.md,
  # "What carries the wave"). The water's path: --set materials.sand.conveyed_path=flow.
  # Every sediment particle with c > c1 belongs to the freezing rule's bed (freeze_above:
  # c1): the grains at the corners of a lattice face (c = 0.50-0.51) otherwise slid off a
  # submerged 25 deg bank under the multiphase pair, 2.0 dx in 60 s; with c1 0.41 dx, the
  # 50 deg bank still failing (more slowly), the channel and the still-water bed unchanged
  # (docs/granular.md, "The face grains of a bank"). The bed before: --set
  # materials.sand.freeze_above=c2.
  # A bed particle is held or conveyed only where it rests on a wall or on held sediment
  # below it (freeze_support: below): a clump of sand lifted into the water (c = 0.37 > c1)
  # was otherwise held where it was, in the water; with it a clump released in still water
  # sinks at 0.19-0.21 m/s (the grain's settling velocity 0.185 m/s), the banks, the channel
  # and the still-water bed unchanged (docs/granular.md, "Sand lifted into the water"). The
  # rule before: --set materials.sand.freeze_support=none.
  # The paper's form: --set materials.sand.surface_transport=creep.
  # The scene before them: --set materials.sand.yield_pressure=effective
  #   --set materials.sand.surface_transport=creep --set materials.sand.freeze_flow_test=strain_rate --set materials.sand.density_rule=continuity
  #   --set materials.sand.density_relaxation_time=0
  #   --set numerics.density_diffusion_interface=own_reference --set numerics.interface_viscosity=arithmetic
  #   --set numerics.pressure_term=monaghan --set numerics.continuity=mass --set numerics.pair_contact=0
  #   --set numerics.bed_continuity=full --set materials.sand.conveyed_spreading=0
  #   --set materials.sand.static_test=magnitude --set materials.sand.conveyed_path=flow
  #   --set materials.sand.freeze_above=c2 --set materials.sand.freeze_support=none
  #   --set numerics.wall_roughness=0 --set numerics.bed_roughness=0 --set "gravity=[0.0, -9.81]"
  #   --set inflow.0.regulation=none --set outflow.0.velocity=zero_gradient
  #   --set outflow.0.velocity_profile=depth_mean
  # chosen (speed, not physics): the frozen bed whose neighbours are all frozen is left out
  # of the step (skip_resting, sph/resting_sediment.py): 2.2x / 1.6x the steps per second at
  # dx = 12.5 mm on 1 / 2 threads; over 0-20 s the bed and z_s differ as much as two runs
  # that differ in round-off alone, and a systematic z_s effect of a few mm is not excluded
  # (docs/granular.md, "Resting sediment")
  sand: {phase: sediment, density: 1990.0, cohesion: 10.0, friction_angle: 41.0,
         eta_max: 0.01, suspension_friction: 0.01, concentration_thresholds: [0.3, 0.6, 0.99],
         yield_pressure: bed_depth, freeze_flow_test: shields, density_rule: summation,
         density_relaxation_time: 1.0, skip_resting: true, surface_transport: bed_load,
         conveyed_spreading: 16.0, static_test: bed_contact, conveyed_path: held_bed_tangent,
         freeze_above: c1, freeze_support: below}
fluid:
  # chosen initial water state (not given): the discharge q everywhere, so that inflow and
  # outflow balance from the start: over the crest h_c at U_c, over the bed h2 at
  # q / h2 = 0.588 m/s (water at rest over the bed sent a surge back over the inlet)
  - {material: water, rectangle: [-0.05, 0.0, 0.0, 0.048], velocity: [0.686, 0.0]}
  - {material: water, rectangle: [0.0, 0.0, 1.2, 0.056], velocity: [0.588, 0.0]}
  - {material: sand, rectangle: [0.0, -0.2, 1.2, 0.0]}
walls:
  # chosen: the sill crest is 0.1 m long upstream of its face (the buffer lies on it); the
  # end sill crest, 0.15 m long, carries the outflow buffer
  - {polyline: [[-0.15, 0.0], [0.0, 0.0], [0.0, -0.2], [1.2, -0.2], [1.2, 0.0], [1.35, 0.0]]}
inflow:
  # net_discharge: the entering particles regulated so that created minus backflow is q
  - {x: -0.05, bed: 0.0, depth: 0.048, velocity: 0.686, regulation: net_discharge}
outflow:
  # chosen: the outflow buffer over the end sill; sediment carried over it leaves and is
  # counted (removed_sediment_mass_kg_per_m in log.jsonl)
  # hold_depth: the buffer's velocity driven by its depth against h2, as a tailgate;
  # by_height: the buffer continues the strip's u layer by layer (du/dx = 0 at each height,
  # the paper's zero gradient), not as a plug at the depth mean; a pit at the end sill's
  # corner forms with either from 40 s on (docs/t21_scour.md, "The outlet's pit")
  - {x: 1.2, bed: 0.0, depth: 0.056, velocity: hold_depth, velocity_profile: by_height}
turbulence:
  model: k_epsilon
  velocity_scale: 0.686          # U_c
  length_scale: 0.00336          # 0.07 h_c, the inflow mixing length
  initial_intensity: 0.01        # the paper: 1 % at the inlet
  max_mixing_length: 0.0574      # kappa h_s: the log-layer length at the surface over the hole
# chosen (none in the paper): the rough-wall log-law wall function on the walls and on the
# bed, k_s = 2.5 d50 = 4.5 mm (sph/wall_function.py); the multiphase pair of the pressure term
# and continuity (Colagrossi & Landrini 2003), which gives a water particle in the bed its
# buoyancy (the paper's pair lets it float there and sink with the bed); the pair contact,
# which ends the clumps of particles on one point (docs/granular.md, "The multiphase pair";
# docs/t21_scour.md, "Keeping water and sand apart"); the held bed a boundary of the water's
# continuity, which takes only the normal part of a water-sand pair's relative velocity there
# (bed_continuity: normal, sph/bed_interface.py; over the immobile bed of the periodic channel
# the whole relative velocity makes the uniform flow linearly unstable, docs/granular.md,
# "The water's continuity at the bed")
# chosen (speed, not physics): one evaluation of the rates per step (integrator:
# lagged_predictor, sph/integrator.py; the paper's two-stage scheme evaluates twice): 1.53x /
# 1.55x the steps per second at dx = 5 mm on 1 / 2 threads; over 0-20 s at 12.5 mm the bed
# and z_s differ from the two-stage runs' by 1.1-1.4 times as much as two two-stage runs
# that differ in round-off alone; the still-water bed and the bed-load channel give the
# two-stage values (docs/benchmarks.md, "One evaluation per step"). The paper's scheme:
# --set numerics.integrator=two_stage
numerics: {wall_slip: no_slip, density_diffusion_interface: same_phase,
           interface_viscosity: harmonic, wall_roughness: 0.0045, bed_roughness: 0.0045,
           pressure_term: colagrossi_landrini, continuity: volume, pair_contact: 0.01,
           bed_continuity: normal, integrator: lagged_predictor}
output:
  end_time: 180.0
  interval: 1.0
  log_every: 200
  snapshot_windows:              # Figs. 7-10 at t = 2 s and t = 165 s
    - {from: 1.5, to: 2.5, interval: 0.05}
    - {from: 164.5, to: 165.5, interval: 0.05}
  # z_s, x_s, l_s and the hole's volume are taken over x = 0-1.05 m: the bed within 0.15 m
  # of the outlet is the outlet's (issue 23's criterion; its pit was the whole record's
  # deepest point, docs/t21_scour.md)
  bed: {interval: 0.5, x_range: [0.0, 1.2], z_range: [-0.2, 0.1], z_ref: 0.0, x_origin: 0.0,
        scour_x_range: [0.0, 1.05]}
  probes:                        # Figs. 5-6: u, w, k in the hole at 50 Hz over 150-180 s
    x: [0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.5, 0.6]
    z: [-0.1, -0.08, -0.06, -0.04, -0.02, 0.0, 0.02, 0.04, 0.06, 0.08, 0.1]
    from_time: 150.0
    interval: 0.02
