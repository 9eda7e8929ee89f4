"""Agreement of a run with a reference for Table 2 (paper Eq. 7): the bed profile, the velocity
magnitude V = sqrt(u^2 + w^2) and direction alpha = arctan(w / u), the turbulence intensities
U', W' and the turbulent kinetic energy K / U_c^2.

The reference is either laboratory data a user supplies (points) or another run (a grid).
Time statistics over a window of snapshots on grids with dims (time, z, x):
    U = <u>, W = <w>, U' = std(u) / U_c, W' = std(w) / U_c, K / U_c^2 = (var u + var w) / 2 / U_c^2
(population statistics, as scoursph.post.turbulence). Nodes inside the bed (time-mean
sediment fraction >= 0.5) or in the air (NaN) are left out. alpha is taken with arctan2 in
degrees, so that reversed flow (u < 0) keeps its direction.
"""
from __future__ import annotations

import numpy as np
import xarray as xr

from scoursph.post.agreement import agreement_summary

FIELDS = {"V": "velocity magnitude [m/s]", "alpha": "velocity direction [deg]",
          "U_prime": "U' [-]", "W_prime": "W' [-]", "K_norm": "K / U_c^2 [-]"}


def window_statistics(grids: xr.Dataset, t_from: float, t_to: float, u_c: float) -> xr.Dataset:
    """V, alpha, U', W', K / U_c^2 on (z, x) over the snapshots with t_from <= t <= t_to."""
    times = grids["time"].values
    chosen = times[(times >= t_from - 1e-9) & (times <= t_to + 1e-9)]
    if chosen.size == 0:
        raise ValueError(f"no snapshot in t = {t_from}-{t_to} s (run has {times[0]}-{times[-1]})")
    part = grids.sel(time=chosen)
    inside = part["fraction_sediment"].mean("time") < 0.5
    u = part["u"].where(inside)
    w = part["w"].where(inside)
    mean_u, mean_w = u.mean("time"), w.mean("time")
    var_u, var_w = u.var("time"), w.var("time")
    return xr.Dataset({"V": np.hypot(mean_u, mean_w),
                       "alpha": np.degrees(np.arctan2(mean_w, mean_u)),
                       "U_prime": np.sqrt(var_u) / u_c, "W_prime": np.sqrt(var_w) / u_c,
                       "K_norm": 0.5 * (var_u + var_w) / u_c**2},
                      attrs={"t_from": float(chosen[0]), "t_to": float(chosen[-1]),
                             "snapshots": int(chosen.size)})


def field_agreement(model: xr.Dataset, reference: xr.Dataset, window: dict) -> dict:
    """agreement_summary per field of window_statistics, the reference interpolated (linearly)
    onto the model's nodes inside window {x_min, x_max, z_min, z_max} [m]."""
    model = model.sel(x=slice(window["x_min"], window["x_max"]),
                      z=slice(window["z_min"], window["z_max"]))
    reference = reference.interp(x=model["x"], z=model["z"])
    out = {}
    for name in FIELDS:
        try:
            out[name] = agreement_summary(model[name].values, reference[name].values)
        except ValueError as error:  # no common finite node
            out[name] = {"willmott_index": np.nan, "rmse": np.nan, "bias": np.nan, "n": 0,
                         "note": str(error)}
    return out


def point_agreement(model: xr.Dataset, points, columns: dict) -> dict:
    """agreement_summary of model fields (dims z, x) interpolated at measured points.

    points: DataFrame with x_m, z_m and the measured columns; columns: field -> column name.
    """
    x = xr.DataArray(points["x_m"].to_numpy(), dims="point")
    z = xr.DataArray(points["z_m"].to_numpy(), dims="point")
    sampled = model.interp(x=x, z=z)
    return {name: agreement_summary(sampled[name].values, points[column].to_numpy())
            for name, column in columns.items() if column in points}


def bed_agreement(model_x, model_z, reference_x, reference_z, x_range) -> dict:
    """agreement_summary of the model bed z_b(x), interpolated at the reference's x inside
    x_range [m], against the reference bed."""
    reference_x = np.asarray(reference_x, dtype=np.float64)
    keep = (reference_x >= x_range[0]) & (reference_x <= x_range[1])
    predicted = np.interp(reference_x[keep], np.asarray(model_x, dtype=np.float64),
                          np.asarray(model_z, dtype=np.float64), left=np.nan, right=np.nan)
    return agreement_summary(predicted, np.asarray(reference_z, dtype=np.float64)[keep])
