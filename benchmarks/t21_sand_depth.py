"""How deep the sand that moves reaches in a T21 run, per stretch of the bed: the measurement
behind the scene's sand depth (docs/t21_scour.md, "How deep the sand must be").

    python benchmarks/t21_sand_depth.py RUN_DIR [--thresholds 0.1 0.5 1] [--until T]

For each threshold (in particle spacings) and each stretch (the hole x = 0-0.3 m, split at
x = 0.05 m from the sill face, the open bed 0.15-1.05 m, everywhere) it prints the lowest starting height z [m] of a sediment particle
whose largest displacement over the snapshots exceeded it
(``scoursph.post.sand_depth.largest_displacements``), beside the lowest bed level the run's bed
record reached in that stretch (records.h5), so that the moving layer's thickness below the
deepest bed is their difference.
"""
from __future__ import annotations

import argparse
import json

import h5py
import numpy as np

from scoursph.io.snapshots import read_snapshot, snapshot_count, snapshot_times, run_attributes
from scoursph.post.sand_depth import largest_displacements, sediment_by_id

STRETCHES = {"hole, x = 0-0.3 m": (0.0, 0.3), "sill face, x = 0-0.05 m": (0.0, 0.05),
             "hole beyond the face, x = 0.05-0.3 m": (0.05, 0.3), "open bed, x = 0.15-1.05 m": (0.15, 1.05),
             "everywhere": (-np.inf, np.inf)}


def lowest_bed(run, x_low: float, x_high: float, until: float) -> float:
    """The lowest bed level [m] of the bed record over x_low <= x <= x_high, t <= until."""
    with h5py.File(f"{run}/records.h5", "r") as f:
        bed = f["bed"]
        x, t, level = bed["x"][...], bed["time"][...], bed["z_b"][...]
    columns = (x >= x_low) & (x <= x_high)
    return float(np.nanmin(level[t <= until][:, columns]))


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run")
    parser.add_argument("--thresholds", type=float, nargs="+", default=[0.1, 0.5, 1.0],
                        help="displacement thresholds in particle spacings")
    parser.add_argument("--until", type=float, default=np.inf, help="last snapshot time [s]")
    args = parser.parse_args()
    dx = float(json.loads(run_attributes(args.run)["config"])["resolution"]["dx"])
    times = snapshot_times(args.run)
    count = int(np.searchsorted(times, args.until, side="right"))
    count = min(count, snapshot_count(args.run))
    first = read_snapshot(args.run, 0)
    _, x0, _ = sediment_by_id(first)
    z0, largest = largest_displacements(read_snapshot(args.run, i) for i in range(count))
    print(f"{args.run}: {count} snapshots to t = {times[count - 1]:.1f} s, dx = {dx * 1e3:g} mm")
    print("| stretch | lowest bed reached [m] | " + " | ".join(
        f"lowest start of sand moved > {t:g} dx [m]" for t in args.thresholds) + " |")
    print("|---" * (2 + len(args.thresholds)) + "|")
    for name, (low, high) in STRETCHES.items():
        inside = (x0 >= low) & (x0 <= high)
        cells = []
        for threshold in args.thresholds:
            moved = inside & (largest > threshold * dx)
            cells.append(f"{z0[moved].min():.3f}" if moved.any() else "-")
        bed = lowest_bed(args.run, max(low, 0.0), min(high, 1.2), times[count - 1])
        print(f"| {name} | {bed:.3f} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
