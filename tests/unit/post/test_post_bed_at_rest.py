"""The rest-state measures of a water-sand tank against a tank built with a known state."""
import numpy as np
import xarray as xr

from scoursph.post.bed_at_rest import rest_state

RHO_W, RHO_B, G, DX = 1000.0, 1990.0, 9.81, 0.01


def tank(pressure_level_above_surface: float, time: float = 0.0) -> xr.Dataset:
    """Four columns: 5 sand rows under 10 water rows on the lattice of spacing DX (bed surface
    at z = 0.05 m, water surface at 0.15 m), the water's pressure hydrostatic below the level
    ``pressure_level_above_surface`` [m] above the water surface."""
    xs = (np.arange(4) + 0.5) * DX
    zs = (np.arange(15) + 0.5) * DX
    x, z = (a.ravel() for a in np.meshgrid(xs, zs))
    phase = np.where(z < 0.05, 1, 0).astype(np.int8)
    p = RHO_W * G * (0.15 + pressure_level_above_surface - z)
    count = x.size
    rho = np.where(phase == 1, RHO_B, RHO_W)
    return xr.Dataset({"x": ("particle", x), "z": ("particle", z), "p": ("particle", p),
                       "phase": ("particle", phase), "rho": ("particle", rho),
                       "mass": ("particle", rho * DX * DX),
                       "kind": ("particle", np.zeros(count, dtype=np.int8)),
                       "pid": ("particle", np.arange(count))}, attrs={"time": time})


def test_a_hydrostatic_column_with_its_zero_above_the_surface_is_hydrostatic_in_gradient():
    offset = 0.0012                      # p = 0 lies 1.2 mm above the top row's z + dx/2
    state = rest_state(tank(offset), tank(offset, 5.0), DX, RHO_W, RHO_B, G)
    # the row errors see the offset: the top row, dx/2 below the surface, by offset / (dx/2)
    assert abs(state.water_error()[0] - offset / (0.5 * DX)) < 1e-9
    # the gradient and the level do not (a line through exact values: round-off)
    assert abs(state.water_gradient_error()) < 1e-9
    assert abs(state.pressure_surface_offset() - offset) < 1e-9


def test_a_column_that_is_not_hydrostatic_shows_its_gradient_error():
    compressed = tank(0.0)
    compressed["p"] = compressed.p * 1.05          # 5 % above hydrostatic everywhere
    state = rest_state(tank(0.0), compressed, DX, RHO_W, RHO_B, G)
    assert abs(state.water_gradient_error() - 0.05) < 1e-9


def test_a_top_row_that_settles_moves_the_row_surface_and_not_the_volume_surface():
    settled = tank(0.0, 5.0)
    top = np.isclose(settled.z.values, 0.145)
    settled["z"] = settled.z.where(~top, 0.145 - 0.3 * DX)        # the top row 0.3 dx lower
    state = rest_state(tank(0.0), settled, DX, RHO_W, RHO_B, G)
    assert abs(state.water_surface_shift + 0.3 * DX) < 1e-12
    assert abs(state.water_volume_surface_shift) < 1e-12


def test_water_that_gains_density_lowers_its_volume_surface_by_its_volume():
    denser = tank(0.0, 5.0)
    water = denser.phase.values == 0
    denser["rho"] = denser.rho.where(~water, 1.01 * RHO_W)        # 1 % denser, same mass
    state = rest_state(tank(0.0), denser, DX, RHO_W, RHO_B, G)
    # 0.1 m of water at 1 % more density holds 0.1 / 1.01 m: 0.990 mm less
    assert abs(state.water_volume_surface_shift - (0.1 / 1.01 - 0.1)) < 1e-12
