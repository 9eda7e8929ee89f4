"""Run directory: snapshots round-trip, provenance attributes, no finished-looking partial file;
checkpoints refuse other code."""
import json
import pickle
import subprocess
import sys

import numpy as np
import pytest

from scoursph.io import checkpoints, read_log, read_snapshot, run_attributes, snapshot_times
from scoursph.io.checkpoints import CheckpointError, read_checkpoint, write_checkpoint
from scoursph.io.provenance import code_version, describe_code_version, source_hash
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


def test_output_fields_add_state_arrays_to_the_snapshots(tmp_path):
    """output.fields: nu and du/dz are written with their units; in a tank at rest nu is the
    water's molecular viscosity, 1e-6 m^2/s, to round-off."""
    scene = load_scene(SCENES / "hydrostatic.yaml",
                       ["output.end_time=0.01", "output.interval=0.01", "output.fields=[nu, dudz]"])
    assert run_scene(scene, tmp_path, progress=False).status == "complete"
    ds = read_snapshot(tmp_path, -1)
    assert ds.nu.attrs["units"] == "m^2/s" and ds.dudz.attrs["units"] == "1/s"
    fluid = ds.kind.values == 0
    assert np.allclose(ds.nu.values[fluid], 1.0e-6, rtol=1e-12)
    assert "strain_rate" not in ds


def test_unstable_run_keeps_only_a_partial_file(tmp_path):
    # a sound speed far too low for the column: density deviates beyond the 50 % guard
    scene = load_scene(SCENES / "hydrostatic.yaml",
                       ["sound_speed={value: 0.5}", "output.end_time=1.0", "output.log_every=5"])
    summary = run_scene(scene, tmp_path, progress=False)
    assert summary.status == "unstable" and "density" in summary.message
    assert not (tmp_path / "particles.h5").exists()
    assert (tmp_path / "particles.h5.partial").exists()


SCENE_CONFIG = {"name": "demo", "resolution": {"dx": 0.01}}
OTHER_CODE = {"package_version": "0.0.1", "git_revision": "0badc0d",
              "source_sha256": "f" * 64}
OTHER_NAMED = "scoursph 0.0.1 (git 0badc0d, sources ffffffffffff)"   # describe_code_version


def payload():
    return {"scene_config": SCENE_CONFIG, "state": np.arange(5.0), "step": 7}


def write_by_other_code(directory, monkeypatch):
    with monkeypatch.context() as patch:
        patch.setattr(checkpoints, "code_version", lambda: OTHER_CODE)
        return write_checkpoint(directory, 7, payload())


def test_a_checkpoint_of_the_same_code_resumes(tmp_path):
    found = read_checkpoint(write_checkpoint(tmp_path, 7, payload()), SCENE_CONFIG)
    assert found["step"] == 7 and np.array_equal(found["state"], np.arange(5.0))


def test_a_checkpoint_of_other_code_is_refused_naming_both_versions(tmp_path, monkeypatch):
    path = write_by_other_code(tmp_path, monkeypatch)
    with pytest.raises(CheckpointError) as refused:
        read_checkpoint(path, SCENE_CONFIG)
    message = str(refused.value)
    assert "\n" not in message
    assert OTHER_NAMED in message and describe_code_version(code_version()) in message


def test_the_code_version_is_checked_before_the_payload_is_unpickled(tmp_path):
    # a payload that this code could not unpickle: the refusal names the versions all the same
    path = tmp_path / "checkpoint_000000007.pkl"
    path.write_bytes(pickle.dumps({"code_version": OTHER_CODE, "scene_config": SCENE_CONFIG})
                     + b"not a pickle")
    with pytest.raises(CheckpointError, match="was written by scoursph 0.0.1"):
        read_checkpoint(path, SCENE_CONFIG)


def test_an_old_checkpoint_without_a_code_version_is_refused(tmp_path):
    path = tmp_path / "checkpoint_000000007.pkl"           # one pickle, as written before
    path.write_bytes(pickle.dumps({**payload(), "package_version": "0.1.0"}))
    with pytest.raises(CheckpointError, match="records no code version"):
        read_checkpoint(path, SCENE_CONFIG)


def test_the_source_hash_follows_the_py_files_only(tmp_path):
    trees = []
    for name in ("a", "b"):
        tree = tmp_path / name
        (tree / "sub").mkdir(parents=True)
        (tree / "m.py").write_text("x = 1\n")
        (tree / "sub" / "n.py").write_text("y = 2\n")
        trees.append(tree)
    same = source_hash(trees[0])
    assert len(same) == 64 and source_hash(trees[1]) == same
    (trees[1] / "sub" / "__pycache__").mkdir()
    (trees[1] / "sub" / "__pycache__" / "n.cpython-311.pyc").write_bytes(b"compiled")
    (trees[1] / "notes.txt").write_text("not code")
    assert source_hash(trees[1]) == same
    (trees[1] / "sub" / "n.py").write_text("y = 3\n")           # an uncommitted edit
    assert source_hash(trees[1]) != same
    # a file moved between directories with the same bytes changes the hash too
    (trees[0] / "sub" / "n.py").rename(trees[0] / "n.py")
    assert source_hash(trees[0]) != same


@pytest.mark.parametrize("command", [["scoursph.cli", "run", "SCENE", "--out", "OUT"],
                                     ["scoursph.steps.run_sph", "SCENE", "OUT"]])
def test_resuming_other_code_prints_one_line_and_exits_2(tmp_path, monkeypatch, command):
    write_by_other_code(tmp_path / "ckpt", monkeypatch)
    where = {"SCENE": str(SCENES / "hydrostatic.yaml"), "OUT": str(tmp_path / "run")}
    result = subprocess.run([sys.executable, "-m", *(where.get(a, a) for a in command),
                             "--checkpoint-dir", str(tmp_path / "ckpt"), "--resume"],
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and OTHER_NAMED in lines[0], result.stderr
