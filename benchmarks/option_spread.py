"""T21 with one scene option at two values, against the spread of the run itself: the bed,
the scour depth, the mass balances and the resting count.

    python benchmarks/option_spread.py [--option KEY --values BASE OTHER] [--name NAME]
                                       [--dx 0.0125] [--end 20] [--runs DIR]

Defaults: ``materials.sand.skip_resting`` false / true (every particle computed against the
resting sediment skipped), name ``resting_sediment``; ``--option numerics.integrator
--values two_stage lagged_predictor --name lagged_predictor`` checks the integrator.

A run of T21 is chaotic: two runs that differ in round-off alone drift apart. So the script
runs four, one thread each (``scoursph run``, into DIR/<run>, default
benchmarks/results/NAME_runs, unless a run's records are already there): the option at BASE
(runs ``base``) and at OTHER (``other``), each with the particles re-sorted by cell every 20
steps (the default) and every 19 (``numerics.sort_every``: the same physics, sums in another
order; ``*_sort19``). The pairs that differ in the sort only measure the spread of the run
itself; the pairs that differ in the option are to be compared with that spread.

Writes benchmarks/results/NAME.csv, one row per pair: the largest RMS difference of the bed
level z_b over x = 0-1.2 m between records [m], the RMS difference of the bed averaged over
the second half of the run [m], the largest and the RMS difference of z_s over the records
[m]; and NAME_summary.csv, per run: its wall time [s] (runs that shared the cores: not a
speed measurement, ``scene_throughput.py`` is), its steps, the largest residual of the
water's and the sediment's mass balances [kg/m], and the resting and frozen particles over
the run (median, least, most). The plot NAME.png shows the beds at the end, z_s against t,
and the resting and frozen counts of the OTHER run.
"""
import argparse
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from scoursph.io.records import read_bed_record, read_scour_record

REPO = Path(__file__).resolve().parents[1]
RESULTS = REPO / "benchmarks" / "results"
BED_X = (0.0, 1.2)      # [m] the reach of the bed compared
# run: (which of the two option values, sort_every)
RUNS = {"base": (0, 20), "base_sort19": (0, 19), "other": (1, 20), "other_sort19": (1, 19)}
PAIRS = [("base", "base_sort19", "spread: sort order, option at BASE"),
         ("other", "other_sort19", "spread: sort order, option at OTHER"),
         ("base", "other", "option, sorted every 20 steps"),
         ("base_sort19", "other_sort19", "option, sorted every 19 steps")]


def start_run(out: Path, dx: float, end: float, option: str, value: str, sort_every: int):
    """``scoursph run`` of T21 with option = value, in the background (one thread)."""
    command = [sys.executable, "-m", "scoursph.cli", "run",
               str(REPO / "config/scenes/t21_scour.yaml"), "--out", str(out), "--quiet",
               "--threads", "1",
               "--set", f"resolution.dx={dx}", "--set", f"output.end_time={end}",
               "--set", f"{option}={value}",
               "--set", f"numerics.sort_every={sort_every}"]
    return subprocess.Popen(command, cwd=REPO)


def read_log(run: Path) -> pd.DataFrame:
    with open(run / "log.jsonl") as f:
        return pd.DataFrame([json.loads(line) for line in f])


def mass_residuals(log: pd.DataFrame) -> dict:
    """Largest residual [kg/m] of the stored water's balance (stored = initial + created -
    backflow - removed - escaped, sediment removed at the outlet included in "removed") and
    of the sediment's (sediment + removed sediment = initial)."""
    stored = log["stored_mass_kg_per_m"]
    change = (log["created_mass_kg_per_m"] - log["backflow_mass_kg_per_m"]
              - log["removed_mass_kg_per_m"] - log["escaped_mass_kg_per_m"])
    water = stored - stored.iloc[0] - (change - change.iloc[0])
    sediment = log["sediment_mass_kg_per_m"] + log["removed_sediment_mass_kg_per_m"]
    return {"water_balance_residual_kg_per_m": float(np.abs(water).max()),
            "sediment_balance_residual_kg_per_m": float(np.abs(sediment - sediment.iloc[0]).max())}


def compare_pair(a: Path, b: Path) -> dict:
    """The differences between the beds and z_s of two runs (module docstring)."""
    bed_a, bed_b = read_bed_record(a), read_bed_record(b)
    count = min(bed_a.sizes["time"], bed_b.sizes["time"])
    reach = ((bed_a["x"] >= BED_X[0]) & (bed_a["x"] <= BED_X[1])).values
    # the records fall on the first step past each nominal time: paired by order
    difference = (bed_b.values[:count] - bed_a.values[:count])[:, reach]
    rms = np.sqrt(np.nanmean(difference ** 2, axis=1))
    half = slice(count // 2, count)
    mean_difference = np.nanmean(bed_b.values[half][:, reach], axis=0) - np.nanmean(
        bed_a.values[half][:, reach], axis=0)
    z_s = (read_scour_record(b)["max_depth"].values[:count]
           - read_scour_record(a)["max_depth"].values[:count])
    return {"bed_rms_largest_m": float(rms.max()),
            "mean_bed_rms_second_half_m": float(np.sqrt(np.nanmean(mean_difference ** 2))),
            "z_s_largest_m": float(np.abs(z_s).max()), "z_s_rms_m": float(np.sqrt(np.mean(z_s ** 2)))}


def summarise(name: str, path: Path) -> dict:
    log = read_log(path)
    resting = log["n_resting"] if "n_resting" in log else pd.Series(np.zeros(len(log)))
    return {"run": name, "wall_time_s": float(log["wall_time_s"].iloc[-1]),
            "t_end_s": float(log["t"].iloc[-1]), "steps": int(log["step"].iloc[-1]),
            **mass_residuals(log),
            "resting_median": float(resting.median()), "resting_min": int(resting.min()),
            "resting_max": int(resting.max()), "frozen_median": float(log["n_frozen"].median()),
            "particles_median": float(log["n_particles"].median())}


def plot(runs: dict, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for name, run in runs.items():
        style = "-" if name.startswith("base") else "--"
        bed = read_bed_record(run)
        axes[0].plot(bed["x"], bed.isel(time=-1), style, lw=1, label=name)
        scour = read_scour_record(run)
        axes[1].plot(scour.index, scour["max_depth"] * 1e3, style, lw=1, label=name)
        log = read_log(run)
        if name == "other":
            if "n_resting" in log:
                axes[2].plot(log["t"], log["n_resting"], label="resting")
            axes[2].plot(log["t"], log["n_frozen"], label="frozen")
    axes[0].set(xlabel="x [m]", ylabel="bed level z_b [m]", title="bed at the end")
    axes[1].set(xlabel="t [s]", ylabel="z_s [mm]", title="deepest point below the original bed")
    axes[2].set(xlabel="t [s]", ylabel="particles", title="sediment particles (OTHER run)")
    for ax in axes:
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--option", default="materials.sand.skip_resting",
                        help="the scene key compared (default: %(default)s)")
    parser.add_argument("--values", nargs=2, default=["false", "true"],
                        metavar=("BASE", "OTHER"))
    parser.add_argument("--name", default="resting_sediment",
                        help="prefix of the output files (default: %(default)s)")
    parser.add_argument("--dx", type=float, default=0.0125)
    parser.add_argument("--end", type=float, default=20.0)
    parser.add_argument("--runs", type=Path,
                        help="where the runs go (default: benchmarks/results/NAME_runs)")
    args = parser.parse_args()
    runs_dir = args.runs or RESULTS / f"{args.name}_runs"
    runs = {name: runs_dir / name for name in RUNS}
    started = [start_run(path, args.dx, args.end, args.option, args.values[RUNS[name][0]],
                         RUNS[name][1])
               for name, path in runs.items() if not (path / "records.h5").exists()]
    for process in started:
        if process.wait() != 0:
            raise SystemExit(f"a T21 run failed (exit {process.returncode}): see {runs_dir}")
    table = pd.DataFrame([{"a": a, "b": b, "pair": what, **compare_pair(runs[a], runs[b])}
                          for a, b, what in PAIRS])
    summary = pd.DataFrame([summarise(name, path) for name, path in runs.items()])
    RESULTS.mkdir(parents=True, exist_ok=True)
    table.to_csv(RESULTS / f"{args.name}.csv", index=False)
    summary.to_csv(RESULTS / f"{args.name}_summary.csv", index=False)
    plot(runs, RESULTS / f"{args.name}.png")
    with pd.option_context("display.width", 200, "display.float_format", "{:.3g}".format):
        print(table.to_string(index=False))
        print(summary.to_string(index=False))


if __name__ == "__main__":
    main()
