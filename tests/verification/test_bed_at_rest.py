"""A sediment bed under still water for 60 s (mobile-bed issue, section 1).

Scene config/scenes/sediment_bed_still_water.yaml: 0.05 m of the paper's sand (bulk density
1990 kg/m^3) under 0.1 m of still water. At rest nothing may move: both surfaces stay where
they started (target: within 0.1 dx), the water is hydrostatic, and the bed rows carry their
submerged weight (rho_b - rho_w) g d in the pressure of Eq. 4. Measured with
``scoursph.post.bed_at_rest``; the table over dx, freezing and the interface options is
benchmarks/bed_at_rest.py and docs/granular.md.

The default suite runs dx = 12.5 mm (the default T21 resolution) with the scene's defaults,
with both integrators; dx = 10 and 5 mm and freezing off are slow.
"""
import numpy as np
import pytest

from scoursph.io import read_snapshot, snapshot_count
from scoursph.post.bed_at_rest import rest_state
from scoursph.scene import load_scene
from scoursph.sph.granular import yield_pressure_of

from ..conftest import SCENES, run_scene_file

RHO_W, RHO_B, G = 1000.0, 1990.0, 9.81


def run_60s(tmp_path_factory, dx, *overrides):
    """The rest state every 10 s of a 60 s run, with the model's own Eq. 4 pressure."""
    out = tmp_path_factory.mktemp(f"bed_at_rest_{dx}")
    settings = [f"resolution.dx={dx}", "output.end_time=60", "output.interval=10", *overrides]
    run_scene_file("sediment_bed_still_water", out, settings)
    scene = load_scene(SCENES / "sediment_bed_still_water.yaml", settings)
    first = read_snapshot(out, 0)
    states = []
    for k in range(1, snapshot_count(out)):
        snapshot = read_snapshot(out, k)
        states.append(rest_state(first, snapshot, dx, RHO_W, RHO_B, G,
                                 yield_pressure_of(scene, *(snapshot[name].values for name
                                                            in ("x", "z", "p", "phase", "kind")))))
    return states


def check_surfaces(states, dx, limit_in_dx):
    sand = max(abs(s.sand_surface_shift) for s in states) / dx
    water = max(abs(s.water_surface_shift) for s in states) / dx
    by_volume = max(abs(s.water_volume_surface_shift) for s in states) / dx
    print(f"dx = {dx * 1000:g} mm, 0-60 s: sand surface within {sand:.3f} dx, "
          f"water surface within {water:.3f} dx (top row), {by_volume:.4f} dx (by volume)")
    return sand, water, by_volume


@pytest.fixture(scope="module", params=["two_stage", "lagged_predictor"])
def default_bed(tmp_path_factory, request):
    """dx = 12.5 mm with the paper's integrator and with T21's (one evaluation per step)."""
    return run_60s(tmp_path_factory, 0.0125, f"numerics.integrator={request.param}")


def test_sand_surface_stays_within_a_tenth_of_a_particle(default_bed):
    sand, water, _ = check_surfaces(default_bed, 0.0125, 0.1)
    assert sand < 0.1                    # target 0.1 dx; measured 0.024 dx
    # the water surface: target 0.1 dx, measured 0.127 dx (the water column settles by
    # 1.6 mm over 60 s, most of it in the first 25 s); with the diffusion across the
    # interface of each particle's own rho_0 (own_reference) it rose by 2.4 dx in 45 s.
    # A regression bound, not the target: the top row settles towards the second, as the
    # same tank with water in place of the sand does (0.093 dx in 30 s; docs/granular.md)
    assert water < 0.2


def test_water_surface_by_volume_stays_within_a_tenth_of_a_particle(default_bed):
    """The water's surface as the bed surface plus its volume sum m / rho over the width: the
    level its mass holds, which the top row's settling does not move."""
    _, _, by_volume = check_surfaces(default_bed, 0.0125, 0.1)
    assert by_volume < 0.1               # target 0.1 dx; measured 0.024 dx (it follows the sand surface)


def test_every_bed_row_carries_its_submerged_weight_in_eq4(default_bed):
    last = default_bed[-1]
    error = last.effective_error()
    print("Eq. 4 pressure / submerged weight - 1, top row first: "
          + " ".join(f"{e:+.4f}" for e in error))
    # target: every row within 10 %, the top row included. The default rule takes the
    # submerged weight below the bed surface it finds (sph/bed_depth.py); the SPH pressure less
    # the pore pressure (yield_pressure: effective) gave -83, -28, -17, -12 % here
    assert np.all(np.abs(error) < 0.10)


def test_water_is_hydrostatic_below_the_surface_rows(default_bed):
    last = default_bed[-1]
    error = last.water_error()
    print("water pressure / rho_w g (eta - z) - 1, top row first: "
          + " ".join(f"{e:+.3f}" for e in error))
    # target 5 % down to the bed: met from the fifth row down (measured +2 to +4 %); the four
    # rows under the surface lie 20-25 Pa above hydrostatic (+34, +13, +8, +5 % measured),
    # not asserted
    assert np.all(np.abs(error[4:]) < 0.05)


def test_water_pressure_gradient_is_hydrostatic_to_the_bed(default_bed):
    """The same rows as one line of p against depth (every row but the top one): its slope
    against rho_w g, whatever level the pressure's zero lies at."""
    last = default_bed[-1]
    gradient, level = last.water_gradient_error(), last.pressure_surface_offset()
    print(f"water pressure gradient / rho_w g - 1: {gradient:+.5f}; p = 0 at "
          f"{level / 0.0125:+.3f} dx above the top row + dx/2")
    # target 5 % (the water target, read as the gradient); measured -0.037 % with the
    # two-stage scheme and -0.033 % with the lagged predictor, p = 0 at 0.172 dx above the
    # top row + dx/2: the row errors above are that level's, not a departure from hydrostatics
    assert abs(gradient) < 0.05


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="measured: the water surfaces of the two runs 0.102 mm "
                   "(0.020 dx) apart at t = 20 s (-0.51 against -0.61 mm), the sand surfaces "
                   "0.007 mm; the target, 0.01 dx, was set before the run and is not met")
def test_skipping_the_resting_bed_leaves_the_bed_at_rest_unchanged(tmp_path_factory):
    """dx = 5 mm (at 12.5 mm the four rows of this bed are all within 2h + skin of the water,
    so none rests): with ``materials.sand.skip_resting`` the surfaces and the Eq. 4 pressure
    of every row stay as computing every particle gives them, within 0.01 dx and 1 %."""
    dx = 0.005
    full = run_60s(tmp_path_factory, dx)
    skipped = run_60s(tmp_path_factory, dx, "materials.sand.skip_resting=true")
    for a, b in zip(full, skipped):
        assert abs(a.sand_surface_shift - b.sand_surface_shift) < 0.01 * dx
        assert abs(a.water_surface_shift - b.water_surface_shift) < 0.01 * dx
    error_full, error_skipped = full[-1].effective_error(), skipped[-1].effective_error()
    print("Eq. 4 pressure / submerged weight - 1, every particle: "
          + " ".join(f"{e:+.4f}" for e in error_full)
          + "; skipping the resting ones: " + " ".join(f"{e:+.4f}" for e in error_skipped))
    assert np.all(np.abs(error_full - error_skipped) < 0.01)
