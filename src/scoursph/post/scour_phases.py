"""The three phases of a scour record (paper Sect. 1 and 3.3; Ben Meftah & Mossa 2006):
a rapid deepening, a transition in which the hole lengthens, a slow approach to equilibrium.

From z_s(t) and l_s(t) [m] (``io.records.read_scour_record``):
    z_final   median of z_s over the last ``final_fraction`` of the record [m]
    t_rapid   first time z_s reaches ``rapid_share`` (0.6) of z_final [s]: end of phase I
    t_slow    first time z_s reaches ``slow_share`` (0.9) of z_final [s]: start of phase III
and the growth of depth and length in each phase, so that a reader can check the paper's
description (phase I deepens, phase II lengthens the hole, phase III changes little).
"""
from dataclasses import dataclass

import numpy as np
import pandas as pd


@dataclass(frozen=True)
class ScourPhases:
    z_final: float            # [m]
    t_rapid: float            # [s] end of phase I
    t_slow: float             # [s] start of phase III
    depth_gain: tuple         # z_s gained in phases I, II, III [m]
    length_gain: tuple        # l_s gained in phases I, II, III [m]


def scour_phases(scour: pd.DataFrame, rapid_share: float = 0.6, slow_share: float = 0.9,
                 final_fraction: float = 0.1) -> ScourPhases:
    """Phases of a record with columns max_depth and length indexed by time [s]."""
    record = scour[["max_depth", "length"]].dropna()
    if len(record) < 3:
        raise ValueError(f"a scour record needs at least 3 times with a hole, has {len(record)}")
    t = record.index.to_numpy(dtype=float)
    depth, length = record["max_depth"].to_numpy(), record["length"].to_numpy()
    tail = t >= t[0] + (1.0 - final_fraction) * (t[-1] - t[0])
    z_final = float(np.median(depth[tail]))

    def first_reaching(share):
        above = np.flatnonzero(depth >= share * z_final)
        return float(t[above[0]]) if above.size else float("nan")

    t_rapid, t_slow = first_reaching(rapid_share), first_reaching(slow_share)
    edges = [t[0], t_rapid, t_slow, t[-1]]

    def gains(values):
        at = np.interp(edges, t, values)
        return tuple(float(b - a) for a, b in zip(at[:-1], at[1:]))

    return ScourPhases(z_final, t_rapid, t_slow, gains(depth), gains(length))
