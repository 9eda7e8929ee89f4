"""Shared test helpers: repository paths, a runner for short scenes and a scene's model at
its initial state."""
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SCENES = REPO / "config" / "scenes"
REFERENCE = REPO / "data" / "reference"
VERIFICATION_OUT = REPO / "results" / "verification"


@pytest.fixture(scope="session")
def verification_dir() -> Path:
    VERIFICATION_OUT.mkdir(parents=True, exist_ok=True)
    return VERIFICATION_OUT


def run_scene_file(name: str, out: Path, overrides=()) -> Path:
    """Run config/scenes/<name>.yaml (with overrides) into out; fail the test unless complete."""
    from scoursph.run import run_scene
    from scoursph.scene import load_scene

    summary = run_scene(load_scene(SCENES / f"{name}.yaml", list(overrides)), out,
                        progress=False)
    assert summary.status == "complete", summary.message
    return out


def model_at_start(name: str, overrides=()):
    """The state and model of config/scenes/<name>.yaml (with overrides) at its initial
    condition, initialised but not evaluated."""
    from scoursph.scene import load_scene
    from scoursph.scene.initial import initial_columns
    from scoursph.sph.model import Model, state_from_columns

    scene = load_scene(SCENES / f"{name}.yaml", list(overrides))
    s = state_from_columns(initial_columns(scene))
    model = Model(scene, s.capacity)
    model.initialise(s)
    return s, model
