"""The t = 0+ pressure of a released column (scene.release) against the problem it solves:
Laplace's equation with p = 0 on the free faces, dp/dx = 0 on the back wall and dp/dz = -rho g
on the bed. Derivatives by central differences with step s = 1e-4 m (error O(s^2))."""
import numpy as np
import pytest

from scoursph.scene.release import released_column_pressure

RHO, G, A, H = 1000.0, 9.81, 0.1, 0.2      # column width a and height H [m]
RHO_G_H = RHO * G * H                       # pressure scale [Pa]
S = 1e-4


def p(x, z):
    return released_column_pressure(x, z, A, H, RHO, G)


def test_free_faces_are_at_zero_pressure():
    z = np.linspace(0.005, 0.195, 39)
    assert np.abs(p(np.full_like(z, A), z)).max() <= 2e-3 * RHO_G_H   # released face
    x = np.linspace(0.005, 0.095, 19)
    assert np.abs(p(x, np.full_like(x, H))).max() <= 1e-9 * RHO_G_H  # top


def test_wall_and_bed_conditions():
    z = np.linspace(0.01, 0.19, 19)
    dpdx = (p(np.full_like(z, S), z) - p(np.full_like(z, -S), z)) / (2 * S)
    assert np.abs(dpdx).max() <= 1e-6 * RHO * G                        # symmetric: exact
    x = np.linspace(0.01, 0.09, 9)
    dpdz = (p(x, np.full_like(x, S)) - p(x, np.full_like(x, -S))) / (2 * S)
    assert np.allclose(dpdz, -RHO * G, rtol=1e-3)


def test_harmonic_inside():
    x, z = np.meshgrid(np.linspace(0.01, 0.09, 9), np.linspace(0.01, 0.19, 19))
    laplacian = (p(x + S, z) + p(x - S, z) + p(x, z + S) + p(x, z - S) - 4 * p(x, z)) / S**2
    assert np.abs(laplacian).max() <= 1e-3 * RHO * G / H


@pytest.mark.parametrize("width", [0.5, 1.0])
def test_deficit_behind_a_wide_column_decays_like_the_first_mode(width):
    """At the back wall of a wide column (a >> H) the deficit below hydrostatic is the first
    term of the series alone, (8 rho g H / pi^2) cos(pi z / 2H) / cosh(pi a / 2H): the next one,
    relative to it about exp(-pi a / H) / 9, is below 1e-4 for a >= 0.5 m."""
    z = np.linspace(0.0, H, 11)
    deficit = RHO * G * (H - z) - released_column_pressure(np.zeros_like(z), z, width, H, RHO, G)
    first_mode = 8 * RHO_G_H / np.pi**2 * np.cos(np.pi * z / (2 * H)) / np.cosh(np.pi * width / (2 * H))
    assert np.allclose(deficit, first_mode, rtol=1e-3, atol=1e-6 * RHO_G_H)
