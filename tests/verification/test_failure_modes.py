"""Where the method fails (issue 16): each known failure mode stops the run with one clear
line and a distinct exit status, or is refused before the run; never NaN output."""
import subprocess
import sys

import h5py
import numpy as np
import pytest

from scoursph.run import run_scene
from scoursph.scene import scene_from_dict

from ..conftest import SCENES


def tank(**changes):
    """0.2 m of water in a 0.3 m wide open tank, dx = 10 mm (changes merged in)."""
    config = {"name": "tank", "domain": {"x_min": -0.05, "x_max": 0.35, "z_min": -0.05,
                                          "z_max": 0.4},
              "resolution": {"dx": 0.01}, "sound_speed": {"value": 15.0},
              "materials": {"water": {"phase": "water", "density": 1000.0, "viscosity": 1e-6}},
              "fluid": [{"material": "water", "rectangle": [0.0, 0.0, 0.3, 0.2]}],
              "walls": [{"tank": [0.0, 0.0, 0.3, 0.3], "open_top": True}],
              "output": {"end_time": 0.2, "interval": 0.05, "log_every": 10}}
    for key, value in changes.items():
        config[key] = {**config[key], **value} if isinstance(value, dict) else value
    return scene_from_dict(config)


def finite_snapshots(run_dir) -> bool:
    with h5py.File(run_dir / "particles.h5.partial", "r") as f:
        return all(np.all(np.isfinite(f["snapshots"][g][key][...]))
                   for g in f["snapshots"] for key in ("position", "velocity", "p"))


def test_a_courant_number_beyond_the_stable_range_is_refused():
    result = subprocess.run([sys.executable, "-m", "scoursph.cli", "run",
                             str(SCENES / "hydrostatic.yaml"), "--out", "/tmp/never-written",
                             "--set", "numerics.courant=0.9"], capture_output=True, text=True)
    assert result.returncode == 2
    assert result.stderr.strip().count("\n") == 0
    assert "'numerics.courant' = 0.9 is out of range (must be <= 0.5)" in result.stderr


def test_too_low_a_sound_speed_stops_on_the_density_check(tmp_path):
    """c = 0.3 m/s against a free-fall speed of 2 m/s: the water compresses far beyond 1 %."""
    scene = tank(sound_speed={"value": 0.3},
                 fluid=[{"material": "water", "rectangle": [0.0, 0.1, 0.3, 0.3],
                         "velocity": [0.0, -2.0], "initial_pressure": "zero"}])
    summary = run_scene(scene, tmp_path, progress=False)
    assert summary.status == "unstable"
    assert "density deviates" in summary.message and "x = " in summary.message
    assert finite_snapshots(tmp_path)


def test_a_viscosity_that_makes_the_viscous_limit_dominate_stops_at_once(tmp_path):
    """nu = 20 m^2/s: the viscous limit 0.125 h^2 / nu = 1.4e-6 s is 1/180 of the acoustic
    one, 0.25 h / c = 2.5e-4 s (the stop is at 1/100)."""
    scene = tank(materials={"water": {"phase": "water", "density": 1000.0, "viscosity": 20.0}})
    summary = run_scene(scene, tmp_path, progress=False)
    assert summary.status == "unstable" and summary.steps == 0
    assert "time step collapsed" in summary.message and "viscous limit" in summary.message
    assert "of the acoustic limit" in summary.message
    assert finite_snapshots(tmp_path)


def test_an_isolated_particle_keeps_the_raw_gradient_and_finite_values(tmp_path):
    """A lone drop over the tank: its renormalization matrix is singular (no neighbours);
    the determinant guard keeps the raw gradient and the run completes with finite output."""
    scene = tank(fluid=[{"material": "water", "rectangle": [0.0, 0.0, 0.3, 0.2]},
                        {"material": "water", "rectangle": [0.14, 0.3, 0.16, 0.32]}],
                 output={"end_time": 0.05, "interval": 0.05, "log_every": 10})
    summary = run_scene(scene, tmp_path, progress=False)
    assert summary.status == "complete", summary.message
    with h5py.File(tmp_path / "particles.h5", "r") as f:
        last = f["snapshots"][sorted(f["snapshots"])[-1]]
        assert np.all(np.isfinite(last["velocity"][...])) and np.all(np.isfinite(last["p"][...]))


def test_a_particle_driven_through_a_thin_wall_stops_the_run_naming_where(tmp_path):
    """Water thrown at 8 m/s onto a wall 2 particles thick (contact force scale c = 15 m/s
    at Mach 0.5): it ends inside the wall and the run stops with the position."""
    scene = tank(fluid=[{"material": "water", "rectangle": [0.1, 0.12, 0.2, 0.2],
                         "velocity": [0.0, -8.0], "initial_pressure": "zero"}],
                 walls=[{"rectangle": [-0.02, 0.0, 0.32, 0.02]}],
                 output={"end_time": 0.1, "interval": 0.1, "log_every": 5})
    summary = run_scene(scene, tmp_path, progress=False)
    assert summary.status == "unstable", summary.message
    assert ("inside a wall" in summary.message or "crossed the bottom" in summary.message
            or "density deviates" in summary.message), summary.message
    assert finite_snapshots(tmp_path)
