"""Geometry sweep: kernel-gradient renormalization and the corrected velocity gradient.

First-order consistency of the first derivatives (paper Sect. 2; Sibilla 2015): with
A_i = sum_j V_j (x_j - x_i) (x) grad W_ij, the renormalized gradient is
grad^ W_ij = M_i grad W_ij with M_i = (A_i^T)^-1, so that sum_j V_j (f_j - f_i) grad^ W_ij is
exact for any linear f. Where A_i is ill-conditioned (a particle with a very truncated
support, e.g. a splash droplet) the correction falls back to the raw gradient (M_i = I).
"""
from numba import njit, prange

from .kernel import wendland_c2, wendland_c2_dw_over_r
from .neighbours import pair_offset
from .rheology import concentration_weights

# det(A) is 1 for a full support and about 0.25 on a flat free surface (each diagonal entry
# about 1/2). Particles below the threshold (the surface row, the tip of a thin sheet) keep
# the raw gradient. Measured on the dam break: correcting down to det = 0.1 or 0.5 made the
# tip of the surge develop tensions of -1e4 Pa and leak through the bed; 0.8 does not.
MIN_DETERMINANT = 0.8
# a finite "never" for min_determinant
NO_CORRECTION = 1.0e300


@njit(inline="always", cache=True)
def renormalized(b11, b12, b21, b22, gx, gz):
    """M grad W for a matrix M = [[b11, b12], [b21, b22]] held in locals. [1/m^3]"""
    return b11 * gx + b12 * gz, b21 * gx + b22 * gz


@njit(inline="always", cache=True)
def matrix_of(i, m11, m12, m21, m22):
    """The renormalization matrix M_i as four locals (load it once per particle)."""
    return m11[i], m12[i], m21[i], m22[i]


@njit(inline="always", cache=True)
def corrected(i, gx, gz, m11, m12, m21, m22):
    """Renormalized kernel gradient M_i grad W_ij. [1/m^3]"""
    return renormalized(m11[i], m12[i], m21[i], m22[i], gx, gz)


@njit(parallel=True, cache=True)
def geometry_sweep(ids, x, z, volume, u, w, u_grad, w_grad, fluid_flag, neighbours, count,
                   moving_count, h, period_x, min_determinant, m11, m12, m21, m22,
                   dudx, dudz, dwdx, dwdz, concentration):
    """Renormalization matrix M_i and corrected velocity gradient for the particles ``ids``,
    and with ``concentration`` the granular concentration (Eq. 3).

    ids (unsigned, as ``forces.force_sweep``'s moving_ids): the moving particles and the wall
    particles with a moving neighbour, the only walls whose M and ghost-velocity gradient a
    pair sweep reads (the list is symmetric). A wall particle away from the flow keeps its
    last M and velocity gradient (neither is written to the snapshots).

    volume = m / rho [m^2]; the gradient sees the velocity u, w of moving particles
    (fluid_flag 1) and the ghost velocity u_grad, w_grad of wall particles (``walls``) [m/s],
    told apart by their place in the neighbour row (moving neighbours first). Where
    det A_i <= min_determinant, M_i = I (pass ``NO_CORRECTION`` to switch it off).
    Writes M (dimensionless) and grad v [1/s].

    concentration: None, or (phase, granular phase, conc, kernel_sum) of
    ``granular.GranularPhase.geometry_terms``: the sums of Eq. 3 over the moving neighbours
    (``rheology.concentration_weights``) ride in this loop, which already has r for the kernel
    (in their own sweep they cost 14 % of a T21 step at 2.5k particles). conc [-] is written
    for every particle of ``ids``, 0 on walls; kernel_sum [1/m^2] is the number density
    sigma_i = sum_j W_ij over the whole row, self included (``summation_density``; in its
    own sweep it cost 11 % of a T21 step at 12.5 mm). Numba compiles one version per argument
    type; the version for None has no concentration terms.
    """
    if concentration is not None:
        phase, granular_phase, conc, kernel_sum = concentration
        self_weight = wendland_c2(0.0, h)
    for t in prange(ids.size):
        i = ids[t]
        moving = fluid_flag[i] != 0.0
        u_i = u[i] if moving else u_grad[i]
        w_i = w[i] if moving else w_grad[i]
        a11 = 0.0
        a12 = 0.0
        a21 = 0.0
        a22 = 0.0
        gu_x = 0.0
        gu_z = 0.0
        gw_x = 0.0
        gw_z = 0.0
        if concentration is not None:
            granular = 0.0
            material = 0.0
            number = self_weight
        for k in range(count[i]):
            j = neighbours[i, k]
            dx, dz = pair_offset(x, z, i, j, period_x)
            r = (dx * dx + dz * dz) ** 0.5
            f = wendland_c2_dw_over_r(r, h) * volume[j]
            gx = f * dx            # V_j grad W_ij; no support test: zero beyond 2h
            gz = f * dz
            # (x_j - x_i) = -(dx, dz)
            a11 -= dx * gx
            a12 -= dx * gz
            a21 -= dz * gx
            a22 -= dz * gz
            # moving neighbours (listed first) give their velocity, walls their ghost velocity
            wall_j = k >= moving_count[i]
            du = (u_grad[j] if wall_j else u[j]) - u_i
            dw = (w_grad[j] if wall_j else w[j]) - w_i
            gu_x += du * gx
            gu_z += du * gz
            gw_x += dw * gx
            gw_z += dw * gz
            if concentration is not None:     # walls are not material: weight 0
                kernel = wendland_c2(r, h)
                weight, granular_weight = concentration_weights(
                    0.0 if wall_j else volume[j], kernel, phase[j], granular_phase)
                material += weight
                granular += granular_weight
                number += kernel
        det = a11 * a22 - a12 * a21
        if det > min_determinant:
            # M = (A^T)^-1 = (A^-1)^T
            inv = 1.0 / det
            b11 = a22 * inv
            b12 = -a21 * inv
            b21 = -a12 * inv
            b22 = a11 * inv
        else:
            b11 = 1.0
            b12 = 0.0
            b21 = 0.0
            b22 = 1.0
        m11[i] = b11
        m12[i] = b12
        m21[i] = b21
        m22[i] = b22
        dudx[i] = b11 * gu_x + b12 * gu_z
        dudz[i] = b21 * gu_x + b22 * gu_z
        dwdx[i] = b11 * gw_x + b12 * gw_z
        dwdz[i] = b21 * gw_x + b22 * gw_z
        if concentration is not None:
            conc[i] = granular / material if moving and material > 0.0 else 0.0
            kernel_sum[i] = number
