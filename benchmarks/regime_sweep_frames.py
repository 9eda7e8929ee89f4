"""The Fig. 11 sweep's frames to classify by eye: the last frame of every sweep point of a
build, with the classifier's label of that frame and the point's label.

    python benchmarks/regime_sweep_frames.py [--results results] [--out DIR]

Reads, for every point of ``config/config.yaml``'s regime_sweep, the grids
RESULTS/grids/regime_sweep/<point>.nc and the jump record
RESULTS/diagnostics/regime_sweep/<point>/jumps.csv of a build (``snakemake``), and draws one
figure per inflow Froude number (``drop_regimes.plot_frames``: vorticity, Eq. 8, streamlines
of the wet velocity, the free surface and the rigid drop) into DIR (default
RESULTS/verification/regime_sweep_frames/), each panel titled with the tailwater ratio, the
frame's time, the classifier's label of that frame, and the point's label with its vote share
over the settled frames (``regime.csv``). The eye reads the paper's marks (Sect. 3.2): a B-jump
has a counter-clockwise roller under a raised surface over the drop that pushes the main flow
down to the bed (negative vorticity under the surface), a wave jump a clockwise eddy over the
hole under a surface jet with an undular surface.
"""
import argparse
from pathlib import Path

import pandas as pd
import xarray as xr
import yaml

from drop_regimes import plot_frames

REPO = Path(__file__).resolve().parents[1]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=REPO / "results")
    parser.add_argument("--out", type=Path)
    args = parser.parse_args(argv)
    out = args.out or args.results / "verification" / "regime_sweep_frames"
    out.mkdir(parents=True, exist_ok=True)
    sweep = yaml.safe_load(open(REPO / "config" / "config.yaml"))["regime_sweep"]
    summary = pd.read_csv(args.results / "diagnostics" / "regime_sweep" / "regime.csv",
                          comment="#").set_index("point")
    by_froude = {}
    for point in sweep["points"]:
        name = point["name"]
        grids = xr.open_dataset(args.results / "grids" / "regime_sweep" / f"{name}.nc")
        jumps = pd.read_csv(args.results / "diagnostics" / "regime_sweep" / name / "jumps.csv",
                            comment="#")
        last = grids.isel(time=-1)
        frame_label = jumps.iloc[-1]["label"]
        row = summary.loc[name]
        label = (f"frame: {frame_label}; point: {row['label']} "
                 f"({row['vote_share']:.2f} of the settled frames)")
        by_froude.setdefault(point["Fr1"], []).append((point["depth_ratio"], last, label))
    for froude, frames in sorted(by_froude.items()):
        path = out / f"F{froude * 10:.0f}.png"
        plot_frames(sorted(frames, key=lambda f: f[0]), path, froude)
        print(path)


if __name__ == "__main__":
    main()
