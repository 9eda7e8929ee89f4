"""Blocked Adami wall sweep against the formula evaluated directly (walls module docstring),
also across a periodic seam, with a partly filled last block and walls whose rows list fluid
beyond the kernel support (the search radius is 2.2 h)."""
import numpy as np
import pytest

from scoursph.sph.kernel import wendland_c2
from scoursph.sph.neighbours import (allocate_bins, allocate_neighbour_table, balanced_parts,
                                     build_neighbour_list)
from scoursph.sph.walls import WALL_BLOCK, wall_blocks, wall_normals, wall_sweep

WALL, FLUID = 1, 0
H, RHO0, C = 0.015, 1000.0, 20.0
GX, GZ = 0.0, -9.81


def direct(i, x, z, u, w, rho, p, fluid, period):
    """Pressure, ghost velocity (no-slip) and mirror velocity of wall particle i, summed over
    every fluid particle within 2h (numpy, no neighbour list)."""
    dx = x[i] - x[fluid]
    if period > 0:
        dx -= period * np.rint(dx / period)
    dz = z[i] - z[fluid]
    wij = np.array([wendland_c2(r, H) for r in np.hypot(dx, dz)])
    weight = wij.sum()
    p_wall = max((np.sum(p[fluid] * wij) + np.sum(rho[fluid] * (GX * dx + GZ * dz) * wij))
                 / weight, 0.0)
    v = np.array([np.sum(u[fluid] * wij), np.sum(w[fluid] * wij)]) / weight
    normal = -np.array([np.sum(dx * wij), np.sum(dz * wij)])
    normal /= np.linalg.norm(normal)
    mirror = v - 2.0 * np.dot(v, normal) * normal
    return p_wall, -v, mirror


@pytest.mark.parametrize("period", [0.0, 1.0])
def test_blocked_wall_sweep_equals_direct_sum(period):
    rng = np.random.default_rng(3)
    n_wall, n_fluid = 3 * WALL_BLOCK + 7, 1200            # the last block partly filled
    x = np.concatenate([rng.uniform(0.0, 1.0, n_wall), rng.uniform(0.0, 1.0, n_fluid)])
    z = np.concatenate([rng.uniform(-0.03, 0.0, n_wall), rng.uniform(0.0, 0.2, n_fluid)])
    kind = np.array([WALL] * n_wall + [FLUID] * n_fluid, dtype=np.int8)
    n = len(x)
    u, w = rng.normal(size=n), rng.normal(size=n)
    rho = RHO0 + rng.uniform(-5.0, 5.0, n)
    p = C**2 * (rho - RHO0)
    rho_ref = np.full(n, RHO0)
    radius = 2.2 * H
    ncx, ncz = int(1.0 / radius), int(0.23 / radius)
    neighbours, count, moving_count = allocate_neighbour_table(n, 160)
    build_neighbour_list(x, z, kind, WALL, n, 0.0, -0.03, 1.0 / ncx, 0.23 / ncz, ncx, ncz,
                         radius, period, neighbours, count, moving_count,
                         allocate_bins(n, ncx, ncz))
    fluid = np.flatnonzero(kind == FLUID)
    support = np.array([np.any(np.hypot(
        (x[i] - x[fluid]) - (period * np.rint((x[i] - x[fluid]) / period) if period else 0.0),
        z[i] - z[fluid]) < 2.0 * H) for i in range(n_wall)])
    active = np.flatnonzero((kind == WALL) & (moving_count > 0))
    assert len(active) > 2 * WALL_BLOCK and np.any(~support[active])   # some only in the skin
    u_grad, w_grad, u_mirror, w_mirror = (np.full(n, np.nan) for _ in range(4))
    wall_sweep(*wall_blocks(active, neighbours, moving_count), x, z, u, w, rho, p, rho_ref, H,
               period, GX, GZ, C, -1.0, True, u_grad, w_grad, u_mirror, w_mirror)
    for i in active:
        if not support[i]:       # fluid in the skin only: no weight, wall at rest, p = 0
            assert p[i] == 0.0 and u_grad[i] == 0.0 and u_mirror[i] == 0.0
            continue
        p_wall, ghost, mirror = direct(i, x, z, u, w, rho, p, fluid, period)
        # tolerance: round-off of sums over about 10 terms, reordered by fastmath
        assert p[i] == pytest.approx(p_wall, rel=1e-12, abs=1e-9)
        assert rho[i] == pytest.approx(RHO0 + p_wall / C**2, rel=1e-14)
        np.testing.assert_allclose([u_grad[i], w_grad[i]], ghost, rtol=1e-11, atol=1e-12)
        np.testing.assert_allclose([u_mirror[i], w_mirror[i]], mirror, rtol=1e-11, atol=1e-12)
    untouched = np.setdiff1d(np.arange(n_wall), active)
    assert np.all(np.isnan(u_grad[untouched]))          # walls far from fluid: not swept


def test_balanced_parts_split_the_work_evenly():
    work_per_block = np.array([1] * 30 + [9] * 30) + 2    # shallow walls first, as under a bed
    bounds = balanced_parts(work_per_block, 2)
    work = [int(work_per_block[a:b].sum()) for a, b in zip(bounds[:-1], bounds[1:])]
    assert bounds[0] == 0 and bounds[-1] == 60
    assert abs(work[0] - work[1]) <= 11              # within one block (at most 9 + 2)
    assert list(balanced_parts(work_per_block, 1)) == [0, 60]
    assert np.all(np.diff(balanced_parts(work_per_block[:3], 8)) >= 0)   # more parts than blocks


def test_wall_normals_of_a_corner():
    # an L-shaped wall, three layers of dx = h / 1.5: a bed (z < 0) and a left wall (x < 0).
    # Reference: the geometry. On the bed's top layer, away from the corner, the surface normal
    # is (0, 1); on the left wall's inner layer (0 < z, away from the bed) it is (1, 0); both
    # exact by the lattice's mirror symmetry (1e-12). The middle layers have walls on both
    # sides: no normal (the contact force stays radial there).
    dx = H / 1.5
    layers = -dx * (np.arange(3) + 0.5)
    columns = dx * (np.arange(60) + 0.5)
    bed = [(xc, zc) for xc in np.concatenate([layers[::-1], columns]) for zc in layers]
    side = [(xc, zc) for xc in layers for zc in columns]
    x, z = np.array(bed + side).T
    n = len(x)
    kind = np.full(n, WALL, dtype=np.int8)
    ncx = ncz = int(0.8 / (2.2 * H)) + 1
    nb, cnt, moving = allocate_neighbour_table(n, 80)
    build_neighbour_list(x, z, kind, WALL, n, -0.1, -0.1, 2.2 * H, 2.2 * H, ncx, ncz, 2.2 * H,
                         0.0, nb, cnt, moving, allocate_bins(n, ncx, ncz))
    nx, nz = np.zeros(n), np.zeros(n)
    wall_normals(np.arange(n, dtype=np.uint32), x, z, nb, cnt, moving, H, 0.0, nx, nz)
    far = 4 * dx
    bed_top = np.isclose(z, layers[0]) & (x > far) & (x < columns[-1] - far)
    side_top = np.isclose(x, layers[0]) & (z > far) & (z < columns[-1] - far)
    assert bed_top.sum() > 40 and side_top.sum() > 40
    assert np.abs(nx[bed_top]).max() < 1e-12 and np.abs(nz[bed_top] - 1.0).max() < 1e-12
    assert np.abs(nz[side_top]).max() < 1e-12 and np.abs(nx[side_top] - 1.0).max() < 1e-12
    middle = np.isclose(z, layers[1]) & (x > far) & (x < columns[-1] - far)
    assert np.all((nx[middle] == 0.0) & (nz[middle] == 0.0))
