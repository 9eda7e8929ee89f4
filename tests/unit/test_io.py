"""Run directory: snapshots round-trip, provenance attributes, no finished-looking partial file."""
import json

import numpy as np

from scoursph.io import read_log, read_snapshot, run_attributes, snapshot_times
from scoursph.run import run_scene
from scoursph.scene import load_scene

from ..conftest import SCENES


def test_run_directory_round_trip(tmp_path):
    scene = load_scene(SCENES / "hydrostatic.yaml",
                       ["output.end_time=0.02", "output.interval=0.01", "output.log_every=10"])
    summary = run_scene(scene, tmp_path, progress=False)
    assert summary.status == "complete"
    assert {p.name for p in tmp_path.iterdir()} == {"particles.h5", "particles.xdmf", "log.jsonl",
                                                   "records.h5"}
    assert np.allclose(snapshot_times(tmp_path), [0.0, 0.01, 0.02], atol=2e-4)
    ds = read_snapshot(tmp_path, 0)
    assert ds.x.attrs["units"] == "m" and ds.p.attrs["units"] == "Pa"
    fluid = ds.kind.values == 0
    # the first snapshot carries the hydrostatic initial pressure, p = rho g (H - z) within 1 %
    expected = 1000 * 9.81 * (0.2 - ds.z.values[fluid])
    assert np.allclose(ds.p.values[fluid], expected, rtol=0.01, atol=1.0)
    attrs = run_attributes(tmp_path)
    assert json.loads(attrs["config"])["name"] == "hydrostatic" and attrs["status"] == "complete"
    assert "package_version" in attrs
    log = read_log(tmp_path)
    assert {"t", "dt", "limit", "n_fluid", "n_wall", "n_removed"} <= set(log.columns)
    assert (log["limit"] == "acoustic").all()
    # mass is carried by particles: the fluid mass is constant to round-off
    assert np.ptp(log["fluid_mass_kg_per_m"]) < 1e-12 * log["fluid_mass_kg_per_m"].iloc[0]
    assert "Polyvertex" in (tmp_path / "particles.xdmf").read_text()


def test_unstable_run_keeps_only_a_partial_file(tmp_path):
    # a sound speed far too low for the column: density deviates beyond the 50 % guard
    scene = load_scene(SCENES / "hydrostatic.yaml",
                       ["sound_speed={value: 0.5}", "output.end_time=1.0", "output.log_every=5"])
    summary = run_scene(scene, tmp_path, progress=False)
    assert summary.status == "unstable" and "density" in summary.message
    assert not (tmp_path / "particles.h5").exists()
    assert (tmp_path / "particles.h5.partial").exists()
