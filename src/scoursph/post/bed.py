"""Bed profile and scour-hole metrics (paper Sect. 3.3, Table 1, Figs. 12-13).

Conventions: x downstream, z up [m]. The scour depth is d(x) = z_ref(x) - z_b(x) > 0 below
the original bed z_ref (scalar or profile, e.g. the initial slope S0 = 0.0086). The hole is
the connected stretch around the deepest point where d > 0; an end of the hole that reaches a
NaN bed (the sill, where the column holds wall rather than sediment) or the end of the data
stops at the last valid node. In 2-D the "volume" is an area per unit flume width [m^3/m].
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd
import xarray as xr

from scoursph.post.grid import GridSpec, crossing_height, interpolate_to_grid


def bed_profile(grid: xr.Dataset, level: float = 0.5) -> xr.DataArray:
    """z_b(x) [m]: topmost height where fraction_sediment crosses ``level`` (the bed surface)."""
    if "fraction_sediment" not in grid:
        raise ValueError(f"grid lacks 'fraction_sediment'; it has {list(grid.data_vars)}")
    heights = crossing_height(grid["fraction_sediment"].values, grid["z"].values, level)
    profile = xr.DataArray(heights, coords={"x": grid["x"]}, dims=("x",), name="z_b",
                           attrs={"units": "m", "long_name": "bed elevation"})
    if "time" in grid.attrs:
        profile = profile.assign_coords(time=float(grid.attrs["time"]))
    return profile


MIN_MATERIAL_SUM = 0.1    # kernel sum below which a node counts as air [-]
# the thinnest sediment layer that counts as bed [particle spacings]: a clump of sand
# particles carried in the water fills a patch of 1-3 dx after smoothing (9 on one point:
# under 3 dx; a 3 x 3 block on the lattice: 3 dx, counted), and the topmost crossing took its
# top as the bed (+78 mm at x = 0.3 m at 5 s in T21, docs/t21_scour.md)
MIN_BED_THICKNESS_IN_DX = 3.0


def bed_from_particles(x, z, volume, phase, h: float, grid: GridSpec,
                       level: float = 0.5, dx: float | None = None) -> np.ndarray:
    """z_b(x) [m] on the columns of ``grid`` straight from particles (walls left out by the
    caller): where the sediment share of the material, S_sediment / S, crosses ``level``, at
    the top of a layer at least MIN_BED_THICKNESS_IN_DX dx thick (or one that starts at the
    grid's bottom) when the particle spacing dx [m] is given, else at the topmost crossing.
    Against a wall (the sill face) the kernel sum S falls below 1 and the fraction of
    ``bed_profile``, S_sediment / max(S, 1), would put the bed too low there."""
    grid_ds = interpolate_to_grid(x, z, volume, {}, h, grid, phase=phase)
    kernel_sum = grid_ds["kernel_sum"].values
    share = np.where(kernel_sum > MIN_MATERIAL_SUM,
                     grid_ds["fraction_sediment"].values * np.maximum(kernel_sum, 1.0)
                     / np.maximum(kernel_sum, MIN_MATERIAL_SUM), 0.0)
    return crossing_height(share, grid.z, level, _min_run(dx, grid.z))


def _min_run(dx, z) -> int:
    """The nodes of a MIN_BED_THICKNESS_IN_DX dx layer on the node heights z; 1 without dx."""
    if dx is None:
        return 1
    return max(1, int(round(MIN_BED_THICKNESS_IN_DX * dx / float(z[1] - z[0]))))


def scour_metrics_or_nan(x, z_b, z_ref, x_origin: float = 0.0) -> dict:
    """``scour_metrics`` as a dict, NaN everywhere when there is no hole yet."""
    try:
        return asdict(scour_metrics(x, z_b, z_ref, x_origin))
    except ValueError:
        return {name: float("nan") for name in ScourMetrics.__dataclass_fields__}


@dataclass(frozen=True)
class ScourMetrics:
    """Scour-hole geometry; lengths [m], slopes [-] (tan of the mean face angle), volume [m^3/m]."""

    max_depth: float          # z_s, maximum of z_ref - z_b
    x_max_depth: float        # x_s, position of the deepest point from x_origin
    length: float             # x_downstream_edge - x_upstream_edge
    volume: float             # integral of the depth over the hole, per unit width
    upstream_slope: float     # max_depth / (x of deepest point - upstream edge)
    downstream_slope: float   # max_depth / (downstream edge - x of deepest point)
    x_upstream_edge: float    # from x_origin
    x_downstream_edge: float  # from x_origin


def _edge(x, d, start, step):
    """Walk from the deepest node ``start`` in direction ``step`` to where d stops being > 0.

    Returns (x of the edge, list of (x, d) points of the hole on that side, edge included).
    """
    points = [(x[start], d[start])]
    i = start
    while True:
        j = i + step
        if j < 0 or j >= x.size or not np.isfinite(d[j]):
            return x[i], points
        if d[j] <= 0.0:
            x_cross = x[i] + d[i] / (d[i] - d[j]) * (x[j] - x[i])
            points.append((x_cross, 0.0))
            return x_cross, points
        points.append((x[j], d[j]))
        i = j


def scour_metrics(x, z_b, z_ref, x_origin: float = 0.0) -> ScourMetrics:
    """Maximum depth, its position x_s, length, volume and face slopes of the scour hole.

    x [m] increasing, z_b [m] bed elevation (NaN where no bed), z_ref [m] original bed (scalar
    or like z_b), x_origin [m] the sill position from which x_s is measured (paper Fig. 4).
    Raises ValueError if the bed is nowhere below z_ref.
    """
    x = np.asarray(x, dtype=np.float64)
    z_b = np.asarray(z_b, dtype=np.float64)
    if x.ndim != 1 or z_b.shape != x.shape:
        raise ValueError(f"x and z_b must be 1-D of equal length, got {x.shape} and {z_b.shape}")
    if np.any(np.diff(x) <= 0.0):
        raise ValueError("x must be strictly increasing")
    depth = np.broadcast_to(np.asarray(z_ref, dtype=np.float64), x.shape) - z_b
    if not np.any(np.isfinite(depth) & (depth > 0.0)):
        raise ValueError("z_b is nowhere below z_ref: no scour hole")
    deepest = int(np.nanargmax(depth))
    x_up, up_points = _edge(x, depth, deepest, -1)
    x_down, down_points = _edge(x, depth, deepest, +1)
    hole = np.array(up_points[::-1] + down_points[1:])
    volume = float(np.trapezoid(hole[:, 1], hole[:, 0]))
    max_depth = float(depth[deepest])
    x_deep = float(x[deepest])
    up_run, down_run = x_deep - x_up, x_down - x_deep
    return ScourMetrics(
        max_depth=max_depth, x_max_depth=x_deep - x_origin, length=float(x_down - x_up),
        volume=volume,
        upstream_slope=max_depth / up_run if up_run > 0.0 else np.inf,
        downstream_slope=max_depth / down_run if down_run > 0.0 else np.inf,
        x_upstream_edge=float(x_up - x_origin), x_downstream_edge=float(x_down - x_origin))


def scour_time_series(bed: xr.DataArray, z_ref, x_origin: float = 0.0) -> pd.DataFrame:
    """scour_metrics for each time of a bed record z_b(time, x) [m]; one row per time t [s]."""
    if bed.dims != ("time", "x"):
        raise ValueError(f"bed must have dims ('time', 'x'), got {bed.dims}")
    rows = [asdict(scour_metrics(bed["x"].values, bed.values[k], z_ref, x_origin))
            for k in range(bed.sizes["time"])]
    return pd.DataFrame(rows, index=pd.Index(bed["time"].values, name="time"))
