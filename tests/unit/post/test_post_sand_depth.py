"""post.sand_depth: the deepest sand that moves, on snapshots written by hand."""
import math

import numpy as np
import xarray as xr

from scoursph.post.sand_depth import largest_displacements, moving_sand_depths


def snapshot(pid, x, z, phase=None, kind=None):
    n = len(pid)
    return xr.Dataset({"pid": ("particle", np.asarray(pid)), "x": ("particle", np.asarray(x, float)),
                       "z": ("particle", np.asarray(z, float)),
                       "phase": ("particle", np.ones(n, int) if phase is None else np.asarray(phase)),
                       "kind": ("particle", np.zeros(n, int) if kind is None else np.asarray(kind))})


def test_the_largest_displacement_counts_even_if_the_particle_returns():
    first = snapshot([0, 1, 2], [0.0, 0.1, 0.2], [-0.01, -0.05, -0.10])
    # particle 1 moves 3 cm and comes back; particle 0 moves 4 mm, then (3 mm, 4 mm) = 5 mm
    # from its start; particle 2 never moves; the list is shuffled in the later snapshots
    middle = snapshot([2, 1, 0], [0.2, 0.13, 0.004], [-0.10, -0.05, -0.01])
    last = snapshot([1, 0, 2], [0.1, 0.003, 0.2], [-0.05, -0.006, -0.10])
    z0, largest = largest_displacements([first, middle, last])
    assert np.allclose(z0, [-0.01, -0.05, -0.10])
    assert np.allclose(largest, [0.005, 0.03, 0.0])
    depths = moving_sand_depths([first, middle, last], [0.001, 0.01, 0.1])
    assert depths[0.001] == -0.05 and depths[0.01] == -0.05 and math.isnan(depths[0.1])


def test_water_walls_and_particles_that_left_do_not_count():
    # particle 3 is water, 4 a wall: both move far; particle 1 leaves after the first snapshot
    first = snapshot([0, 1, 3, 4], [0.0, 0.1, 0.2, 0.3], [-0.01, -0.2, -0.3, -0.4],
                     phase=[1, 1, 0, 1], kind=[0, 0, 0, 1])
    last = snapshot([0, 3, 4], [0.002, 1.2, 1.3], [-0.01, -0.3, -0.4],
                    phase=[1, 0, 1], kind=[0, 0, 1])
    assert moving_sand_depths([first, last], [0.001])[0.001] == -0.01
