"""Particle shifting (sph/shifting.py): a lattice stays put, a clump comes apart, the free
surface does not swell."""
import numpy as np
import pytest

from scoursph.sph.neighbours import allocate_bins, allocate_neighbour_table, build_neighbour_list
from scoursph.sph.shifting import shift_particles

DX, H = 0.01, 0.015
SIDE = 24                  # a free block of 24 x 24 particles, free surface all round
DIFFUSION = 0.07 * H * H   # A h U dt of T21 at dx = 12.5 mm (A = 4, U = 1.5 m/s, dt = 2.2e-4 s)


def lattice():
    i, k = np.meshgrid(np.arange(SIDE), np.arange(SIDE), indexing="ij")
    return (i.ravel() + 0.5) * DX, (k.ravel() + 0.5) * DX


def shift(x, z, times, phase=None):
    """Apply the shifting `times` times at rest (no velocity correction), rebuilding the
    neighbour list each time."""
    n = len(x)
    phase = np.zeros(n, np.int8) if phase is None else phase
    neighbours, count, moving = allocate_neighbour_table(n, 80)
    ncell = int((SIDE + 6) * DX / (2 * H)) + 1
    zero = np.zeros(n)
    for _ in range(times):
        build_neighbour_list(x, z, np.zeros(n, np.int8), 1, n, -3 * DX, -3 * DX, 2 * H, 2 * H,
                             ncell, ncell, 2 * H, 0.0, neighbours, count, moving,
                             allocate_bins(n, ncell, ncell))
        shift_particles(np.arange(n, dtype=np.uint32), x, z, zero, zero, phase,
                        neighbours, count,
                        moving, H, 0.0, 0.0, DX, DIFFUSION, zero, zero, zero, zero, False,
                        np.zeros((4, n)), np.zeros(n, np.int8))


def test_a_square_lattice_does_not_move():
    # every particle of a regular lattice away from the corners has a symmetric support
    # along the surface and inside: its shift is zero to round-off (1e-12 dx)
    x, z = lattice()
    x0, z0 = x.copy(), z.copy()
    shift(x, z, 1)
    away_from_corners = ((x0 > 3.5 * DX) & (x0 < (SIDE - 3.5) * DX)) | (
        (z0 > 3.5 * DX) & (z0 < (SIDE - 3.5) * DX))
    moved = np.hypot(x - x0, z - z0)[away_from_corners]
    assert moved.max() < 1e-12 * DX


@pytest.mark.parametrize("offset_in_dx", [0.05, 0.3])
def test_a_clump_comes_apart_and_the_surface_stays(offset_in_dx):
    # a particle moved to `offset` of its neighbour in the middle of the block: the pair
    # force of the paper's scheme vanishes as the two meet; shifting must part them to the
    # lattice's spacing (more than 0.9 dx) within 100 steps of T21's size, while the two
    # rows at the top surface move by less than 0.01 dx (a swelling surface would rise)
    x, z = lattice()
    centre = np.argmin(np.hypot(x - 0.12 + 0.5 * DX, z - 0.12 + 0.5 * DX))
    moved = np.argmin(np.hypot(x - 0.13 + 0.5 * DX, z - 0.12 + 0.5 * DX))
    x[moved], z[moved] = x[centre] + offset_in_dx * DX, z[centre]
    top_rows = z > (SIDE - 2) * DX
    middle = (x > 4 * DX) & (x < (SIDE - 4) * DX)
    z_top = z[top_rows & middle].copy()
    shift(x, z, 100)
    assert np.hypot(x[moved] - x[centre], z[moved] - z[centre]) > 0.9 * DX
    assert np.abs(z[top_rows & middle] - z_top).max() < 0.01 * DX


def test_water_beside_the_other_phase_does_not_shift():
    # the lower half of the block is sand (phase 1): a water pair pushed to 0.3 dx apart in
    # the first water row keeps its places (the interface's pressure gap must not be shifted
    # shut), while the same pair four rows up comes apart
    x, z = lattice()
    phase = (z < SIDE / 2 * DX).astype(np.int8)
    pairs = []
    for row in (SIDE // 2, SIDE // 2 + 4):
        zc = (row + 0.5) * DX
        a = np.argmin(np.hypot(x - 0.125, z - zc))
        b = np.argmin(np.hypot(x - 0.135, z - zc))
        x[b] = x[a] + 0.3 * DX
        pairs.append((a, b))
    (a0, b0), (a1, b1) = pairs
    at_interface = np.array([x[a0], z[a0], x[b0], z[b0]])
    shift(x, z, 100, phase)
    assert np.array_equal([x[a0], z[a0], x[b0], z[b0]], at_interface)
    assert np.hypot(x[b1] - x[a1], z[b1] - z[a1]) > 0.9 * DX
