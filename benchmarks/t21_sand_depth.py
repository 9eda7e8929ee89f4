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
from itertools import chain

import numpy as np

from scoursph.io.records import read_bed_record
from scoursph.io.snapshots import read_snapshot, snapshot_times
from scoursph.post.sand_depth import largest_displacements, sediment_by_id

STRETCHES = {"hole, x = 0-0.3 m": (0.0, 0.3), "sill face, x = 0-0.05 m": (0.0, 0.05),
             "hole beyond the face, x = 0.05-0.3 m": (0.05, 0.3),
             "open bed, x = 0.15-1.05 m": (0.15, 1.05), "everywhere": (-np.inf, np.inf)}


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run")
    parser.add_argument("--thresholds", type=float, nargs="+", default=[0.1, 0.5, 1.0],
                        help="displacement thresholds in particle spacings")
    parser.add_argument("--until", type=float, default=np.inf, help="last snapshot time [s]")
    args = parser.parse_args()
    times = snapshot_times(args.run)
    count = int(np.searchsorted(times, args.until, side="right"))
    first = read_snapshot(args.run, 0)
    dx = float(first.attrs["dx"])
    _, x0, _ = sediment_by_id(first)
    z0, largest = largest_displacements(
        chain([first], (read_snapshot(args.run, i) for i in range(1, count))))
    bed = read_bed_record(args.run)
    bed = bed.sel(time=bed.time <= times[count - 1])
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
        lowest = float(bed.sel(x=(bed.x >= low) & (bed.x <= high)).min(skipna=True))
        print(f"| {name} | {lowest:.3f} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
