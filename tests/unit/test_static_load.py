"""The static test's load (materials.<sand>.static_load: bed_patch, sph/static_load.py): the
kernel mean of the bed grains' reactions passes a load common to the patch whole and keeps a
few per cent of the lattice's odd-even mode (the Shepard mean of a Wendland C2 kernel at
h = 1.5 dx on a full square lattice: 6.9 % of a mode along one axis, 2.6 % of the
checkerboard, computed from the kernel's weights)."""
import numpy as np

from scoursph.sph.static_load import bed_patch_acceleration

from .test_bed_interface import DX, H, SAND, sand_under_water

FLUID, C_BED = 0, 0.6


def patch(ax, az, phase, x, z, nb, cnt, conc=None):
    n = len(x)
    conc = np.where(phase == SAND, 1.0, 0.0) if conc is None else conc
    rho = np.where(phase == SAND, 1990.0, 1000.0)
    out_x, out_z = np.full(n, np.nan), np.full(n, np.nan)
    bed_patch_acceleration(n, np.zeros(n, np.int8), FLUID, phase, SAND, conc, C_BED, x, z,
                           rho * DX * DX, rho, ax, az, nb, cnt, H, 0.0, out_x, out_z)
    return out_x, out_z


def interior(x, z, phase, margin=3 * H):
    """Sand particles whose whole support lies in sand, away from the lattice's edges."""
    nx_edge, nz_edge = x.max() + 0.5 * DX, z[phase == SAND].max() + 0.5 * DX
    return ((phase == SAND) & (x > margin) & (x < nx_edge - margin) & (z > margin)
            & (z < nz_edge - margin))


def test_a_load_common_to_the_patch_passes_whole():
    x, z, phase, _, nb, cnt = sand_under_water()
    n = len(x)
    ax, az = np.full(n, 2.1), np.full(n, -0.7)          # a uniform slope's reaction [m/s^2]
    out_x, out_z = patch(ax, az, phase, x, z, nb, cnt)
    sand = phase == SAND
    np.testing.assert_allclose(out_x[sand], 2.1, rtol=1e-12)
    np.testing.assert_allclose(out_z[sand], -0.7, rtol=1e-12)


def test_the_odd_even_mode_is_left_at_a_few_per_cent():
    x, z, phase, _, nb, cnt = sand_under_water()
    i = np.rint(x / DX - 0.5).astype(int)
    k = np.rint(z / DX - 0.5).astype(int)
    inside = interior(x, z, phase)
    for mode, kept in (((-1.0) ** i, 0.069), ((-1.0) ** (i + k), 0.026)):
        out_x, _ = patch(10.0 * mode, np.zeros(len(x)), phase, x, z, nb, cnt)
        ratio = out_x[inside] / (10.0 * mode[inside])
        np.testing.assert_allclose(ratio, kept, atol=0.002)


def test_particles_outside_the_bed_keep_their_own_and_are_not_averaged_in():
    x, z, phase, _, nb, cnt = sand_under_water()
    n = len(x)
    conc = np.where(phase == SAND, 1.0, 0.0)
    ax = np.where(phase == SAND, 1.0, 50.0)              # the water's, which must not enter
    out_x, _ = patch(ax, np.zeros(n), phase, x, z, nb, cnt, conc)
    water = phase != SAND
    np.testing.assert_array_equal(out_x[water], ax[water])
    np.testing.assert_allclose(out_x[phase == SAND], 1.0, rtol=1e-12)
