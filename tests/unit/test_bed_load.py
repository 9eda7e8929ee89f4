"""Bed load of the surface layer (sph/bed_load.py, surface_transport: bed_load): the law, the
speed that gives one particle row the law's flux at any dx, which particles are conveyed, and
how they move."""
import math

import numpy as np
import pytest

from scoursph.scene import SceneError, load_scene
from scoursph.sph import bed_load
from scoursph.sph.neighbours import (allocate_bins, allocate_neighbour_table,
                                     build_neighbour_list)

from ..conftest import SCENES
from .test_release_impulse import instant

G = 9.81
D50 = 0.0018


@pytest.mark.parametrize("law, theta, expected", [
    # Wong & Parker 2006, eq. 20: q* = 3.97 (theta - 0.0495)^1.5
    ("wong_parker", 0.1, 3.97 * 0.0505 ** 1.5),
    ("wong_parker", 0.4, 3.97 * 0.3505 ** 1.5),
    ("wong_parker", 0.049, 0.0),
    # Meyer-Peter & Mueller 1948: q* = 8 (theta - 0.047)^1.5
    ("meyer_peter_mueller", 0.2, 8.0 * 0.153 ** 1.5),
    ("meyer_peter_mueller", 0.02, 0.0),
])
def test_bed_load_number_is_the_published_law(law, theta, expected):
    coefficient, critical = bed_load.LAWS[law]
    assert bed_load.bed_load_number(theta, coefficient, critical) == pytest.approx(expected,
                                                                                  rel=1e-12)


@pytest.mark.parametrize("dx", [0.0025, 0.005, 0.0125])
def test_one_conveyed_row_carries_the_law_flux_whatever_dx(dx):
    # a row of particles of bulk volume dx^2, spacing dx, moving at u_b: grain flux per unit
    # width (1 - n) dx u_b, n = (2650 - 1990) / 1650 = 0.4; per unit q* it must be the
    # Einstein scale sqrt((s - 1) g d50^3) = sqrt(1.65 9.81 0.0018^3) = 3.07e-4 m^2/s
    scale = bed_load.speed_scale(2650.0, 1000.0, 1990.0, (0.0, -G), D50, dx)
    assert (1.0 - 0.4) * dx * scale == pytest.approx(math.sqrt(1.65 * G * D50 ** 3), rel=1e-12)


def test_released_surface_particles_are_conveyed_while_their_path_is_inside_the_cone():
    # seven bed particles: 0 below the surface layer (not wet_surface; the freezing rule's
    # state, 1, stays), 1 held by the Shields test (stress below tau_c; the freezing rule's
    # state from the full static test, here 0, stays), 2 released with |a . e| inside the
    # static limit, 3 released with it outside, 4 released at theta = 0.048, above the Shields
    # test's 0.047 and below Wong & Parker's 0.0495 (conveyed at zero speed), 5 released with
    # |a| beyond the limit but normal to its path e, 6 released under water at rest (no path)
    critical = 0.047 * 1650.0 * G * D50
    to_shields = 1.0 / (1650.0 * G * D50)
    wet = np.array([0, 1, 1, 1, 1, 1, 1], dtype=np.int8)
    stress = np.array([0.0, 0.03, 0.2, 0.2, 0.048, 0.2, 0.2]) / to_shields
    frozen = np.array([1, 0, 0, 0, 0, 0, 0], dtype=np.int8)
    limit = 3.0
    ax = np.array([0.0, 0.5, 2.0, 3.5, 0.0, 0.5, 0.0])
    az = np.array([0.0, -4.0, -2.0, -0.5, 0.0, -4.0, 0.0])
    flow_u, flow_w = np.full(7, 0.3), np.full(7, 0.04)
    flow_u[6] = flow_w[6] = 0.0
    speed_of_water = math.hypot(0.3, 0.04)
    along = np.abs(ax * 0.3 + az * 0.04) / speed_of_water
    assert along[2] < limit < along[3] and along[5] < limit < math.hypot(0.5, 4.0)
    scale = bed_load.speed_scale(2650.0, 1000.0, 1990.0, (0.0, -G), D50, 0.01)
    convey_u, convey_w = np.full(7, 9.0), np.full(7, 9.0)
    coefficient, theta_c = bed_load.LAWS["wong_parker"]
    no_normal = np.zeros(7)
    conveyed = bed_load.convey_released_surface(
        7, wet, stress, critical, ax, az, limit, flow_u, flow_w, to_shields, coefficient,
        theta_c, scale, no_normal, no_normal, frozen, convey_u, convey_w, None, *instant(7))
    assert list(frozen) == [1, 0, 2, 0, 2, 2, 0] and conveyed == 3
    speed = scale * 3.97 * (0.2 - 0.0495) ** 1.5
    for i in (2, 5):
        assert convey_u[i] == pytest.approx(speed * 0.3 / speed_of_water, rel=1e-9)
        assert convey_w[i] == pytest.approx(speed * 0.04 / speed_of_water, rel=1e-9)
    others = [0, 1, 3, 4, 6]
    assert np.all(convey_u[others] == 0.0) and np.all(convey_w[others] == 0.0)


def test_conveyed_path_on_the_bed_tangent():
    # conveyed_path: bed_tangent. Three released particles at theta = 0.2 under water moving
    # at (0.3, 0.04) m/s: on a flat bed (n = +z) the path is horizontal at the law's speed; on
    # a bed sloping down at 10 deg it follows the slope; with the water moving along n alone
    # nothing is conveyed (the freezing rule's state, 0, stays).
    critical = 0.047 * 1650.0 * G * D50
    to_shields = 1.0 / (1650.0 * G * D50)
    wet = np.ones(3, dtype=np.int8)
    stress = np.full(3, 0.2) / to_shields
    slope = math.radians(10.0)
    normal_x = np.array([0.0, math.sin(slope), 0.0])
    normal_z = np.array([1.0, math.cos(slope), 1.0])
    flow_u = np.array([0.3, 0.3, 0.0])
    flow_w = np.array([0.04, 0.04, 0.5])
    frozen = np.zeros(3, dtype=np.int8)
    convey_u, convey_w = np.zeros(3), np.zeros(3)
    scale = bed_load.speed_scale(2650.0, 1000.0, 1990.0, (0.0, -G), D50, 0.01)
    coefficient, theta_c = bed_load.LAWS["wong_parker"]
    conveyed = bed_load.convey_released_surface(
        3, wet, stress, critical, np.zeros(3), np.zeros(3), 3.0, flow_u, flow_w, to_shields,
        coefficient, theta_c, scale, normal_x, normal_z, frozen, convey_u, convey_w, None,
        *instant(3))
    speed = scale * 3.97 * (0.2 - 0.0495) ** 1.5
    assert conveyed == 2 and list(frozen) == [2, 2, 0]
    assert convey_u[0] == pytest.approx(speed, rel=1e-12) and convey_w[0] == 0.0
    assert convey_u[1] == pytest.approx(speed * math.cos(slope), rel=1e-12)
    assert convey_w[1] == pytest.approx(-speed * math.sin(slope), rel=1e-12)
    assert convey_u[2] == 0.0 and convey_w[2] == 0.0


def relaxed_numbers(theta, flow_u, length, period_x=0.0, bin_width=0.01):
    """relaxed_bed_load_number for one wet-surface particle per column of bin_width, at the
    Shields numbers ``theta`` and the mean flows ``flow_u``, columns from x = 0."""
    columns = len(theta)
    x = (np.arange(columns) + 0.5) * bin_width
    to_shields = 1.0 / (1650.0 * G * D50)
    stress = np.asarray(theta, dtype=float) / to_shields
    coefficient, theta_c = bed_load.LAWS["wong_parker"]
    out = np.full(columns, -1.0)
    bed_load.relaxed_bed_load_number(
        columns, x, np.ones(columns, dtype=np.int8), stress, np.asarray(flow_u, dtype=float),
        to_shields, coefficient, theta_c, 0.0, bin_width, length, period_x,
        *(np.zeros(columns) for _ in range(5)), out)
    return out, np.array([bed_load.bed_load_number(t, coefficient, theta_c) for t in theta])


def test_the_saturation_length_relaxes_the_flux_along_the_flow():
    # a uniform stress over a bed entered by clear water at x = 0: q* = q*_eq (1 - exp(-x/L))
    # at the columns' downstream ends, x = (b + 1) dx (the exact solution of L dq/dx = q_eq -
    # q from q = 0); to round-off
    length, width, columns = 0.0105, 0.01, 12
    relaxed, equilibrium = relaxed_numbers([0.2] * columns, [0.3] * columns, length)
    ends = (np.arange(columns) + 1) * width
    np.testing.assert_allclose(relaxed, equilibrium * (1.0 - np.exp(-ends / length)),
                               rtol=1e-12)
    # flow towards -x: the same relaxation from the +x end
    reverse, _ = relaxed_numbers([0.2] * columns, [-0.3] * columns, length)
    np.testing.assert_allclose(reverse, relaxed[::-1], rtol=1e-12)
    # periodic and uniform: no entry, the flux is the law's everywhere (1e-12)
    periodic, _ = relaxed_numbers([0.2] * columns, [0.3] * columns, length,
                                  period_x=columns * width)
    np.testing.assert_allclose(periodic, equilibrium, rtol=1e-12)
    # a step of the stress in a periodic bed: the periodic solution, against the same
    # recursion iterated round the period until it no longer changes (1e-12), lags the
    # step and reaches the law's value downstream of it (within 1e-3 of it 26 L past it)
    theta = [0.1] * 6 + [0.3] * 30
    step, law = relaxed_numbers(theta, [0.3] * 36, length, period_x=36 * width)
    keep, carried = math.exp(-width / length), 0.0
    for _ in range(50):
        iterated = []
        for q_eq in law:
            carried = q_eq + (carried - q_eq) * keep
            iterated.append(carried)
    np.testing.assert_allclose(step, iterated, rtol=1e-12)
    assert law[0] < step[6] < law[6] and abs(step[-1] / law[-1] - 1.0) < 1e-3


def test_the_saturation_length_without_bed_load_is_refused():
    with pytest.raises(SceneError, match=r"'materials\.sand\.saturation_length' > 0 needs "
                                         r"'materials\.sand\.surface_transport' = 'bed_load'"):
        load_scene(SCENES / "sediment_bed_still_water.yaml",
                   ["materials.sand.saturation_length=0.01"])


def test_conveyed_particles_move_at_their_speed_and_wrap_the_period():
    frozen = np.array([2, 1, 0, 2], dtype=np.int8)
    x_old, z_old = np.array([0.10, 0.2, 0.3, 0.599]), np.array([0.0, 0.0, 0.0, 0.01])
    x, z = np.full(4, -1.0), np.full(4, -1.0)
    convey_u, convey_w = np.array([0.01, 0.0, 0.0, 0.02]), np.array([0.002, 0.0, 0.0, 0.0])
    u, w = np.zeros(4), np.zeros(4)
    for carry in (0, 1):
        bed_load.advance_conveyed(4, frozen, x, z, x_old, z_old, convey_u, convey_w, 0.1, 0.0,
                                  0.6, carry, u, w)
        assert x[0] == pytest.approx(0.101) and z[0] == pytest.approx(0.0002)
        assert x[3] == pytest.approx(0.001) and z[3] == 0.01
        assert x[1] == -1.0 and x[2] == -1.0      # the others are the integrator's
        # conveyed_velocity: zero leaves every velocity at the integrator's zero; conveying
        # gives the conveyed particles their conveying velocity, and only them
        expected_u = convey_u * (frozen == 2) * carry
        expected_w = convey_w * (frozen == 2) * carry
        assert np.array_equal(u, expected_u) and np.array_equal(w, expected_w)


@pytest.mark.parametrize("key, value", [("conveyed_velocity", "conveying"),
                                        ("conveyed_path", "held_bed_tangent")])
def test_the_conveyed_row_options_without_bed_load_are_refused(key, value):
    with pytest.raises(SceneError, match=rf"'materials\.sand\.{key}' = '{value}' "
                                         r"needs 'materials\.sand\.surface_transport' = "
                                         r"'bed_load'"):
        load_scene(SCENES / "sediment_bed_still_water.yaml", [f"materials.sand.{key}={value}"])


def test_bed_load_without_the_shields_test_is_refused():
    with pytest.raises(SceneError, match=r"'materials\.sand\.surface_transport' = 'bed_load' "
                                         r"needs .*freeze_flow_test' = 'shields'"):
        load_scene(SCENES / "sediment_bed_still_water.yaml",
                   ["materials.sand.surface_transport=bed_load",
                    "materials.sand.freeze_flow_test=strain_rate"])


# --- the conveyed row's spreading (materials.<sand>.conveyed_spreading) ----------------------

ROW_DX, ROW_H, ROW_N = 0.01, 0.015, 40
PERIOD = ROW_N * ROW_DX


def conveyed_row_over_held_row(displacement):
    """A periodic row of ROW_N conveyed particles (frozen = 2) at z = 0, spacing ROW_DX, each
    displaced along x by ``displacement`` [m], over a held row (frozen = 1) at z = -ROW_DX;
    the neighbour lists within 2h."""
    lattice = (np.arange(ROW_N) + 0.5) * ROW_DX
    x = np.concatenate([(lattice + displacement) % PERIOD, lattice])
    z = np.concatenate([np.zeros(ROW_N), np.full(ROW_N, -ROW_DX)])
    frozen = np.concatenate([np.full(ROW_N, 2), np.ones(ROW_N)]).astype(np.int8)
    n = len(x)
    nb, cnt, moving = allocate_neighbour_table(n, 40)
    ncx = int(PERIOD / (2 * ROW_H))
    build_neighbour_list(x, z + 2 * ROW_DX, np.zeros(n, np.int8), 1, n, 0.0, 0.0,
                         PERIOD / ncx, 2 * ROW_H, ncx, 2, 2 * ROW_H, PERIOD, nb, cnt, moving,
                         allocate_bins(n, ncx, 2))
    return x, z, frozen, nb, cnt


def spread(x, z, frozen, nb, cnt, coefficient, speed=0.03):
    """The spread speeds of the top row; the bed normal (0, 1), every particle sediment."""
    n = len(x)
    convey_u = np.where(frozen == 2, speed, 0.0)
    convey_w = np.zeros(n)
    bed_load.spread_conveyed_row(n, frozen, x, z, np.ones(n, np.int8), 1, nb, cnt, ROW_H,
                                 PERIOD, ROW_DX, coefficient, np.zeros(n), np.ones(n),
                                 convey_u, convey_w)
    return convey_u[:ROW_N], convey_w[:ROW_N]


def test_a_uniform_conveyed_row_keeps_the_law_speed():
    # grad C . e vanishes on a uniform row by symmetry: the law's speed to round-off, and the
    # held row below (not conveyed) takes no part
    u, w = spread(*conveyed_row_over_held_row(np.full(ROW_N, 0.3 * ROW_DX)), coefficient=16.0)
    assert np.max(np.abs(u - 0.03)) < 1e-15 and np.all(w == 0.0)


def test_the_end_of_a_conveyed_stretch_beside_held_particles_of_its_row_keeps_the_law_speed():
    # the row's particles 20-39 held (frozen = 1): they count in the row's concentration, so
    # the conveyed particles beside them see the uniform lattice, not a gap
    x, z, frozen, nb, cnt = conveyed_row_over_held_row(np.zeros(ROW_N))
    frozen[20:ROW_N] = 1
    u, _ = spread(x, z, frozen, nb, cnt, coefficient=16.0)
    assert np.max(np.abs(u[:20] - 0.03)) < 1e-15 and np.all(u[20:] == 0.0)


def test_the_spreading_slows_a_particle_that_closes_on_the_one_ahead_and_keeps_the_flux():
    # particle 10 moved 0.1 dx downstream: nearer 11, farther from 9. It slows, 11 and 9
    # speed up; the pair corrections are equal and opposite (grad W_ij = -grad W_ji), so the
    # row's total flux is the uniform row's to round-off
    displacement = np.zeros(ROW_N)
    displacement[10] = 0.1 * ROW_DX
    u, _ = spread(*conveyed_row_over_held_row(displacement), coefficient=16.0)
    assert u[10] < 0.03 < min(u[9], u[11])
    assert abs(u.sum() - ROW_N * 0.03) < 1e-14 * ROW_N
    untouched, _ = spread(*conveyed_row_over_held_row(displacement), coefficient=0.0)
    assert np.all(untouched == 0.03)


def test_the_spreading_damps_a_spacing_wave_and_keeps_the_mean_speed():
    # a sinusoidal displacement of 0.01 dx, mode 8 of 40 (5 dx, the wavelength that grew in
    # the periodic channel at theta = 0.4, where it grew by 1.6 decades per second): moved at
    # the spread speeds for 1 s in steps of 1e-3 s it decays faster than that growth (about
    # 15 decades here), while the row's mean speed stays 0.03 m/s (the law's flux)
    lattice = (np.arange(ROW_N) + 0.5) * ROW_DX
    displacement = 0.01 * ROW_DX * np.sin(2 * np.pi * 8 * lattice / PERIOD)
    start = np.std(displacement)
    mean_speeds = []
    for _ in range(1000):
        u, _ = spread(*conveyed_row_over_held_row(displacement), coefficient=16.0)
        mean_speeds.append(u.mean())
        displacement = displacement + 1e-3 * (u - 0.03)
    assert np.std(displacement) < 10.0 ** -1.6 * start
    assert max(abs(s - 0.03) for s in mean_speeds) < 1e-15


def test_the_spreading_without_the_bed_normals_is_refused():
    with pytest.raises(SceneError, match=r"'materials\.sand\.conveyed_spreading' > 0 needs "
                                         r".*'numerics\.bed_continuity' = 'normal'"):
        load_scene(SCENES / "t21_scour.yaml", ["materials.sand.conveyed_spreading=16",
                                               "numerics.bed_continuity=full"])


@pytest.mark.parametrize("setting, key", [
    ("materials.sand.conveyed_path=bed_tangent", r"'materials\.sand\.conveyed_path' = "
                                                 r"'bed_tangent' needs"),
    ("materials.sand.static_test=bed_contact", r"'materials\.sand\.static_test' = "
                                               r"'bed_contact' needs")])
def test_the_bed_normal_options_without_the_bed_normals_are_refused(setting, key):
    with pytest.raises(SceneError, match=key + r".*'numerics\.bed_continuity' = 'normal'"):
        load_scene(SCENES / "t21_scour.yaml", [setting, "materials.sand.conveyed_spreading=0",
                                               "numerics.bed_continuity=full"])


def test_the_conveyed_path_follows_the_flat_bed_beneath_the_row_in_the_channel():
    # conveyed_path: held_bed_tangent in the periodic channel at theta = 0.1 (dx = 12.5 mm,
    # T21's bed set): the normals of the bed beneath the conveyed row are the flat bed's,
    # (0, 1) within the held lattice's ripple of 1e-4 (3.4e-5 here after 40 steps), and the
    # row moves along x within the same 1e-4 (|w_b| <= 1e-4 u_b), where along the water's
    # direction (conveyed_path: flow) it moves up or down with it (|w_b| / u_b up to 1.5e-3).
    from scoursph.run import prepare
    settings = ["numerics.bed_roughness=0.0045", "numerics.pair_contact=0.01",
                "numerics.pressure_term=colagrossi_landrini", "numerics.continuity=volume",
                "numerics.bed_continuity=normal", "materials.sand.freeze_flow_test=shields",
                "materials.sand.density_rule=summation",
                "materials.sand.density_relaxation_time=1.0",
                "materials.sand.surface_transport=bed_load",
                "materials.sand.conveyed_spreading=16", "materials.sand.static_test=bed_contact",
                "materials.sand.conveyed_path=held_bed_tangent"]
    state, model = prepare(load_scene(SCENES / "channel_sand_bed.yaml", settings))
    model.evaluate(state)
    for _ in range(40):
        model.step(state)
    conveyed = state.frozen[:state.n] == bed_load.CONVEYED
    assert conveyed.sum() == 32                      # the whole top row of the 0.4 m channel
    granular = next(c for c in model.components if hasattr(c, "path_normals"))
    normal_x, normal_z = (a[:state.n][conveyed] for a in granular.path_normals)
    assert np.max(np.abs(normal_x)) < 1e-4 and np.min(normal_z) > 1.0 - 1e-8
    u_b, w_b = state.convey_u[:state.n][conveyed], state.convey_w[:state.n][conveyed]
    assert np.all(u_b > 0.0) and np.all(np.abs(w_b) <= 1e-4 * u_b)
