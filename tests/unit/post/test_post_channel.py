"""post.channel: bed stress, log-law profile and sediment flux measured on analytic fields."""
import math

import numpy as np
import xarray as xr

from scoursph.post import channel

G, RHO_W, RHO_S, D50 = 9.81, 1000.0, 2650.0, 0.0018


def lattice_snapshot(time, u_of_z, dx=0.0125, length=0.4, depth=0.1, bed_rows=4, x_shift=0.0):
    """Water rows over sand rows on a square lattice, z = 0 the bed surface, every particle of
    volume dx^2; u = u_of_z(z) in the water, u = 0.1 m/s in the sand; the sand shifted by
    x_shift (wrapped into [0, L))."""
    columns = np.arange(0.5, round(length / dx)) * dx
    water_z = np.arange(0.5, round(depth / dx)) * dx
    sand_z = -np.arange(0.5, bed_rows) * dx
    xw, zw = (a.ravel() for a in np.meshgrid(columns, water_z))
    xs, zs = (a.ravel() for a in np.meshgrid(columns, sand_z))
    xs = (xs + x_shift) % length
    rho = np.r_[np.full(xw.size, RHO_W), np.full(xs.size, 1990.0)]
    data = {"x": np.r_[xw, xs], "z": np.r_[zw, zs], "u": np.r_[u_of_z(zw), np.full(xs.size, 0.1)],
            "rho": rho, "mass": rho * dx * dx,
            "phase": np.r_[np.zeros(xw.size, int), np.ones(xs.size, int)],
            "kind": np.zeros(xw.size + xs.size, int), "pid": np.arange(xw.size + xs.size)}
    ds = xr.Dataset({k: ("particle", v) for k, v in data.items()})
    ds.attrs["time"] = time
    return ds


def test_the_layer_means_of_a_log_law_lattice_are_the_log_law_at_the_rows():
    """One lattice row per layer: the layer mean is the log law at the row, to round-off."""
    u_star, k_s = 0.054, 0.0045
    snap = lattice_snapshot(0.0, lambda z: channel.rough_log_law(z, u_star, k_s))
    z, u = channel.layer_means([snap, snap], "u", 0.0, 0.0125, 8)
    assert np.allclose(z, (np.arange(8) + 0.5) * 0.0125, rtol=0, atol=1e-15)
    assert np.max(np.abs(u / channel.rough_log_law(z, u_star, k_s) - 1.0)) < 1e-12


def test_the_depth_mean_log_law_is_the_mean_of_the_profile():
    """(u*/kappa)(ln(h/z0) - 1 + z0/h) against a midpoint sum of the profile from z0 = k_s/30
    to h, divided by h (rel. tolerance 1e-6)."""
    u_star, k_s, h = 0.054, 0.0045, 0.1
    z0 = k_s / 30.0
    edges = np.linspace(z0, h, 200001)
    mid = 0.5 * (edges[1:] + edges[:-1])
    mean = np.sum(channel.rough_log_law(mid, u_star, k_s) * np.diff(edges)) / h
    assert math.isclose(channel.depth_mean_log_law(h, u_star, k_s), mean, rel_tol=1e-6)


def test_shields_number_slope_and_stress_are_consistent():
    """theta = 0.1 at h = 0.1 m: S = 0.1 * 1650 * 0.0018 / 100 = 2.97e-3 and tau_b = 2.914 Pa."""
    slope = channel.slope_for_shields(0.1, 0.1, D50, RHO_S, RHO_W)
    assert math.isclose(slope, 2.97e-3, rel_tol=1e-12)
    tau = channel.momentum_balance_stress(RHO_W, G, 0.1, slope)
    assert math.isclose(tau, 2.913570, rel_tol=1e-6)
    assert math.isclose(channel.shields_number(tau, G, D50, RHO_S, RHO_W), 0.1, rel_tol=1e-12)
    assert math.isclose(channel.shear_velocity(G, 0.1, slope) ** 2 * RHO_W, tau, rel_tol=1e-12)


def test_bed_load_laws_at_hand_computed_points():
    """3.97 (0.2 - 0.0495)^1.5 = 0.231790 and 8 (0.2 - 0.047)^1.5 = 0.478770; none below the
    threshold; q_* of q_s = sqrt(1.65 g d50^3) is 1."""
    assert np.allclose(channel.wong_parker([0.02, 0.2]), [0.0, 0.231790], rtol=1e-5)
    assert np.allclose(channel.meyer_peter_mueller([0.02, 0.2]), [0.0, 0.478770], rtol=1e-5)
    assert math.isclose(float(channel.einstein_number(math.sqrt(1.65 * G * D50 ** 3), G, D50,
                                                      RHO_S, RHO_W)), 1.0, rel_tol=1e-12)


def test_sediment_flux_of_a_bed_moving_as_a_block_across_the_seam():
    """A bed 4 rows (0.05 m) deep moved by 0.03 m in 0.5 s, wrapped across the seam: bulk
    volume flux 0.05 * 0.06 m^2/s, grain volume flux (1 - 0.4) of it = 1.8e-3 m^2/s."""
    first = lattice_snapshot(1.0, lambda z: z)
    second = lattice_snapshot(1.5, lambda z: z, x_shift=0.03)
    q_s = channel.sediment_flux(first, second, 0.4, 0.4)
    assert math.isclose(q_s, 0.6 * 0.05 * 0.06, rel_tol=1e-12)
    assert channel.sediment_flux(first, first.assign_attrs(time=2.0), 0.4, 0.4) == 0.0


def test_band_mean_and_water_depth():
    """The mean of u = z over the first water row is its height dx/2; the water's volume per
    bed length is its depth 0.1 m."""
    snap = lattice_snapshot(0.0, lambda z: z)
    mean = channel.band_mean([snap], lambda s: s.u.values, channel.PHASE_WATER, 0.0, 0.0125)
    assert math.isclose(mean, 0.00625, rel_tol=1e-12)
    assert math.isclose(channel.water_depth(snap, 0.4), 0.1, rel_tol=1e-12)
