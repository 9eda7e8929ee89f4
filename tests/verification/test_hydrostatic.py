"""Water at rest in a tank: hydrostatic pressure, no leak through walls, free surface in place,
with both integrators (numerics.integrator: two_stage, the paper's; lagged_predictor, one
force evaluation per step)."""
import numpy as np
import pytest

from scoursph.io import read_snapshot
from scoursph.run import run_scene
from scoursph.scene import load_scene

from ..conftest import SCENES

RHO, G, DEPTH = 1000.0, 9.81, 0.2   # config/scenes/hydrostatic.yaml


@pytest.fixture(scope="module", params=["two_stage", "lagged_predictor"])
def settled(tmp_path_factory, request):
    out = tmp_path_factory.mktemp("hydrostatic")
    scene = load_scene(SCENES / "hydrostatic.yaml",
                       ["output.end_time=1.5", f"numerics.integrator={request.param}"])
    assert run_scene(scene, out, progress=False).status == "complete"
    return read_snapshot(out, -1)


def test_bottom_pressure_is_hydrostatic(settled):
    fluid = settled.kind.values == 0
    z, p = settled.z.values[fluid], settled.p.values[fluid]
    bottom_row = z < settled.dx
    expected = RHO * G * (DEPTH - z[bottom_row])
    # issue 2: within 2 % of rho g H at the bottom
    assert abs(p[bottom_row].mean() / expected.mean() - 1.0) < 0.02


def test_no_particle_inside_a_wall_and_surface_in_place(settled):
    fluid = settled.kind.values == 0
    x, z = settled.x.values[fluid], settled.z.values[fluid]
    assert z.min() > 0.0 and x.min() > 0.0 and x.max() < 0.4     # tank inner faces
    surface = np.sort(z)[-40:].mean() + 0.5 * settled.dx          # top row (40 particles)
    assert abs(surface - DEPTH) < 0.5 * settled.dx                 # drift below 0.5 dx
