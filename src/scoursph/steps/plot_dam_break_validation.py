"""Rule plot_dam_break_validation: front and residual height of a dam-break run vs experiments.

    python -m scoursph.steps.plot_dam_break_validation RUN_DIR REFERENCE_DIR OUT.png OUT.csv
           --column-width A --label TEXT --config NAME
"""
import argparse
import sys
from pathlib import Path

from ..figures.dam_break_validation import plot_dam_break_validation
from ..io import run_attributes
from ..post.surge import dam_break_series
from . import common


def run(run_dir, reference_dir, png, csv, column_width, label, config):
    series = dam_break_series(run_dir, column_width)
    prov = common.provenance({"profile": config, "column_width": column_width, "label": label},
                             [run_dir])
    common.write_csv(series, csv, prov, index=False)
    scene = str(run_attributes(run_dir).get("scene", "")).split("\n", 1)[0].replace("name: ", "")
    plot_dam_break_validation(series, Path(reference_dir), Path(png), label, scene, config,
                              metadata={k: str(v) for k, v in prov.items()})


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("reference_dir")
    parser.add_argument("png")
    parser.add_argument("csv")
    parser.add_argument("--column-width", type=float, required=True)
    parser.add_argument("--label", default="scoursph")
    parser.add_argument("--config", default="")
    args = parser.parse_args(argv)
    run(args.run_dir, args.reference_dir, args.png, args.csv, args.column_width, args.label,
        args.config)
    return 0


if __name__ == "__main__":
    sys.exit(main())
