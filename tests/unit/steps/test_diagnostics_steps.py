"""Diagnostics steps called without Snakemake, on synthetic inputs with known answers and on
a tiny real T21 run."""
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from scoursph.io.records import RunRecords, read_scour_record
from scoursph.post.bed import scour_metrics
from scoursph.steps import (classify_jumps, common, compute_flow_diagnostics,
                            compute_scour_metrics, compute_turbulence_statistics,
                            fit_regime_boundary, interpolate_grid)

from .conftest import PARAMS, synthetic_grids


def test_interpolate_grid_reproduces_the_run_uniform_inflow_and_carries_provenance(t21_chain):
    grids = common.read_netcdf(t21_chain["grids"])
    assert grids["u"].dims == ("time", "z", "x")
    np.testing.assert_allclose(grids["time"].values, [0.0, 0.05, 0.1, 0.15], atol=1e-3)
    # Shepard interpolation at t = 0: the water over the bed moves at the scene's
    # q / h2 = 0.588 m/s and the sand rests, so u = 0.588 S_water / (S_water + S_sand), i.e.
    # 0.588 times the water's share of the two phase fractions (far from inlet and outlet)
    first = grids.isel(time=0).sel(x=slice(0.3, 0.9), z=slice(-0.05, 0.05))
    water, sand = first["fraction_water"].values, first["fraction_sediment"].values
    expected = 0.588 * water / (water + sand)
    finite = np.isfinite(first["u"].values)
    assert finite.sum() > 100
    np.testing.assert_allclose(first["u"].values[finite], expected[finite], rtol=1e-5, atol=1e-6)
    for key in ("scene", "config", "package_version", "git_revision"):
        assert key in grids.attrs
    assert grids.attrs["scene"].startswith("name: t21_scour")


def test_flow_diagnostics_of_solid_body_rotation(write_grids, tmp_path):
    """u = -Omega z, w = Omega x: omega = -2 Omega everywhere (central differences of a linear
    field are exact), s_n = s_s = 0, so W = -omega^2 = -4 Omega^2 and W / W0 is constant."""
    omega_0 = 3.0
    ds = synthetic_grids([0.0, 1.0, 2.0, 3.0], lambda x, z: -omega_0 * z,
                         lambda x, z: omega_0 * x)
    path = write_grids(ds)
    out = tmp_path / "flow.nc"
    flow = compute_flow_diagnostics.run({"grids": path}, {"flow": str(out)},
                                        {**PARAMS, "early_time_s": 0.9,
                                         "equilibrium_time_s": 5.0, "mean_window_s": 1.5})
    np.testing.assert_allclose(flow["time"].values, [1.0, 3.0])   # nearest, clipped to the end
    inner = flow["omega"].isel(z=slice(2, 30), x=slice(2, -2))
    np.testing.assert_allclose(inner.values, -2 * omega_0, rtol=1e-5)
    assert flow.attrs["mean_snapshots"] == 2                       # t = 2 and 3 s
    np.testing.assert_allclose(flow["mean_u"].isel(z=10).values, -omega_0 * ds["z"].values[10],
                               rtol=1e-6)
    assert common.read_netcdf(out).attrs["scene"] == "name: synthetic\n"


def _records_with_a_triangular_hole(run_dir: Path, depth=0.06, centre=0.25, half=0.2):
    """records.h5 whose bed is z_b = -depth max(0, 1 - |x - centre| / half) at t = 1 and 2 s."""
    x = np.linspace(0.0, 1.2, 121)
    records = RunRecords(bed_x=x, z_ref=0.0, x_origin=0.0)
    flat = np.zeros_like(x)
    records.add_bed(0.0, flat, {"max_depth": np.nan, "x_max_depth": np.nan, "length": np.nan,
                                "volume": np.nan})
    for t, scale in ((1.0, 0.5), (2.0, 1.0)):
        bed = -scale * depth * np.maximum(0.0, 1.0 - np.abs(x - centre) / half)
        m = scour_metrics(x, bed, 0.0)
        records.add_bed(t, bed, {"max_depth": m.max_depth, "x_max_depth": m.x_max_depth,
                                 "length": m.length, "volume": m.volume})
    run_dir.mkdir(parents=True, exist_ok=True)
    records.write(run_dir / "records.h5", {"scene": "name: synthetic\n"}, "complete")
    return run_dir / "records.h5"


def test_scour_metrics_of_a_triangular_hole(tmp_path, write_grids):
    """Hand values: z_s = 0.06 m at x_s = 0.25 m, l_s = 0.4 m, area = 0.06 * 0.2 = 0.012 m^2/m;
    the free surface at 0.05 m gives h_s = 0.11 m; errors against Table 1: -28.6 % and -21.4 %."""
    records = _records_with_a_triangular_hole(tmp_path / "run")
    grids = write_grids(synthetic_grids([0.0, 1.0, 2.0], lambda x, z: 0 * x, lambda x, z: 0 * x,
                                        x=np.linspace(0.0, 1.2, 121),
                                        z=np.linspace(-0.1, 0.1, 201), surface=0.05))
    out = {k: str(tmp_path / f) for k, f in (("scour", "scour.csv"), ("bed", "bed.nc"),
                                              ("summary", "summary.json"))}
    summary = compute_scour_metrics.run({"records": str(records), "grids": grids}, out,
                                        {**PARAMS, "equilibrium_time_s": 1.8, "z_s_m": 0.084,
                                         "h_s_m": 0.14})
    assert summary["time"] == 2.0
    assert summary["z_s"] == pytest.approx(0.06, abs=1e-12)
    assert summary["x_s"] == pytest.approx(0.25, abs=1e-12)
    assert summary["l_s"] == pytest.approx(0.4, abs=1e-9)
    assert summary["volume"] == pytest.approx(0.012, rel=1e-9)
    assert summary["h_s"] == pytest.approx(0.11, abs=0.0015)          # grid spacing 1 mm
    assert summary["z_s_relative_error"] == pytest.approx(0.06 / 0.084 - 1, abs=1e-12)
    scour = pd.read_csv(out["scour"], comment="#", index_col="time")
    pd.testing.assert_frame_equal(scour, read_scour_record(tmp_path / "run"), check_names=False)
    assert json.loads(Path(out["summary"]).read_text())["provenance"]["scene"].startswith("name")


def test_turbulence_statistics_of_a_sine_record(tmp_path):
    """u = 0.5 + A sin(2 pi t / T) over whole periods: std(u) = A / sqrt(2), so
    U' = A / (sqrt 2 U_c); w = B cos(...): W' = B / (sqrt 2 U_c); K = (A^2 + B^2) / 4 / U_c^2."""
    a, b, u_c, period = 0.1, 0.04, 0.686, 0.5
    t = np.arange(200) * period / 50       # 4 whole periods
    records = RunRecords(probe_x=[0.1, 0.2], probe_z=[0.0, -0.02])
    for ti in t:
        phase = 2 * np.pi * ti / period
        records.add_probes(ti, {"u": [0.5 + a * np.sin(phase)] * 2,
                                "w": [b * np.cos(phase)] * 2, "k": [0.0, 0.0]})
    run = tmp_path / "run"
    run.mkdir()
    records.write(run / "records.h5", {"scene": "name: synthetic\n"}, "complete")
    (tmp_path / "summary.json").write_text(json.dumps({"z_s": 0.05, "x_s": 0.2, "z_ref": 0.0,
                                                       "x_origin": 0.0}))
    stats = compute_turbulence_statistics.run(
        {"records": str(run / "records.h5"), "summary": str(tmp_path / "summary.json")},
        {"turbulence": str(tmp_path / "t.nc")}, {**PARAMS, "u_c_m_s": u_c, "z_s_m": 0.084})
    np.testing.assert_allclose(stats["U_prime"].values, a / np.sqrt(2) / u_c, rtol=1e-10)
    np.testing.assert_allclose(stats["W_prime"].values, b / np.sqrt(2) / u_c, rtol=1e-10)
    np.testing.assert_allclose(stats["K_norm"].values, (a**2 + b**2) / 4 / u_c**2, rtol=1e-10)
    np.testing.assert_allclose(stats["x_over_xs"].values, [0.5, 1.0])
    np.testing.assert_allclose(stats["Z_over_zs"].values, [0.0, -0.4])


def test_real_run_chain_gives_consistent_records(t21_chain):
    summary = json.loads(Path(t21_chain["summary"]).read_text())
    scour = pd.read_csv(t21_chain["scour"], comment="#", index_col="time")
    assert summary["time"] == pytest.approx(0.15, abs=1e-3)
    if summary.get("z_s") is not None:    # z_s of the record at that time, as the summary says
        assert summary["z_s"] == pytest.approx(scour.loc[summary["time"], "max_depth"])
        assert 0.0 < summary["h_s"] < 0.15
    jumps = pd.read_csv(t21_chain["jumps"], comment="#", index_col="time")
    assert len(jumps) == 4
    # Fr1 over the crest of a critical inflow: U_c / sqrt(g h_c) = 1.0 within the coarse grid
    assert jumps["Fr1"].iloc[0] == pytest.approx(1.0, abs=0.15)
    turbulence = xr.open_dataset(t21_chain["turbulence"], engine="h5netcdf")
    assert turbulence.sizes["probe"] == 110


def test_fit_regime_boundary_step_on_a_mirror_symmetric_sweep(tmp_path):
    """Pairs of points mirrored about the line h2/h1 = 3 + 1.5 ln Fr1 in the (ln Fr1, h2/h1)
    plane, wave jumps on the upper side: the fitted boundary is that line (the penalised
    logistic fit is unique and invariant under the mirror with the labels swapped)."""
    a, b = 3.0, 1.5
    normal = np.array([-b, 1.0]) / np.hypot(b, 1.0)
    paths, points = [], []
    for k, log_froude in enumerate(np.log([1.0, 1.5, 2.0, 3.0])):
        on_line = np.array([log_froude, a + b * log_froude])
        for side, label in ((+0.4, "wave jump"), (-0.4, "B-jump")):
            x, ratio = on_line + side * normal
            name = f"p{k}{label[0]}"
            history = pd.DataFrame({"label": [label, label, label, "undetermined"],
                                    "Fr1": [np.exp(x)] * 4, "depth_ratio": [ratio] * 4},
                                   index=pd.Index([1.0, 2.0, 3.0, 4.0], name="time"))
            path = tmp_path / f"{name}.csv"
            common.write_csv(history, path, {"scene": "name: synthetic\n"})
            paths.append(str(path))
            points.append([name, float(np.exp(x)), float(ratio)])
    out = {"points": str(tmp_path / "regime.csv"), "boundary": str(tmp_path / "b.json")}
    # the params as the pipeline passes them: through JSON with sorted keys, which must keep
    # each input paired with its own point (names in reverse sorted order here)
    paths, points = paths[::-1], points[::-1]
    params = json.loads(json.dumps({**PARAMS, "settle_time_s": 1.5, "points": points},
                                   sort_keys=True))
    table, boundary = fit_regime_boundary.run({"jumps": " ".join(paths)}, out, params)
    # every row carries its own file's values: imposed and measured Fr1 equal (to the CSV's
    # round-off)
    np.testing.assert_allclose(table["Fr1"], table["Fr1_imposed"], rtol=1e-9)
    np.testing.assert_allclose(table["depth_ratio"], table["depth_ratio_imposed"], rtol=1e-9)
    assert boundary["wave_side"] == "above"
    assert boundary["a"] == pytest.approx(a, abs=1e-4)
    assert boundary["b"] == pytest.approx(b, abs=1e-4)
    assert (table["label"].str[0] == table.index.str[2]).all()
    assert (table["snapshots"] == 3).all()          # t >= 1.5 s: three snapshots, one undecided
    assert np.allclose(table["vote_share"], 2 / 3, atol=1e-4)   # the undecided one votes too


def test_classify_jumps_main_parses_its_command_line(t21_chain, tmp_path):
    out = tmp_path / "jumps.csv"
    params = {**PARAMS, "x_range": [0.0, 0.5], "x1": -0.025, "z_bottom1": 0.0, "x2": 0.3}
    assert classify_jumps.main(["--in", f"grids={t21_chain['grids']}", "--out", f"jumps={out}",
                                "--params", json.dumps(params)]) == 0
    first = out.read_text().splitlines()[0]
    assert first.startswith("# provenance: ")
    assert json.loads(first[len("# provenance: "):])["config"] == json.dumps(params,
                                                                            sort_keys=True)


def test_interpolate_grid_main_writes_the_grid(t21_run, tmp_path):
    out = tmp_path / "g.nc"
    interpolate_grid.main(["--in", f"particles={t21_run / 'particles.h5'}", "--out",
                           f"grids={out}", "--params", json.dumps({"spacing_over_dx": 2.0})])
    assert common.read_netcdf(out).attrs["spacing"] == pytest.approx(0.04)
