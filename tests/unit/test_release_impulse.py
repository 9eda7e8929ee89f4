"""Release of a held grain by the impulse of its load (materials.<sand>.static_release:
impulse, sph/release_impulse.py): the travel s_e = double integral of the load's excess
releases a steadily overloaded particle at t = sqrt(2 s_lim / Delta a) (the kinematics of
uniform acceleration), a one-step spike does not, and a grain that friction brings back to rest
starts afresh."""
import numpy as np

from scoursph.sph import rheology
from scoursph.sph.release_impulse import accumulate_travel

C2, LIMIT = 0.6, 3.0                 # the bed's concentration threshold, g' sin phi [m/s^2]


def instant(n):
    """The release arguments (travel, travel_limit, excess) of the compiled tests for
    static_release: instant."""
    return np.zeros(n), 0.0, np.zeros(n)


def freeze(ax, travel, travel_limit):
    """The freezing rule for bed particles held by the flow under loads ax [m/s^2]."""
    n = len(ax)
    ones = np.ones(n, dtype=np.int8)
    frozen, excess = np.zeros(n, dtype=np.int8), np.full(n, np.nan)
    rheology.freeze_unyielded(n, np.zeros(n, dtype=np.int8), 0, ones, 1, np.ones(n), C2, ones,
                              np.asarray(ax, float), np.zeros(n), LIMIT, np.zeros(n),
                              np.zeros(n), frozen, np.asarray(travel, float), travel_limit,
                              excess)
    return frozen, excess


def test_an_overloaded_particle_is_held_until_its_travel_reaches_the_limit():
    frozen, excess = freeze([2.0, 3.5, 3.5, 3.5], [0.0, 0.0, 8.9e-4, 9.0e-4], 9.0e-4)
    assert list(frozen) == [1, 1, 1, 0]
    np.testing.assert_allclose(excess, [-1.0, 0.5, 0.5, 0.5], rtol=1e-12)
    # instant (travel limit 0): the first evaluation over the limit releases
    frozen, _ = freeze([2.0, 3.5], [0.0, 0.0], 0.0)
    assert list(frozen) == [1, 0]


def release_time(excess_of_step, dt, travel_limit):
    """Time [s] at which a particle under the excess excess_of_step(t) [m/s^2] is released."""
    speed, travel = np.zeros(1), np.zeros(1)
    t = 0.0
    while t < 10.0:
        frozen, excess = freeze([LIMIT + excess_of_step(t)], travel, travel_limit)
        if frozen[0] == 0:
            return t
        accumulate_travel(1, excess, frozen, dt, speed, travel)
        t += dt
    return np.inf


def test_a_steady_excess_releases_at_the_time_of_uniform_acceleration():
    # Delta a = 0.54 m/s^2 (a 50 deg slope over phi = 41 deg) and s_lim = 0.9 mm:
    # t = sqrt(2 s_lim / Delta a) = 0.0577 s; the discrete sum is within one step of it
    dt = 2e-4
    t = release_time(lambda t: 0.54, dt, 9e-4)
    assert abs(t - np.sqrt(2 * 9e-4 / 0.54)) <= 1.5 * dt


def test_a_one_step_spike_does_not_release_and_a_grain_brought_to_rest_starts_afresh():
    dt = 2e-4
    # 30 m/s^2 for one step in every 100: each spike carries the particle 30 dt^2 = 1.2e-6 m
    # (far below 0.9 mm) and the steps between, 0.5 m/s^2 within the limit, stop it within
    # 60 steps: never released
    assert release_time(lambda t: 30.0 if int(round(t / dt)) % 100 == 0 else -0.5, dt,
                        9e-4) == np.inf
    # friction stops it: a step within the limit that brings v_e to zero resets s_e
    speed, travel = np.array([1e-4]), np.array([1e-4])
    accumulate_travel(1, np.array([-1.0]), np.array([1], np.int8), dt, speed, travel)
    assert speed[0] == 0.0 and travel[0] == 0.0
    # one that only slows it keeps the travel and adds the step's
    speed, travel = np.array([1e-3]), np.array([1e-4])
    accumulate_travel(1, np.array([-1.0]), np.array([1], np.int8), dt, speed, travel)
    assert abs(speed[0] - 8e-4) < 1e-15 and abs(travel[0] - (1e-4 + 8e-4 * dt)) < 1e-15
    # a released particle (frozen = 0) keeps both: held again under a load over the limit,
    # it is released again at once
    speed, travel = np.array([1e-2]), np.array([1e-3])
    accumulate_travel(1, np.array([2.0]), np.array([0], np.int8), dt, speed, travel)
    assert speed[0] == 1e-2 and travel[0] == 1e-3
    frozen, _ = freeze([LIMIT + 0.1], travel, 9e-4)
    assert frozen[0] == 0
