"""Cell-linked neighbour list against brute force, also periodic in x."""
import numpy as np
import pytest

from scoursph.sph.neighbours import (allocate_bins, allocate_neighbour_table, build_neighbour_list, cell_sort_order,
                                     max_neighbours_for)


def brute_force(x, z, radius, period):
    dx = x[:, None] - x[None, :]
    if period > 0:
        dx -= period * np.rint(dx / period)
    dz = z[:, None] - z[None, :]
    close = dx**2 + dz**2 < radius**2
    np.fill_diagonal(close, False)
    return [set(np.flatnonzero(row)) for row in close]


@pytest.mark.parametrize("period", [0.0, 1.0])
def test_neighbour_list_equals_brute_force(period):
    rng = np.random.default_rng(1)
    n, radius = 1500, 0.06
    x = rng.uniform(0.0, 1.0, n)
    z = rng.uniform(0.0, 0.5, n)
    ncx, ncz = int(1.0 / radius), int(0.5 / radius)
    width = 80
    kind = (rng.uniform(size=n) < 0.3).astype(np.int8)     # 1: wall, 0: fluid
    neighbours, count, moving_count = allocate_neighbour_table(n, width)
    largest = build_neighbour_list(x, z, kind, 1, n, 0.0, 0.0, 1.0 / ncx, 0.5 / ncz, ncx, ncz,
                                   radius, period, neighbours, count, moving_count,
                                   allocate_bins(n, ncx, ncz))
    assert largest <= width
    expected = brute_force(x, z, radius, period)
    for i in range(n):
        row = neighbours[i, :count[i]]
        assert len(row) == len(expected[i]) and set(row) == expected[i]
        # the moving (non-wall) neighbours first, then the walls
        assert np.all(kind[row[:moving_count[i]]] == 0) and np.all(kind[row[moving_count[i]:]] == 1)


def test_cell_sort_is_a_permutation_grouping_cells():
    rng = np.random.default_rng(2)
    x, z = rng.uniform(0, 1, 500), rng.uniform(0, 1, 500)
    order = cell_sort_order(x, z, 500, 0.0, 0.0, 0.1, 0.1, 10, 10, allocate_bins(500, 10, 10))
    assert sorted(order) == list(range(500))
    cells = (np.minimum((z[order] / 0.1).astype(int), 9) * 10
             + np.minimum((x[order] / 0.1).astype(int), 9))
    assert np.all(np.diff(cells) >= 0)


def test_table_width_covers_lattice_neighbours():
    # 2-D lattice at h/dx = 1.5: about pi (3)^2 = 28 neighbours; the table must hold twice that
    assert max_neighbours_for(1.5) >= 2 * 28
