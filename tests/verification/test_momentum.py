"""The pair forces conserve total linear momentum to round-off (no walls, no gravity)."""
import numpy as np
import pytest

from scoursph.scene import scene_from_dict
from scoursph.scene.initial import initial_columns
from scoursph.sph.model import Model, state_from_columns


def free_blob(height: float, viscosity: float, numerics: dict | None = None):
    """A gravity-free blob of water 0.2 m wide, dx = 5 mm, no walls. [m, m^2/s]"""
    return scene_from_dict({
        "name": "free_blob", "domain": {"x_min": -0.1, "x_max": 0.3, "z_min": -0.1, "z_max": 0.3},
        "gravity": [0.0, 0.0], "resolution": {"dx": 0.005}, "sound_speed": {"value": 10.0},
        "materials": {"water": {"phase": "water", "density": 1000.0, "viscosity": viscosity}},
        "fluid": [{"material": "water", "rectangle": [0.0, 0.0, 0.2, height],
                   "initial_pressure": "zero"}],
        "numerics": numerics or {},
        "output": {"end_time": 0.01, "interval": 0.01},
    })


@pytest.mark.parametrize("numerics", [None, {"particle_shifting": 4.0,
                                               "shifting_velocity": "none"}],
                         ids=["paper", "shifting_keeps_velocity"])
def test_pair_forces_conserve_momentum(numerics):
    # with particle shifting that keeps each particle's velocity, the step still conserves
    # momentum to round-off (the Taylor correction, shifting_velocity = taylor, does not:
    # 1.5e-4 of sum m |v| here, docs/verification.md)
    scene = free_blob(0.2, 0.0, numerics)
    s = state_from_columns(initial_columns(scene))
    rng = np.random.default_rng(3)
    n = s.n
    s.u[:n] = rng.normal(0, 0.1, n)
    s.w[:n] = rng.normal(0, 0.1, n)
    s.rho[:n] *= 1.0 + rng.uniform(-0.01, 0.01, n)      # pressure differences of +-1000 Pa
    model = Model(scene, s.capacity)
    model.evaluate(s)
    mass = s.live("mass").copy()
    force = np.array([np.dot(mass, s.live("ax")), np.dot(mass, s.live("az"))])
    scale = np.dot(mass, np.hypot(s.live("ax"), s.live("az")))
    # round-off: relative to the sum of force magnitudes, 1e-12
    assert np.abs(force).max() < 1e-12 * scale
    initial = np.array([np.dot(mass, s.live("u")), np.dot(mass, s.live("w"))])
    for _ in range(20):
        model.step(s)
    final = np.array([np.dot(mass, s.live("u")), np.dot(mass, s.live("w"))])
    magnitude = np.dot(mass, np.hypot(s.live("u"), s.live("w")))
    # 20 steps of the two-stage integrator: still round-off (1e-12 of sum m |v|)
    assert np.abs(final - initial).max() < 1e-12 * magnitude


@pytest.mark.parametrize("renormalization", [True, False])
def test_viscous_pair_forces_conserve_momentum_with_renormalization(renormalization):
    # a free blob in a non-linear shear flow with an eddy-like viscosity nu = 0.005 m^2/s,
    # densities perturbed by +-1 %: the viscous pair forces must still cancel. (The one-sided
    # renormalized Laplacian, M_i grad W_ij with V_j, left a net force of -3.9e-3 sum |f| here.)
    scene = free_blob(0.1, 0.005, {"renormalization": renormalization,
                                   "density_diffusion": 0.0, "xsph": 0.0})
    s = state_from_columns(initial_columns(scene))
    n = s.n
    z = s.z[:n]
    s.u[:n] = np.sqrt(z / 0.1) + 0.2 * np.sin(60.0 * z)
    s.rho[:n] *= 1.0 + np.random.default_rng(5).uniform(-0.01, 0.01, n)
    model = Model(scene, s.capacity)
    model.evaluate(s)
    mass = s.live("mass")
    force = np.dot(mass, s.live("ax"))
    scale = np.dot(mass, np.abs(s.live("ax")))
    assert abs(force) < 1e-12 * scale
