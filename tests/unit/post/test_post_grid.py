"""Particles -> grid interpolation (scoursph.post.grid) on fields with known answers."""
import numpy as np
import pytest
import xarray as xr

from scoursph.post.grid import (GridSpec, crossing_height, interpolate_snapshot,
                                interpolate_to_grid, load_grid, save_grid)

DX = 0.01
H = 1.5 * DX


def nodes(grid):
    return np.meshgrid(grid.x, grid.z)


@pytest.mark.parametrize("method", ["shepard", "mls"])
def test_constant_field_is_reproduced_on_every_unmasked_node(lattice, method):
    x, z, v = lattice(DX, 0.4, 0.2)
    grid = GridSpec(-0.05, 0.45, -0.05, 0.3, 37, 29)
    ds = interpolate_to_grid(x, z, v, {"c": np.full(x.size, 7.5)}, H, grid, method=method)
    values = ds["c"].values
    assert np.isfinite(values).sum() > 300
    # Both methods are exact for constants: round-off only (1e-12 relative).
    np.testing.assert_allclose(values[np.isfinite(values)], 7.5, rtol=1e-12)


def test_mls_reproduces_a_linear_field_up_to_the_free_surface_and_corners(lattice):
    x, z, v = lattice(DX, 0.4, 0.2)
    grid = GridSpec(-0.05, 0.45, -0.05, 0.3, 37, 29)
    ds = interpolate_to_grid(x, z, v, {"f": 1.0 + 2.0 * x - 3.0 * z}, H, grid, method="mls")
    xg, zg = nodes(grid)
    finite = np.isfinite(ds["f"].values)
    # First-order consistency: exact to round-off (1e-12 absolute on values of order 1).
    np.testing.assert_allclose(ds["f"].values[finite], (1.0 + 2.0 * xg - 3.0 * zg)[finite],
                               atol=1e-12)


def test_shepard_error_on_a_linear_field_is_the_centroid_offset(lattice):
    """Shepard gives f(x_bar), x_bar the kernel-weighted centroid: error = b . (x_bar - x_g)."""
    x, z, v = lattice(DX, 0.4, 0.2)
    grid = GridSpec(0.1, 0.3, 0.12, 0.22, 8, 10)  # top rows straddle the free surface z = 0.2
    bx, bz = 2.0, -3.0
    ds = interpolate_to_grid(x, z, v, {"f": bx * x + bz * z}, H, grid, method="shepard")
    xg, zg = nodes(grid)
    # Independent reference: Wendland C2 written out in numpy, brute force over all particles.
    r = np.hypot(x[None, None, :] - xg[..., None], z[None, None, :] - zg[..., None])
    q = r / H
    kernel = 7.0 / (4.0 * np.pi * H**2) * np.clip(1.0 - q / 2.0, 0.0, None) ** 4 * (2.0 * q + 1.0)
    weight = v * kernel
    x_bar = (weight * x).sum(-1) / weight.sum(-1)
    z_bar = (weight * z).sum(-1) / weight.sum(-1)
    finite = np.isfinite(ds["f"].values)
    expected_error = bx * (x_bar - xg) + bz * (z_bar - zg)
    np.testing.assert_allclose((ds["f"].values - (bx * xg + bz * zg))[finite],
                               expected_error[finite], atol=1e-12)  # round-off
    # At the free surface the centroid moves down by O(h): the error is first order there.
    assert np.nanmax(np.abs(expected_error[finite])) > 0.1 * abs(bz) * H


@pytest.mark.parametrize("method", ["shepard", "mls"])
def test_interpolation_of_a_smooth_field_converges_at_second_order(lattice, method):
    length = 0.4
    grid = GridSpec(0.1, 0.3, 0.1, 0.3, 17, 13)  # interior: full kernel support
    xg, zg = nodes(grid)
    exact = np.sin(2 * np.pi * xg / length) * np.cos(2 * np.pi * zg / length)
    errors = []
    for dx in (0.02, 0.01, 0.005):
        x, z, v = lattice(dx, length, length)
        f = np.sin(2 * np.pi * x / length) * np.cos(2 * np.pi * z / length)
        ds = interpolate_to_grid(x, z, v, {"f": f}, 1.5 * dx, grid, method=method)
        errors.append(np.max(np.abs(ds["f"].values - exact)))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    # h/dx fixed at 1.5: smoothing error O(h^2), so the observed order is 2 (measured 1.97, 1.99).
    assert np.all(orders > 1.9), orders


def test_kernel_sum_is_one_half_at_a_flat_free_surface_and_masks_the_air(lattice):
    x, z, v = lattice(DX, 0.4, 0.2)  # water up to z = 0.2 (top particle centres at 0.195)
    grid = GridSpec(0.1, 0.3, 0.19, 0.23, 20, 2)  # node rows at z = 0.20 and 0.22
    ds = interpolate_to_grid(x, z, v, {"u": np.ones(x.size)}, H, grid)
    # Half of the kernel support is filled: 1/2 of the continuous integral, lattice
    # quadrature error below 1 % at h/dx = 1.5.
    np.testing.assert_allclose(ds["kernel_sum"].values[0], 0.5, atol=0.01)
    # z = 0.22 is 2 dx above the surface: kernel sum 0.01 < 0.5, masked; air fraction ~ 1.
    assert np.all(np.isnan(ds["u"].values[1]))
    np.testing.assert_allclose(ds["fraction_air"].values[1], 1.0, atol=0.02)


def test_phase_fractions_tell_water_sediment_and_air_apart(lattice):
    x, z, v = lattice(DX, 0.4, 0.3)
    phase = np.where(z < 0.1, 1, 0).astype(np.int8)  # sediment below z = 0.1, water to 0.3
    grid = GridSpec(0.1, 0.3, 0.0, 0.4, 4, 8)  # node rows z = 0.025, 0.075, ..., 0.375
    ds = interpolate_to_grid(x, z, v, {}, H, grid, phase=phase)
    sediment = ds["fraction_sediment"].values
    water = ds["fraction_water"].values
    air = ds["fraction_air"].values
    np.testing.assert_allclose(sediment + water + air, 1.0, atol=1e-12)  # partition of unity
    # Rows deeper than 2h from any interface hold one phase only (exact 1 and 0, 1e-12).
    np.testing.assert_allclose(sediment[1], 1.0, atol=1e-12)  # z = 0.075, in the sediment
    np.testing.assert_allclose(water[3], 1.0, atol=1e-12)     # z = 0.175, in the water
    np.testing.assert_allclose(air[7], 1.0, atol=1e-12)       # z = 0.375, air


def test_crossing_height_interpolates_linearly_from_the_top():
    z = np.array([0.0, 1.0, 2.0, 3.0])
    fraction = np.array([[1.0, 1.0, 0.0], [1.0, 0.8, 0.0], [0.0, 0.2, 0.0], [0.0, 0.0, 0.0]])
    # Column 0: 1.0 at z=1, 0.0 at z=2 -> 0.5 at z = 1.5. Column 1: 0.8 at z=1, 0.2 at z=2
    # -> 0.5 at z = 1.5 as well. Column 2 never reaches 0.5 -> NaN. (hand-computed, exact)
    np.testing.assert_allclose(crossing_height(fraction, z), [1.5, 1.5, np.nan], rtol=1e-15)


def test_crossing_height_passes_over_a_patch_thinner_than_min_run():
    z = np.arange(10.0)
    column = np.zeros(10)
    column[:4] = 1.0          # the layer: nodes 0-3, from the bottom
    column[6:8] = 1.0         # a patch of two nodes above it (a clump in the water)
    fraction = np.stack([column, column], axis=1)
    fraction[:, 1] = 0.0
    fraction[6:9, 1] = 1.0    # column 1: a patch of three nodes, no layer from the bottom
    # min_run 1: the patch's top, 7.5 (hand-computed: between 1.0 at 7 and 0.0 at 8);
    # min_run 3: column 0 the layer's top 3.5, column 1 its three-node patch, 8.5
    np.testing.assert_allclose(crossing_height(fraction, z), [7.5, 8.5], rtol=1e-15)
    np.testing.assert_allclose(crossing_height(fraction, z, min_run=3), [3.5, 8.5], rtol=1e-15)
    np.testing.assert_allclose(crossing_height(fraction, z, min_run=4), [3.5, np.nan],
                               rtol=1e-15)


def snapshot_dataset(x, z, v, kind, phase):
    n = x.size
    rho = np.full(n, 1000.0)
    return xr.Dataset(
        {"x": ("particle", x), "z": ("particle", z),
         "u": ("particle", np.where(kind == 1, 99.0, 1.0)),
         "w": ("particle", np.zeros(n)), "rho": ("particle", rho), "p": ("particle", np.zeros(n)),
         "mass": ("particle", v * rho), "phase": ("particle", phase), "kind": ("particle", kind)},
        attrs={"time": 2.0, "scene": "t21_scour", "h": H, "dx": DX})


def test_snapshot_wrapper_leaves_out_walls_and_round_trips_through_netcdf(lattice, tmp_path):
    x, z, v = lattice(DX, 0.4, 0.2)
    kind = np.where(z < 0.05, 1, 0).astype(np.int8)  # bottom rows are wall particles, u = 99
    snapshot = snapshot_dataset(x, z, v, kind, np.zeros(x.size, dtype=np.int8))
    grid = GridSpec(0.1, 0.3, 0.1, 0.18, 4, 4)
    ds = interpolate_snapshot(snapshot, grid, source_run="results/sims/t21/test")
    # Only fluid particles (u = 1) are gathered: exact 1 to round-off.
    np.testing.assert_allclose(ds["u"].values, 1.0, rtol=1e-12)
    assert ds.attrs["time"] == 2.0 and ds.attrs["scene"] == "t21_scour"
    assert ds.attrs["method"] == "shepard" and ds.attrs["source_run"] == "results/sims/t21/test"
    assert ds["u"].attrs["units"] == "m/s" and ds["x"].attrs["units"] == "m"
    path = tmp_path / "grid.nc"
    save_grid(ds, path)
    back = load_grid(path)
    xr.testing.assert_identical(back, ds)


def test_bad_arguments_raise_clear_errors(lattice):
    x, z, v = lattice(DX, 0.1, 0.1)
    grid = GridSpec(0.0, 0.1, 0.0, 0.1, 4, 4)
    with pytest.raises(ValueError, match="method must be one of"):
        interpolate_to_grid(x, z, v, {}, H, grid, method="sph")
    with pytest.raises(ValueError, match="field 'u' must have the shape of x"):
        interpolate_to_grid(x, z, v, {"u": np.ones(3)}, H, grid)
    with pytest.raises(ValueError, match="h must be > 0"):
        interpolate_to_grid(x, z, v, {}, 0.0, grid)
    with pytest.raises(ValueError, match="nx >= 2"):
        GridSpec(0.0, 1.0, 0.0, 1.0, 1, 4)


def test_grid_spec_from_spacing_places_nodes_at_cell_centres():
    grid = GridSpec.from_spacing(0.0, 1.2, 0.0, 0.6, 0.002)
    # 1.2 / 0.002 = 600 and 0.6 / 0.002 = 300 cells; first centre at 0.001 m (hand-computed).
    assert (grid.nx, grid.nz) == (600, 300)
    assert grid.x[0] == pytest.approx(0.001, abs=1e-15)
    assert grid.z[-1] == pytest.approx(0.599, abs=1e-12)


def test_snapshot_without_smoothing_length_or_variables_is_refused(lattice):
    x, z, v = lattice(DX, 0.1, 0.1)
    snapshot = snapshot_dataset(x, z, v, np.zeros(x.size, np.int8), np.zeros(x.size, np.int8))
    grid = GridSpec(0.0, 0.1, 0.0, 0.1, 4, 4)
    with pytest.raises(ValueError, match=r"snapshot lacks variables \['k'\]"):
        interpolate_snapshot(snapshot, grid, fields=("u", "k"))
    del snapshot.attrs["h"]
    with pytest.raises(ValueError, match="smoothing length 'h'"):
        interpolate_snapshot(snapshot, grid)
