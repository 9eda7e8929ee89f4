"""Rough-wall momentum wall function (numerics.wall_roughness > 0; not in the paper's scheme).

The paper's no-slip wall takes its shear stress from the viscous pair term against the wall's
ghost velocity -v (``forces``, ``walls``), with the fluid particle's viscosity nu_i (eddy
viscosity included). At dx = 12.5 mm that wall acts as a roughness of about 4 dx: in the
periodic channel at theta = 0.1 the stress is right (within 3 % of rho g h S) but the flow
is 42 % slower than the rough-wall log law with k_s = 4.5 mm (docs/granular.md, "The stress
on the bed and the log law"). The wall function gives the wall the stress of the rough-wall
log law (Launder & Spalding 1974, Nikuradse's k_s) at the particle's own distance y from the
wall surface and its speed u_t along the wall:

    u* = kappa u_t / ln(30 y / k_s),        tau_w = rho u*^2

(ln floored at 1, which holds for y >= 0.09 k_s). It does so through the pair term itself,
so that nothing else of the sweep changes: in a pair of water particle i and wall particle j
the viscosity nu_i + nu_j is replaced by

    nu_w,i = tau_w / (rho 2 u_t Gamma) = (kappa / ln(30 y / k_s))^2 u_t / (2 Gamma),

with Gamma [1/m] the pair term's geometric sum per unit wall length on a flat lattice wall,
Gamma = -(1 / dx) sum_i V_i sum_j V_j (x_ij . grad W_ij) / (r^2 + 0.01 h^2) over one column
of fluid particles i and the wall's particles j (``pair_term_share``). A near-wall layer
moving at u_t against the ghost velocity -u_t then takes rho u*^2 per unit wall length: each
particle's share is its part of Gamma, and each takes u* from its own u_t and y, which in a
log layer is the same u*. Only water particles within 2h of a wall take it; sediment beside
a wall keeps the paper's pair term. y is the nearest wall particle's centre distance less
dx / 2 (as ``turbulence.wall_distance``), u_t the speed along that particle's wall normal
(the whole speed where it has none). The same particles take the log law's shear
u*/(kappa y) in the k-epsilon production in place of the SPH strain rate against the ghost
velocity (``turbulence.turbulence_rates``; with it, the first row of the rigid channel had
2.8 times the equilibrium k); the k-epsilon bound on eps next to walls is unchanged.

It applies to no-slip walls only (numerics.wall_slip = no_slip); the scene says so if not.

The sediment bed (numerics.bed_roughness > 0): the same law at the water-sediment interface,
where the paper's scheme exchanges momentum through the water-sand pairs with the pair
viscosity of ``forces.pair_viscosity_sum`` (measured in the periodic channel over the paper's
sand held immobile: 0.29 m/s where the log law gives 0.72 m/s at the same bed stress,
docs/granular.md). In a pair of water particle i and sediment particle j the pair viscosity
becomes

    nu_b,i = (kappa / ln(30 y / k_s))^2 |v_i - v_s| / (f Gamma),   f = 2 rho_s / (rho_w + rho_s),

with y the distance to the nearest sediment particle s less dx / 2, v_s its velocity (the
pair term acts on the relative velocity, not against a ghost: no factor 2), and f the pair
term's m_j / rho_ij for a sediment particle j over the water's V_j. The same value enters the
pair seen from the sediment particle, so the pair forces stay equal and opposite and the bed
takes the stress that the water loses. It applies to every water particle within 2h of a
sediment particle; k_s is the scene's (2.5 d50 = 4.5 mm for the paper's sand). Its u*^2 is
what the Shields test of the freezing rule then reads (``rheology.held_by_water_stress``).
"""
import math

import numpy as np
from numba import njit, prange

from .kernel import wendland_c2_dw_over_r
from .neighbours import pair_offset
from .turbulence import KARMAN, surface_distance

SMALLEST_LOG = 1.0    # floor of ln(30 y / k_s) [-]


def pair_term_share(dx: float, h: float) -> float:
    """Gamma [1/m] (module docstring): the viscous pair term's geometric sum per unit wall
    length, for a flat wall lattice of spacing dx under a fluid lattice of the same spacing,
    both of volume dx^2 per particle, as many fluid and wall rows as the kernel's support
    2h reaches."""
    reach = int(math.ceil(2.0 * h / dx)) + 1
    offsets = np.arange(-reach, reach + 1) * dx
    wall_rows = -(np.arange(reach) + 0.5) * dx
    total = 0.0
    for y in (np.arange(reach) + 0.5) * dx:            # one column of fluid particles
        for zw in wall_rows:
            ddz = y - zw
            r2 = offsets * offsets + ddz * ddz
            f = np.array([wendland_c2_dw_over_r(math.sqrt(q), h) for q in r2])
            total += float(np.sum(dx * dx * f * r2 / (r2 + 0.01 * h * h))) * dx * dx
    return -total / dx


@njit(cache=True)
def nearest_boundary(i, x, z, neighbours, start, stop, phase, skip_phase, period_x, h,
                     dx_lattice, roughness):
    """The nearest of the neighbours start..stop-1 of particle i, leaving out those of phase
    skip_phase (-1 leaves out none): its index (-1 if none lies within 2h), the distance y
    [m] to the boundary's surface (its centre distance less dx / 2, at least dx / 2) and
    kappa / ln(30 y / k_s) [-] (the log floored at SMALLEST_LOG)."""
    nearest2 = 1.0e300        # the squared distance: one square root per particle, not per pair
    nearest_j = -1
    for m in range(start, stop):
        j = neighbours[i, m]
        if phase[j] == skip_phase:
            continue
        dx, dz = pair_offset(x, z, i, j, period_x)
        r2 = dx * dx + dz * dz
        if r2 < nearest2:
            nearest2 = r2
            nearest_j = j
    y = surface_distance(math.sqrt(nearest2), h, dx_lattice)
    if y > 1.0e299:
        return -1, 0.0, 0.0
    return nearest_j, y, KARMAN / max(math.log(30.0 * y / roughness), SMALLEST_LOG)


@njit(parallel=True, cache=True)
def wall_function_viscosity(ids, x, z, u, w, nu, phase, water_phase, neighbours, count,
                            moving_count, period_x, h, dx_lattice, wall_nx, wall_nz, roughness,
                            share, extra, log_law_shear):
    """extra[i] [m^2/s], what the force sweep adds to nu_i + nu_j in every pair of particle i
    with a wall particle j so that the pair takes the log-law stress (module docstring):
    (kappa / ln(30 y / k_s))^2 u_t / (2 Gamma) - nu_i - nu_j for the water particles of
    ``ids`` within 2h of a wall (nu_j of the nearest wall particle: every wall of a scene
    carries the same molecular viscosity), 0 for the others; log_law_shear[i] = u*/(kappa y)
    [1/s] for the same particles (the k-epsilon production there), 0 for the others.
    roughness = k_s [m], share = Gamma [1/m]."""
    for a in prange(ids.size):
        i = ids[a]
        extra[i] = 0.0
        log_law_shear[i] = 0.0
        if phase[i] != water_phase:
            continue
        nearest_j, y, coefficient = nearest_boundary(i, x, z, neighbours, moving_count[i],
                                                     count[i], phase, -1, period_x, h,
                                                     dx_lattice, roughness)
        if nearest_j < 0:
            continue
        n_x = wall_nx[nearest_j]
        n_z = wall_nz[nearest_j]
        normal = u[i] * n_x + w[i] * n_z          # 0 where the wall particle has no normal
        along = math.sqrt((u[i] - normal * n_x) ** 2 + (w[i] - normal * n_z) ** 2)
        extra[i] = coefficient * coefficient * along / (2.0 * share) - nu[i] - nu[nearest_j]
        log_law_shear[i] = coefficient * along / (KARMAN * y)     # u* / (kappa y)


@njit(parallel=True, cache=True)
def bed_function_viscosity(ids, x, z, u, w, rho_ref, phase, water_phase, neighbours,
                           moving_count, period_x, h, dx_lattice, roughness, share, bed_nu,
                           log_law_shear, friction_velocity2):
    """bed_nu[i] [m^2/s], the pair viscosity of every pair of water particle i with a
    sediment particle (module docstring): (kappa / ln(30 y / k_s))^2 |v_i - v_s| / (f Gamma)
    for the water particles of ``ids`` within 2h of a sediment particle, 0 for every other
    particle of ``ids``; log_law_shear[i] = u*/(kappa y) [1/s] for the same particles where
    it exceeds the wall's (the k-epsilon production there; call it after
    ``wall_function_viscosity``, or with log_law_shear zeroed); friction_velocity2[i] = u*^2
    [m^2/s^2] of the log law for the same particles, 0 for the others (the stress rho_w u*^2
    that the Shields test of the freezing rule reads, ``rheology.held_by_water_stress``).
    roughness = k_s [m], share = Gamma [1/m]."""
    for a in prange(ids.size):
        i = ids[a]
        bed_nu[i] = 0.0
        friction_velocity2[i] = 0.0
        if phase[i] != water_phase:
            continue
        nearest_j, y, coefficient = nearest_boundary(i, x, z, neighbours, 0, moving_count[i],
                                                     phase, water_phase, period_x, h,
                                                     dx_lattice, roughness)
        if nearest_j < 0:
            continue
        relative = math.sqrt((u[i] - u[nearest_j]) ** 2 + (w[i] - w[nearest_j]) ** 2)
        density_factor = 2.0 * rho_ref[nearest_j] / (rho_ref[i] + rho_ref[nearest_j])
        bed_nu[i] = coefficient * coefficient * relative / (density_factor * share)
        log_law_shear[i] = max(log_law_shear[i], coefficient * relative / (KARMAN * y))
        friction_velocity2[i] = (coefficient * relative) ** 2
