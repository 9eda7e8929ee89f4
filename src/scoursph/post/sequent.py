"""Sequent depths of a classic hydraulic jump, per snapshot of a run, against Belanger.

For each snapshot (t >= start_up) with a toe inside the domain:
  h1, U1   depth and depth-averaged velocity upstream, on 0.05 m < x < toe - 0.1 m;
  h2       depth downstream, on toe + 6 h2_nominal < x < outlet_x - outlet_zone: past the
           roller (a jump is about 6 h2 long) and clear of the outlet, whose fixed
           hydrostatic pressure lowers the momentum function over its last 0.4 m (measured
           at dx = 5 mm, see the issue-4 note);
  c        toe speed [m/s], positive downstream: slope of a straight-line fit of the toe
           positions of the snapshots within the centred window toe_window [s]; the toe is
           where the depth profile (0.05 m bins) rises through (h1 + h2) / 2 (nominal depths),
           interpolated between bins (a binned toe moves in 0.05 m steps, and its speed over
           a 1 s window was off by 0.02 m/s, about 1 % in the ratio, on a synthetic jump).
Belanger's h2/h1 = (sqrt(1 + 8 Fr^2) - 1) / 2 holds in the frame where the jump is at rest,
so it is evaluated twice: with Fr1 = U1 / sqrt(g h1) (fixed frame, strictly valid only for a
stationary toe) and with Fr1' = (U1 - c) / sqrt(g h1) (the jump's frame, the surge form of
the same momentum balance, e.g. Chanson 2004, Hydraulics of Open Channel Flow, Sect. 3.3).
Units: m, m/s, s.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from scoursph.io import read_snapshot, snapshot_count
from scoursph.post.depth import belanger_ratio, depth_crossing, depth_profile

GRAVITY = 9.81        # m/s^2
BIN_WIDTH = 0.05      # m
OUTLET_ZONE = 0.4     # m


def toe_speed(times, toes, time: float, window: float) -> float:
    """Slope [m/s] of a line fitted to the toe positions [m] at times [s] within
    [time - window/2, time + window/2] (NaN with fewer than 3 finite samples)."""
    times, toes = np.asarray(times), np.asarray(toes)
    near = (np.abs(times - time) <= 0.5 * window + 1e-9) & np.isfinite(toes)
    if near.sum() < 3:
        return float("nan")
    return float(np.polyfit(times[near], toes[near], 1)[0])


def sequent_depth_table(run, h1_nominal: float, h2_nominal: float, outlet_x: float,
                        start_up: float, toe_window: float = 1.0,
                        outlet_zone: float = OUTLET_ZONE) -> pd.DataFrame:
    """One row per snapshot after start_up: t, toe_m, toe_speed_m_s, h1_m, u1_m_s, h2_m, fr1,
    fr1_jump_frame, ratio_fixed_frame, ratio_jump_frame (measured h2/h1 over Belanger's)."""
    bins = np.arange(0.0, outlet_x + 1e-9, BIN_WIDTH)
    snapshots = []
    for index in range(snapshot_count(run)):
        ds = read_snapshot(run, index)
        water = ds.kind.values == 0
        centres, depth, velocity = depth_profile(ds.x.values[water], ds.z.values[water],
                                                 ds.u.values[water], bins, 0.0, ds.dx)
        toe = depth_crossing(centres, depth, 0.5 * (h1_nominal + h2_nominal))
        snapshots.append((float(ds.attrs["time"]), toe, depth, velocity))
    times = [t for t, *_ in snapshots]
    toes = [toe for _, toe, *_ in snapshots]
    rows = []
    for time, toe, depth, velocity in snapshots:
        upstream = (centres > 0.05) & (centres < toe - 0.1)
        downstream = (centres > toe + 6 * h2_nominal) & (centres < outlet_x - outlet_zone)
        if time < start_up or not (np.isfinite(toe) and upstream.any() and downstream.any()):
            continue
        h1, u1 = np.nanmean(depth[upstream]), np.nanmean(velocity[upstream])
        h2 = np.nanmean(depth[downstream])
        speed = toe_speed(times, toes, time, toe_window)
        fr1, fr1_moving = u1 / np.sqrt(GRAVITY * h1), (u1 - speed) / np.sqrt(GRAVITY * h1)
        rows.append(dict(t=time, toe_m=toe, toe_speed_m_s=speed, h1_m=h1, u1_m_s=u1, h2_m=h2,
                         fr1=fr1, fr1_jump_frame=fr1_moving,
                         ratio_fixed_frame=(h2 / h1) / belanger_ratio(fr1),
                         ratio_jump_frame=(h2 / h1) / belanger_ratio(fr1_moving)))
    return pd.DataFrame(rows)
