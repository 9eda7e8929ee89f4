"""The rough-wall function (sph/wall_function.py) gives a flat no-slip wall the stress of the
rough-wall log law, rho u*^2, under a log-law velocity profile; off, the wall term is the
paper's."""
import numpy as np
import pytest

from scoursph.scene import SceneError, scene_from_dict
from scoursph.scene.initial import initial_columns
from scoursph.sph.model import Model, state_from_columns
from scoursph.sph.state import KIND_FLUID
from scoursph.sph.turbulence import KARMAN
from scoursph.sph.wall_function import pair_term_share

from ..conftest import model_at_start

DX, LENGTH, DEPTH = 0.0125, 0.4, 0.1
ROUGHNESS = 0.0045        # k_s = 2.5 d50 of the paper's sand [m]
FRICTION_VELOCITY = 0.054  # u* [m/s], rho u*^2 = 2.92 Pa


def channel(numerics: dict):
    """The periodic channel of config/scenes/channel_rigid.yaml without gravity: no pressure,
    so the only net force on the water is the wall's."""
    return scene_from_dict({
        "name": "wall_function_channel",
        "domain": {"x_min": 0.0, "x_max": LENGTH, "z_min": -0.05, "z_max": 0.2,
                   "periodic_x": True},
        "gravity": [0.0, 0.0], "resolution": {"dx": DX, "h_over_dx": 1.5},
        "sound_speed": {"value": 10.0},
        "materials": {"water": {"phase": "water", "density": 1000.0, "viscosity": 1.0e-6}},
        "fluid": [{"material": "water", "rectangle": [0.0, 0.0, LENGTH, DEPTH]}],
        "walls": [{"rectangle": [0.0, -3 * DX, LENGTH, 0.0]}],
        "numerics": numerics,
        "output": {"end_time": 0.01, "interval": 0.01},
    })


def log_law(z):
    """u = (u*/kappa) ln(30 z / k_s) [m/s]"""
    return FRICTION_VELOCITY / KARMAN * np.log(30.0 * z / ROUGHNESS)


def wall_stress(numerics: dict, profile=log_law) -> float:
    """Net x-force per unit wall length on the water [Pa] under the velocity profile u(z)."""
    scene = channel(numerics)
    s = state_from_columns(initial_columns(scene))
    model = Model(scene, s.capacity)
    model.initialise(s)
    fluid = s.live("kind") == KIND_FLUID
    s.live("u")[fluid] = profile(s.live("z")[fluid])
    model.evaluate(s)
    return float(np.sum(s.live("mass")[fluid] * s.live("ax")[fluid])) / LENGTH


def test_the_wall_takes_the_log_law_stress():
    # every near-wall row reads the same u* from its own speed and distance, so the wall's
    # force per unit length is -rho u*^2: within 2 % (the renormalization matrices of the
    # lattice are not exactly the identity that the share Gamma assumes)
    stress = wall_stress({"wall_roughness": ROUGHNESS, "renormalization": True})
    assert stress == pytest.approx(-1000.0 * FRICTION_VELOCITY ** 2, rel=0.02)


def test_without_roughness_the_wall_term_is_the_papers():
    # the paper's no-slip pair term with the molecular viscosity alone, nu_i + nu_j = 2 nu,
    # on a uniform flow U against the ghost velocity -U: the share Gamma of the module
    # gives its stress, -rho 2 nu 2 U Gamma, within 2 % (renormalization as above)
    speed = 0.5
    stress = wall_stress({"renormalization": True}, lambda z: np.full_like(z, speed))
    expected = -1000.0 * 2e-6 * 2 * speed * pair_term_share(DX, 1.5 * DX)
    assert stress == pytest.approx(expected, rel=0.02)


def test_a_free_slip_wall_with_roughness_is_a_scene_error():
    with pytest.raises(SceneError, match="wall_slip"):
        channel({"wall_roughness": ROUGHNESS, "wall_slip": "free_slip"})


def test_the_sand_takes_the_stress_the_water_loses():
    # config/scenes/channel_sand_bed.yaml without gravity (no pressure), the sand at rest and
    # the water on the log-law profile above its surface z = 0, the bed function on: the net
    # x-force per unit length on the water is -rho_w u*^2 within 2 % (the renormalization, as
    # for the wall), and the sand takes the opposite force to round-off (1e-9 of it; the
    # rigid bottom under the sand carries none: sand and ghost velocity are both at rest)
    from scoursph.sph.state import PHASE_SEDIMENT, PHASE_WATER
    s, model = model_at_start("channel_sand_bed",
                              ["gravity=[0.0, 0.0]", f"numerics.bed_roughness={ROUGHNESS}"])
    fluid = s.live("kind") == KIND_FLUID
    water = fluid & (s.live("phase") == PHASE_WATER)
    sand = fluid & (s.live("phase") == PHASE_SEDIMENT)
    s.live("u")[water] = log_law(s.live("z")[water])
    s.live("u")[sand] = 0.0
    model.evaluate(s)
    force = s.live("mass") * s.live("ax")
    on_water = float(np.sum(force[water])) / LENGTH
    on_sand = float(np.sum(force[sand])) / LENGTH
    assert on_water == pytest.approx(-1000.0 * FRICTION_VELOCITY ** 2, rel=0.02)
    assert abs(on_water + on_sand) < 1e-9 * abs(on_water)
