"""Rule compute_scour_metrics: the bed and scour records of a run, and its state at equilibrium.

    python -m scoursph.steps.compute_scour_metrics --in records=RUN/records.h5 --in grids=G.nc
           --out scour=scour.csv --out bed=bed.nc --out summary=summary.json --params JSON

params: equilibrium_time_s [s], z_s_m and h_s_m (Table 1 point values [m]). The summary gives
z_s, x_s, l_s and the scour volume at the record time nearest the equilibrium time (or the last
one), the flow depth over the deepest point h_s (free surface of the nearest grid minus the bed
there) and their relative errors against Table 1.
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from ..io.records import read_bed_record, read_scour_record
from ..post.fields import free_surface_line
from . import common


def depth_over_deepest_point(grids, time: float, x_deepest: float, z_bed: float) -> float:
    """Free surface minus bed [m] at x_deepest in the grid nearest ``time``."""
    grid = grids.sel(time=time, method="nearest")
    surface = free_surface_line(grid).sel(x=x_deepest, method="nearest")
    return float(surface) - z_bed


def equilibrium_state(scour: pd.DataFrame, bed, grids, params: dict) -> dict:
    """The summary at the record time nearest the equilibrium time (see the module doc)."""
    if scour.empty:
        return {"time": None, "note": "the run has no scour record (no sediment)"}
    valid = scour.dropna(subset=["max_depth"])
    if valid.empty:
        return {"time": float(scour.index[-1]), "note": "no scour hole in the record"}
    time = float(valid.index[np.argmin(np.abs(valid.index - params["equilibrium_time_s"]))])
    row = valid.loc[time]
    x_origin = float(bed.attrs.get("x_origin", 0.0))
    z_ref = float(bed.attrs.get("z_ref", 0.0))
    x_deep = float(row["x_max_depth"]) + x_origin
    h_s = depth_over_deepest_point(grids, time, x_deep, z_ref - float(row["max_depth"]))
    z_s = float(row["max_depth"])
    return {"time": time, "z_s": z_s, "x_s": float(row["x_max_depth"]),
            "l_s": float(row["length"]), "volume": float(row["volume"]), "h_s": h_s,
            "z_ref": z_ref, "x_origin": x_origin,
            "z_s_relative_error": z_s / params["z_s_m"] - 1.0,
            "h_s_relative_error": h_s / params["h_s_m"] - 1.0,
            "table1": {"z_s": params["z_s_m"], "h_s": params["h_s_m"]},
            "requested_time": params["equilibrium_time_s"]}


def run(inputs, outputs, params):
    run_dir = Path(inputs["records"]).parent
    bed = read_bed_record(run_dir)
    scour = read_scour_record(run_dir)
    grids = common.read_netcdf(inputs["grids"])
    prov = common.provenance(params, [inputs["records"], inputs["grids"]])
    summary = equilibrium_state(scour, bed, grids, params)
    common.write_csv(scour, outputs["scour"], prov)
    common.write_netcdf(bed.to_dataset(name="z_b"), outputs["bed"], prov)
    common.write_json(summary, outputs["summary"], prov)
    return summary


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
