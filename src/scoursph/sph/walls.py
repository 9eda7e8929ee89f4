"""Solid walls from fixed boundary particles (Adami, Hu & Adams 2012, J. Comput. Phys. 231).

Each wall particle w takes the pressure extrapolated from its fluid neighbours f,
    p_w = [sum_f p_f W_wf + (g - a_w) . sum_f rho_f (x_w - x_f) W_wf] / sum_f W_wf,
clamped at zero (walls only push, see ``forces``), and the density that the equation of state
gives for that pressure.

Two ghost velocities extend the fluid velocity v~ (Shepard average around the wall particle)
into the wall, n being the unit vector from the wall particle towards its fluid neighbours:
- the mirror velocity v~ - 2 (v~ . n) n, seen by the continuity equation: it reverses the
  normal component, so fluid approaching a wall is compressed and repelled, and keeps the
  tangential one, so fluid sliding along a wall sees no spurious divergence;
- the stress velocity, seen by the velocity gradient and the viscous term: -v~ for a no-slip
  wall (the velocity vanishes on the wall surface), the mirror velocity for a free-slip wall.
Walls are at rest.
"""
from numba import njit, prange

from .eos import density_from_pressure
from .kernel import wendland_c2
from .neighbours import pair_offset


@njit(parallel=True, cache=True, fastmath=True)
def wall_sweep(active_walls, x, z, u, w, rho, p, rho_ref, neighbours, moving_count, h,
               period_x, gx, gz, sound_speed, slip_sign, clamp_negative, u_grad, w_grad,
               u_mirror, w_mirror):
    """Set pressure, density and ghost velocity of the wall particles ``active_walls`` (those
    with moving neighbours, ``quiet_walls`` for the others).

    slip_sign = -1 for no-slip walls, +1 for free-slip walls. The ghost arrays of moving
    particles are not written: the sweeps read u, w for them. Units: SI. fastmath: 1.7x
    (0.078 -> 0.045 ms, 97k-particle dam break, 2 threads; pressures equal to 5e-16 of the
    largest), since the sums over the few fluid neighbours may then be reordered.
    """
    for a in prange(len(active_walls)):
        i = active_walls[a]
        weight = 0.0
        p_sum = 0.0
        head = 0.0
        u_sum = 0.0
        w_sum = 0.0
        nx = 0.0
        nz = 0.0
        for k in range(moving_count[i]):     # the fluid around it (listed first in its row)
            j = neighbours[i, k]
            dx, dz = pair_offset(x, z, i, j, period_x)
            wij = wendland_c2((dx * dx + dz * dz) ** 0.5, h)
            weight += wij
            p_sum += p[j] * wij
            head += rho[j] * (gx * dx + gz * dz) * wij
            u_sum += u[j] * wij
            w_sum += w[j] * wij
            nx -= dx * wij
            nz -= dz * wij
        if weight > 0.0:
            p_wall = (p_sum + head) / weight
            if clamp_negative:
                p_wall = max(p_wall, 0.0)
            u_mean = u_sum / weight
            w_mean = w_sum / weight
            norm = max((nx * nx + nz * nz) ** 0.5, 1e-300)
            normal = (u_mean * nx + w_mean * nz) / (norm * norm)
            u_mirror[i] = u_mean - 2.0 * normal * nx
            w_mirror[i] = w_mean - 2.0 * normal * nz
            if slip_sign < 0.0:
                u_grad[i] = -u_mean
                w_grad[i] = -w_mean
            else:
                u_grad[i] = u_mirror[i]
                w_grad[i] = w_mirror[i]
        else:
            p_wall = 0.0
            u_grad[i] = 0.0
            w_grad[i] = 0.0
            u_mirror[i] = 0.0
            w_mirror[i] = 0.0
        p[i] = p_wall
        rho[i] = density_from_pressure(p_wall, rho_ref[i], sound_speed)


def quiet_walls(quiet, p, rho, rho_ref, u_grad, w_grad, u_mirror, w_mirror) -> None:
    """Wall particles without moving neighbours (indices ``quiet``): zero pressure,
    reference density, ghost velocities at rest: what ``wall_sweep`` gives a wall particle
    with no fluid within 2h. Set at each neighbour-list rebuild (no fluid can come within 2h
    of a quiet wall before the next one)."""
    p[quiet] = 0.0
    rho[quiet] = rho_ref[quiet]
    for ghost in (u_grad, w_grad, u_mirror, w_mirror):
        ghost[quiet] = 0.0
