"""Bed profile extraction and scour-hole metrics against known shapes."""
import numpy as np
import pytest
import xarray as xr

from scoursph.post.bed import bed_from_particles, bed_profile, scour_metrics, scour_time_series
from scoursph.post.grid import GridSpec, interpolate_to_grid


def test_bed_of_a_two_phase_particle_set_is_recovered_within_half_a_spacing(lattice):
    dx = 0.005
    z_bed = lambda x: 0.08 - 0.04 * np.exp(-((x - 0.2) / 0.05) ** 2)
    x, z, v = lattice(dx, 0.4, 0.2)
    phase = (z < z_bed(x)).astype(np.int8)  # sediment below the interface, water above
    grid = GridSpec(0.02, 0.38, 0.0, 0.2, 72, 80)
    ds = interpolate_to_grid(x, z, v, {}, 1.5 * dx, grid, phase=phase, attrs={"time": 3.0})
    profile = bed_profile(ds)
    # The interface of a particle set is known to within its spacing: dx/2 (measured 0.26 dx).
    np.testing.assert_allclose(profile.values, z_bed(grid.x), atol=0.5 * dx)
    assert float(profile["time"]) == 3.0


def test_the_bed_record_passes_over_a_sand_clump_carried_in_the_water(lattice):
    dx = 0.01
    x, z, v = lattice(dx, 0.4, 0.3)
    phase = (z < 0.1).astype(np.int8)       # a flat bed, its surface at z = 0.1 m
    # a clump of nine sand particles on one point, 8 dx above the bed at x = 0.2 m
    clump = np.argmin(np.hypot(x - 0.205, z - 0.185))
    x = np.concatenate([x, np.full(8, x[clump])])
    z = np.concatenate([z, np.full(8, z[clump])])
    v = np.concatenate([v, np.full(8, v[clump])])
    phase = np.concatenate([phase, np.ones(8, np.int8)])
    phase[clump] = 1
    grid = GridSpec.from_spacing(0.05, 0.35, 0.0, 0.3, 0.5 * dx)
    topmost = bed_from_particles(x, z, v, phase, 1.5 * dx, grid)
    layer = bed_from_particles(x, z, v, phase, 1.5 * dx, grid, dx=dx)
    above = np.abs(grid.x - 0.205) < 0.5 * dx
    # the topmost crossing takes the clump as bed; the 3 dx layer rule finds the flat bed,
    # within dx / 2 as the interface of a particle set (test above)
    assert np.all(topmost[above] > 0.15)
    np.testing.assert_allclose(layer, 0.1, atol=0.5 * dx)


def triangle_hole(x):
    """Depth 0.08 m at x = 0.40 m; faces reach the original bed at 0.30 m and 0.60 m."""
    return np.where(x < 0.4, 0.08 * (x - 0.3) / 0.1, 0.08 * (0.6 - x) / 0.2).clip(min=0.0)


def test_metrics_of_a_triangular_hole_are_exact():
    x = np.linspace(0.0, 1.0, 101)  # kinks at the nodes 0.30, 0.40, 0.60
    z_ref = 0.1
    metrics = scour_metrics(x, z_ref - triangle_hole(x), z_ref, x_origin=0.25)
    # Hand-computed: depth 0.08 m at 0.40 m (0.15 m from the origin at 0.25 m); length
    # 0.30 m; area 0.5 * 0.30 * 0.08 = 0.012 m^3/m; slopes 0.08/0.1 and 0.08/0.2.
    # Linear between nodes, so exact to round-off (1e-12).
    assert metrics.max_depth == pytest.approx(0.08, abs=1e-12)
    assert metrics.x_max_depth == pytest.approx(0.15, abs=1e-12)
    assert metrics.length == pytest.approx(0.30, abs=1e-12)
    assert metrics.volume == pytest.approx(0.012, abs=1e-12)
    assert metrics.upstream_slope == pytest.approx(0.8, abs=1e-10)
    assert metrics.downstream_slope == pytest.approx(0.4, abs=1e-10)
    assert metrics.x_upstream_edge == pytest.approx(0.05, abs=1e-12)
    assert metrics.x_downstream_edge == pytest.approx(0.35, abs=1e-12)


def test_parabolic_hole_next_to_the_sill_on_a_sloping_bed():
    spacing = 0.002
    x = np.arange(0.0, 1.2 + spacing / 2, spacing)
    slope = 0.0086
    z_ref = 0.2 - slope * x  # original bed with the flume slope S0 (paper Sect. 3.1)
    depth_max, centre, half = 0.084, 0.5, 0.3
    depth = (depth_max * (1 - ((x - centre) / half) ** 2)).clip(min=0.0)
    z_b = z_ref - depth
    z_b[x < 0.3] = np.nan  # the sill: no sediment in these columns
    metrics = scour_metrics(x, z_b, z_ref, x_origin=0.3)
    # Deepest node at x = 0.5: exact 0.084 m, 0.2 m from the sill (1e-12).
    assert metrics.max_depth == pytest.approx(depth_max, abs=1e-12)
    assert metrics.x_max_depth == pytest.approx(0.2, abs=1e-12)
    # The hole starts at the sill (last valid node 0.3) and ends at 0.8 m (node, exact).
    assert metrics.x_upstream_edge == pytest.approx(0.0, abs=1e-12)
    assert metrics.length == pytest.approx(0.5, abs=1e-12)
    # Area: integral of the parabola from 0.3 to 0.8 = D (0.5 - (0.3^3 - (-0.2)^3)/(3 * 0.09))
    # = 0.084 * 0.37037... ; trapezoidal error L * spacing^2 * |d''| / 12 = 4e-7 m^2.
    exact = depth_max * (0.5 - (0.3**3 + 0.2**3) / (3 * half**2))
    assert metrics.volume == pytest.approx(exact, abs=4e-7)
    assert metrics.upstream_slope == pytest.approx(depth_max / 0.2, rel=1e-10)
    assert metrics.downstream_slope == pytest.approx(depth_max / 0.3, rel=1e-10)


def test_scour_time_series_has_one_row_per_time():
    x = np.linspace(0.0, 1.0, 101)
    beds = np.stack([0.1 - 0.5 * triangle_hole(x), 0.1 - triangle_hole(x)])
    bed = xr.DataArray(beds, coords={"time": [10.0, 20.0], "x": x}, dims=("time", "x"))
    table = scour_time_series(bed, 0.1)
    # Half the depth gives half the depth, the same length and half the area (exact, 1e-12).
    np.testing.assert_allclose(table["max_depth"].values, [0.04, 0.08], atol=1e-12)
    np.testing.assert_allclose(table["volume"].values, [0.006, 0.012], atol=1e-12)
    np.testing.assert_allclose(table["length"].values, [0.3, 0.3], atol=1e-12)
    assert list(table.index) == [10.0, 20.0]


def test_flat_bed_has_no_scour_hole():
    x = np.linspace(0.0, 1.0, 11)
    with pytest.raises(ValueError, match="no scour hole"):
        scour_metrics(x, np.full(11, 0.1), 0.1)
