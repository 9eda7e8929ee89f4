"""Where the main flow runs over T21's hole, frame by frame: near the bed (a B-jump's main
flow, pushed down to the bed, paper Sect. 3.2) or near the surface (a flow that skims over
the hole).

    python benchmarks/t21_main_flow.py GRID.nc [--x-range 0.0 0.3] [--csv OUT.csv]

GRID.nc is a run's grid (``results/grids/t21_scour/<variant>.nc``, the pipeline's
interpolate_grid rule). In every grid column of --x-range [m] with at least 4 liquid nodes
(fraction_water >= 0.5): the mean u of the top third of the liquid nodes over the mean u of
the bottom third [-] (below 1: the main flow at the bed) and the height of the velocity
maximum above the lowest liquid node over the column's liquid height [-]. Per frame the
medians over the columns; printed as medians per time window.
"""
import argparse

import numpy as np
import pandas as pd
import xarray as xr

WINDOWS_S = [(0, 5), (5, 20), (20, 40), (40, 60), (60, 70), (70, 100), (100, 140), (140, 180.1)]


def frame_main_flow(frame: xr.Dataset) -> tuple[float, float]:
    """(median top/bottom u ratio [-], median relative height of u max [-]) of one frame."""
    u, wet_fraction, z = frame["u"].values, frame["fraction_water"].values, frame["z"].values
    ratios, heights = [], []
    for column in range(frame["x"].size):
        wet = (wet_fraction[:, column] >= 0.5) & np.isfinite(u[:, column])
        if wet.sum() < 4:
            continue
        heights_z, speeds = z[wet], u[wet, column]
        third = len(speeds) // 3
        ratios.append(np.mean(speeds[-third:]) / max(np.mean(speeds[:third]), 1e-6))
        heights.append((heights_z[np.argmax(speeds)] - heights_z[0])
                       / (heights_z[-1] - heights_z[0]))
    return (float(np.median(ratios)), float(np.median(heights))) if ratios else (np.nan, np.nan)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("grid")
    parser.add_argument("--x-range", type=float, nargs=2, default=(0.0, 0.3))
    parser.add_argument("--csv")
    args = parser.parse_args(argv)
    grids = xr.open_dataset(args.grid).sel(x=slice(*args.x_range))
    table = pd.DataFrame([(float(t), *frame_main_flow(grids.sel(time=t)))
                          for t in grids["time"].values],
                         columns=["time_s", "top_over_bottom_u", "height_of_u_max"])
    for start, end in WINDOWS_S:
        part = table[(table["time_s"] >= start) & (table["time_s"] < end)]
        if len(part):
            print(f"{start:5.0f}-{end:5.0f} s, {len(part):3d} frames: top/bottom u "
                  f"{part['top_over_bottom_u'].median():.2f} (range "
                  f"{part['top_over_bottom_u'].min():.2f}-{part['top_over_bottom_u'].max():.2f}),"
                  f" height of u max / depth {part['height_of_u_max'].median():.2f}")
    if args.csv:
        table.to_csv(args.csv, index=False)


if __name__ == "__main__":
    main()
