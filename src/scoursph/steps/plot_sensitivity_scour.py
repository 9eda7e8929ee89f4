"""Rule plot_sensitivity_scour: z_s(t) and the final bed of every T21 variant (sensitivity).

    python -m scoursph.steps.plot_sensitivity_scour --in scour="A/scour.csv B/scour.csv"
           --in bed="A/bed.nc B/bed.nc" --out png=F.png --out pdf=F.pdf
           --params '{"variants": ["A", "B"], ...}'
"""
import sys

import pandas as pd

from ..figures.sensitivity_scour import plot_sensitivity
from ..figures.style import save_figure
from . import common


def run(inputs, outputs, params):
    scours = common.split_paths(inputs["scour"])
    beds = common.split_paths(inputs["bed"])
    variants = {}
    for name, scour, bed in zip(params["variants"], scours, beds):
        ds = common.read_netcdf(bed)
        variants[name] = (pd.read_csv(scour, comment="#", index_col="time"),
                          ds["z_b"].assign_attrs(ds.attrs))
    fig = plot_sensitivity(variants, params, params.get("z_s_m"))
    save_figure(fig, outputs, common.provenance(params, scours + beds), params)


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
