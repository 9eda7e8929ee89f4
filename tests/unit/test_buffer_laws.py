"""Control laws of the open boundaries (sph/buffer_laws.py) and the outflow buffer's depth
measure. References: closed-form responses of the laws, closed-form steady states of a
level-pool reach and of a constant backflow, and the depth of a constructed lattice."""
import math

import numpy as np
import pytest

from scoursph.scene import load_scene
from scoursph.sph.buffer_laws import (DEPTH_FILTER_TIME, INLET_RANGE, DepthHold,
                                      regulated_inflow_velocity)
from scoursph.sph.open_boundaries import OutflowBuffer
from scoursph.sph.state import KIND_FLUID, PHASE_WATER

from ..conftest import SCENES

G, H2, Q = 9.81, 0.056, 0.0329            # T21: h2 [m], q [m^2/s] (Table 1, Sect. 3.1)
RHO, U_C, H1 = 1000.0, 0.686, 0.048


def test_proportional_gain_is_the_gravity_wave_discharge():
    """A depth error dh leaves at sqrt(g h2) dh: h2 (u_b - u_strip) = sqrt(g h2) dh at the
    first step (integral still ~0). Tolerance: the integral's share dt / T_reset = 5e-4."""
    hold = DepthHold(H2, G, reset_time=2.0)
    dh = 0.002
    offset = hold.update(H2 + dh, H2, 1e-3)
    assert H2 * offset == pytest.approx(math.sqrt(G * H2) * dh, rel=1e-3)


def test_constant_error_gives_the_closed_form_pi_response():
    """For a constant error e, after t >> DEPTH_FILTER_TIME:
    offset = sqrt(g/h2) (e + e t / T_reset); the filter's residue is e^-10 after 1 s."""
    hold = DepthHold(H2, G, reset_time=2.0)
    error, dt, steps = -0.003, 1e-3, 1000
    for _ in range(steps):
        hold.update(H2 + error, H2, dt)
    expected = math.sqrt(G / H2) * (error + error * steps * dt / 2.0)
    assert hold.offset == pytest.approx(expected, rel=1e-3)
    assert steps * dt >= 10 * DEPTH_FILTER_TIME


def test_offset_is_held_within_half_the_wave_speed_without_wind_up():
    hold = DepthHold(H2, G, reset_time=0.01)
    for _ in range(100):
        hold.update(2.0 * H2, H2, 1e-3)
    assert hold.offset == pytest.approx(0.5 * math.sqrt(G * H2))
    integral = hold.integral
    hold.update(2.0 * H2, H2, 1e-3)
    assert hold.integral == integral


def level_pool(reset_time, u_follow, length=1.2, t_end=60.0, dt=1e-3):
    """A reach of length L fed at q whose outlet moves at u_follow + offset (the law):
    L dh/dt = q - h (u_follow + offset). Returns the depth at t_end [m]."""
    hold, h = DepthHold(H2, G, reset_time), H2
    for _ in range(int(t_end / dt)):
        offset = hold.update(h, H2, dt)
        h += dt * (Q - h * (u_follow + offset)) / length
    return h


def test_integral_brings_a_level_pool_to_h2_and_proportional_alone_to_its_closed_form():
    """The zero-gradient speed is 20 % short of q/h2 (the interior would fill the reach).
    With the integral the depth settles at h2 (tolerance 1e-4 relative); with the integral off
    (T_reset huge) at the root of q = h (u_f + sqrt(g/h2) (h - h2)), within 1e-4."""
    u_follow = 0.8 * Q / H2
    assert level_pool(2.0, u_follow) == pytest.approx(H2, rel=1e-4)
    k = math.sqrt(G / H2)
    b = u_follow - k * H2                                   # k h^2 + b h - q = 0
    root = (-b + math.sqrt(b * b + 4.0 * k * Q)) / (2.0 * k)
    assert level_pool(1e12, u_follow) == pytest.approx(root, rel=1e-4)
    assert root > 1.05 * H2                                  # the offset the integral removes


class Strip:
    """The live arrays the outflow buffer reads: a lattice of depth `depth` over x in
    [x0, x1], bed 0."""

    def __init__(self, dx, depth, x0, x1):
        xs = np.arange(x0 + 0.5 * dx, x1, dx)
        zs = np.arange(0.5 * dx, depth, dx)
        x, z = (a.ravel() for a in np.meshgrid(xs, zs))
        self.arrays = {"x": x, "z": z, "kind": np.full(x.size, KIND_FLUID, np.int8),
                       "phase": np.full(x.size, PHASE_WATER, np.int8)}

    def live(self, name):
        return self.arrays[name]


def test_strip_depth_is_the_lattice_depth():
    """Seven rows of dx = 8 mm: depth 0.056 m, exact (top centre + dx/2) to round-off."""
    scene = load_scene(SCENES / "t21_rigid_flat_bed.yaml", ["resolution.dx=0.008"])
    outlet = OutflowBuffer(scene.config["outflow"][0], scene)
    assert outlet.hold is not None
    assert outlet.strip_depth(Strip(0.008, H2, 0.9, 1.4)) == pytest.approx(H2, abs=1e-12)


def test_inflow_velocity_is_raised_by_the_mass_owed_and_held_in_range():
    """U_b = U_c + D / (rho h1 T): 1.5 kg/m owed over 1 s adds 1.5 / 48 m/s."""
    assert regulated_inflow_velocity(U_C, 1.5, RHO, H1, 1.0) == pytest.approx(U_C + 1.5 / 48.0)
    assert regulated_inflow_velocity(U_C, 1e6, RHO, H1, 1.0) == INLET_RANGE[1] * U_C
    assert regulated_inflow_velocity(U_C, -1e6, RHO, H1, 1.0) == INLET_RANGE[0] * U_C


def test_regulated_inlet_delivers_the_target_net_of_a_steady_backflow():
    """Backflow b = 2 kg/m/s (6 % of rho U_c h1): after t >> T the net rate equals the target
    (1e-6 relative) and the mass still owed is the closed form D = b T."""
    target, back, regulation_time, dt = RHO * U_C * H1, 2.0, 1.0, 1e-3
    entered, deficit, velocity = 0.0, 0.0, U_C
    for step in range(1, 30001):
        entered += RHO * velocity * H1 * dt
        deficit = target * step * dt - (entered - back * step * dt)
        velocity = regulated_inflow_velocity(U_C, deficit, RHO, H1, regulation_time)
    net = RHO * velocity * H1 - back
    assert net == pytest.approx(target, rel=1e-6)
    assert deficit == pytest.approx(back * regulation_time, rel=1e-3)


def sheared_strip_and_buffer(dx, depth, x_out, width, speed_at):
    """A lattice of water over x in [x_out - width, x_out + width], bed 0, with u = speed_at(z)
    upstream of x_out and u = 0 in the buffer; as the arrays outflow_crossings takes."""
    xs = np.arange(x_out - width + 0.5 * dx, x_out + width, dx)
    zs = np.arange(0.5 * dx, depth, dx)
    x, z = (a.ravel() for a in np.meshgrid(xs, zs))
    u = np.where(x < x_out, speed_at(z), 0.0)
    return x, z, u, np.full(x.size, KIND_FLUID, np.int8), np.full(x.size, PHASE_WATER, np.int8)


@pytest.mark.parametrize("profile", ["by_height", "depth_mean"])
def test_the_outflow_buffer_continues_the_strip_velocity_at_each_height(profile):
    """Zero gradient along x (paper Sect. 2): with velocity_profile by_height a buffer
    particle takes the mean u of the strip's water in its layer (one dx above the bed), so a
    linear profile u = 0.3 + 5 z [m/s] passes into the buffer exactly (the lattice rows are
    the layers' centres; round-off); depth_mean gives every buffer particle the strip's depth
    mean, 0.3 + 5 h2/2 (round-off)."""
    from scoursph.sph.open_boundaries import outflow_crossings
    from scoursph.sph.state import KIND_OUTFLOW
    scene = load_scene(SCENES / "t21_rigid_flat_bed.yaml",
                       ["resolution.dx=0.008", f"outflow.0.velocity_profile={profile}"])
    outlet = OutflowBuffer(scene.config["outflow"][0], scene)
    x, z, u, kind, phase = sheared_strip_and_buffer(0.008, H2, outlet.x_out, outlet.width,
                                                    lambda height: 0.3 + 5.0 * height)
    outflow_crossings(x.size, kind, KIND_FLUID, KIND_OUTFLOW, PHASE_WATER, x, z, u, phase,
                      outlet.x_out, outlet.width, outlet.bed, 0.0, outlet.layer)
    in_buffer = kind == KIND_OUTFLOW
    assert in_buffer.sum() == (x >= outlet.x_out).sum() > 0
    expected = 0.3 + 5.0 * (z[in_buffer] if profile == "by_height" else np.mean(z[~in_buffer]))
    assert np.max(np.abs(u[in_buffer] - expected)) < 1e-12
