"""Particle shifting (numerics.particle_shifting; not in the paper's scheme, off by default).

Without it, two particles of the paper's scheme that come closer than about dx / 2 stay
together: the Wendland C2 gradient dW/dr vanishes at r = 0, so the pressure term of the pair
tends to zero as they meet. In T21 such clumps form in the jet and sink through the frozen bed
(docs/t21_scour.md, "Clumped particles"). Shifting moves each water particle a little down
the gradient of the particle concentration at the end of a step (Fickian shifting, Lind et
al. 2012, J. Comput. Phys. 231:1499, with the anti-clumping weight of their Eq. 15, and the
WCSPH diffusion coefficient of Sun et al. 2017, Comput. Phys. Commun. 211:1):

    grad C_i = dx^2 sum_j (1 + R (W_ij / W(dx))^4) grad W_ij,      R = 0.2
    delta r_i = -A h U dt grad C_i,   |delta r_i| <= MAX_SHIFT_IN_DX dx

over every neighbour, A = numerics.particle_shifting [-], U the largest fluid speed of the
step [m/s], dt the step [s]; A = 4 is Sun et al.'s CFL Ma (2h)^2 with dt = CFL h / c. C is
the number density times the lattice volume dx^2, not sum_j (m_j / rho_j) W_ij, so that it
measures the particles' spacing alone (the sand's m / rho differs from the water's by its
compression, 3-4 % in the periodic channel, whose sand equation of state is soft). The
velocity is carried to the new position to first order, v_i += (delta r_i . grad) v_i, with
the renormalized velocity gradient of the step's last evaluation (Lind et al. Eq. 16;
numerics.shifting_velocity = taylor), or kept (none, as DualSPHysics's shifting does). Mass
is untouched; momentum is conserved to round-off when the velocity is kept, and only to
first order by the Taylor correction.

Where it does not shift, and why (each measured):
- **Free surface.** grad C points into the fluid and would push the surface out. A particle
  whose kernel sum dx^2 sum_j W_ij is below SURFACE_KERNEL_SUM is a surface particle (0.75 on
  a flat surface, 1.005 inside, at h = 1.5 dx); it, and every particle within 2h of one,
  keeps only the part of its shift normal to the plain grad C (Sun et al.'s near-surface
  band).
- **Beside a wall** (a wall particle within 2h): no shift, as DualSPHysics's "no shifting
  near boundaries". A wall that rises above the water hides the surface beside it from the
  kernel sum, and a corner has no direction along both walls. On the dam break at a/40,
  with walls in the surface test, the water by the back wall was shifted up the wall at
  0.1 dx per step and the run failed at t = 0.048 s; with walls left out of it, the water in
  the bottom corner was shifted into the bed at 1e-3 dx per step. (Both measured before the
  cache guard of ``compiled_cache``; the dam break has no turbulence model.)
- **Beside the other phase** (a sand particle within 2h of a water particle): no shift. The
  pressure term of a water-sand pair leaves a gap at the interface in which the two sides are
  in equilibrium; shifting the water back across it at every step made the pair force push
  the sand down for good. In the periodic channel (theta = 0.02, dx = 12.5 mm) with the
  interface water shifted, the first water row was shifted 0.0037 dx down at every step while
  its velocity carried it up as much, and the four sand rows were squeezed into the bottom
  12.5 mm in 10 s (the same again with a cleared cache: all 128 sand particles in the
  bottom 12.5 mm at 40 s).
- **Sediment, walls and buffers** never shift (``Model.shift_particles``). A shifted grain
  would move at a rate set by the flow's fastest particle, whatever Eq. 6 says. (One T21 run
  at dx = 12.5 mm that shifted the unfrozen sand too, with an earlier form that kept walls in
  the surface test, went unstable at t = 9.8 s at the end sill's crest, sand at -55 kPa;
  which of the two caused it was not separated, and it ran before the cache guard.)
"""
import math

from numba import njit, prange

from .forces import pair_kernel
from .kernel import wendland_c2
from .neighbours import pair_offset

ANTI_CLUMPING_WEIGHT = 0.2      # R of Lind et al. (2012), Eq. 15, with exponent 4
SURFACE_KERNEL_SUM = 0.85       # 0.75 on a flat surface, 0.986 one row below, 1.005 inside
MAX_SHIFT_IN_DX = 0.1           # the largest shift of one step, in dx


@njit(parallel=True, cache=True)
def shift_particles(ids, x, z, u, w, phase, neighbours, count, moving_count, h, x_min,
                    period_x, dx, diffusion, dudx, dudz, dwdx, dwdz, correct_velocity, work,
                    surface):
    """Shift the particles ``ids`` (unsigned) by -diffusion grad C [m], diffusion = A h U dt
    [m^2], capped and restricted near the free surface as the module says; with
    correct_velocity, carry u, w along with the velocity gradient.

    moving_count: the number of non-wall neighbours at the head of each row (``neighbours``);
    a particle with a wall neighbour, or one of another phase, within 2h is not shifted.
    work: float array (4, capacity) for the shift and the unit normal of each particle;
    surface: int8 array (capacity) for the surface flags. All shifts are found before any
    particle moves, so the result does not depend on the order of the particles."""
    w_dx = wendland_c2(dx, h)
    max_shift = MAX_SHIFT_IN_DX * dx
    volume = dx * dx            # the lattice's: C measures the particles' spacing
    for i in prange(len(surface)):
        surface[i] = 0
    for a in prange(len(ids)):
        i = ids[a]
        gx = 0.0
        gz = 0.0
        plain_x = 0.0
        plain_z = 0.0
        kernel_sum = volume * wendland_c2(0.0, h)
        beside_boundary = False
        for k in range(count[i]):
            j = neighbours[i, k]
            _, _, _, r, _, grad_x, grad_z = pair_kernel(x, z, i, j, period_x, h)
            wij = wendland_c2(r, h)
            ratio = wij / w_dx
            weight = volume * (1.0 + ANTI_CLUMPING_WEIGHT * ratio * ratio * ratio * ratio)
            gx += weight * grad_x
            gz += weight * grad_z
            plain_x += volume * grad_x
            plain_z += volume * grad_z
            kernel_sum += volume * wij
            # wall neighbours come last in the row
            if wij > 0.0 and (k >= moving_count[i] or phase[j] != phase[i]):
                beside_boundary = True
        work[0, i] = 0.0 if beside_boundary else -diffusion * gx
        work[1, i] = 0.0 if beside_boundary else -diffusion * gz
        norm = math.sqrt(plain_x * plain_x + plain_z * plain_z)
        work[2, i] = plain_x / norm if norm > 0.0 else 0.0
        work[3, i] = plain_z / norm if norm > 0.0 else 0.0
        if kernel_sum < SURFACE_KERNEL_SUM:
            surface[i] = 1
    support = 2.0 * h
    for a in prange(len(ids)):
        i = ids[a]
        near_surface = surface[i] == 1
        for k in range(count[i]):
            if near_surface:
                break
            j = neighbours[i, k]
            if surface[j] == 1:
                rx, rz = pair_offset(x, z, i, j, period_x)
                near_surface = rx * rx + rz * rz < support * support
        sx = work[0, i]
        sz = work[1, i]
        if near_surface:
            along = sx * work[2, i] + sz * work[3, i]
            sx -= along * work[2, i]
            sz -= along * work[3, i]
        length = math.sqrt(sx * sx + sz * sz)
        if length > max_shift:
            sx *= max_shift / length
            sz *= max_shift / length
        work[0, i] = sx
        work[1, i] = sz
    for a in prange(len(ids)):
        i = ids[a]
        sx = work[0, i]
        sz = work[1, i]
        x[i] += sx
        z[i] += sz
        if period_x > 0.0:
            if x[i] < x_min:
                x[i] += period_x
            elif x[i] >= x_min + period_x:
                x[i] -= period_x
        if correct_velocity:
            u[i] += dudx[i] * sx + dudz[i] * sz
            w[i] += dwdx[i] * sx + dwdz[i] * sz
