"""Fixtures of the step tests: a tiny real T21 run (the test-profile scene for 0.15 s) and
synthetic grid files with fields whose diagnostics are known in closed form."""
import json

import numpy as np
import pytest
import xarray as xr

from scoursph.steps import common

from ...conftest import run_scene_file

PARAMS = {"profile": "test", "profile_label": "test profile: coarse", "dpi": 60,
          "width_in": 6.0}


@pytest.fixture(scope="session")
def t21_run(tmp_path_factory):
    """The T21 scene at dx = 0.02 m for 0.15 s: snapshots, bed record and probes every 0.05 s."""
    out = tmp_path_factory.mktemp("t21") / "run"
    return run_scene_file("t21_scour", out, ["resolution.dx=0.02", "output.end_time=0.15",
                                             "output.interval=0.05", "output.bed.interval=0.05",
                                             "output.probes.from_time=0.0",
                                             "output.probes.interval=0.05"])


@pytest.fixture(scope="session")
def t21_chain(t21_run, tmp_path_factory):
    """Every diagnostics step run on t21_run; returns {name: path} of their outputs."""
    from scoursph.steps import (classify_jumps, compute_flow_diagnostics,
                                compute_scour_metrics, compute_turbulence_statistics,
                                interpolate_grid)

    out = tmp_path_factory.mktemp("t21_chain")
    files = {"particles": str(t21_run / "particles.h5"), "records": str(t21_run / "records.h5"),
             "grids": str(out / "grids.nc"), "scour": str(out / "scour.csv"),
             "bed": str(out / "bed.nc"), "summary": str(out / "summary.json"),
             "flow": str(out / "flow.nc"), "turbulence": str(out / "turbulence.nc"),
             "jumps": str(out / "jumps.csv")}
    interpolate_grid.run({"particles": files["particles"]}, {"grids": files["grids"]},
                         {**PARAMS, "spacing_over_dx": 1.0})
    compute_scour_metrics.run({"records": files["records"], "grids": files["grids"]},
                              {k: files[k] for k in ("scour", "bed", "summary")},
                              {**PARAMS, "equilibrium_time_s": 0.15, "z_s_m": 0.084,
                               "h_s_m": 0.14})
    compute_flow_diagnostics.run({"grids": files["grids"]}, {"flow": files["flow"]},
                                 {**PARAMS, "early_time_s": 0.05, "equilibrium_time_s": 0.15,
                                  "mean_window_s": 0.1})
    compute_turbulence_statistics.run({"records": files["records"], "summary": files["summary"]},
                                      {"turbulence": files["turbulence"]},
                                      {**PARAMS, "u_c_m_s": 0.686, "z_s_m": 0.084})
    classify_jumps.run({"grids": files["grids"]}, {"jumps": files["jumps"]},
                       {**PARAMS, "x_range": [0.0, 0.5], "x1": -0.025, "z_bottom1": 0.0,
                        "x2": 0.3, "follow_deepest": True})
    return files


def synthetic_grids(times, u, w, x=None, z=None, surface=0.05, bed=None) -> xr.Dataset:
    """Grid series (time, z, x) with velocity functions u(x, z), w(x, z) [m/s], water below
    ``surface`` [m] and sediment below ``bed`` [m] (None: no sediment)."""
    x = np.linspace(0.0, 0.6, 61) if x is None else x
    z = np.linspace(-0.1, 0.1, 41) if z is None else z
    xx, zz = np.meshgrid(x, z)
    air = (zz > surface).astype(float)
    sediment = np.zeros_like(xx) if bed is None else (zz < bed).astype(float)
    data = {}
    for name, values in (("u", u(xx, zz)), ("w", w(xx, zz))):
        data[name] = (("time", "z", "x"), np.where(air > 0, np.nan, values)[None].repeat(
            len(times), axis=0))
    for name, values in (("fraction_air", air), ("fraction_sediment", sediment),
                         ("fraction_water", 1.0 - air - sediment)):
        data[name] = (("time", "z", "x"), values[None].repeat(len(times), axis=0))
    return xr.Dataset(data, coords={"time": np.asarray(times, dtype=float), "x": x, "z": z},
                      attrs={"scene": "name: synthetic\n", "git_revision": "test"})


@pytest.fixture
def write_grids(tmp_path):
    def write(ds, name="grids.nc"):
        path = tmp_path / name
        common.write_netcdf(ds, path, {"scene": "name: synthetic\n", "config": json.dumps({})})
        return str(path)
    return write
