"""How the periodic channel's water column loses its depth over a sand bed: a time series per
run of ``channel_flow.py``.

    python benchmarks/channel_crowding.py CASE [CASE ...] [--theta 0.2] [--dx 0.0125]

For each snapshot of results/verification/channel_flow/<case>_dx<dx>mm_theta<theta>/: the mean
u of the water [m/s], the top of the water (mean z of its 10 highest particles [m]), the
water's nearest-neighbour distance (median, and the share nearer than 0.8 dx; periodic in x),
the particles in the first water row (0 <= z < dx), and the top sand row's (-dx <= z < 0)
frozen share and how many of its particles rose more than dx/4 above the row's centre.
Writes results/verification/channel_crowding.csv and .png.
"""
import argparse

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from channel_flow import LENGTH, OUT
from scoursph.io import read_snapshot, snapshot_count
from scoursph.post.channel import KIND_FLUID, PHASE_SEDIMENT, PHASE_WATER, band
from scoursph.post.clumping import nearest_distances


def series(run, dx: float) -> pd.DataFrame:
    rows = []
    for k in range(snapshot_count(run)):
        s = read_snapshot(run, k)
        fluid = s.kind.values == KIND_FLUID
        water = fluid & (s.phase.values == PHASE_WATER)
        sand = fluid & (s.phase.values == PHASE_SEDIMENT)
        x, z = s.x.values[water], s.z.values[water]
        nearest = nearest_distances(x, z, LENGTH) / dx
        top_row = band(s, PHASE_SEDIMENT, -dx, 0.0)
        rows.append({"time_s": float(s.attrs["time"]),
                     "water_mean_u_m_s": float(s.u.values[water].mean()),
                     "water_top_m": float(np.sort(z)[-10:].mean()),
                     "nearest_neighbour_median_dx": float(np.median(nearest)),
                     "share_nearer_than_0.8dx": float((nearest < 0.8).mean()),
                     "first_water_row_particles": int(((z >= 0.0) & (z < dx)).sum()),
                     "top_sand_row_frozen_share": (float(s.frozen.values[top_row].mean())
                                                   if top_row.any() else np.nan),
                     "top_sand_row_risen": int((sand & (s.z.values > -0.25 * dx)).sum())})
    return pd.DataFrame(rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("cases", nargs="+")
    parser.add_argument("--theta", type=float, default=0.2)
    parser.add_argument("--dx", type=float, default=0.0125)
    args = parser.parse_args()
    tables = []
    for case in args.cases:
        run = OUT / "channel_flow" / f"{case}_dx{args.dx * 1000:g}mm_theta{args.theta:g}"
        tables.append(series(run, args.dx).assign(case=case, theta=args.theta, dx_m=args.dx))
    table = pd.concat(tables, ignore_index=True)
    table.to_csv(OUT / "channel_crowding.csv", index=False)
    with pd.option_context("display.width", 200, "display.max_columns", 20):
        print(table.round(3).to_string(index=False))
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    colours = plt.get_cmap("tab20").colors
    for index, (case, group) in enumerate(table.groupby("case", sort=False)):
        style = dict(color=colours[index % len(colours)], marker="os^"[index // 20 % 3])
        axes[0].plot(group["time_s"], group["water_mean_u_m_s"], label=case, **style)
        axes[1].plot(group["time_s"], group["share_nearer_than_0.8dx"], **style)
        axes[2].plot(group["time_s"], group["top_sand_row_frozen_share"], **style)
    axes[0].set(xlabel="t [s]", ylabel="mean u of the water [m/s]")
    axes[1].set(xlabel="t [s]", ylabel="water particles nearer than 0.8 dx [-]")
    axes[2].set(xlabel="t [s]", ylabel="top sand row frozen [-]")
    axes[0].legend(fontsize=6)
    fig.suptitle(f"periodic channel over sand, theta = {args.theta:g}, dx = {args.dx * 1000:g} mm")
    fig.tight_layout()
    fig.savefig(OUT / "channel_crowding.png", dpi=120)


if __name__ == "__main__":
    main()
