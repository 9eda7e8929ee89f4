"""Depth profile, momentum function, Belanger ratio, jump toe and toe speed on synthetic data."""
import numpy as np
import pytest

from scoursph.post.depth import (belanger_ratio, depth_crossing, depth_profile, jump_toe,
                                 momentum_function_profile)
from scoursph.post.sequent import toe_speed


def test_belanger_ratio_hand_values():
    # Fr1 = 1: no jump (ratio 1); Fr1 = sqrt(3): (sqrt(25) - 1) / 2 = 2
    assert belanger_ratio(1.0) == pytest.approx(1.0)
    assert belanger_ratio(np.sqrt(3.0)) == pytest.approx(2.0)


def test_depth_profile_of_a_step_recovers_depths_and_toe():
    dx = 0.01
    xs = (np.arange(100) + 0.5) * dx
    columns = [(xi, (np.arange(int(round((0.03 if xi < 0.5 else 0.1) / dx))) + 0.5) * dx)
               for xi in xs]
    x = np.concatenate([np.full(len(c), xi) for xi, c in columns])
    z = np.concatenate([c for _, c in columns])
    u = np.where(x < 0.5, 2.0, 0.6)
    centres, depth, velocity = depth_profile(x, z, u, np.arange(0, 1.01, 0.05), 0.0, dx)
    assert depth[centres < 0.5] == pytest.approx(0.03)       # exact on the lattice
    assert depth[centres > 0.5] == pytest.approx(0.1)
    assert velocity[0] == pytest.approx(2.0)
    assert jump_toe(centres, depth, 0.03, 0.1) == pytest.approx(0.525)   # first bin past 0.5


def test_momentum_function_of_a_hydrostatic_column_is_g_h_squared_over_two_plus_u_squared_h():
    # n lattice rows of spacing dx, p = rho g (H - z) at the centres: sum (p/rho) dx = g H^2 / 2
    # exactly for H = n dx (midpoint rule of a linear integrand)
    dx, n, rho0, g, speed = 0.01, 12, 1000.0, 9.81, 0.7
    xs = (np.arange(20) + 0.5) * dx
    zs = (np.arange(n) + 0.5) * dx
    x, z = (a.ravel() for a in np.meshgrid(xs, zs))
    p = rho0 * g * (n * dx - z)
    rho = np.full_like(x, rho0)
    pressure, velocity = momentum_function_profile(x, np.full_like(x, speed), p, rho,
                                                   rho * dx * dx, np.arange(0, 0.201, 0.05))
    assert pressure == pytest.approx(g * (n * dx) ** 2 / 2, rel=1e-12)
    assert velocity == pytest.approx(speed**2 * n * dx, rel=1e-12)


def test_toe_speed_is_the_slope_of_a_moving_toe():
    t = np.arange(0.0, 3.0, 0.25)
    toe = 0.4 - 0.05 * t
    assert toe_speed(t, toe, 1.5, 1.0) == pytest.approx(-0.05, rel=1e-9)
    assert np.isnan(toe_speed(t, toe, 10.0, 1.0))            # no samples near t = 10 s


def test_depth_crossing_interpolates_between_bins():
    centres = np.array([0.025, 0.075, 0.125, 0.175])
    depth = np.array([0.03, 0.05, 0.09, 0.13])       # rises through 0.07 halfway 0.075 -> 0.125
    assert depth_crossing(centres, depth, 0.07) == pytest.approx(0.1, abs=1e-15)
    assert depth_crossing(centres, depth, 0.01) == pytest.approx(0.025)   # already deeper
    assert np.isnan(depth_crossing(centres, depth, 0.2))
