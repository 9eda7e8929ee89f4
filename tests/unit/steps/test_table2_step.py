"""make_table2_willmott without Snakemake: against another run and against supplied data."""
import json

import numpy as np
import pandas as pd
import pytest

from scoursph.steps import common, make_table2_willmott

from .conftest import PARAMS, synthetic_grids

TABLE_PARAMS = {**PARAMS, "equilibrium_time_s": 3.0, "mean_window_s": 2.0, "u_c_m_s": 0.686,
                "window": {"x_min": 0.0, "x_max": 0.6, "z_min": -0.1, "z_max": 0.1},
                "model_label": "coarse", "reference_label": "fine"}
SUMMARY = {"time": 3.0, "z_s": 0.063, "h_s": 0.154, "z_s_relative_error": 0.063 / 0.084 - 1,
           "h_s_relative_error": 0.154 / 0.14 - 1, "table1": {"z_s": 0.084, "h_s": 0.14}}


def _bed(tmp_path, name, depth):
    bed = synthetic_bed(depth)
    path = tmp_path / name
    common.write_netcdf(bed, path, {"scene": "name: synthetic\n"})
    return str(path)


def synthetic_bed(depth):
    import xarray as xr
    x = np.linspace(0.0, 1.2, 121)
    z_b = -depth * np.maximum(0.0, 1.0 - np.abs(x - 0.25) / 0.2)
    return xr.Dataset({"z_b": (("time", "x"), np.stack([0 * x, z_b]))},
                      coords={"time": [0.0, 3.0], "x": x}, attrs={"z_ref": 0.0, "x_origin": 0.0})


def _series(t):
    """u = 0.3 + 0.05 sin(2 pi t) per snapshot: a fluctuating but known velocity record."""
    return lambda x, z: 0.3 + 0.05 * np.sin(2 * np.pi * t / 4.0) + 0 * x


def _grids(write_grids, name, factor=1.0):
    import xarray as xr
    parts = [synthetic_grids([t], lambda x, z, t=t: factor * _series(t)(x, z),
                             lambda x, z: 0.1 * factor * x) for t in (0.0, 1.0, 2.0, 3.0)]
    return write_grids(xr.concat(parts, dim="time"), name)


def table_against_run(tmp_path, write_grids, reference_depth):
    """Table 2 of a model run (hole 0.06 m deep) against a reference run with the same flow."""
    grids = _grids(write_grids, "a.nc")
    (tmp_path / "summary.json").write_text(json.dumps(SUMMARY))
    inputs = {"model_grids": grids, "reference_grids": grids,
              "model_bed": _bed(tmp_path, "a_bed.nc", 0.06),
              "reference_bed": _bed(tmp_path, "b_bed.nc", reference_depth),
              "summary": str(tmp_path / "summary.json")}
    outputs = {"csv": str(tmp_path / "t.csv"), "md": str(tmp_path / "t.md")}
    return make_table2_willmott.run(inputs, outputs, TABLE_PARAMS).set_index("variable"), outputs


def test_identical_runs_agree_perfectly_and_the_table_says_against_what(tmp_path, write_grids):
    table, outputs = table_against_run(tmp_path, write_grids, 0.06)
    for variable in make_table2_willmott.PAPER:
        assert table.loc[variable, "I_W"] == pytest.approx(1.0, abs=1e-12), variable
        assert "run fine (finest resolution)" in table.loc[variable, "compared_against"]
    assert table.loc["velocity magnitude V", "I_W_paper"] == 0.85
    assert "relative error -25.0%" in table.loc["maximum scour depth z_s", "note"]
    assert "relative error +10.0%" in table.loc["depth over the hole h_s", "note"]
    assert "not bundled" in open(outputs["md"]).read()
    assert pd.read_csv(outputs["csv"], comment="#").shape[0] == 8


def test_bed_index_against_a_shallower_reference_by_hand(tmp_path, write_grids):
    """Model hole 0.06 m deep, reference 0.03 m, triangles of half-width 0.2 m: on the
    reference's nodes in the hole window (x = 0..0.6, 61 nodes, 39 of them outside the hole)
    the index follows Eq. 7 computed directly here."""
    table, _ = table_against_run(tmp_path, write_grids, 0.03)
    x = np.linspace(0.0, 0.6, 61)
    shape = np.maximum(0.0, 1.0 - np.abs(x - 0.25) / 0.2)
    p, o = -0.06 * shape, -0.03 * shape
    expected = 1 - np.sum((p - o) ** 2) / np.sum((np.abs(p - o.mean()) + np.abs(o - o.mean())) ** 2)
    assert table.loc["bed profile z_b", "I_W"] == pytest.approx(expected, rel=1e-9)
    assert table.loc["bed profile z_b", "n"] == 61


def test_supplied_measurements_replace_the_reference_run(tmp_path, write_grids):
    """Measured velocities equal to the model's time-mean (u = 0.3 + mean of the sine over
    t = 1-3 s, w = 0.1 x) give I_W = 1 for V and alpha; the bed rows use the measured file."""
    grids = _grids(write_grids, "a.nc")
    (tmp_path / "summary.json").write_text(json.dumps(SUMMARY))
    x = np.array([0.1, 0.2, 0.3, 0.4])
    mean_u = 0.3 + 0.05 * np.mean(np.sin(2 * np.pi * np.array([1.0, 2.0, 3.0]) / 4.0))
    pd.DataFrame({"x_m": x, "z_m": 0.0, "u_m_s": mean_u, "w_m_s": 0.1 * x}).to_csv(
        tmp_path / "velocity.csv", index=False)
    pd.DataFrame({"x_m": [0.15, 0.25, 0.35], "z_b_m": [-0.03, -0.06, -0.03]}).to_csv(
        tmp_path / "bed_profile.csv", index=False)
    inputs = {"model_grids": grids, "model_bed": _bed(tmp_path, "a_bed.nc", 0.06),
              "summary": str(tmp_path / "summary.json"),
              "measured_velocity": str(tmp_path / "velocity.csv"),
              "measured_bed": str(tmp_path / "bed_profile.csv")}
    outputs = {"csv": str(tmp_path / "t.csv"), "md": str(tmp_path / "t.md")}
    table = make_table2_willmott.run(inputs, outputs, TABLE_PARAMS).set_index("variable")
    assert table.loc["velocity magnitude V", "I_W"] == pytest.approx(1.0, abs=1e-6)
    assert table.loc["velocity direction alpha", "I_W"] == pytest.approx(1.0, abs=1e-6)
    assert table.loc["bed profile z_b", "I_W"] == pytest.approx(1.0, abs=1e-12)
    assert table.loc["bed profile z_b", "compared_against"] == "measurements (bed_profile.csv)"
    assert "turbulence intensity U'" not in table.index      # no turbulence.csv supplied
