name: granular_column_collapse
description: >
  Dry granular column collapse in 2-D (issue 5): a column of sand L_i = 0.1 m long and
  H_i = 0.1 m high (aspect ratio a = H_i / L_i = 1) against the left wall of a 0.5 m long
  tank, released at t = 0. Compared with the 2-D collapse scalings (Balmforth & Kerswell
  2005, J. Fluid Mech. 538:399, checked: run-out ~ a^0.9 with a material-dependent
  prefactor; Lube et al. 2005, Phys. Rev. E 72:041301, and Lajeunesse et al. 2005, Phys.
  Fluids 17:103302: run-out 1.0-1.2 L_i at a = 1 as usually quoted, not checked); see
  docs/granular.md. Dry bed: bulk density (1 - n) 2650 = 1590 kg/m^3 for porosity n = 0.4;
  no pore water, so the pressure of Eq. 4 is the total pressure. Paper constants (Eqs. 3-6)
  and freezing on: the collapse is quasi-static (tests/verification/test_granular_collapse.py).
domain: {x_min: -0.05, x_max: 0.55, z_min: -0.05, z_max: 0.2}
gravity: [0.0, -9.81]
resolution: {dx: 0.005, h_over_dx: 1.5}
sound_speed: {velocity_scale: 1.4, mach: 0.1}    # sqrt(2 g H_i), free-fall speed
materials:
  # Eqs. 3-6 constants: paper defaults. yield_pressure: effective (here the SPH pressure: a
  # dry scene has no pore pressure), not the bed-depth rule: the vertical depth below the
  # column's top is no measure of the confinement at its free vertical face (with it the
  # converged-cap collapse moved 0.02 L_i instead of 0.566, docs/granular.md)
  sand: {phase: sediment, density: 1590.0, yield_pressure: effective}
fluid:
  - {material: sand, rectangle: [0.0, 0.0, 0.1, 0.1]}
walls:
  - {tank: [0.0, 0.0, 0.5, 0.15], open_top: true}
output: {end_time: 1.0, interval: 0.05, log_every: 200}
