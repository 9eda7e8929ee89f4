"""Rule plot_flow_field: velocity field, streamlines and free surface of a run's snapshot(s).

    python -m scoursph.steps.plot_flow_field RUN_DIR OUT.png [--from-time T] [--spacing DX]
           [--config NAME]

With --from-time the grids of all snapshots at t >= T are averaged (time-mean field).
"""
import argparse
import sys

import xarray as xr

from ..figures.flow_field import plot_flow_field
from ..io import read_snapshot, snapshot_times
from ..post.fields import free_surface_line
from ..post.grid import GridSpec, interpolate_snapshot
from . import common


def mean_grid(run_dir, from_time, spacing):
    times = snapshot_times(run_dir)
    indices = [i for i, t in enumerate(times) if t >= from_time] or [len(times) - 1]
    first = read_snapshot(run_dir, indices[0])
    fluid = first.kind.values != 1
    walls = first.kind.values == 1
    x, z = first.x.values, first.z.values
    spec = GridSpec.from_spacing(float(x.min()), float(x.max()), float(z[fluid].min()) - spacing,
                                 float(z[fluid].max()) + 2 * spacing, spacing)
    grids = [interpolate_snapshot(read_snapshot(run_dir, i), spec, fields=("u", "w"),
                                  source_run=str(run_dir)) for i in indices]
    grid = xr.concat(grids, dim="time").mean("time", keep_attrs=True)
    return grid, (x[walls], z[walls]), times[indices]


def run(run_dir, png, from_time=None, spacing=None, config=""):
    last = read_snapshot(run_dir, -1)
    spacing = spacing or 2.0 * last.attrs["dx"]
    start = last.attrs["time"] if from_time is None else from_time
    grid, walls, times = mean_grid(run_dir, start, spacing)
    surface = free_surface_line(grid)
    label = (f"t = {times[0]:.2f} s" if len(times) == 1
             else f"mean over {len(times)} snapshots, t = {times[0]:.1f}-{times[-1]:.1f} s")
    prov = common.provenance({"profile": config, "from_time": from_time, "spacing": spacing},
                             [run_dir])
    plot_flow_field(grid, surface, png, f"{last.attrs['scene']}: velocity, {label}",
                    last.attrs["scene"], config, particles=walls,
                    metadata={k: str(v) for k, v in prov.items()})
    return grid, surface


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("png")
    parser.add_argument("--from-time", type=float, default=None)
    parser.add_argument("--spacing", type=float, default=None)
    parser.add_argument("--config", default="")
    args = parser.parse_args(argv)
    run(args.run_dir, args.png, args.from_time, args.spacing, args.config)
    return 0


if __name__ == "__main__":
    sys.exit(main())
