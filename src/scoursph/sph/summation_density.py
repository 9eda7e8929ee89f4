"""The sediment's density from its particles' number density (``materials.<sand>.density_rule:
summation``; not in the paper, whose Eq. 1 integrates every density by continuity).

    rho_i = m_i sigma_i / (sigma_0 dx^2),   sigma_i = sum_j W(r_ij) (self, fluid and walls),

sigma_0 the number density of the square lattice of spacing dx that the scene starts from
(``lattice_number_density``), so that every particle starts at the density it was given
(its mass is rho dx^2, ``scene/initial``), and never below rho_0: the bed carries no tension.
Every particle counts as one, whatever its phase:
the number-density form of Hu & Adams (2006, J. Comput. Phys. 213:844), exact across a density
jump where the particles keep one spacing.

Why: a density integrated by continuity follows the velocity divergence, not the particles'
spacing. In T21 the top rows of the bed pack closer than their density says: over
x = 0.1-1.1 m at 40 s the Shepard sum sum_j V_j W_ij of the sand (1.005 on the lattice) has a
median of 1.58 in the top particle row, 1.45 in the second and 1.28 in rows 3-4, while their
densities lie 0.05-0.16 % over rho_0 (the hydrostatic compression), so no pressure resists
the packing and the bed loses height without losing sand (``docs/t21_scour.md``). With the
density from the number density, a packing of 1 % raises the pressure by 0.01 rho_0 c^2
(8 kPa at c = 20 m/s), as the weak compressibility intends.

With ``density_relaxation_time`` T > 0 the density is integrated by continuity and relaxed
towards the number density, D rho_i/Dt += (rho_sigma,i - rho_i) / T (``granular``): set to
it at every evaluation, the bed's surface particles take the number-density noise of the
water passing over them as pressure (151 Pa of scatter in the top row of a uniform channel
at 12.5 mm, against 31 Pa integrated), which releases and roughens the surface
(``docs/granular.md``, "Relaxed towards the number density").
"""
import math

import numpy as np
from numba import njit, prange

from .kernel import SUPPORT_RADIUS_IN_H, wendland_c2
from .neighbours import pair_offset


def lattice_number_density(dx: float, h: float) -> float:
    """sigma_0 = sum_j W(r_ij) over a square lattice of spacing dx, self included [1/m^2]."""
    reach = int(math.ceil(SUPPORT_RADIUS_IN_H * h / dx))
    offsets = np.arange(-reach, reach + 1) * dx
    gx, gz = np.meshgrid(offsets, offsets)
    return float(sum(wendland_c2(r, h) for r in np.hypot(gx, gz).ravel()))


@njit(parallel=True, cache=True)
def summation_density(ids, x, z, mass, rho_ref, neighbours, count, h, period_x, lattice_density,
                      dx, rho):
    """rho_i = max(m_i sigma_i / (sigma_0 dx^2), rho_ref_i) [kg/m^3] for the particles ``ids``
    (module docstring); sigma_i sums the whole neighbour row (moving neighbours and walls).
    The floor at rho_ref (p >= 0): a bed of grains carries no tension, so a sand that
    loosens does not pull itself together again (under still water it never acts: the bed's
    density stays 0.24-0.66 % over rho_0 with or without it, 15 s at dx = 12.5 mm)."""
    self_weight = wendland_c2(0.0, h)
    scale = 1.0 / (lattice_density * dx * dx)
    for t in prange(ids.size):
        i = ids[t]
        sigma = self_weight
        for k in range(count[i]):
            ddx, ddz = pair_offset(x, z, i, neighbours[i, k], period_x)
            sigma += wendland_c2((ddx * ddx + ddz * ddz) ** 0.5, h)
        rho[i] = density_of_number_density(mass[i], sigma, scale, rho_ref[i])


@njit(inline="always", cache=True)
def density_of_number_density(mass_i, sigma_i, scale, rho_ref_i):
    """rho_i = max(m_i sigma_i scale, rho_ref_i) [kg/m^3], scale = 1 / (sigma_0 dx^2)."""
    return max(mass_i * sigma_i * scale, rho_ref_i)


@njit(parallel=True, cache=True)
def relax_towards_number_density(ids, mass, rho_ref, kernel_sum, lattice_density, dx,
                                 relaxation_time, rho, target, drho):
    """D rho_i/Dt += (rho_sigma,i - rho_i) / T [kg/m^3/s] for the particles ``ids``, with
    rho_sigma,i (written to target[i]) the density of the number density kernel_sum[i]
    [1/m^2] (summed in ``correction.geometry_sweep``, whose loop visits the same row) and
    T = relaxation_time [s] (``density_relaxation_time``, module docstring)."""
    scale = 1.0 / (lattice_density * dx * dx)
    for t in prange(ids.size):
        i = ids[t]
        target[i] = density_of_number_density(mass[i], kernel_sum[i], scale, rho_ref[i])
        drho[i] += (target[i] - rho[i]) / relaxation_time
