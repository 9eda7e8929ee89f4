"""Rule plot_fig04_velocity_hole: Fig. 4, mean velocity vectors in the hole and the bed profile.

    python -m scoursph.steps.plot_fig04_velocity_hole --in flow=flow.nc --in bed=bed.nc
           [--in measured_bed=data/measurements/bed_profile.csv] --out png=F.png --out pdf=F.pdf
           --params JSON   (hole window, equilibrium_time_s, style)
"""
import sys

import numpy as np
import pandas as pd

from ..figures.fig04_velocity_hole import plot_velocity_hole
from ..figures.style import MISSING_MEASUREMENTS, save_figure
from . import common


def bed_at(bed, time: float):
    """z_b(x) [m] of the bed record nearest ``time`` [s], x from the sill."""
    times = bed["time"].values
    profile = bed["z_b"].isel(time=int(np.argmin(np.abs(times - time))))
    return profile.assign_coords(x=profile["x"] - bed.attrs.get("x_origin", 0.0))


def run(inputs, outputs, params):
    flow = common.read_netcdf(inputs["flow"])
    bed = common.read_netcdf(inputs["bed"])
    measured = inputs.get("measured_bed")
    measured_bed = pd.read_csv(measured, comment="#") if measured else None
    profile = bed_at(bed, float(flow.attrs["mean_to_s"])) if bed.sizes.get("time") else \
        bed["z_b"].isel(time=slice(0, 0)).mean("time")
    fig = plot_velocity_hole(flow, profile, params, params["window"], measured_bed)
    note = "" if measured else MISSING_MEASUREMENTS
    save_figure(fig, outputs, common.provenance(params, [inputs["flow"], inputs["bed"]]), params,
                note)


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
