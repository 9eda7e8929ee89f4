"""Where T21's sand is launched into the flow, and how compressed it was just before
(docs/t21_scour.md, "What carries the sand out of the hole").

    python benchmarks/t21_launches.py RUN [--speed 0.3] [--before 1.0]

A launch: a sediment particle that was in the bed (z < 0, below the original bed level) and
is later found above z = 0 moving faster than --speed [m/s]; its place is the last snapshot
with z < 0 before that. For each launch the largest density the particle had over the
--before seconds up to its first fast snapshot. Printed by stretch of x from the sill face:
the number of launches, the median of that largest density [kg/m^3] and how many exceeded
2050 kg/m^3 (3 % over the bed's 1990, about 24 kPa at c = 20 m/s).
"""
from __future__ import annotations

import argparse

import numpy as np

from scoursph.io.snapshots import read_snapshot, snapshot_times

STRETCHES = ((0.0, 0.025), (0.025, 0.05), (0.05, 0.1), (0.1, 0.3), (0.3, 1.2))
SQUEEZED = 2050.0      # kg/m^3


def sediment_tracks(run):
    """{pid: array of (time, x, z, speed, rho)} of every sediment particle."""
    tracks = {}
    for k, time in enumerate(snapshot_times(run)):
        s = read_snapshot(run, k)
        sand = (s.phase.values == 1) & (s.kind.values == 0)
        speed = np.hypot(s.u.values[sand], s.w.values[sand])
        for row in zip(s.pid.values[sand], s.x.values[sand], s.z.values[sand], speed,
                       s.rho.values[sand]):
            tracks.setdefault(int(row[0]), []).append((time, *row[1:]))
    return {pid: np.array(rows) for pid, rows in tracks.items()}


def launches(tracks, speed, before):
    """(time [s], x [m], largest density [kg/m^3]) of every launch (module docstring)."""
    found = []
    for track in tracks.values():
        fast = np.flatnonzero((track[:, 3] > speed) & (track[:, 2] > 0.0))
        if not fast.size:
            continue
        first = fast[0]
        in_bed = np.flatnonzero(track[:first, 2] < 0.0)
        if not in_bed.size:
            continue
        place = in_bed[-1]
        recent = (track[:, 0] >= track[first, 0] - before) & (track[:, 0] <= track[first, 0])
        found.append((track[place, 0], track[place, 1], track[recent, 4].max()))
    return np.array(found).reshape(-1, 3)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run")
    parser.add_argument("--speed", type=float, default=0.3, help="[m/s]")
    parser.add_argument("--before", type=float, default=1.0, help="[s]")
    args = parser.parse_args()
    found = launches(sediment_tracks(args.run), args.speed, args.before)
    print(f"{args.run}: {len(found)} launches into the flow (faster than {args.speed:g} m/s "
          "above z = 0, from z < 0)")
    print("| launched at x [m] | launches | largest density in the second before, median "
          f"[kg/m^3] | over {SQUEEZED:g} kg/m^3 |")
    print("|---|---|---|---|")
    for low, high in STRETCHES:
        here = (found[:, 1] >= low) & (found[:, 1] < high)
        median = f"{np.median(found[here, 2]):.0f}" if here.any() else "-"
        print(f"| {low:g}-{high:g} | {here.sum()} | {median} | "
              f"{int(np.sum(found[here, 2] > SQUEEZED))} |")


if __name__ == "__main__":
    main()
