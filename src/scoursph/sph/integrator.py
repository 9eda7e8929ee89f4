"""Second-order two-stage explicit (midpoint predictor-corrector) integrator with XSPH.

One step of length dt, with R(.) the rates of the force sweep and v~ the XSPH velocity:
    stage 1:  R^n = R(y^n);  v* = v^n + dt/2 a^n,  x* = x^n + dt/2 v~^n,  rho* = rho^n + dt/2 Drho^n
    stage 2:  R*  = R(y*);   x^{n+1} = x^n + dt v~*,  v^{n+1} = v^n + dt a*,  rho^{n+1} = rho^n + dt Drho*
With numerics.integrator = lagged_predictor, stage 1 reuses the rates of the previous step's
stage 2 (R^{n-1/2} instead of R^n; the first step evaluates them): one evaluation per step, as
PySPH's PECIntegrator, at the price of a predictor that lags by half a step. A particle that
entered the flow since the last evaluation has no such rates and takes zero ones for stage 1
(``hold_entrants``): it keeps its buffer's motion for that half step. It is there for a
like-for-like speed comparison (benchmarks/peer_pysph.py); the paper's method is two_stage.
Only fluid particles move; walls stay where they are, and so do frozen particles (``frozen``
= 1), whose velocity is held at zero while their density keeps evolving (the conveyed surface layer,
frozen = 2, is then moved by ``bed_load``).
"""
from numba import njit, prange


@njit(inline="always", cache=True)
def wrap_into_period(x, x_min, period_x):
    """x moved by one period into [x_min, x_min + period_x) if periodic (period_x > 0). [m]"""
    if period_x > 0.0:
        if x < x_min:
            return x + period_x
        if x >= x_min + period_x:
            return x - period_x
    return x


@njit(parallel=True, cache=True)
def save_step_start(n, x, z, u, w, rho, x_old, z_old, u_old, w_old, rho_old):
    for i in prange(n):
        x_old[i] = x[i]
        z_old[i] = z[i]
        u_old[i] = u[i]
        w_old[i] = w[i]
        rho_old[i] = rho[i]


@njit(parallel=True, cache=True)
def advance_from_step_start(n, fraction_dt, kind, moving_kind, frozen, x, z, u, w, rho,
                            x_old, z_old, u_old, w_old, rho_old,
                            ax, az, drho, xsph_u, xsph_w, x_min, period_x):
    """y = y^n + fraction_dt * R for moving particles; positions advance with v + XSPH.

    The position update uses the current velocity (v^n in stage 1, v* in stage 2) before
    the velocity itself is updated. Positions wrap into [x_min, x_min + period_x) if periodic.
    """
    for i in prange(n):
        if kind[i] != moving_kind:
            continue
        if frozen[i]:
            # held in place (unyielded sediment; a conveyed one, frozen = 2, is moved by
            # ``bed_load.advance_conveyed``): at rest, density still evolves
            u[i] = 0.0
            w[i] = 0.0
            rho[i] = rho_old[i] + fraction_dt * drho[i]
            continue
        x[i] = wrap_into_period(x_old[i] + fraction_dt * (u[i] + xsph_u[i]), x_min, period_x)
        z[i] = z_old[i] + fraction_dt * (w[i] + xsph_w[i])
        u[i] = u_old[i] + fraction_dt * ax[i]
        w[i] = w_old[i] + fraction_dt * az[i]
        rho[i] = rho_old[i] + fraction_dt * drho[i]


@njit(parallel=True, cache=True)
def hold_entrants(n, kind, moving_kind, fluid_at_rates, ax, az, drho, xsph_u, xsph_w, dk,
                  deps, wall_y):
    """Zero stage-1 rates for the moving particles that were not moving ones at the last
    evaluation (fluid_at_rates = 0: an inflow particle released since; the lagged
    predictor): velocity, density, k and eps unchanged and the position advanced at the
    velocity the buffer gave it, as the buffer moved it; and no wall distance (wall_y =
    1e300, the eps floor's 'no wall') until stage 2 evaluates it. (It is not held: ``frozen``
    starts at 0 for an appended particle and is set for bed sediment only.)"""
    for i in prange(n):
        if kind[i] == moving_kind and fluid_at_rates[i] == 0:
            ax[i] = 0.0
            az[i] = 0.0
            drho[i] = 0.0
            xsph_u[i] = 0.0
            xsph_w[i] = 0.0
            dk[i] = 0.0
            deps[i] = 0.0
            wall_y[i] = 1.0e300
