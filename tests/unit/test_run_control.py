"""Long-run control (issue 14): checkpoints and resume, signals, splashes that leave the
domain, a collapsing time step, the k-epsilon length bound and backflow over the inlet."""
import os
import signal
import subprocess
import sys

import h5py
import numpy as np
import pytest

from scoursph.io import read_log
from scoursph.io.checkpoints import newest_checkpoint
from scoursph.run import prepare, run_scene
from scoursph.scene import load_scene, scene_from_dict
from scoursph.sph.model import UnstableRun
from scoursph.sph.state import KIND_FLUID, KIND_WALL
from scoursph.sph.turbulence import KARMAN, advance_turbulence

from ..conftest import SCENES

T21_SHORT = ["resolution.dx=0.02", "output.end_time=0.3", "output.interval=0.05",
             "output.bed.interval=0.05", "output.log_every=20", "output.progress_every_s=0.2"]


def run_step(out, *extra):
    """The run_sph step in a fresh process on one thread (bit-reproducible)."""
    command = [sys.executable, "-m", "scoursph.steps.run_sph", str(SCENES / "t21_scour.yaml"),
               str(out), *[a for o in T21_SHORT for a in ("--set", o)],
               "--checkpoint-dir", str(out / "ckpt"), *extra]
    return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, env={**os.environ, "NUMBA_NUM_THREADS": "1"})


def snapshots_of(path):
    with h5py.File(path, "r") as f:
        return {name: {key: g[key][...] for key in g} | {"time": g.attrs["time"]}
                for name, g in ((n, f["snapshots"][n]) for n in sorted(f["snapshots"]))}


@pytest.fixture(scope="module")
def interrupted_and_resumed(tmp_path_factory):
    base = tmp_path_factory.mktemp("restart")
    reference = run_step(base / "reference")
    interrupted = run_step(base / "interrupted")
    lines = 0
    for line in interrupted.stdout:           # the third progress line: well into the loop
        lines += line.startswith("t = ")
        if lines == 3:
            break
    interrupted.send_signal(signal.SIGINT)
    interrupted_output = interrupted.communicate(timeout=300)[0]
    run = base / "interrupted"
    state = {"returncode": interrupted.returncode, "output": interrupted_output,
             "complete_file": (run / "particles.h5").exists(),
             "partial_status": h5py.File(run / "particles.h5.partial", "r").attrs["status"],
             "checkpoint": newest_checkpoint(run / "ckpt")}
    resumed = run_step(run, "--resume")
    state["resumed_returncode"] = resumed.wait(timeout=300)
    assert reference.wait(timeout=300) == 0, reference.stdout.read()
    state["reference"] = base / "reference"
    state["run"] = run
    return state


def test_a_signal_writes_a_checkpoint_and_the_run_never_looks_complete(interrupted_and_resumed):
    r = interrupted_and_resumed
    assert r["returncode"] == 4, r["output"][-2000:]
    assert "interrupted by SIGINT" in r["output"]
    assert not r["complete_file"] and r["partial_status"] == "interrupted"
    assert r["checkpoint"] is not None


def test_a_resumed_run_writes_the_same_snapshots_bit_for_bit_on_one_thread(
        interrupted_and_resumed):
    r = interrupted_and_resumed
    assert r["resumed_returncode"] == 0
    expected = snapshots_of(r["reference"] / "particles.h5")
    got = snapshots_of(r["run"] / "particles.h5")
    assert list(got) == list(expected)
    for name in expected:
        for key, values in expected[name].items():
            assert np.array_equal(got[name][key], values), (name, key)
    log = read_log(r["run"])
    assert (log["event"] == "resumed").sum() == 1 if "event" in log else False


def splash_scene():
    """A block of water thrown upwards at 3 m/s in a tank open at the top, whose domain box
    ends 0.1 m above the water: it rises sqrt(3^2 / 2g) = 0.46 m, so water leaves the box."""
    return scene_from_dict({
        "name": "splash", "domain": {"x_min": -0.05, "x_max": 0.25, "z_min": -0.05, "z_max": 0.2},
        "resolution": {"dx": 0.01}, "sound_speed": {"value": 30.0},
        "materials": {"water": {"phase": "water", "density": 1000.0, "viscosity": 1e-6}},
        "fluid": [{"material": "water", "rectangle": [0.0, 0.0, 0.2, 0.1], "velocity": [0.0, 3.0],
                   "initial_pressure": "zero"}],
        "walls": [{"tank": [0.0, 0.0, 0.2, 0.2], "open_top": True}],
        "output": {"end_time": 0.1, "interval": 0.05, "log_every": 10}})


def test_particles_that_leave_through_the_open_top_are_removed_counted_and_balanced(tmp_path):
    summary = run_scene(splash_scene(), tmp_path, progress=False)
    assert summary.status == "complete", summary.message
    log = read_log(tmp_path)
    assert log["n_escaped"].iloc[-1] > 0
    total = log["fluid_mass_kg_per_m"] + log["escaped_mass_kg_per_m"]
    assert np.abs(total / total.iloc[0] - 1.0).max() < 1e-12


def test_a_collapsing_time_step_stops_the_run_naming_the_limit_and_the_particle():
    scene = load_scene(SCENES / "hydrostatic.yaml")
    state, model = prepare(scene)
    for _ in range(5):
        model.step(state)
    fluid = np.flatnonzero(state.kind[:state.n] == KIND_FLUID)
    i = fluid[len(fluid) // 2]
    state.nu_ref[i] = 50.0     # the viscous limit takes dt down by orders of magnitude
    with pytest.raises(UnstableRun, match=r"time step collapsed: .*viscous limit.*x = "):
        model.step(state)


def test_the_length_bound_keeps_the_eddy_viscosity_of_the_stalled_trial_small():
    """Issue 14's trial: eps at its floor with k = 7e-4 m^2/s^2 gave nu_t = 422 m^2/s. With
    l_max = kappa 0.14 m the state eps is raised so that nu_t = c_mu^(1/4) sqrt(k) l_max."""
    c_mu, l_max, k = 0.09, KARMAN * 0.14, 7e-4
    kind = np.zeros(1, np.int8)
    k_arr, eps_arr = np.array([k]), np.array([1e-10])
    advance_turbulence(1, 0.0, kind, 0, k_arr, eps_arr, k_arr.copy(), eps_arr.copy(),
                       np.zeros(1), np.zeros(1), np.array([1e300]), c_mu, l_max)
    nu_t = c_mu * k_arr[0] ** 2 / eps_arr[0]
    assert abs(nu_t / (c_mu ** 0.25 * k ** 0.5 * l_max) - 1.0) < 1e-12
    assert nu_t < 1e-3


def test_water_flowing_back_over_the_inlet_is_removed_and_counted():
    scene = load_scene(SCENES / "t21_scour.yaml", ["resolution.dx=0.02"])
    state, model = prepare(scene)
    inflow = next(c for c in model.components if type(c).__name__ == "InflowBuffer")
    n = state.n
    state.append(x=np.array([inflow.x_in - 0.005]), z=np.array([0.04]), u=np.array([-0.5]),
                 mass=np.array([0.4]), rho=np.array([1000.0]), rho_ref=np.array([1000.0]),
                 kind=np.array([KIND_FLUID], np.int8))
    inflow.end_of_step(model, state)
    assert inflow.backflow == 1 and inflow.backflow_mass == 0.4
    assert state.n >= n and not np.any((state.kind[:state.n] == KIND_FLUID)
                                       & (state.x[:state.n] < inflow.x_in))
    assert KIND_WALL in state.kind[:state.n]
