"""Flat sediment bed under still water (issue 5): at rest, conserved, and the two modelling
choices of Eq. 4 (effective pressure, saturated bulk density) shown by their consequences.

Scene config/scenes/sediment_bed_still_water.yaml: bed H_b = 0.05 m of rho_b = 1990 kg/m^3
(grains 2650 kg/m^3, porosity 0.4) under H_w = 0.1 m of water, dx = 0.01 m, 5 s.
"""
import math

import numpy as np
import pytest

from scoursph.io import read_snapshot
from scoursph.post.bank import displacement, sediment_by_pid
from scoursph.scene import load_scene

from ..conftest import SCENES, run_scene_file

RHO_W, RHO_B, RHO_GRAIN, POROSITY, G = 1000.0, 1990.0, 2650.0, 0.4, 9.81
H_B, H_W, DX = 0.05, 0.10, 0.01
CHI, PHI = 10.0, math.radians(41.0)


@pytest.fixture(scope="module")
def bed_run(tmp_path_factory):
    return run_scene_file("sediment_bed_still_water", tmp_path_factory.mktemp("sediment_bed"))


def test_bed_stays_at_rest(bed_run):
    first, last = read_snapshot(bed_run, 0), read_snapshot(bed_run, -1)
    assert abs(last.attrs["time"] - 5.0) < 1e-3
    moved = displacement(first, last)
    print(f"largest bed displacement in 5 s: {moved.max() / DX:.3f} dx")
    assert moved.max() < 0.5 * DX                       # issue 5: below 0.5 dx over 5 s


def final_state_with_concentration(bed_run):
    """The model's state at the last snapshot, evaluated once (c_i by Eq. 3)."""
    from scoursph.scene.initial import initial_columns
    from scoursph.sph.model import Model, state_from_columns
    last = read_snapshot(bed_run, -1)
    scene = load_scene(SCENES / "sediment_bed_still_water.yaml")
    s = state_from_columns(initial_columns(scene))
    for name in ("x", "z", "u", "w", "rho", "mass"):
        s.arrays[name][: s.n] = last[name].values
    for name in ("phase", "kind"):
        s.arrays[name][: s.n] = last[name].values
    s.arrays["rho_ref"][: s.n] = np.where(last.phase.values == 1, RHO_B, RHO_W)
    wall = last.kind.values == 1
    s.arrays["rho_ref"][: s.n][wall] = s.arrays["mass"][: s.n][wall] / DX**2
    Model(scene, s.capacity).evaluate(s)
    return s


def test_no_sediment_below_the_wall_or_in_suspension(bed_run):
    sed = sediment_by_pid(read_snapshot(bed_run, -1))
    assert sed["z"].min() > 0.0                          # bottom wall face at z = 0
    s = final_state_with_concentration(bed_run)
    c_sed = s.live("conc")[(s.live("phase") == 1) & (s.live("kind") == 0)]
    print(f"smallest concentration at a sediment particle: {c_sed.min():.3f}")
    assert c_sed.min() > 0.3                             # issue 5: none mixed in above c = 0.3


def test_sediment_mass_is_conserved_exactly(bed_run):
    first = sediment_by_pid(read_snapshot(bed_run, 0))
    last = sediment_by_pid(read_snapshot(bed_run, -1))
    assert len(first["pid"]) == len(last["pid"]) == round(0.2 / DX) * round(H_B / DX)
    assert first["mass"].sum() == last["mass"].sum()     # exact: particle masses are constant


def row_pressure(bed_run, z_row):
    sed = sediment_by_pid(read_snapshot(bed_run, -1))
    return sed["p"][np.abs(sed["z"] - z_row) < 0.3 * DX].mean()


def test_bed_pressure_is_the_weight_of_water_and_saturated_bed(bed_run):
    z = 0.5 * DX                                         # bottom row
    expected = RHO_W * G * H_W + RHO_B * G * (H_B - z)
    measured = row_pressure(bed_run, z)
    print(f"bottom-row pressure {measured:.0f} Pa, weight above {expected:.0f} Pa "
          f"({measured / expected - 1:+.1%}); with grain density 2650 kg/m^3 it would be "
          f"{RHO_W * G * H_W + RHO_GRAIN * G * (H_B - z):.0f} Pa")
    # measured +6.0 %; the water-only hydrostatic tank reaches 2 %: the excess is a pressure
    # jump of about +120 Pa that the Monaghan pressure term builds at the water-sediment
    # interface (density ratio 2), see docs/granular.md
    assert abs(measured / expected - 1.0) < 0.07


def test_effective_pressure_carries_the_submerged_weight_of_a_porous_bed(bed_run):
    # consequence of the two choices: the pressure of Eq. 4 grows through the bed at the
    # submerged weight (rho_b - rho_w) g = (1 - n)(rho_grain - rho_w) g of a real bed of
    # porosity n (9712 Pa/m), not (rho_grain - rho_w) g = 16187 Pa/m of a pore-free continuum
    top, bottom = H_B - 0.5 * DX, 0.5 * DX
    pore = lambda z: RHO_W * G * (H_B + H_W - z)
    gradient = ((row_pressure(bed_run, bottom) - pore(bottom))
                - (row_pressure(bed_run, top) - pore(top))) / (top - bottom)
    submerged = (1.0 - POROSITY) * (RHO_GRAIN - RHO_W) * G
    print(f"effective-pressure gradient {gradient:.0f} Pa/m, submerged bed weight "
          f"{submerged:.0f} Pa/m, pore-free grains {(RHO_GRAIN - RHO_W) * G:.0f} Pa/m")
    assert abs(gradient / submerged - 1.0) < 0.15        # measured -10 %
    # yield stress of the top bed row (Eq. 4): effective vs total pressure
    p_top = row_pressure(bed_run, top)
    tau_eff = CHI * math.cos(PHI) + (p_top - pore(top)) * math.sin(PHI)
    tau_tot = CHI * math.cos(PHI) + p_top * math.sin(PHI)
    shields = 0.047 * (RHO_GRAIN - RHO_W) * G * 1.8e-3   # critical bed shear stress, d50 1.8 mm
    print(f"top-row yield stress: effective {tau_eff:.0f} Pa, total {tau_tot:.0f} Pa; "
          f"Shields critical stress {shields:.2f} Pa")
    # with the total pressure the bed surface is at least 5 times harder to yield, and the
    # ratio grows with the water depth (rho_w g H_w sin phi = 643 Pa per 0.1 m)
    assert tau_tot > 5.0 * tau_eff
