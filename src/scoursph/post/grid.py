"""Particles to a regular (x, z) grid by kernel interpolation (paper Sect. 3, Figs. 4, 7-10).

Every grid node g gathers the fluid particles j within the kernel support 2h:

    S(g)   = sum_j V_j W(|x_g - x_j|, h)                       kernel sum [-]
    f(g)   = sum_j f_j V_j W / S(g)                            method "shepard"
    f(g)   = a,  where a + b . (x_j - x_g) is the weighted
             least-squares linear fit of f_j with weights V_j W   method "mls"

with V_j = m_j / rho_j [m^2 per unit width] and W the 2-D Wendland C2 kernel (paper Eq. 1).
Shepard reproduces constants exactly; a linear field f = f0 + b . x comes out as
f(x_bar) with x_bar = sum V_j W x_j / S the kernel-weighted centroid, i.e. an error
b . (x_bar - x_g), which is zero by symmetry deep inside a uniform lattice but O(h) at free
surfaces and interfaces. The "mls" (first-order corrected) variant reproduces linear fields
exactly wherever its moment matrix is well conditioned, and falls back to Shepard where it is not.

Nodes with S < min_kernel_sum (default 0.5: at a flat free surface S is 1/2) are NaN, so
free surfaces and the bed are not smeared into the air. Phase fractions (water, sediment, air)
are returned on every node: alpha_p = S_p / max(S, 1), alpha_air = 1 - S / max(S, 1).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

import numpy as np
import xarray as xr
from numba import njit, prange

from scoursph.sph.kernel import SUPPORT_RADIUS_IN_H, wendland_c2
from scoursph.sph.neighbours import bin_particles

METHODS = ("shepard", "mls")
PHASE_WATER = 0
PHASE_SEDIMENT = 1
KIND_WALL = 1
# Guard of the "mls" variant: determinant of the normalised moment (covariance) matrix, in
# units of h^4: 0.077 for a full kernel support, 0.027 at a flat free surface, 0.0095 in a
# right-angled corner; below 1e-3 the fit is ill-posed and the node falls back to Shepard.
MLS_MIN_DETERMINANT = 1.0e-3

FIELD_UNITS = {
    "u": "m/s", "w": "m/s", "p": "Pa", "rho": "kg/m^3", "mass": "kg", "k": "m^2/s^2",
    "eps": "m^2/s^3", "nu_t": "m^2/s", "c": "1",
}


@dataclass(frozen=True)
class GridSpec:
    """Regular grid of nx * nz cells over [x_min, x_max] x [z_min, z_max] [m]; nodes at centres."""

    x_min: float
    x_max: float
    z_min: float
    z_max: float
    nx: int
    nz: int

    def __post_init__(self):
        if not (self.x_max > self.x_min and self.z_max > self.z_min):
            raise ValueError(f"GridSpec needs x_max > x_min and z_max > z_min, got {self}")
        if self.nx < 2 or self.nz < 2:
            raise ValueError(f"GridSpec needs nx >= 2 and nz >= 2, got nx={self.nx}, nz={self.nz}")

    @classmethod
    def from_spacing(cls, x_min: float, x_max: float, z_min: float, z_max: float,
                     spacing: float) -> "GridSpec":
        """Grid with square cells of about ``spacing`` metres covering the box."""
        if spacing <= 0.0:
            raise ValueError(f"spacing must be > 0 m, got {spacing}")
        nx = max(2, int(round((x_max - x_min) / spacing)))
        nz = max(2, int(round((z_max - z_min) / spacing)))
        return cls(x_min, x_max, z_min, z_max, nx, nz)

    @property
    def dx(self) -> float:
        return (self.x_max - self.x_min) / self.nx

    @property
    def dz(self) -> float:
        return (self.z_max - self.z_min) / self.nz

    @property
    def x(self) -> np.ndarray:
        return self.x_min + (np.arange(self.nx) + 0.5) * self.dx

    @property
    def z(self) -> np.ndarray:
        return self.z_min + (np.arange(self.nz) + 0.5) * self.dz


@njit(parallel=True, cache=True)
def _gather_to_nodes(node_x, node_z, px, pz, pv, pphase, pf, h, cell_start, x0, z0, cell,
                     ncx, ncz, corrected, min_det, values, kernel_sum, phase_sum, fx, fz):
    """Each node (row iz owned by one prange iteration) gathers from cell-sorted particles.

    px, pz, pv, pphase, pf[f, :] are already in cell order, so cell c holds the particles
    cell_start[c]:cell_start[c + 1]. Writes values[f, iz, ix], kernel_sum, phase_sum[p, iz, ix].
    """
    nf = pf.shape[0]
    nz = node_z.shape[0]
    nx = node_x.shape[0]
    radius = SUPPORT_RADIUS_IN_H * h
    r2max = radius * radius
    for iz in prange(nz):
        zg = node_z[iz]
        cz = int(math.floor((zg - z0) / cell))
        for ix in range(nx):
            xg = node_x[ix]
            cx = int(math.floor((xg - x0) / cell))
            s0 = 0.0
            sx = 0.0
            sz = 0.0
            sxx = 0.0
            sxz = 0.0
            szz = 0.0
            for f in range(nf):
                values[f, iz, ix] = 0.0
                fx[f, iz, ix] = 0.0
                fz[f, iz, ix] = 0.0
            phase_sum[0, iz, ix] = 0.0
            phase_sum[1, iz, ix] = 0.0
            for jz in range(max(cz - 1, 0), min(cz + 2, ncz)):
                for jx in range(max(cx - 1, 0), min(cx + 2, ncx)):
                    c = jz * ncx + jx
                    for s in range(cell_start[c], cell_start[c + 1]):
                        dxj = px[s] - xg
                        dzj = pz[s] - zg
                        r2 = dxj * dxj + dzj * dzj
                        if r2 >= r2max:
                            continue
                        wv = pv[s] * wendland_c2(math.sqrt(r2), h)
                        ax = dxj / h
                        az = dzj / h
                        s0 += wv
                        sx += wv * ax
                        sz += wv * az
                        sxx += wv * ax * ax
                        sxz += wv * ax * az
                        szz += wv * az * az
                        if pphase[s] == 0:
                            phase_sum[0, iz, ix] += wv
                        elif pphase[s] == 1:
                            phase_sum[1, iz, ix] += wv
                        for f in range(nf):
                            values[f, iz, ix] += wv * pf[f, s]
                            fx[f, iz, ix] += wv * ax * pf[f, s]
                            fz[f, iz, ix] += wv * az * pf[f, s]
            kernel_sum[iz, ix] = s0
            if s0 <= 0.0:
                for f in range(nf):
                    values[f, iz, ix] = np.nan
                continue
            # Normalised moments: M = [[1, mx, mz], [mx, mxx, mxz], [mz, mxz, mzz]].
            mx = sx / s0
            mz = sz / s0
            cxx = sxx / s0 - mx * mx
            cxz = sxz / s0 - mx * mz
            czz = szz / s0 - mz * mz
            det = cxx * czz - cxz * cxz
            use_mls = corrected and det > min_det
            for f in range(nf):
                g0 = values[f, iz, ix] / s0
                if use_mls:
                    # Solve M [a, bx, bz] = [g0, gx, gz] by eliminating a (covariance form).
                    gx = fx[f, iz, ix] / s0 - mx * g0
                    gz = fz[f, iz, ix] / s0 - mz * g0
                    bx = (czz * gx - cxz * gz) / det
                    bz = (cxx * gz - cxz * gx) / det
                    values[f, iz, ix] = g0 - bx * mx - bz * mz
                else:
                    values[f, iz, ix] = g0


def _check_inputs(x, z, volume, fields, h, method, phase, min_kernel_sum):
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    if not h > 0.0:
        raise ValueError(f"h must be > 0 m, got {h}")
    if not min_kernel_sum >= 0.0:
        raise ValueError(f"min_kernel_sum must be >= 0, got {min_kernel_sum}")
    n = x.shape[0]
    for name, arr in (("z", z), ("volume", volume)):
        if arr.shape != (n,):
            raise ValueError(f"{name} must have the shape of x {(n,)}, got {arr.shape}")
    if phase is not None and phase.shape != (n,):
        raise ValueError(f"phase must have the shape of x {(n,)}, got {phase.shape}")
    for name, arr in fields.items():
        if np.shape(arr) != (n,):
            raise ValueError(f"field {name!r} must have the shape of x {(n,)}, got {np.shape(arr)}")
    if np.any(volume < 0.0) or not np.all(np.isfinite(volume)):
        raise ValueError("volume must be finite and >= 0 (volume = mass / rho, m^2 per unit width)")


def interpolate_to_grid(x, z, volume, fields: Mapping[str, np.ndarray], h: float,
                        grid: GridSpec, *, method: str = "shepard", phase=None,
                        min_kernel_sum: float = 0.5, units: Mapping[str, str] | None = None,
                        attrs: Mapping[str, object] | None = None) -> xr.Dataset:
    """Kernel interpolation of particle fields onto ``grid`` (Wendland C2, paper Eq. 1).

    x, z [m], volume = mass / rho [m^2 per unit width], fields: name -> values per particle,
    h smoothing length [m], phase (int, 0 water, 1 sediment; None means all water).
    Returns a Dataset with dims (z, x): every field (NaN where kernel_sum < min_kernel_sum),
    kernel_sum [-] and fraction_water, fraction_sediment, fraction_air [-] (unmasked).
    """
    x = np.ascontiguousarray(x, dtype=np.float64)
    z = np.ascontiguousarray(z, dtype=np.float64)
    volume = np.ascontiguousarray(volume, dtype=np.float64)
    if phase is not None:
        phase = np.asarray(phase)
    _check_inputs(x, z, volume, fields, h, method, phase, min_kernel_sum)
    names = list(fields)
    support = SUPPORT_RADIUS_IN_H * h
    near = ((x > grid.x_min - support) & (x < grid.x_max + support)
            & (z > grid.z_min - support) & (z < grid.z_max + support))
    px, pz, pv = x[near], z[near], volume[near]
    pphase = (np.zeros(px.shape[0], dtype=np.int8) if phase is None
              else phase[near].astype(np.int8))
    pf = np.empty((len(names), px.shape[0]), dtype=np.float64)
    for k, name in enumerate(names):
        pf[k] = np.asarray(fields[name], dtype=np.float64)[near]
    n = px.shape[0]
    nx, nz = grid.nx, grid.nz
    values = np.zeros((len(names), nz, nx))
    kernel_sum = np.zeros((nz, nx))
    phase_sum = np.zeros((2, nz, nx))
    if n > 0:
        x0, z0 = px.min(), pz.min()
        ncx = int((px.max() - x0) / support) + 1
        ncz = int((pz.max() - z0) / support) + 1
        cell_start, order = bin_particles(px, pz, n, x0, z0, support, support, ncx, ncz)
        scratch_x = np.empty_like(values)
        scratch_z = np.empty_like(values)
        _gather_to_nodes(grid.x, grid.z, px[order], pz[order], pv[order], pphase[order],
                         np.ascontiguousarray(pf[:, order]), float(h), cell_start, x0, z0,
                         support, ncx, ncz, method == "mls", MLS_MIN_DETERMINANT, values,
                         kernel_sum, phase_sum, scratch_x, scratch_z)
    else:
        values[:] = np.nan
    return _grid_dataset(grid, names, values, kernel_sum, phase_sum, min_kernel_sum, units,
                         {"method": method, "h": float(h), "min_kernel_sum": min_kernel_sum,
                          **dict(attrs or {})})


def _grid_dataset(grid, names, values, kernel_sum, phase_sum, min_kernel_sum, units, attrs):
    units = {**FIELD_UNITS, **dict(units or {})}
    empty = kernel_sum < min_kernel_sum
    denominator = np.maximum(kernel_sum, 1.0)
    data = {}
    for k, name in enumerate(names):
        field = np.where(empty, np.nan, values[k])
        data[name] = (("z", "x"), field, {"units": units.get(name, "unknown")})
    data["kernel_sum"] = (("z", "x"), kernel_sum, {"units": "1", "long_name": "sum of V_j W_j"})
    data["fraction_water"] = (("z", "x"), phase_sum[0] / denominator, {"units": "1"})
    data["fraction_sediment"] = (("z", "x"), phase_sum[1] / denominator, {"units": "1"})
    data["fraction_air"] = (("z", "x"), 1.0 - kernel_sum / denominator, {"units": "1"})
    coords = {"x": ("x", grid.x, {"units": "m", "long_name": "streamwise position"}),
              "z": ("z", grid.z, {"units": "m", "long_name": "vertical position"})}
    return xr.Dataset(data, coords=coords, attrs=dict(attrs))


def interpolate_snapshot(snapshot: xr.Dataset, grid: GridSpec, *,
                         fields=("u", "w", "p", "rho"), method: str = "shepard",
                         include_walls: bool = False, min_kernel_sum: float = 0.5,
                         source_run: str = "") -> xr.Dataset:
    """interpolate_to_grid for a particle snapshot Dataset (dimension "particle").

    Uses x, z, mass, rho, phase, kind and attrs h, time, scene; walls (kind 1) are left out
    unless include_walls. Output attrs: source_run, time [s], scene, method, h [m].
    """
    missing = [v for v in ("x", "z", "mass", "rho", "kind", *fields) if v not in snapshot]
    if missing:
        raise ValueError(f"snapshot lacks variables {missing}; it has {list(snapshot.data_vars)}")
    if "h" not in snapshot.attrs:
        raise ValueError("snapshot.attrs must hold the smoothing length 'h' [m]")
    keep = np.ones(snapshot.sizes["particle"], dtype=bool)
    if not include_walls:
        keep &= snapshot["kind"].values != KIND_WALL
    volume = snapshot["mass"].values[keep] / snapshot["rho"].values[keep]
    phase = snapshot["phase"].values[keep] if "phase" in snapshot else None
    attrs = {"source_run": source_run, "time": float(snapshot.attrs.get("time", np.nan)),
             "scene": str(snapshot.attrs.get("scene", "")), "include_walls": int(include_walls)}
    return interpolate_to_grid(snapshot["x"].values[keep], snapshot["z"].values[keep], volume,
                               {name: snapshot[name].values[keep] for name in fields},
                               float(snapshot.attrs["h"]), grid, method=method, phase=phase,
                               min_kernel_sum=min_kernel_sum, attrs=attrs)


def save_grid(grid_ds: xr.Dataset, path) -> None:
    """Write a grid Dataset to NetCDF-4 with the h5netcdf engine."""
    grid_ds.to_netcdf(path, engine="h5netcdf")


def load_grid(path) -> xr.Dataset:
    """Read a grid Dataset written by save_grid (loaded into memory, file closed)."""
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return ds.load()


def crossing_height(fraction: np.ndarray, z: np.ndarray, level: float = 0.5,
                    min_run: int = 1) -> np.ndarray:
    """Per column x, the height [m] of the topmost upward crossing of ``level`` by ``fraction``
    that tops a run of at least ``min_run`` consecutive nodes at or above the level (a run that
    starts at the bottom node counts whatever its length).

    fraction has dims (z, x). Each column is scanned from the top down to the first node with
    fraction >= level that tops such a run; the height is interpolated linearly between that
    node and the one above (NaN counts as 0 there). NaN where no node reaches the level; the top
    node's z if it does. With min_run > 1 a thinner patch above the layer below it (a clump of
    sediment carried in the water, for the bed surface) is passed over.
    """
    fraction = np.asarray(fraction, dtype=np.float64)
    z = np.asarray(z, dtype=np.float64)
    if fraction.ndim != 2 or fraction.shape[0] != z.shape[0]:
        raise ValueError(f"fraction must have dims (z, x) with {z.shape[0]} rows, "
                         f"got shape {fraction.shape}")
    if np.any(np.diff(z) <= 0.0):
        raise ValueError("z must be strictly increasing")
    if min_run < 1:
        raise ValueError(f"min_run must be >= 1 node, got {min_run}")
    filled = np.nan_to_num(fraction, nan=0.0) >= level
    heights = np.full(fraction.shape[1], np.nan)
    for ix in range(fraction.shape[1]):
        top = _top_of_run(filled[:, ix], min_run)
        if top < 0:
            continue
        if top == z.shape[0] - 1:
            heights[ix] = z[top]
            continue
        f_in, f_out = fraction[top, ix], np.nan_to_num(fraction[top + 1, ix], nan=0.0)
        heights[ix] = z[top] + (f_in - level) / (f_in - f_out) * (z[top + 1] - z[top])
    return heights


def _top_of_run(filled: np.ndarray, min_run: int) -> int:
    """The index of the topmost node of the topmost run of ``filled`` (bottom first) that is
    at least min_run nodes long or starts at node 0; -1 if there is none."""
    rows = np.nonzero(filled)[0]
    if rows.size == 0:
        return -1
    # runs of consecutive indices: split where the gap is more than one node
    runs = np.split(rows, np.nonzero(np.diff(rows) > 1)[0] + 1)
    for run in reversed(runs):
        if run.size >= min_run or run[0] == 0:
            return int(run[-1])
    return -1
