"""Bed level of T21 runs side by side: z_b - z_ref at chosen stations and times.

    python benchmarks/t21_bed_table.py NAME=RUN_DIR [NAME=RUN_DIR ...]
        [--times 5 10 20] [--x 0.02 0.05 0.1 0.2 0.4 0.8] [--out results/verification/t21_bed]

Reads each run's bed record (records.h5: z_b(t, x), every 0.5 s) and writes OUT.csv and OUT.md
(one row per run and time, one column per station, in mm, z_b above the original bed level;
x from the sill face) and OUT.png (the profiles).
"""
import argparse
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd

from scoursph.io.records import read_bed_record

REPO = Path(__file__).resolve().parents[1]


def station_table(runs: dict, times, stations) -> pd.DataFrame:
    rows = []
    for name, run in runs.items():
        bed = read_bed_record(run)
        x = bed.x - bed.attrs["x_origin"]
        level = (bed - bed.attrs["z_ref"]).assign_coords(x=x)
        for t in times:
            at = level.sel(time=t, method="nearest")
            row = {"run": name, "t_s": float(at.time)}
            row.update({f"x={s:g} m": 1000.0 * float(at.interp(x=s)) for s in stations})
            rows.append(row)
    return pd.DataFrame(rows)


def plot(runs: dict, times, path: Path) -> None:
    fig, ax = plt.subplots(figsize=(9, 4))
    styles = ["-", "--", ":", "-."]
    for k, (name, run) in enumerate(runs.items()):
        bed = read_bed_record(run)
        x = bed.x - bed.attrs["x_origin"]
        for t, color in zip(times, ["C0", "C1", "C2", "C3", "C4"]):
            at = bed.sel(time=t, method="nearest")
            ax.plot(x, 1000.0 * (at - bed.attrs["z_ref"]), styles[k % 4], color=color,
                    label=f"{name}, t = {float(at.time):g} s")
    ax.axhline(0.0, color="0.5", lw=0.5)
    ax.set(xlabel="x from the sill face [m]", ylabel="z_b - original bed [mm]",
           title="T21 bed level (no measured profile at these times is bundled)")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", metavar="NAME=RUN_DIR")
    parser.add_argument("--times", type=float, nargs="+", default=[5.0, 10.0, 20.0])
    parser.add_argument("--x", type=float, nargs="+", default=[0.02, 0.05, 0.1, 0.2, 0.4, 0.8])
    parser.add_argument("--out", default=str(REPO / "results/verification/t21_bed"))
    args = parser.parse_args()
    runs = dict(item.split("=", 1) for item in args.runs)
    table = station_table(runs, args.times, args.x)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(out.with_suffix(".csv"), index=False, float_format="%.1f")
    out.with_suffix(".md").write_text(
        "z_b - original bed [mm]\n\n" + table.to_markdown(index=False, floatfmt=".1f") + "\n")
    plot(runs, args.times, out.with_suffix(".png"))
    print(table.round(1).to_string(index=False))


if __name__ == "__main__":
    main()
