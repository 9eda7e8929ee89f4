"""Release of a held grain by the impulse of its load (``materials.<sand>.static_release:
impulse``; not in the paper, whose bed is not frozen).

With ``instant`` (the default) the static test of the freezing rule (``rheology``) and the
conveyed row's test along its path (``bed_load``) release a particle at the first evaluation
whose load exceeds the Coulomb limit g' sin phi, however briefly. A grain is not dislodged by
the peak of a force but by its impulse: it must be pushed long enough to leave the pocket the
grains around it form (Diplas et al. 2008, Science 322:717: entrainment under turbulent
fluctuations follows the product of the force's excess and its duration, not its peak;
Valyrakis et al. 2010, J. Geophys. Res. 115:F02006). In this model a single release is also
not harmless: the neighbours of a particle released for one step see their pair rules change
(the bed's normals and the water's continuity over them), and in the periodic channel at
theta = 0.4 one held particle released for one step breaks the whole bed up within 12 steps
(``benchmarks/release_cascade.py``; docs/granular.md, "The seam of the periodic channel,
and the release of a held grain").

With ``impulse`` the held particle is a grain in its pocket. Its load's excess over the limit,
Delta a = |a_load| - a_limit (negative within it), accelerates it, friction stops it:

    v_e <- max(0, v_e + Delta a dt),   s_e <- s_e + v_e dt, and s_e <- 0 when v_e = 0
                                                                  [m/s, m, per step dt],

and it stays held while s_e is below ``release_travel`` = f d50 (f =
``release_travel_grains``, 0.5 by default: the grain lifted by its radius out of its pocket).
Once s_e reaches it the particle is released as with ``instant``, and it keeps v_e and s_e
while it moves: out of its pocket, it is released again at once whenever the rule would hold
it under a load over the limit, until steps within the limit bring v_e back to zero. A
steady excess Delta a releases after t = sqrt(2 f d50 / Delta a): 0.042 s for 1 m/s^2 and
f d50 = 0.9 mm, 0.058 s on a submerged slope of 50 deg (Delta a = g' (sin 50 - sin 41) =
0.54 m/s^2, g' = 4.88 m/s^2); a one-step spike of 30 m/s^2 (dt = 2e-4 s) carries the grain
30 dt^2 = 1.2e-6 m, and the steps within the limit after it stop it again.
"""
from numba import njit, prange


@njit(inline="always", cache=True)
def still_held(travel, travel_limit):
    """Whether a particle whose load exceeds the limit is still held: its accumulated travel
    s_e [m] below the release travel [m] (0 = ``instant``: never)."""
    return travel < travel_limit


@njit(parallel=True, cache=True)
def accumulate_travel(n, excess, frozen, dt, speed, travel):
    """After a step of dt [s], for each held particle (frozen != 0) with the load excess
    [m/s^2] of the step's evaluation (negative within the limit): v_e <- max(0, v_e + excess
    dt) [m/s], s_e <- s_e + v_e dt [m], s_e <- 0 where v_e = 0 (module docstring). A free
    particle (frozen = 0) keeps both: a grain released moves by Eqs. 4-6, and where the rule
    holds it again it is released again at once while its load exceeds the limit, until the
    steps within the limit have stopped it (v_e = 0)."""
    for i in prange(n):
        if frozen[i] == 0:
            continue        # free: out of its pocket, its travel kept until it is stopped
        speed[i] = max(speed[i] + excess[i] * dt, 0.0)
        if speed[i] == 0.0:
            travel[i] = 0.0
        else:
            travel[i] += speed[i] * dt
