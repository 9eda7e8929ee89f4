"""Renormalized gradient: exact for linear fields in the bulk and near a free surface."""
import numpy as np
import pytest

from scoursph.sph.correction import MIN_DETERMINANT, NO_CORRECTION, geometry_sweep
from scoursph.sph.neighbours import allocate_bins, allocate_neighbour_table, build_neighbour_list


def block(nx, nz, dx, jitter, seed=0):
    rng = np.random.default_rng(seed)
    i, k = np.meshgrid(np.arange(nx), np.arange(nz), indexing="ij")
    x = (i.ravel() + 0.5) * dx + jitter * dx * rng.uniform(-1, 1, i.size)
    z = (k.ravel() + 0.5) * dx + jitter * dx * rng.uniform(-1, 1, i.size)
    return x, z


def sweep(x, z, dx, h, u, w, min_determinant):
    n = len(x)
    ncx = int(x.max() / (2 * h)) + 1
    ncz = int(z.max() / (2 * h)) + 1
    nb, cnt, moving = allocate_neighbour_table(n, 80)
    build_neighbour_list(x, z, np.zeros(n, np.int8), 1, n, 0.0, 0.0, 2 * h, 2 * h, ncx, ncz,
                         2 * h, 0.0, nb, cnt, moving, allocate_bins(n, ncx, ncz))
    out = {k: np.zeros(n) for k in ("m11", "m12", "m21", "m22", "dudx", "dudz", "dwdx", "dwdz")}
    volume = np.full(n, dx * dx)
    geometry_sweep(np.arange(n, dtype=np.uint32), x, z, volume, u, w, u, w, np.ones(n), nb, cnt,
                   moving, h, 0.0,
                   min_determinant, *out.values(), None)   # all moving: no ghost velocities
    return out


@pytest.mark.parametrize("jitter", [0.0, 0.2])
def test_linear_field_gradient_is_exact_where_corrected(jitter):
    dx, h = 0.01, 0.015
    x, z = block(30, 20, dx, jitter)
    u = 2.0 + 3.0 * x - 1.5 * z
    w = -1.0 + 0.5 * x + 4.0 * z
    g = sweep(x, z, dx, h, u, w, MIN_DETERMINANT)
    corrected = ~((g["m11"] == 1.0) & (g["m12"] == 0.0) & (g["m22"] == 1.0))
    # tolerance 1e-10 (issue 2): exact up to round-off wherever the correction applies
    for key, value in (("dudx", 3.0), ("dudz", -1.5), ("dwdx", 0.5), ("dwdz", 4.0)):
        assert np.abs(g[key][corrected] - value).max() < 1e-10
    # "near a free surface": the second and third rows below the top (z = H - 1.5 dx and
    # H - 2.5 dx, truncated supports) are corrected and exact
    top = z.max()
    near_surface = (z > top - 2.6 * dx) & (z < top - 0.9 * dx) & (x > 3 * dx) & (x < 27 * dx)
    if jitter == 0.0:  # disordered rows: the determinant guard may fall back to raw gradients
        assert np.all(corrected[near_surface])
    interior = (x > 3 * dx) & (x < 27 * dx) & (z > 3 * dx) & (z < 17 * dx)
    assert np.all(corrected[interior])


def test_raw_gradient_is_not_exact_at_the_surface():
    """Without the correction the surface row loses about half its gradient (sanity check)."""
    dx, h = 0.01, 0.015
    x, z = block(30, 20, dx, 0.0)
    u = 3.0 * z
    g = sweep(x, z, dx, h, u, np.zeros_like(u), NO_CORRECTION)
    surface = (z > z.max() - 0.5 * dx) & (x > 3 * dx) & (x < 27 * dx)
    assert np.all(np.abs(g["dudz"][surface] - 3.0) > 0.5)
