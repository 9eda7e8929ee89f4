"""The pair contact between moving particles (numerics.pair_contact, sph/forces.py): zero on a
lattice, equal and opposite forces on a pair closer than dx / 2, pushing them apart."""
import numpy as np

from scoursph.sph.forces import PAIR_CONTACT_RADIUS_IN_DX, force_sweep
from tests.unit.test_rheology import interface_lattice

DX, H, C = 0.01, 0.015, 20.0


def accelerations(x, z, phase, rho_ref, nb, cnt, contact):
    """(a_x, a_z) [m/s^2] of a water-sediment lattice at rest at uniform pressure 100 Pa, no
    gravity, with the pair contact coefficient ``contact`` (a_p dx / c^2)."""
    n = len(x)
    p0 = 100.0
    rho = rho_ref + p0 / C**2
    mass = rho * DX * DX
    zero, one = np.zeros(n), np.ones(n)
    out = [np.zeros(n) for _ in range(5)]
    force_sweep(np.arange(n, dtype=np.uint32), np.array([0, n]), x, z, zero, zero, zero, zero,
                zero, zero, rho, np.full(n, p0), mass, mass / rho, p0 / rho**2, rho - rho_ref,
                rho_ref, zero, nb, cnt, cnt, H, 0.0, one, zero, zero, one, 1.0, True, 0.0, 0.0,
                0.0, C, 0.0, (phase, 0.0, 0.0, 0.0, 0.0, 0.0), 0.0, 0.0, 0.9 * DX, 0.0,
                PAIR_CONTACT_RADIUS_IN_DX * DX, contact * C**2 / DX, zero, zero, zero, zero,
                0.0, *out, None)
    return out[0], out[1], mass


def test_the_pair_contact_is_zero_on_a_lattice():
    lattice = interface_lattice(dx=DX, h=H)
    ax_on, az_on, _ = accelerations(*lattice, contact=0.01)
    ax_off, az_off, _ = accelerations(*lattice, contact=0.0)
    assert np.array_equal(ax_on, ax_off) and np.array_equal(az_on, az_off)


def test_a_close_pair_is_pushed_apart_with_equal_and_opposite_forces():
    x, z, phase, rho_ref, nb, cnt = interface_lattice(dx=DX, h=H)
    # a water particle moved to 0.2 dx above the sand particle below it (neighbour lists of
    # the lattice: its 2h = 3 dx support holds both, and the move stays within the skin)
    water = np.flatnonzero((phase == 0) & (np.abs(x - 12.5 * DX) < 1e-9))[0]
    sand = np.flatnonzero((phase == 1) & (np.abs(x - 12.5 * DX) < 1e-9))[-1]
    z = z.copy()
    z[water] = z[sand] + 0.2 * DX
    ax_on, az_on, mass = accelerations(x, z, phase, rho_ref, nb, cnt, contact=0.01)
    ax_off, az_off, _ = accelerations(x, z, phase, rho_ref, nb, cnt, contact=0.0)
    dax, daz = ax_on - ax_off, az_on - az_off
    others = np.ones(len(x), bool)
    others[[water, sand]] = False
    assert np.all(dax[others] == 0.0) and np.all(daz[others] == 0.0)
    # momentum: m_w a_w = -m_s a_s to round-off
    force = mass[water] * daz[water]
    assert abs(force + mass[sand] * daz[sand]) < 1e-12 * abs(force)
    assert abs(dax[water]) < 1e-12 * abs(daz[water])
    # apart, with the magnitude of the law at r = 0.2 dx, r_p = 0.5 dx (1 - 0.4 = 0.6 of a_p,
    # weighted 2 m_s / (m_w + m_s))
    expected = 0.01 * C**2 / DX * 0.6 * 2 * mass[sand] / (mass[water] + mass[sand])
    assert daz[water] > 0.0 and abs(daz[water] / expected - 1.0) < 1e-9
