"""A clump of sand in still water sinks (mobile-bed issue; docs/granular.md, "Sand lifted into
the water").

Scene config/scenes/sediment_settling.yaml: a 2 x 2 clump of the paper's sand at dx = 12.5 mm
released at rest in a tank of still water, with the sand material and the numerics of
t21_scour.yaml. Its particles' Eq. 3 sum, c = 0.37, exceeds c1 = 0.3, so with freeze_above c1
the freezing rule counts them as bed: in still water the water's stress is below the Shields
stress and the rule held the clump where it was released, in the water. With freeze_support
below only sediment that rests on a wall or on held sediment may be held. Reference: a grain
of d50 = 1.8 mm at 2650 kg/m^3 sinks at w_s = 0.185 m/s (Ferguson & Church 2004, J. Sediment.
Res. 74:933, C1 = 18, C2 = 1, nu = 1e-6 m^2/s); the clump is a lump of those grains at
porosity 0.4, whose drag the SPH pair terms give, so the test asks for half of w_s.
"""
import numpy as np
import pytest

from scoursph.io import read_snapshot, snapshot_count
from scoursph.scene import settings_of

from ..conftest import SCENES, run_scene_file

SETTLING_VELOCITY = 0.185      # m/s, Ferguson & Church (2004) for the paper's sand
START = {"interior": "[0.1375, 0.2875, 0.1625, 0.3125]",     # 0.15 m under the surface
         "surface": "[0.1375, 0.425, 0.1625, 0.45]"}          # the top two water rows


def clump_heights(out):
    """(time [s], mean z of the sediment particles [m]) of every snapshot."""
    rows = []
    for k in range(snapshot_count(out)):
        s = read_snapshot(out, k)
        sand = (s.phase.values == 1) & (s.kind.values == 0)
        rows.append((float(s.attrs["time"]), float(s.z.values[sand].mean())))
    return np.array(rows)


def run_clump(tmp_path, start, support, end_time):
    settings = [*settings_of(SCENES / "t21_scour.yaml", ["materials.sand", "numerics"]),
                f"materials.sand.freeze_support={support}", f"fluid.0.rectangle={START[start]}",
                f"output.end_time={end_time}", "output.interval=0.05"]
    return clump_heights(run_scene_file("sediment_settling", tmp_path / f"{start}_{support}",
                                        settings))


@pytest.mark.parametrize("start", [pytest.param("interior", marks=pytest.mark.slow), "surface"])
def test_a_clump_released_in_the_water_sinks_with_freeze_support_below(tmp_path, start):
    heights = run_clump(tmp_path, start, "below", 2.0)
    z0 = heights[0, 1]
    passed = heights[heights[:, 1] < 0.1]
    assert passed.size, ("the clump did not reach z = 0.1 m in 2 s "
                         f"(lowest {heights[:, 1].min():.3f} m)")
    speed = (z0 - 0.1) / passed[0, 0]
    print(f"{start}: from z = {z0:.3f} m to 0.1 m in {passed[0, 0]:.2f} s, {speed:.3f} m/s "
          f"({speed / SETTLING_VELOCITY:.2f} w_s)")
    # measured 0.190 m/s from the interior and 0.211 m/s from the surface (1.03 / 1.14 w_s)
    assert speed > 0.5 * SETTLING_VELOCITY


def test_without_support_the_freezing_rule_holds_the_clump_in_the_water(tmp_path):
    """The reason for the option: freeze_support none (the rule before) holds the clump."""
    heights = run_clump(tmp_path, "surface", "none", 1.0)
    fall = heights[0, 1] - heights[:, 1].min()
    print(f"freeze_support none: the clump fell {fall * 1000:.1f} mm in 1 s")
    assert fall < 0.0125           # measured 5.5 mm (0.44 dx) in 1 s
