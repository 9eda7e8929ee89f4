"""Dam-break diagnostics: surge-front position and residual column height at the back wall.

Dimensionless as in the experiments (Martin & Moyce 1952; Koshizuka & Oka 1996), for a column
of width a and height 2a against a back wall at x = x_wall:
    T = t sqrt(2 g / a),  Z = (x_front - x_wall) / a,   tau = t sqrt(g / a),  H = eta / (2 a).
"""
import numpy as np
import pandas as pd

from ..io import read_snapshot, snapshot_count

FLUID = 0


def surge_front(x: np.ndarray, dx: float, x_wall: float = 0.0, skip: int = 2) -> float:
    """Front position [m from the wall]: the (skip+1)-th largest particle x plus dx/2, so that
    one or two detached droplets ahead of the front do not count."""
    ordered = np.sort(x)
    return float(ordered[-1 - min(skip, len(x) - 1)] + 0.5 * dx - x_wall)


def residual_height(x: np.ndarray, z: np.ndarray, dx: float, x_wall: float = 0.0,
                    z_bed: float = 0.0) -> float:
    """Water height at the back wall [m]: highest particle of the two columns next to the wall."""
    near = x < x_wall + 2.0 * dx
    return float(z[near].max() + 0.5 * dx - z_bed) if np.any(near) else 0.0


def dimensionless_front(t, front, height, column_width: float, gravity: float = 9.81) -> dict:
    """T, Z, tau, H (module docstring) of a time t [s], a front position and a residual
    height [m] (scalars or arrays)."""
    return {"T": t * np.sqrt(2.0 * gravity / column_width), "Z": front / column_width,
            "tau": t * np.sqrt(gravity / column_width), "H": height / (2.0 * column_width)}


def surge_row(ds, column_width: float, gravity: float = 9.81) -> dict:
    """t_s, T, Z, tau, H of one snapshot (``io.read_snapshot``) of a dam-break run."""
    fluid = ds.kind.values == FLUID
    x, z = ds.x.values[fluid], ds.z.values[fluid]
    dx, t = ds.attrs["dx"], ds.attrs["time"]
    return {"t_s": t, **dimensionless_front(t, surge_front(x, dx), residual_height(x, z, dx),
                                            column_width, gravity)}


def dam_break_series(run, column_width: float, gravity: float = 9.81) -> pd.DataFrame:
    """T, Z, tau, H for every snapshot of a dam-break run directory."""
    return pd.DataFrame([surge_row(read_snapshot(run, k), column_width, gravity)
                         for k in range(snapshot_count(run))])


def relative_errors(simulated_t, simulated_y, measured_t, measured_y) -> np.ndarray:
    """(sim - measured) / measured at the measured times (simulation linearly interpolated)."""
    sim = np.interp(measured_t, simulated_t, simulated_y)
    return (sim - np.asarray(measured_y)) / np.asarray(measured_y)


def best_start_delay(simulated_t, simulated_y, measured_t, measured_y, max_delay: float,
                     step: float = 0.01) -> tuple[float, float]:
    """The delay d in [0, max_delay] (same units as t, grid of ``step``) that minimises the RMS
    relative error of the simulation against the measurements taken as if at t - d, and that
    RMS: how much of a gap a late start of the experiment (a gate that takes time to open)
    would explain. A diagnostic, not a correction: the verification compares without delay."""
    delays = np.arange(0.0, max_delay + 0.5 * step, step)
    measured_t = np.asarray(measured_t, dtype=float)
    rms = [float(np.sqrt(np.mean(relative_errors(simulated_t, simulated_y, measured_t - d,
                                                 measured_y) ** 2))) for d in delays]
    best = int(np.argmin(rms))
    return float(delays[best]), rms[best]
