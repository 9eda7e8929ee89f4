"""The odd-even (2 dx) mode of the rows next to a periodic channel's bed: how fast it grows.

    python benchmarks/row_checkerboard.py RUN [RUN ...] [--rows 2] [--fields u w p]

RUN is a run directory of ``bed_load.py`` or ``channel_flow.py`` (periodic in x, a lattice of
columns of width dx). The rows are the lattice rows of the first snapshot, followed by their
particles' ids (``post.bed_at_rest.lattice_rows``): the lowest ``--rows`` rows of water (row
1 is the first above the bed) and the highest ``--rows`` rows of sediment (row 1 the top one,
where the bed-load surface is conveyed). For every snapshot and row, the amplitude of the
shortest mode the row can carry, a sign that alternates from one particle to the next along
x: A = |sum_j (-1)^j (f_j - mean f)| / N over the row's N particles in the order of x [the
field's unit], for the fields u, w [m/s] and p [Pa]. A column-symmetric flow keeps A at
round-off; a mode that grows from round-off is the checkerboard that SPH's pair sums can
carry on a lattice.

Prints per run, row and field the growth rate [1/s] of log A fitted over the snapshots where A
lies between 1e3 times its round-off floor (its median over the first 5 s) and 1e-3 of the
field's scale (u and w: the depth-mean speed; p: rho_w g h), and writes RUN/row_checkerboard.csv
and RUN/row_checkerboard.png (A against t, log axis, one panel per field).
"""
import argparse
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from scoursph.io import read_snapshot, snapshot_count
from scoursph.post.bed_at_rest import lattice_rows
from scoursph.sph.state import PHASE_SEDIMENT, PHASE_WATER

PERIOD = 0.4          # [m] config/scenes/channel_sand_bed.yaml and channel_rigid.yaml


def alternating_amplitude(x: np.ndarray, values: np.ndarray) -> float:
    """|sum_j (-1)^j (f_j - mean f)| / N over a row's particles taken in the order of x."""
    ordered = values[np.argsort(x % PERIOD)]
    signs = np.where(np.arange(ordered.size) % 2 == 0, 1.0, -1.0)
    return float(abs(np.sum(signs * (ordered - ordered.mean()))) / ordered.size)


def row_ids(first, rows: int) -> dict:
    """{row name: particle ids}: the lowest ``rows`` water rows ('water 1' the first above the
    bed) and the highest ``rows`` sediment rows ('sand 1' the top one)."""
    dx = float(first.attrs["dx"])
    named = {}
    water = lattice_rows(first, PHASE_WATER, dx)
    bottom = max(water.values())
    for k in range(rows):
        named[f"water {k + 1}"] = np.array([p for p, r in water.items() if r == bottom - k])
    sand = lattice_rows(first, PHASE_SEDIMENT, dx) if (first.phase.values
                                                       == PHASE_SEDIMENT).any() else {}
    for k in range(rows if sand else 0):
        named[f"sand {k + 1}"] = np.array([p for p, r in sand.items() if r == k])
    return named


def checkerboard_table(run: Path, rows: int, fields: list) -> pd.DataFrame:
    first = read_snapshot(run, 0)
    named = row_ids(first, rows)
    records = []
    for k in range(snapshot_count(run)):
        snapshot = read_snapshot(run, k)
        pid = snapshot.pid.values
        for name, ids in named.items():
            keep = np.isin(pid, ids)
            if keep.sum() < 2:
                continue
            x = snapshot.x.values[keep]
            records.append({"t_s": float(snapshot.attrs["time"]), "row": name,
                            **{f"{f}_amplitude": alternating_amplitude(x, snapshot[f].values[keep])
                               for f in fields}})
    return pd.DataFrame(records)


def growth_rates(table: pd.DataFrame, fields: list, speed: float, pressure: float) -> pd.DataFrame:
    """The growth rate of each row's and field's amplitude (module docstring)."""
    scales = {"u": speed, "w": speed, "p": pressure}
    out = []
    for row, part in table.groupby("row", sort=False):
        entry = {"row": row}
        for f in fields:
            t, a = part.t_s.values, part[f"{f}_amplitude"].values
            early = (t > 0.0) & (t <= 5.0)
            floor = np.median(a[early]) if early.any() else 0.0
            low, high = max(1e3 * floor, 1e-300), 1e-3 * scales.get(f, 1.0)
            band = (a > low) & (a < high)
            entry[f"{f}_growth_1_s"] = (np.polyfit(t[band], np.log(a[band]), 1)[0]
                                        if band.sum() >= 3 else np.nan)
            entry[f"{f}_last"] = a[-1]
        out.append(entry)
    return pd.DataFrame(out)


def plot(table: pd.DataFrame, fields: list, title: str, path: Path) -> None:
    fig, axes = plt.subplots(1, len(fields), figsize=(4.2 * len(fields), 3.6))
    units = {"u": "m/s", "w": "m/s", "p": "Pa"}
    for ax, f in zip(np.atleast_1d(axes), fields):
        for row, part in table.groupby("row", sort=False):
            ax.semilogy(part.t_s, np.maximum(part[f"{f}_amplitude"], 1e-18), label=row)
        ax.set(xlabel="t [s]", ylabel=f"2 dx mode of {f} [{units.get(f, '')}]")
    np.atleast_1d(axes)[0].legend(fontsize=7)
    fig.suptitle(title, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--rows", type=int, default=2)
    parser.add_argument("--fields", nargs="+", default=["u", "w", "p"])
    parser.add_argument("--speed", type=float, default=1.0, help="the flow's speed scale [m/s]")
    parser.add_argument("--depth", type=float, default=0.1, help="the water depth [m]")
    args = parser.parse_args()
    for run in args.runs:
        table = checkerboard_table(run, args.rows, args.fields)
        table.to_csv(run / "row_checkerboard.csv", index=False)
        plot(table, args.fields, f"{run.name}: the odd-even mode of the rows at the bed",
             run / "row_checkerboard.png")
        rates = growth_rates(table, args.fields, args.speed, 1000.0 * 9.81 * args.depth)
        print(run.name)
        print(rates.to_string(index=False, float_format=lambda v: f"{v:.3g}"))


if __name__ == "__main__":
    main()
