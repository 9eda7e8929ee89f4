"""The record's scour metrics are taken inside ``output.bed.scour_x_range`` (run.Recorder).
Reference: a constructed bed profile with a hole of known depth and position at the sill and
a deeper pit at the outlet."""
import numpy as np
import pytest

from scoursph import run
from scoursph.scene import SceneError, load_scene

from ..conftest import SCENES


def hole_and_outlet_pit(x):
    """z_b [m]: a hole with a flat floor 30 mm deep over x = 0.08-0.12 m and a pit with a
    flat floor 50 mm deep over x = 1.16-1.2 m, both with 1:2 faces."""
    hole = np.clip(0.030 - 0.5 * np.maximum(np.abs(x - 0.1) - 0.02, 0.0), 0.0, None)
    pit = np.clip(0.050 - 0.5 * np.maximum(np.abs(x - 1.18) - 0.02, 0.0), 0.0, None)
    return -(hole + pit)


@pytest.mark.parametrize("window, depth, x_deepest", [
    (None, 0.050, 1.18), ("[0.0,1.05]", 0.030, 0.1)])
def test_the_scour_metrics_come_from_the_window(monkeypatch, window, depth, x_deepest):
    overrides = ["resolution.dx=0.02"] + (
        [f"output.bed.scour_x_range={window}"] if window else [])
    scene = load_scene(SCENES / "t21_scour.yaml", overrides)
    if window is None:                  # without the key: the whole record (x = 0-1.2 m)
        scene.output["bed"].pop("scour_x_range", None)
    recorder = run.Recorder(scene)
    monkeypatch.setattr(run, "bed_from_particles",
                        lambda *args, **kwargs: hole_and_outlet_pit(recorder.records.bed_x))

    class NoParticles:
        n = 0
        kind = x = z = mass = rho = phase = np.zeros(0)

    recorder._record_bed(1.0, NoParticles())
    z_s, x_s, _, _ = recorder.records.scour_rows[-1]
    assert z_s == pytest.approx(depth, abs=1e-12)
    assert abs(x_s - x_deepest) <= 0.02 + 1e-12                  # on the flat floor


def test_a_scour_window_outside_the_record_is_refused():
    with pytest.raises(SceneError, match=r"'output.bed.scour_x_range' = \[0.5, 1.5\] must be"):
        load_scene(SCENES / "t21_scour.yaml", ["output.bed.scour_x_range=[0.5,1.5]"])
