"""Rule interpolate_grid: every snapshot of a run to a regular (x, z) grid in one NetCDF file.

    python -m scoursph.steps.interpolate_grid --in particles=RUN/particles.h5 --out grids=OUT.nc
           --params '{"spacing_over_dx": 1.0, "method": "shepard"}'

The grid covers the scene's domain with square cells of spacing_over_dx * dx; the fields are
u, w [m/s] (and k [m^2/s^2] with a turbulence model) with the phase fractions of
scoursph.post.grid, stacked along a time dimension [s].
"""
import json
import sys
from pathlib import Path

import xarray as xr

from ..io import read_snapshot, run_attributes, snapshot_count
from ..post.grid import GridSpec, interpolate_snapshot
from . import common


def run_grids(run_dir, spacing_over_dx: float = 1.0, method: str = "shepard") -> xr.Dataset:
    """Grids of every snapshot of ``run_dir`` (dims time, z, x)."""
    scene = json.loads(run_attributes(run_dir)["config"])
    domain = scene["domain"]
    spacing = spacing_over_dx * float(scene["resolution"]["dx"])
    spec = GridSpec.from_spacing(domain["x_min"], domain["x_max"], domain["z_min"],
                                 domain["z_max"], spacing)
    grids = []
    for index in range(snapshot_count(run_dir)):
        snapshot = read_snapshot(run_dir, index)
        fields = ("u", "w", "k") if "k" in snapshot else ("u", "w")
        grid = interpolate_snapshot(snapshot, spec, fields=fields, method=method,
                                    source_run=str(run_dir))
        grids.append(grid.expand_dims(time=[snapshot.attrs["time"]]))
    ds = xr.concat(grids, dim="time", combine_attrs="drop_conflicts")
    ds["time"].attrs["units"] = "s"
    ds.attrs.pop("time", None)
    ds.attrs.update(dx=float(scene["resolution"]["dx"]), spacing=spacing)
    return ds


def run(inputs, outputs, params):
    run_dir = Path(inputs["particles"]).parent
    ds = run_grids(run_dir, params.get("spacing_over_dx", 1.0), params.get("method", "shepard"))
    common.write_netcdf(ds, outputs["grids"], common.provenance(params, [inputs["particles"]]))
    return ds


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
