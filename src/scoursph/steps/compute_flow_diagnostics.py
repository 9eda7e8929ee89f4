"""Rule compute_flow_diagnostics: vorticity, Okubo-Weiss, streamlines and the surface-parallel
convective acceleration at the paper's two instants, and the time-mean velocity (Figs. 4, 7-10).

    python -m scoursph.steps.compute_flow_diagnostics --in grids=G.nc --out flow=flow.nc
           --params JSON

params: early_time_s, equilibrium_time_s, mean_window_s [s]. Each instant takes the snapshot
nearest to it (the last one if the run ends before it). Nodes inside the bed (sediment
fraction >= 0.5) and in the air are NaN. The mean velocity and the mean free surface are
averaged over the snapshots in [t_eq - window, t_eq]; the convective term of Eq. 10 uses the
inclination of that mean surface and the instantaneous velocity.
"""
import sys

import numpy as np
import xarray as xr

from ..post.fields import (flow_diagnostics, free_surface_line, stream_function,
                           surface_parallel_convective_term)
from . import common

INSTANTS = ("early", "equilibrium")


def water_only(grid: xr.Dataset) -> xr.Dataset:
    """u, w NaN inside the bed (sediment fraction >= 0.5)."""
    bed = grid["fraction_sediment"] >= 0.5
    return grid.assign(u=grid["u"].where(~bed), w=grid["w"].where(~bed))


def nearest_time(times, target: float) -> float:
    return float(times[np.argmin(np.abs(np.asarray(times) - target))])


def mean_state(grids: xr.Dataset, t_end: float, window: float):
    """(time-mean grid, mean free surface, number of snapshots) over [t_end - window, t_end]."""
    times = grids["time"].values
    chosen = times[(times >= t_end - window - 1e-9) & (times <= t_end + 1e-9)]
    part = water_only(grids.sel(time=chosen))
    mean = part.mean("time", keep_attrs=True)
    surface = free_surface_line(mean)
    return mean, surface, len(chosen)


def instant(grids, time, mean_surface):
    grid = water_only(grids.sel(time=time)).drop_vars("time")
    diagnostics = flow_diagnostics(grid)
    return xr.Dataset({
        "u": grid["u"], "w": grid["w"], "omega": diagnostics["omega"],
        "W_over_W0": diagnostics["W_over_W0"], "psi": stream_function(grid),
        "convective_term": surface_parallel_convective_term(grid, mean_surface),
        "fraction_sediment": grid["fraction_sediment"], "surface": free_surface_line(grid),
        "W0": ((), diagnostics["W_over_W0"].attrs["W0"], {"units": "1/s^2"})})


def run(inputs, outputs, params):
    grids = common.read_netcdf(inputs["grids"])
    times = grids["time"].values
    chosen = [nearest_time(times, params["early_time_s"]),
              nearest_time(times, params["equilibrium_time_s"])]
    mean, surface, count = mean_state(grids, chosen[1], params["mean_window_s"])
    snapshots = [instant(grids, t, surface) for t in chosen]
    flow = xr.concat(snapshots, dim="instant")
    flow = flow.assign_coords(instant=list(INSTANTS), time=("instant", chosen))
    flow["mean_u"], flow["mean_w"] = mean["u"], mean["w"]
    flow["mean_surface"] = surface
    flow["mean_fraction_sediment"] = mean["fraction_sediment"]
    flow.attrs.update(mean_from_s=chosen[1] - params["mean_window_s"], mean_to_s=chosen[1],
                      mean_snapshots=count,
                      requested_times_s=[params["early_time_s"], params["equilibrium_time_s"]])
    common.write_netcdf(flow, outputs["flow"], common.provenance(params, [inputs["grids"]]))
    return flow


def main(argv=None) -> int:
    return common.main(run, argv, __doc__.splitlines()[0])


if __name__ == "__main__":
    sys.exit(main())
