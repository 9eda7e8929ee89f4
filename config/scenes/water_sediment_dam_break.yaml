name: water_sediment_dam_break
description: >
  Dam break over a mobile bed (issue 5): a water column 0.1 m wide and 0.15 m high released at
  t = 0 over a saturated sand bed 0.04 m thick that covers the whole 0.6 m long tank, in the
  spirit of Spinewine & Zech (2007, J. Hydraul. Res. 45:73-86) at a smaller scale. Sand of
  their experiments (data/reference/spinewine_zech_2007_mobile_bed_dambreak_materials.csv):
  grain density 2683 kg/m^3, porosity 0.47, friction angle 30 deg; saturated bulk density
  0.53 2683 + 0.47 1000 = 1892 kg/m^3. Cohesion, eta_max, c_f and the blend thresholds are the
  paper's defaults. The pore pressure of Eq. 4 is hydrostatic below the bed surface z = 0.04 m.
domain: {x_min: -0.05, x_max: 0.65, z_min: -0.05, z_max: 0.3}
gravity: [0.0, -9.81]
resolution: {dx: 0.005, h_over_dx: 1.5}
sound_speed: {velocity_scale: 1.7, mach: 0.1}    # sqrt(2 g 0.15), surge speed
materials:
  water: {phase: water, density: 1000.0, viscosity: 1.0e-6}
  # the effective-pressure rule with a fixed pore-water level (the bed-depth rule ignores it)
  sand: {phase: sediment, density: 1892.0, friction_angle: 30.0, yield_pressure: effective,
         pore_water_level: 0.04}
fluid:
  - {material: sand, rectangle: [0.0, 0.0, 0.6, 0.04]}
  - {material: water, rectangle: [0.0, 0.04, 0.1, 0.19]}
walls:
  - {tank: [0.0, 0.0, 0.6, 0.25], open_top: true}
# no artificial viscosity: before the wall contact force (sph/forces.py) the column's acoustic
# tension at the back wall stopped the run at t = 0.16 s unless alpha = 0.1 was added; with it the
# paper's method runs to 0.6 s.
numerics: {wall_slip: free_slip}
output: {end_time: 0.6, interval: 0.05, log_every: 200}
