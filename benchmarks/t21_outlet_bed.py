"""The bed at T21's outlet against the hole at the sill, per bed record (issue 23, "Sand at
the outlet": the bed within 0.15 m of the outlet stays within 1 dx of its initial level).

    python benchmarks/t21_outlet_bed.py RUN_DIR [RUN_DIR ...] [--times 10 30 60 ...]
                                        [--csv OUT.csv] [--png OUT.png]

For each run directory (records.h5, or records.h5.partial of a run still going) and each
bed record time: the lowest bed level within --outlet (0.15 m) of the outlet at x = 1.2 m
and where it lies, the median bed over the reach x = 0.5-1.0 m, the deepest point over the
rest (x = 0-1.05 m, the scene's scour window) and the sand removed over the end sill by then
(log.jsonl). Levels in m against the original bed z = 0. --png draws the lowest outlet bed
and the hole against time, with the -1 dx line of the run's resolution.
"""
import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from scoursph.io import read_log
from scoursph.io.records import read_bed_record

X_OUTLET = 1.2      # m, the end sill's face in t21_scour.yaml
REACH = (0.5, 1.0)  # m


def outlet_table(run, outlet: float = 0.15) -> pd.DataFrame:
    """One row per bed record time [s]: levels [m], positions [m], sand removed [kg/m]."""
    bed = read_bed_record(run)
    x = bed["x"].values
    near_outlet = x >= X_OUTLET - outlet
    reach = (x >= REACH[0]) & (x <= REACH[1])
    log = read_log(run)
    rows = []
    for time, z_b in zip(bed["time"].values, bed.values):
        lowest = int(np.nanargmin(np.where(near_outlet, z_b, np.inf)))
        deepest = int(np.nanargmin(np.where(~near_outlet, z_b, np.inf)))
        logged = log.iloc[int(np.argmin(np.abs(log["t"].values - time)))]
        rows.append({"time_s": time, "outlet_lowest_m": z_b[lowest], "x_outlet_lowest_m": x[lowest],
                     "reach_median_m": float(np.nanmedian(z_b[reach])),
                     "hole_deepest_m": z_b[deepest], "x_hole_deepest_m": x[deepest],
                     "sand_out_kg_per_m": float(logged.get("removed_sediment_mass_kg_per_m",
                                                           np.nan))})
    table = pd.DataFrame(rows)
    table.attrs["dx_m"] = 2.0 * float(x[1] - x[0])   # the bed grid is dx / 2 (run.Recorder)
    return table


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--outlet", type=float, default=0.15, help="[m] from the outlet")
    parser.add_argument("--times", type=float, nargs="*", default=[10, 30, 60, 100, 165, 180])
    parser.add_argument("--csv")
    parser.add_argument("--png")
    args = parser.parse_args(argv)
    tables = {run: outlet_table(run, args.outlet) for run in args.runs}
    for run, table in tables.items():
        nearest = {int(np.argmin(np.abs(table["time_s"].values - t))) for t in args.times
                   if t <= table["time_s"].iloc[-1] + 0.5}
        picked = table.iloc[sorted(nearest)]
        print(f"{run}: levels [mm] against the original bed, x [m], sand out [kg/m]")
        levels = ["outlet_lowest_m", "reach_median_m", "hole_deepest_m"]
        shown = picked.assign(**{c: 1000.0 * picked[c] for c in levels}).rename(
            columns={c: c[:-2] + "_mm" for c in levels})
        print(shown.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    if args.csv:
        pd.concat([t.assign(run=str(r)) for r, t in tables.items()]).to_csv(args.csv,
                                                                              index=False)
    if args.png:
        plot(tables, args.png, args.outlet)


def plot(tables: dict, path, outlet: float) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from scoursph import __version__

    fig, ax = plt.subplots(figsize=(7, 4))
    for k, (run, table) in enumerate(tables.items()):
        name = Path(run).name
        ax.plot(table["time_s"], 1000 * table["outlet_lowest_m"], f"C{k}-",
                label=f"{name}: lowest bed within {outlet:g} m of the outlet")
        ax.plot(table["time_s"], 1000 * table["hole_deepest_m"], f"C{k}:",
                label=f"{name}: deepest point over x = 0-{X_OUTLET - outlet:g} m")
        ax.axhline(-1000 * table.attrs["dx_m"], color=f"C{k}", lw=0.6, ls="--")
    ax.set(xlabel="t [s]", ylabel="bed level against the original bed [mm]",
           title="T21: the bed at the outlet and the hole at the sill (dashed: -1 dx)")
    ax.legend(fontsize=6)
    fig.text(0.99, 0.01, f"scoursph {__version__}", ha="right", fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


if __name__ == "__main__":
    main()
