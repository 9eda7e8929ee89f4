"""Windows and the reach depth of post/open_channel.py. References: the window arithmetic by
hand and the depth of a constructed lattice (top centre + dx/2, exact)."""
import numpy as np
import pytest
import xarray as xr

from scoursph.post.open_channel import reach_depth, windows
from scoursph.sph.state import KIND_FLUID, KIND_WALL, PHASE_WATER


def test_windows_end_at_a_log_a_few_steps_short_of_the_end_time():
    assert windows(10.0, 30.0, 5.0) == [(10.0, 15.0), (15.0, 20.0), (20.0, 25.0), (25.0, 30.0)]
    assert windows(10.0, 29.99, 5.0)[-1] == (25.0, 29.99)      # 0.2 % short: kept, clipped
    assert len(windows(10.0, 29.0, 5.0)) == 3                   # 20 % short: dropped


def test_reach_depth_of_a_lattice_above_a_lowered_bed():
    """Nine rows of dx = 10 mm on a bed at -0.084 m: depth 0.09 m over the reach; the wall
    particles below the bed are not water and do not count."""
    dx, bed = 0.01, -0.084
    xs = np.arange(0.905, 1.2, dx)
    zs = bed + (np.arange(9) + 0.5) * dx
    x, z = (a.ravel() for a in np.meshgrid(xs, zs))
    wall_x, wall_z = xs, np.full(xs.size, bed - 0.5 * dx)
    kind = np.r_[np.full(x.size, KIND_FLUID), np.full(xs.size, KIND_WALL)].astype(np.int8)
    ds = xr.Dataset({"x": ("particle", np.r_[x, wall_x]), "z": ("particle", np.r_[z, wall_z]),
                     "kind": ("particle", kind),
                     "phase": ("particle", np.full(kind.size, PHASE_WATER, np.int8))},
                    attrs={"dx": dx})
    assert reach_depth(ds, (1.0, 1.15), bed) == pytest.approx(0.09, abs=1e-12)
