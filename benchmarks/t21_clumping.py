"""Clumped particles and water in the bed of T21 runs side by side, against time.

    python benchmarks/t21_clumping.py NAME=RUN_DIR [NAME=RUN_DIR ...] [--every 4]
        [--out results/verification/t21_clumping]

RUN_DIR is a run directory or its particles.h5(.partial). For every ``--every``-th snapshot,
``scoursph.post.clumping`` counts the water and sand particles whose nearest fluid neighbour
is closer than 0.2 dx, and the water particles more than 2 dx below the sand top of their
column (2 dx wide). Writes OUT.csv (one row per run and time) and OUT.png (the counts
against time).
"""
import argparse
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd

from scoursph.io import read_snapshot, snapshot_count
from scoursph.post.clumping import clumping

REPO = Path(__file__).resolve().parents[1]


def particles_file(run: str) -> Path:
    path = Path(run)
    if path.is_dir():
        done = path / "particles.h5"
        return done if done.exists() else path / "particles.h5.partial"
    return path


def counts_against_time(runs: dict, every: int) -> pd.DataFrame:
    rows = []
    for name, run in runs.items():
        path = particles_file(run)
        for index in range(0, snapshot_count(path), every):
            snapshot = read_snapshot(path, index)
            row = {"run": name, "t_s": float(snapshot.attrs["time"])}
            row.update(clumping(snapshot, float(snapshot.attrs["dx"])))
            rows.append(row)
    return pd.DataFrame(rows)


def plot(table: pd.DataFrame, path: Path) -> None:
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), sharex=True)
    for name, rows in table.groupby("run", sort=False):
        axes[0].plot(rows.t_s, rows.water_clumped, label=f"{name}: water")
        axes[0].plot(rows.t_s, rows.sand_clumped, "--", label=f"{name}: sand")
        axes[1].plot(rows.t_s, rows.water_in_bed, label=name)
    axes[0].set(xlabel="t [s]", ylabel="particles with a neighbour < 0.2 dx")
    axes[1].set(xlabel="t [s]", ylabel="water particles > 2 dx below the sand top")
    for ax in axes:
        ax.legend(fontsize=7)
    fig.suptitle("T21: clumped particles and water in the bed (scoursph, "
                 "benchmarks/t21_clumping.py)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="NAME=RUN_DIR")
    parser.add_argument("--every", type=int, default=4)
    parser.add_argument("--out", default=str(REPO / "results/verification/t21_clumping"))
    args = parser.parse_args()
    runs = dict(item.split("=", 1) for item in args.runs)
    table = counts_against_time(runs, args.every)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(out.with_suffix(".csv"), index=False)
    plot(table, out.with_suffix(".png"))
    print(table.to_string(index=False))


if __name__ == "__main__":
    main()
