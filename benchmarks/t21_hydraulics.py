"""The hydraulics of a channel run per 5 s window after the first 10 s (issue 23): the water
depth over x = 1.0-1.15 m against h2, and the net discharge into the domain against q.

    python benchmarks/t21_hydraulics.py RUN_DIR [--h2 0.056] [--csv OUT.csv]

RUN_DIR is a run directory of config/scenes/t21_rigid_flat_bed.yaml (or t21_scour.yaml);
its snapshots give the depth, its log.jsonl the discharge (scoursph.post.open_channel).
"""
import argparse

from scoursph.io import read_log
from scoursph.post.open_channel import discharge_windows, depth_windows, windows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run")
    parser.add_argument("--h2", type=float, default=0.056)
    parser.add_argument("--reach", type=float, nargs=2, default=(1.0, 1.15))
    parser.add_argument("--bed", type=float, default=0.0, help="bed elevation of the reach [m]")
    parser.add_argument("--csv")
    args = parser.parse_args(argv)
    end = float(read_log(args.run)["t"].iloc[-1])
    spans = windows(10.0, end, 5.0)
    table = depth_windows(args.run, args.reach, spans, args.bed).merge(
        discharge_windows(args.run, spans), on=["t_from", "t_to"])
    table["depth_error"] = table["depth_m"] / args.h2 - 1.0
    print(table.to_string(index=False, float_format=lambda v: f"{v:.4f}"))
    if args.csv:
        table.to_csv(args.csv, index=False)


if __name__ == "__main__":
    main()
