"""Granular phase rheology (paper Sect. 2 "Granular and suspension flow", Eqs. 3-6; Ulrich et
al. 2013) and the freezing rule of unyielded sediment.

Pointwise laws (kinematic viscosities in m^2/s, strain-rate norm in 1/s, pressures in Pa):

    Eq. 3  c_i = sum_{j granular} V_j W_ij / sum_{k all} V_k W_ik
    Eq. 4  eta_MC = min(eta_max, (chi cos phi + p_i sin phi) / (rho_g ||s_i||))
    Eq. 5  eta_S  = min(eta_max, c_f |v_i|^2 / ||s_i||)
    Eq. 6  eta_i  = piecewise-linear blend in c_i: eddy -> eta_S on [0, c1), eta_S on [c1, c2],
                    eta_S -> eta_MC on (c2, c3), eta_MC on [c3, 1]

||s|| = sqrt(2 D:D) with D = (grad v + grad v^T)/2, the norm that equals |du/dz| in simple
shear, so that rho_g eta_MC ||s|| is the Mohr-Coulomb yield stress chi cos phi + p sin phi in
yielded material (a regularised Bingham law). The concentration runs over all material
neighbours (water and sediment, as in the paper); wall particles are not material and enter
neither sum. In Eq. 3 any common normalisation of W (the paper's renormalised W^) cancels
between numerator and denominator, so the plain Wendland kernel is used.

Freezing (issue 5, point 5; see docs/granular.md): a bed particle (sediment, c_i > c2, or
c_i > c1 / c3 with freeze_above: c1 / c3) is held at rest when it is unyielded in both senses
  - by the flow: its uncapped Mohr-Coulomb viscosity exceeds eta_max, i.e. the stress that the
    capped law would carry, rho_g eta_max ||s||, is below the yield stress;
  - statically: the acceleration a_i that the force sweep computes for it (the reaction needed
    to hold it) is within the Coulomb friction cone of its submerged weight,
    |a_i| <= g' sin phi with g' = |g| (1 - rho_pore / rho_g). On an infinite cohesionless
    slope of angle theta at rest, |a_i| = g' sin theta, so this is theta <= phi.
    With ``static_test: bed_contact`` (not in the paper; docs/granular.md, "The static test at
    the bed surface") a held particle of the bed surface, which has an outward bed normal n
    (``bed_interface.bed_normals``), leaves out the part of a_i along n that pushes it into
    the bed: |a_i - min(a_i . n, 0) n| <= g' sin phi. At the water-sand interface the SPH
    pressure carries only part of the top row's submerged weight; the rest, |a| = 2.7-2.9
    m/s^2 on a flat bed at dx = 12.5 mm against g' sin phi = 3.2 m/s^2, points into the bed,
    where the grains below carry it by contact, and does not load the friction cone.
With ``static_release: impulse`` (``release_impulse``; not in the paper) a particle held by the
flow whose load exceeds the limit stays held until the load's excess, integrated twice over
the steps it lasts, has carried it release_travel_grains d50: a grain leaves its pocket by the
impulse of the force, not its peak.
The flow half reads the strain rate (``freeze_flow_test: strain_rate``, above) or, with
``freeze_flow_test: shields``, for the grains of the bed surface, the stress of the water on
them (not in the paper; see docs/granular.md): a bed particle of the surface layer (its
centre less than one particle spacing below the local bed surface, ``bed_depth``) with water
neighbours is held while the kernel mean over its water neighbours j of
tau_j = rho_w (c_mu^1/2 k_j + nu_w ||s_j||) (the turbulent stress of the log layer, as in a
wall function, plus the molecular one) is at most the critical Shields stress
theta_c (rho_s - rho_w) |g| d50 of one grain. Below the surface layer, and where no water
touches it, the strain-rate form applies.
"""
import math

from numba import njit, prange

from .kernel import wendland_c2
from .neighbours import pair_offset
from .release_impulse import still_held


@njit(inline="always", cache=True)
def strain_rate_norm(dudx, dudz, dwdx, dwdz):
    """||s|| = sqrt(2 D:D), D the strain-rate tensor; |du/dz| in simple shear. [1/s]"""
    shear = dudz + dwdx
    return (2.0 * dudx * dudx + 2.0 * dwdz * dwdz + shear * shear) ** 0.5


@njit(inline="always", cache=True)
def yield_stress(pressure, cohesion, sin_phi, cos_phi):
    """Mohr-Coulomb yield stress chi cos phi + p sin phi, no friction under tension. [Pa]"""
    return cohesion * cos_phi + max(pressure, 0.0) * sin_phi


@njit(inline="always", cache=True)
def mohr_coulomb_viscosity(tau_yield, rho_g, strain_rate, eta_max):
    """Eq. 4: min(eta_max, tau_y / (rho_g ||s||)); eta_max at rest. [m^2/s]"""
    if rho_g * strain_rate * eta_max <= tau_yield:
        return eta_max
    return tau_yield / (rho_g * strain_rate)


@njit(inline="always", cache=True)
def suspension_viscosity(speed2, strain_rate, c_f, eta_max):
    """Eq. 5: min(eta_max, c_f |v|^2 / ||s||); 0 for a particle at rest. [m^2/s]"""
    stress = c_f * speed2
    if strain_rate * eta_max <= stress:
        return eta_max if stress > 0.0 else 0.0
    return stress / strain_rate


@njit(inline="always", cache=True)
def blended_viscosity(c, eddy, eta_s, eta_mc, c1, c2, c3):
    """Eq. 6: piecewise-linear blend eddy -> eta_S -> eta_MC in the concentration c. [m^2/s]"""
    if c < c1:
        return eddy + (eta_s - eddy) * c / c1
    if c <= c2:
        return eta_s
    if c < c3:
        return eta_s + (eta_mc - eta_s) * (c - c2) / (c3 - c2)
    return eta_mc


@njit(inline="always", cache=True)
def concentration_weights(volume_j, kernel, phase_j, granular_phase):
    """One neighbour's terms of Eq. 3: (V_j W_ij, V_j W_ij if j is granular else 0) [m^2 /
    m^2 = -], kernel = W_ij [1/m^2], summed over the moving neighbours of i (walls are not
    material) by ``correction.geometry_sweep``, which divides the second sum by the first."""
    weight = volume_j * kernel
    return weight, weight if phase_j == granular_phase else 0.0


@njit(parallel=True, cache=True)
def granular_viscosity(n, kind, moving_kind, conc, u, w, p, pore,
                       dudx, dudz, dwdx, dwdz, rho_g, cohesion, sin_phi, cos_phi, eta_max, c_f, c1, c2, c3,
                       nu, strain_rate, mc_unclamped_above_cap):
    """Eq. 6 viscosity of every moving particle 0..n-1, in place of the eddy viscosity nu.

    The pore pressure pore[i] [Pa] (``pore_pressure``; zeros for the total pressure) is
    subtracted from p in Eq. 4. Writes nu
    [m^2/s], ||s|| [1/s] and whether the uncapped Eq. 4 exceeds eta_max (1) or not (0).
    """
    for i in prange(n):
        if kind[i] != moving_kind:
            continue
        s = strain_rate_norm(dudx[i], dudz[i], dwdx[i], dwdz[i])
        strain_rate[i] = s
        tau_y = yield_stress(p[i] - pore[i], cohesion, sin_phi, cos_phi)
        mc_unclamped_above_cap[i] = 1 if rho_g * s * eta_max <= tau_y else 0
        eta_mc = mohr_coulomb_viscosity(tau_y, rho_g, s, eta_max)
        eta_s = suspension_viscosity(u[i] * u[i] + w[i] * w[i], s, c_f, eta_max)
        nu[i] = blended_viscosity(conc[i], nu[i], eta_s, eta_mc, c1, c2, c3)


@njit(inline="always", cache=True)
def is_bed_particle(i, kind, moving_kind, phase, granular_phase, conc, c_bed):
    """Whether particle i belongs to the bed of the freezing rule: moving sediment with
    c > c_bed."""
    return kind[i] == moving_kind and phase[i] == granular_phase and conc[i] > c_bed


@njit(parallel=True, cache=True)
def held_by_water_stress(n, ids, x, z, kind, moving_kind, phase, granular_phase, conc, c_bed,
                         depth, surface_layer, mass, rho, u, w, k, strain_rate, neighbours,
                         moving_count, period_x, h, rho_water, nu_water, sqrt_c_mu,
                         friction_velocity2, log_law_weight, critical_stress,
                         mc_unclamped_above_cap, hold_below_surface, flow_stress, held,
                         flow_u, flow_w, wet_surface):
    """The flow half of ``freeze_flow_test: shields`` (module docstring) for the bed particles
    (sediment, c > c_bed). In the surface layer (depth below the bed surface under
    surface_layer; the depth in m, or the bed-depth rule's skeleton pressure, proportional to
    it, with surface_layer in Pa): flow_stress[i] = sum_j V_j W_ij tau_j / sum_j V_j W_ij over
    the water neighbours j, tau_j = rho_w (c_mu^1/2 k_j + nu_w ||s_j||) [Pa] (log_law_weight
    = 0), or tau_j = rho_w u*_j^2 with friction_velocity2 = u*^2 of the bed's momentum wall
    function (log_law_weight = 1, ``wall_function.bed_function_viscosity``), and held[i] = 1
    if it is at most critical_stress [Pa]; (flow_u, flow_w) [m/s] is the same kernel mean of
    their velocity (the direction of ``bed_load``), and wet_surface[i] = 1 marks them. Deeper bed particles and those without
    water neighbours get flow_stress 0 and the strain-rate form, held = mc_unclamped_above_cap,
    except, with hold_below_surface = 1 (``surface_transport: bed_load``, whose surface layer
    carries the water's stress), the deeper ones with water neighbours, which the flow holds
    (held = 1: the strain rate that the water within their kernel gives them does not release
    them); the other particles flow_stress 0 and held 0.

    Only the particles ``ids`` (uint32; the targets of the force sweep) are tested against
    their water neighbours; every other bed particle among 0..n-1 is taken to have none (a
    resting particle, ``resting_sediment``: its neighbour row holds frozen sediment and walls
    only) and gets the strain-rate form. With ids = 0..n-1 every particle is tested."""
    for i in prange(n):
        flow_stress[i] = 0.0
        flow_u[i] = 0.0
        flow_w[i] = 0.0
        wet_surface[i] = 0
        bed = is_bed_particle(i, kind, moving_kind, phase, granular_phase, conc, c_bed)
        held[i] = mc_unclamped_above_cap[i] if bed else 0
    for a in prange(ids.size):
        i = ids[a]
        if not is_bed_particle(i, kind, moving_kind, phase, granular_phase, conc, c_bed):
            continue
        below_surface = depth[i] >= surface_layer
        if below_surface and not hold_below_surface:
            continue
        weighted, weights, weighted_u, weighted_w = 0.0, 0.0, 0.0, 0.0
        for t in range(moving_count[i]):
            j = neighbours[i, t]
            if phase[j] == granular_phase:
                continue
            dx, dz = pair_offset(x, z, i, j, period_x)
            weight = mass[j] / rho[j] * wendland_c2((dx * dx + dz * dz) ** 0.5, h)
            turbulent = sqrt_c_mu * k[j] + nu_water * strain_rate[j]
            weighted += weight * rho_water * (
                turbulent + log_law_weight * (friction_velocity2[j] - turbulent))
            weights += weight
            weighted_u += weight * u[j]
            weighted_w += weight * w[j]
            if below_surface and weights > 0.0:
                break         # held by the flow: one water neighbour decides
        if weights > 0.0 and below_surface:
            held[i] = 1
        elif weights > 0.0:
            wet_surface[i] = 1
            flow_stress[i] = weighted / weights
            flow_u[i] = weighted_u / weights
            flow_w[i] = weighted_w / weights
            held[i] = 1 if flow_stress[i] <= critical_stress else 0


@njit(parallel=True, cache=True)
def release_unsupported(ids, x, z, kind, moving_kind, phase, granular_phase, conc, c_bed,
                        frozen, neighbours, moving_count, count, period_x, down_x, down_z,
                        below, held_by_flow, wet_surface):
    """``materials.<sand>.freeze_support: below`` (not in the paper): a bed particle (sediment,
    c > c_bed) among ``ids`` may be held or conveyed only if it rests on something, a wall
    particle or a sediment particle held or conveyed at the last evaluation (frozen >= 1)
    among its neighbours (the list's reach: 2h and its skin) and lower than itself along
    gravity, (x_j - x_i) . (down_x, down_z) > below [m]. One that does not (a clump of sand
    lifted into the water, whose own Eq. 3 sum exceeds c_bed) gets held_by_flow = 0 and
    wet_surface = 0: the freezing rule and the bed load leave it free, and it moves by
    Eqs. 4-6 (it sinks). Returns the number released."""
    released = 0
    for a in prange(ids.size):
        i = ids[a]
        if not is_bed_particle(i, kind, moving_kind, phase, granular_phase, conc, c_bed):
            continue
        supported = False
        for t in range(count[i]):
            j = neighbours[i, t]
            offset_x, offset_z = pair_offset(x, z, j, i, period_x)
            if offset_x * down_x + offset_z * down_z <= below:
                continue
            if t >= moving_count[i] or (phase[j] == granular_phase and frozen[j] >= 1):
                supported = True
                break
        if not supported:
            held_by_flow[i] = 0
            wet_surface[i] = 0
            released += 1
    return released


@njit(inline="always", cache=True)
def frictional_acceleration2(ax, az, normal_x, normal_z):
    """|a - min(a . n, 0) n|^2 [m^2/s^4]: the acceleration a that the hold must cancel, less its
    part along the outward bed normal n that pushes into the bed (``static_test:
    bed_contact``, module docstring); with n = 0 (no normal), |a|^2."""
    into = min(ax * normal_x + az * normal_z, 0.0)
    tangential_x = ax - into * normal_x
    tangential_z = az - into * normal_z
    return tangential_x * tangential_x + tangential_z * tangential_z


@njit(parallel=True, cache=True)
def freeze_unyielded(n, kind, moving_kind, phase, granular_phase, conc, c_bed,
                     held_by_flow, ax, az, static_limit, normal_x, normal_z, frozen, travel,
                     travel_limit, excess):
    """Freezing rule: frozen = 1 for unyielded bed particles (module docstring).

    A bed particle is sediment with c > c_bed (c1, c2 or c3, ``freeze_above``). It is held if the
    flow holds it (held_by_flow = 1: its uncapped Eq. 4 exceeds eta_max, or the water's
    stress on it is below the critical Shields stress) and |a - min(a . n, 0) n| <=
    static_limit = g' sin phi [m/s^2], n its outward bed normal (``static_test:
    bed_contact``) or zero (the whole |a|: ``static_test: magnitude``, and every particle
    without a normal). travel [m], travel_limit [m], excess [m/s^2] (``release``): a particle
    held by the flow whose load exceeds the limit stays held while its travel is below
    travel_limit (``release_impulse``; 0: released at once), and excess receives the load's
    excess over the limit, |a - min(a . n, 0) n| - static_limit, negative within it (with
    travel_limit > 0; zero for every other particle). Returns the number held.
    """
    held = 0
    for i in prange(n):
        frozen[i] = 0
        excess[i] = 0.0
        if not is_bed_particle(i, kind, moving_kind, phase, granular_phase, conc, c_bed):
            continue
        if not held_by_flow[i]:
            continue
        load2 = frictional_acceleration2(ax[i], az[i], normal_x[i], normal_z[i])
        if travel_limit > 0.0:
            excess[i] = load2 ** 0.5 - static_limit
        if load2 > static_limit ** 2 and not still_held(travel[i], travel_limit):
            continue
        frozen[i] = 1
        held += 1
    return held


def bed_concentration_threshold(sediment: dict) -> float:
    """c_bed [-]: the concentration above which sediment belongs to the freezing rule's bed,
    c1, c2 or c3 of ``concentration_thresholds`` as ``freeze_above`` names."""
    c1, c2, c3 = (float(c) for c in sediment["concentration_thresholds"])
    return {"c1": c1, "c2": c2, "c3": c3}[sediment["freeze_above"]]


def critical_shields_stress(theta_c: float, rho_grain: float, rho_water: float, gravity,
                            d50: float) -> float:
    """theta_c (rho_s - rho_w) |g| d50: the bed stress that sets a grain in motion. [Pa]"""
    return theta_c * (rho_grain - rho_water) * math.hypot(*gravity) * d50


def submerged_gravity(gravity, rho_g: float, rho_pore: float) -> float:
    """g' = |g| (1 - rho_pore / rho_g): gravity of the grain skeleton net of buoyancy. [m/s^2]"""
    return math.hypot(*gravity) * (1.0 - rho_pore / rho_g)
