"""The hydraulics a channel run holds, per time window (issue 23): the water depth over a
reach near the outlet and the net discharge into the domain. Units: m, s, kg/m, kg/m/s.

depth_windows: the water depth over a reach (mean over its dx-wide bins of the top of the
water column above the bed, ``depth_profile``), averaged over the snapshots in each window.
discharge_windows: per window, the mass that entered the domain at x_in, the backflow removed
over x_in and the net (entered - backflow), each as a rate, from the cumulative counters of
log.jsonl interpolated at the window's ends.
"""
import numpy as np
import pandas as pd

from ..io import read_log, read_snapshot, snapshot_count, snapshot_times
from .depth import depth_profile
from ..sph.state import KIND_FLUID, PHASE_WATER


def windows(start: float, end: float, width: float) -> list:
    """[(a, a + width), ...] from start while a + width <= end [s]; the last one ends at end
    if it falls short by under 1 % of width (a log's last line may lie a few steps before the
    end time)."""
    count = int(np.floor((end - start) / width + 0.01))
    return [(start + i * width, min(start + (i + 1) * width, end)) for i in range(count)]


def reach_depth(ds, x_range, bed: float = 0.0) -> float:
    """Mean over the dx-wide bins of x_range of the top of the water column above bed [m]."""
    water = (ds.kind.values == KIND_FLUID) & (ds.phase.values == PHASE_WATER)
    x, z = ds.x.values[water], ds.z.values[water]
    bins = np.arange(x_range[0], x_range[1] + 0.5 * ds.dx, ds.dx)
    _, depth, _ = depth_profile(x, z, np.zeros_like(x), bins, bed, ds.dx)
    return float(np.nanmean(depth))


def depth_windows(run, x_range, spans, bed: float = 0.0) -> pd.DataFrame:
    """Per window (t_from, t_to): the mean reach depth above bed of the snapshots with
    t_from <= t < t_to [m] and their number."""
    times = snapshot_times(run)
    depth = np.array([reach_depth(read_snapshot(run, i), x_range, bed)
                        for i in range(snapshot_count(run))])
    rows = []
    for a, b in spans:
        inside = (times >= a - 1e-9) & (times < b - 1e-9)
        rows.append({"t_from": a, "t_to": b, "depth_m": float(depth[inside].mean()),
                     "snapshots": int(inside.sum())})
    return pd.DataFrame(rows)


def discharge_windows(run, spans) -> pd.DataFrame:
    """Per window: entered, backflow and net (entered - backflow) mass rates [kg/m/s], and
    the net over the target rho U_c h1 - 1."""
    log = read_log(run)
    t = log["t"].to_numpy()
    target = float(log["inflow_target_kg_per_m_s"].iloc[-1])
    rows = []
    for a, b in spans:
        entered = np.diff(np.interp([a, b], t, log["entered_mass_kg_per_m"].to_numpy()))[0]
        back = np.diff(np.interp([a, b], t, log["backflow_mass_kg_per_m"].to_numpy()))[0]
        span = b - a
        rows.append({"t_from": a, "t_to": b, "entered_kg_m_s": entered / span,
                     "backflow_kg_m_s": back / span, "net_kg_m_s": (entered - back) / span,
                     "net_error": (entered - back) / span / target - 1.0})
    return pd.DataFrame(rows)
