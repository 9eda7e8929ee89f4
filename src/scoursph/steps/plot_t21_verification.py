"""Verification plot and phase table of T21 runs (issue 14).

    python -m scoursph.steps.plot_t21_verification OUT.png OUT.csv RUN_DIR [RUN_DIR ...]

The first run is the main one (its bed profiles are drawn); each run's records.h5 (or
records.h5.partial while it runs) gives z_s(t) and l_s(t). The CSV has one row per run: z_s,
x_s, l_s at the record time nearest 165 s and the phases of ``post.scour_phases``.
"""
import argparse
import sys
from pathlib import Path

import pandas as pd

from ..io.records import read_bed_record, read_scour_record
from ..post.scour_phases import scour_phases
from ..figures.t21_verification import plot_t21_verification

EQUILIBRIUM_TIME = 165.0    # [s] the paper's equilibrium snapshot (Figs. 7-10)


def summarise(label: str, scour: pd.DataFrame) -> dict:
    at = scour.iloc[scour.index.get_indexer([EQUILIBRIUM_TIME], method="nearest")[0]]
    row = {"run": label, "t_s": float(at.name), "z_s_m": at["max_depth"],
           "x_s_m": at["x_max_depth"], "l_s_m": at["length"], "volume_m3_per_m": at["volume"],
           "z_s_over_measured_0.084": at["max_depth"] / 0.084}
    try:
        phases = scour_phases(scour)
        row.update(z_final_m=phases.z_final, t_rapid_s=phases.t_rapid, t_slow_s=phases.t_slow,
                   depth_gain_I_II_III_m=" / ".join(f"{g:.4f}" for g in phases.depth_gain),
                   length_gain_I_II_III_m=" / ".join(f"{g:.4f}" for g in phases.length_gain))
    except ValueError:
        pass
    return row


def run(png, csv, run_dirs):
    runs, rows = {}, []
    for run_dir in run_dirs:
        label = Path(run_dir).name
        scour, bed = read_scour_record(run_dir), read_bed_record(run_dir)
        runs[label] = (scour, bed)
        rows.append(summarise(label, scour))
    bed = next(iter(runs.values()))[1]
    end = float(bed["time"][-1])
    times = [t for t in (10, 30, 60, 120, 165, 180) if t <= end + 1e-9] or [end]
    provenance = {"scene": "t21_scour", "config": ", ".join(runs),
                  "note": "measured profile (Ben Meftah & Mossa 2006) not bundled"}
    fig = plot_t21_verification(runs, times, provenance)
    Path(png).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=130)
    pd.DataFrame(rows).to_csv(csv, index=False)
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("png")
    parser.add_argument("csv")
    parser.add_argument("runs", nargs="+")
    args = parser.parse_args(argv)
    for row in run(args.png, args.csv, args.runs):
        print(row)
    return 0


if __name__ == "__main__":
    sys.exit(main())
