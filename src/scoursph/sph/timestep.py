"""Stable time step: the minimum of the acoustic, viscous and body-force limits.

    dt_acoustic = C_cfl h / (c + |v|_max)          (Courant-Friedrichs-Lewy)
    dt_viscous  = C_visc h^2 / nu_max              (explicit diffusion)
    dt_force    = C_force sqrt(h / |a|_max)        (Monaghan 1992)
"""
import math

import numpy as np
from numba import njit, prange

COURANT_VISCOUS = 0.125
COURANT_FORCE = 0.25
LIMIT_NAMES = ("acoustic", "viscous", "force")


@njit(parallel=True, cache=True)
def rate_maxima(n, u, w, ax, az, nu, kind, moving_kind):
    """Largest speed [m/s], acceleration [m/s^2] and viscosity [m^2/s] of moving particles."""
    speed2 = 0.0
    acc2 = 0.0
    visc = 0.0
    for i in prange(n):
        if kind[i] == moving_kind:
            speed2 = max(speed2, u[i] * u[i] + w[i] * w[i])
            acc2 = max(acc2, ax[i] * ax[i] + az[i] * az[i])
            visc = max(visc, nu[i])
    return speed2 ** 0.5, acc2 ** 0.5, visc


def acoustic_time_step(h, sound_speed, courant, max_speed):
    """dt_acoustic = C_cfl h / (c + |v|_max) [s]."""
    return courant * h / (sound_speed + max_speed)


def stable_time_step(h, sound_speed, courant, max_speed, max_acceleration, max_viscosity):
    """Return (dt [s], name of the limiting constraint)."""
    limits = (
        acoustic_time_step(h, sound_speed, courant, max_speed),
        COURANT_VISCOUS * h * h / max_viscosity if max_viscosity > 0.0 else math.inf,
        COURANT_FORCE * math.sqrt(h / max_acceleration) if max_acceleration > 0.0 else math.inf,
    )
    k = min(range(3), key=limits.__getitem__)
    return limits[k], LIMIT_NAMES[k]


def collapse_message(s, dt, limit, reference_dt, reference, moving_kind) -> str:
    """One line naming the limit that collapsed dt and the particle that sets it."""
    n = s.n
    moving = np.flatnonzero(s.kind[:n] == moving_kind)
    measure = {"acoustic": s.u[:n] ** 2 + s.w[:n] ** 2, "viscous": s.nu[:n],
               "force": s.ax[:n] ** 2 + s.az[:n] ** 2}[limit][moving]
    i = moving[int(np.argmax(measure))]
    speed = math.hypot(s.u[i], s.w[i])
    return (f"time step collapsed: dt = {dt:.3g} s ({limit} limit), {dt / reference_dt:.2g} of "
            f"{reference} {reference_dt:.3g} s; set by the particle at x = {s.x[i]:.4f} m, "
            f"z = {s.z[i]:.4f} m (nu = {s.nu[i]:.3g} m^2/s, |v| = {speed:.3g} m/s, "
            f"|a| = {math.hypot(s.ax[i], s.az[i]):.3g} m/s^2)")


@njit(cache=True)
def any_outside(n, x, z, kind, moving_kind, x_min, x_max, z_min, z_max, periodic_x):
    """True if a moving particle lies outside the box (x ignored when periodic in x)."""
    for i in range(n):
        if kind[i] != moving_kind:
            continue
        if z[i] < z_min or z[i] > z_max:
            return True
        if not periodic_x and (x[i] < x_min or x[i] > x_max):
            return True
    return False
