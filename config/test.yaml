# Seconds-long profile for the workflow tests: every figure and table, coarse and short.
profile: test
profile_label: "test profile: coarse"
reference_dir: data/reference
measurements_dir: data/measurements
simulations:
  dam_break:
    scene: config/scenes/dam_break.yaml
    variants:
      a10:
        - resolution.dx=0.01
        - output.end_time=0.05
        - output.interval=0.01
  sill_fixed_bed:
    scene: config/scenes/sill_fixed_bed.yaml
    variants:
      smoke:
        - resolution.dx=0.02
        - output.end_time=0.1
        - output.interval=0.05
  # ---- T21 scour run ----
  t21_scour:
    scene: config/scenes/t21_scour.yaml
    variants:
      smoke:
        - resolution.dx=0.02
        - output.end_time=0.3
        - output.interval=0.05
        - output.probes.from_time=0.1
        - output.bed.interval=0.05
      smoke_fine:
        - resolution.dx=0.016
        - output.end_time=0.2
        - output.interval=0.05
        - output.probes.from_time=0.1
        - output.bed.interval=0.05
  # ---- end of the T21 block ----
t21:
  simulation: t21_scour
  main: smoke
  table2: {model: smoke, reference: smoke_fine}
  sensitivity: [smoke, smoke_fine]
  early_time_s: 0.1
  equilibrium_time_s: 0.3
  mean_window_s: 0.1
  snapshot_times_s: [0.0, 0.1, 0.2, 0.3]
  profile_times_s: [0.0, 0.1, 0.2, 0.3]
  hole: {x_min: 0.0, x_max: 0.6, z_min: -0.15, z_max: 0.12}
  u_c_m_s: 0.686
  z_s_m: 0.084
  h_s_m: 0.14
  jump: {x_range: [0.0, 0.5], x1: -0.025, z_bottom1: 0.0, x2: 0.3}
studies:
  column_width_m: 0.1
  far_wall_sensor: {x_wall_m: 0.8, z_from_m: 0.0, z_to_m: 0.03}
  speed_accuracy:
    scene: config/scenes/dam_break.yaml
    common: [output.end_time=0.18, output.interval=0.01]
    resolutions: [10, 20]
    variants_at: 10
    variants:
      - {name: no_density_diffusion, overrides: [numerics.density_diffusion=0.0]}
    pysph: {enabled: false}           # builds PySPH from source: too long for the quick look
    t21_variants: [smoke, smoke_fine]
    t21_reference: smoke_fine
  stability:
    scene: config/scenes/dam_break.yaml
    a_over_dx: 10
    common: [output.end_time=0.5, output.interval=0.004]
    courant: [0.25, 0.5]
    sound_speed_ratio: [5, 10]
    at: {courant: 0.25, sound_speed_ratio: 10}
    density_diffusion: [0.0]
    grid_density_diffusion: 0.1
    h_over_dx: []
  stability_t21:
    scene: config/scenes/t21_scour.yaml
    measure: bed
    from_time_s: 0.1
    common: [resolution.dx=0.02, output.end_time=0.3, output.interval=0.05, output.bed.interval=0.05]
    courant: [0.25]
    sound_speed_ratio: [10]
    at: {courant: 0.25, sound_speed_ratio: 10}
    density_diffusion: [0.2]
    eta_max: []
  model_cost:
    calls: 3
    scenes:
      - {name: hydrostatic, scene: config/scenes/hydrostatic.yaml}
      - {name: t21_scour, scene: config/scenes/t21_scour.yaml, overrides: [resolution.dx=0.02]}
grid:
  spacing_over_dx: 1.0
  method: shepard
regime_sweep:
  scene: config/scenes/sill_fixed_bed.yaml
  h1_m: 0.048
  drop_m: 0.084
  common:
    - resolution.dx=0.02
    - output.end_time=0.2
    - output.interval=0.05
  settle_time_s: 0.1
  jump: {x_range: [0.2, 0.7], x1: 0.1, z_bottom1: 0.0, x2: 0.9, z_bottom2: -0.084}
  points:
    - {name: F10_Y25, Fr1: 1.0, depth_ratio: 2.5}
    - {name: F15_Y40, Fr1: 1.5, depth_ratio: 4.0}
figures:
  dam_break_validation:
    simulation: dam_break
    variant: a10
    column_width_m: 0.1
    label: "scoursph, a/dx = 10 (test profile)"
  sill_flow_field:
    simulation: sill_fixed_bed
    variant: smoke
    from_time_s: 0.0
  style:
    dpi: 100
    width_in: 7.0
    water_colour: "#1f63b4"
    sediment_colour: "#e8c547"
    wall_colour: "0.45"
    cmap_vorticity: RdBu_r
    cmap_okubo_weiss: PuOr_r
    cmap_acceleration: RdBu_r
  fig02_setup: {}
  fig03_snapshots: {marker_size: 3.0}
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
