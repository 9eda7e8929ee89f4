# Default profile: every figure and table of the paper on a 2-core machine (coarse dx).
profile: default
profile_label: "default profile: T21 at dx = 12.5 mm"
reference_dir: data/reference
measurements_dir: data/measurements
simulations:
  dam_break:
    scene: config/scenes/dam_break.yaml
    variants:
      a40:                     # 40 particles across the column width a = 0.1 m
        - resolution.dx=0.0025
        - output.end_time=0.214   # T = 3
        - output.interval=0.005
  sill_fixed_bed:
    scene: config/scenes/sill_fixed_bed.yaml
    threads: 1                 # 2 000 particles: 1 and 2 threads take the same time per step
    variants:
      dx10mm:
        - resolution.dx=0.01
        - output.end_time=30.0
  # ---- T21 scour run: main run, resolution pair, sensitivity variants ----
  t21_scour:
    scene: config/scenes/t21_scour.yaml
    threads: 1                 # 2-5 k particles: the two runs share the two cores instead
    variants:
      dx12mm:                  # the main run (figures 3-13): dx = 12.5 mm, 3.8 particles over h_c
        - resolution.dx=0.0125
        - output.end_time=180.0
      dx8mm_60s:               # dx = 8.5 mm (1.47x the particles across h_c), first 60 s
        - resolution.dx=0.0085
        - output.end_time=60.0
      # the granular constants' variants (Sect. 3.1), 0-60 s at the main run's dx, in the
      # sensitivity figure (t21.sensitivity below)
      phi35:
        - resolution.dx=0.0125
        - output.end_time=60.0
        - materials.sand.friction_angle=35
      phi45:
        - resolution.dx=0.0125
        - output.end_time=60.0
        - materials.sand.friction_angle=45
      etamax0.1:
        - resolution.dx=0.0125
        - output.end_time=60.0
        - materials.sand.eta_max=0.1
      cohesion0:
        - resolution.dx=0.0125
        - output.end_time=60.0
        - materials.sand.cohesion=0
      cohesion20:
        - resolution.dx=0.0125
        - output.end_time=60.0
        - materials.sand.cohesion=20
  # ---- end of the T21 block ----
t21:
  simulation: t21_scour
  main: dx12mm                 # the run that Figs. 3-13 show
  table2: {model: dx12mm, reference: dx8mm_60s}   # without measurements: model run vs the finest run
  # run and overlaid in results/figures/sensitivity_scour
  sensitivity: [dx12mm, dx8mm_60s, phi35, phi45, etamax0.1, cohesion0, cohesion20]
  early_time_s: 2.0            # "beginning of erosive action" (Figs. 7-8)
  equilibrium_time_s: 165.0    # "stable configuration" (Figs. 4, 7, 9, 10; Table 2)
  mean_window_s: 5.0           # time-mean fields over [t - window, t] (Fig. 4, Table 2)
  snapshot_times_s: [0.0, 2.0, 10.0, 30.0, 63.0, 100.0, 165.0, 180.0]   # Fig. 3
  profile_times_s: [2.0, 10.0, 30.0, 63.0, 65.0, 100.0, 140.0, 165.0]   # Fig. 12
  hole: {x_min: 0.0, x_max: 0.6, z_min: -0.15, z_max: 0.12}   # the scour-hole window [m]
  u_c_m_s: 0.686               # Table 1, velocity over the sill
  z_s_m: 0.084                 # Table 1, equilibrium scour depth (point value)
  h_s_m: 0.14                  # Table 1, flow depth over the deepest point (point value)
  jump: {x_range: [0.0, 0.5], x1: -0.025, z_bottom1: 0.0, x2: 0.3}
studies:                       # issue 16: speed against accuracy, stability, model cost
  column_width_m: 0.1          # the dam break's a (config/scenes/dam_break.yaml)
  far_wall_sensor: {x_wall_m: 0.8, z_from_m: 0.0, z_to_m: 0.03}   # pressure sensor [m]
  speed_accuracy:
    scene: config/scenes/dam_break.yaml
    common: [output.end_time=0.18, output.interval=0.005]   # T = 2.5
    resolutions: [10, 20, 40, 80]      # a/dx of the paper's method
    variants_at: 40                    # a/dx of the method variants
    variants:
      - {name: no_renormalization, overrides: [numerics.renormalization=false]}
      - {name: no_density_diffusion, overrides: [numerics.density_diffusion=0.0]}
      - {name: xsph_0, overrides: [numerics.xsph=0.0]}
      - {name: xsph_0.1, overrides: [numerics.xsph=0.1]}
      - {name: h_over_dx_1.3, overrides: [resolution.h_over_dx=1.3]}
      - {name: h_over_dx_2.0, overrides: [resolution.h_over_dx=2.0]}
      - {name: one_evaluation, overrides: [numerics.integrator=lagged_predictor]}
    pysph: {enabled: true, resolutions: [10, 20, 40]}   # PySPH's WCSPH beside (needs a C++ compiler)
    t21_variants: [dx12mm, dx8mm_60s]  # T21 runs of simulations.t21_scour
    t21_reference: dx8mm_60s           # the finest of them
  stability:
    scene: config/scenes/dam_break.yaml
    a_over_dx: 20
    common: [output.end_time=0.5, output.interval=0.002]   # T = 7: the surge hits the far wall at T ~ 5.7
    courant: [0.1, 0.25, 0.5]          # the scene schema refuses more than 0.5
    sound_speed_ratio: [5, 10, 20, 40] # c0 / U_max
    at: {courant: 0.25, sound_speed_ratio: 10}   # the one-setting variations below
    density_diffusion: [0.0, 0.05, 0.2]          # the grid's own is below
    grid_density_diffusion: 0.1                  # config/scenes/dam_break.yaml
    h_over_dx: [1.3, 2.0]                        # 1.5 is the grid's own
  stability_t21:                # a short T21 run: failures, and the bed's pressure scatter
    scene: config/scenes/t21_scour.yaml
    measure: bed
    from_time_s: 1.0             # the scatter over the snapshots from here on
    common: [resolution.dx=0.0125, output.end_time=2.0, output.interval=0.1]
    courant: [0.25, 0.5]
    sound_speed_ratio: [5, 10, 20]   # c0 / 2 m/s (the scene's velocity scale)
    at: {courant: 0.25, sound_speed_ratio: 10}
    density_diffusion: [0.0, 0.05, 0.2]   # the scene's own is 0.1
    eta_max: [0.1, 1.0]                   # m^2/s; the scene's own is 0.01
  model_cost:
    calls: 20
    scenes:
      - {name: hydrostatic, scene: config/scenes/hydrostatic.yaml}
      - {name: dam_break, scene: config/scenes/dam_break.yaml, overrides: [resolution.dx=0.0025]}
      - {name: sill_fixed_bed, scene: config/scenes/sill_fixed_bed.yaml, overrides: [resolution.dx=0.01]}
      - {name: t21_scour, scene: config/scenes/t21_scour.yaml, overrides: [resolution.dx=0.0125]}
grid:
  spacing_over_dx: 1.0         # grid node spacing / particle spacing
  method: shepard
regime_sweep:                  # Fig. 11: clear-water runs over the rigid-bed drop
  scene: config/scenes/sill_fixed_bed.yaml
  h1_m: 0.048                  # inflow depth over the crest (Table 1 h_c)
  drop_m: 0.084                # crest above the lowered bed (Table 1 z_s)
  common:
    - resolution.dx=0.012      # 4 particles across h1; 1 s costs ~18 s on one loaded core
    - output.end_time=10.0     # 11 points x 3-5 min on 1 thread each: ~25 min on 2 cores
    - output.interval=0.25
  settle_time_s: 5.0           # classify the snapshots after this time (the jump has settled)
  axes: imposed                # fit in the inflow's Fr1 and the outlet's h2/h1: a drowned inflow
                               # reads Fr1 0.01-0.2 at the toe station
  jump: {x_range: [0.2, 0.7], x1: 0.1, z_bottom1: 0.0, x2: 0.9, z_bottom2: -0.084}
  points:                      # Fr1 and h2/h1 as imposed at the inflow and the outlet (a list:
                               # a profile's list replaces the default's, a mapping would merge)
    - {name: F10_Y32, Fr1: 1.0, depth_ratio: 3.2}
    - {name: F10_Y40, Fr1: 1.0, depth_ratio: 4.0}
    - {name: F10_Y48, Fr1: 1.0, depth_ratio: 4.8}
    - {name: F15_Y32, Fr1: 1.5, depth_ratio: 3.2}
    - {name: F15_Y40, Fr1: 1.5, depth_ratio: 4.0}
    - {name: F15_Y48, Fr1: 1.5, depth_ratio: 4.8}
    - {name: F20_Y32, Fr1: 2.0, depth_ratio: 3.2}
    - {name: F20_Y40, Fr1: 2.0, depth_ratio: 4.0}
    - {name: F20_Y48, Fr1: 2.0, depth_ratio: 4.8}
    # Y = 5.6 (1.70 and 1.46 Y_B of the drop's momentum balance): B-jumps that do not
    # alternate between builds as Y = 4.0-4.8 do, so that Fig. 11 has two of each type
    - {name: F10_Y56, Fr1: 1.0, depth_ratio: 5.6}
    - {name: F15_Y56, Fr1: 1.5, depth_ratio: 5.6}
figures:
  dam_break_validation:
    simulation: dam_break
    variant: a40
    column_width_m: 0.1
    label: "scoursph, a/dx = 40"
  sill_flow_field:
    simulation: sill_fixed_bed
    variant: dx10mm
    from_time_s: 20.0
  style:                       # shared by the paper figures; each figure may override
    dpi: 150
    width_in: 7.0
    water_colour: "#1f63b4"
    sediment_colour: "#e8c547"
    wall_colour: "0.45"
    cmap_vorticity: RdBu_r
    cmap_okubo_weiss: PuOr_r
    cmap_acceleration: RdBu_r
  fig02_setup: {}
  fig03_snapshots: {marker_size: 1.5}
  fig04_velocity_hole: {arrow_every: 1, arrow_scale: 8.0}
  fig05_turbulence_intensity: {}
  fig06_tke: {}
  fig07_vorticity_streamlines: {omega_limit: 30.0, streamline_density: 1.2}
  fig08_okubo_weiss_early: {omega_limit: 30.0, w_limit: 5.0}
  fig09_okubo_weiss_equilibrium: {omega_limit: 30.0, w_limit: 5.0}
  fig10_convective_acceleration: {limit: 5.0}
  fig11_regime_diagram: {}
  fig12_scour_profiles: {}
  fig13_scour_evolution: {}
  sensitivity_scour: {}
