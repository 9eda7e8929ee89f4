"""Bed load of the surface layer (``materials.<sand>.surface_transport: bed_load``; not in the
paper, see docs/granular.md, "Bed load of the surface layer").

The paper moves its 2 mm particles by Eqs. 4-6. At the particle sizes this project can afford
(5-12.5 mm, 3-7 d50) the surface row that the Shields test releases (``rheology``) creeps at
the capped viscosity eta_max, so its flux goes as dx^2 and the scour hole it digs is a few
particle rows deep at every dx (docs/t21_scour.md). With bed_load, a released surface-layer
particle is instead *conveyed*: it keeps the kinematics of a frozen particle (velocity zero in
the force sweep, so that neighbours see it as part of the bed, and the force sweep's
acceleration is the reaction that holds it) and its position moves at the speed that gives
one particle row of thickness dx a bed-load law's flux:

    theta = tau / ((rho_s - rho_w) |g| d50)                      Shields number of the water's
                                                                 stress tau on it [Pa] (the
                                                                 Shields test's flow stress)
    q*    = A (theta - theta_c)^1.5, 0 below theta_c             the bed-load law [-]
            (Wong & Parker 2006: A = 3.97, theta_c = 0.0495;
             Meyer-Peter & Mueller 1948: A = 8, theta_c = 0.047)
    u_b   = q* sqrt((s - 1) |g| d50^3) / ((1 - n) dx)             [m/s], s = rho_s / rho_w,
                                                                 n = (rho_s - rho_b) / (rho_s - rho_w)

along the kernel-mean direction of its water neighbours' velocity. The row's grain flux per
unit width is then (1 - n) dx u_b = q* sqrt((s - 1) |g| d50^3), whatever dx. A conveyed particle
carries frozen = 2. Its static test reads the acceleration along its path only,
|a . e| <= g' sin phi in place of the freezing rule's |a| <= g' sin phi: a path up or down a
face steeper than phi, or a neighbour it runs into, frees it and it moves by Eqs. 4-6, as
without this option; the normal part of the reaction that holds it on the bed does not. (At
the water-sand interface the SPH pressure carries only part of the top row's submerged
weight: |a| is 2.1-2.9 m/s^2 in the periodic channel at dx = 12.5 mm, against g' sin phi =
3.2 m/s^2.) The surface particles that the Shields test holds keep the full test (less the
push into the bed with ``static_test: bed_contact``, ``rheology``): under water at rest e is
the direction of the velocity noise, and with |a . e| a 60 deg bank held
(face 56.3 -> 56.9 deg in 1.5 s). Below the surface layer, the bed particles with water
neighbours are held by the flow (``rheology``: the water's stress is the surface layer's),
with the full static test.

**The conveyed particle's velocity** (``materials.<sand>.conveyed_velocity``, not in the
paper). With ``zero`` (the default) a conveyed particle shows its neighbours the velocity of a
held one, zero, while its position moves at u_b: the continuity sums of the water and sand
around it, sum_j m_j (v_i - v_j) . grad W_ij, miss the row's motion, which moves their number
density by about u_b / h per unit time where the row's spacing varies (u_b scales as 1 / dx,
so that error as 1 / dx^2). With ``conveying`` it shows u_b e, the velocity at which its
position moves, and the pair sums (continuity, viscosity, XSPH, the velocity gradient) see the
row move. Measured (docs/granular.md, "The 5 mm channel with T21's bed set"): the bed-load
channel is unchanged at 12.5 mm, and at 5 mm the moving row drags the held rows below it
through their granular viscosity and the bed breaks up at once; no scene takes it.

**The saturation length** (``materials.<sand>.saturation_length`` = L [m], 0 = off; not in
the paper). With L = 0 each conveyed particle moves at the law's speed for the stress it
reads itself. A bed-load flux does not follow the local stress at once: it relaxes towards
its equilibrium value over a saturation length, L dq/ds = q_eq - q along the flow, of a few
grain diameters (Charru 2006, Phys. Fluids 18:121508; Claudin & Andreotti 2006, Earth Planet.
Sci. Lett. 252:30: L = 2.2 (rho_s / rho_w) d50 over dunes in air, water and on Mars). With
L > 0 the wet surface's q*_eq is taken per column of width dx and relaxed along the flow
(``relaxed_bed_load_number``); every conveyed particle of a column moves at that column's
relaxed q* (times the spreading factor below). The relaxation damps disturbances of the flux
shorter than about 2 pi L, and its length is the grains', not the particle spacing's. Columns
in x assume a bed surface that is a function of x (a channel, T21's scour hole), not an
overhang. Measured (same section): with L = 10.5 mm the 12.5 mm channel is unchanged and the
5 mm one still breaks up at theta = 0.4, 0.8 s later; no scene takes it.

**The conveyed path** (``materials.<sand>.conveyed_path``, not in the paper): along the water's
direction e itself (``flow``), or along its projection on a bed's tangent, e - (e . n) n
normalised, n an outward bed normal: a row of grains rolling and sliding on the bed stays on
it, where the water's vertical velocity over the discrete bed would move it into the held
rows or off them (docs/granular.md, "The conveyed path"). With ``bed_tangent`` n is that of
``bed_interface.bed_normals`` (needs ``numerics.bed_continuity: normal``), summed over the
held particles, the conveyed row among them, so that the row's own spacing tilts it; with
``held_bed_tangent`` n is that of the bed beneath the released row,
``bed_interface.normals_of_the_bed_beneath``, from the held particles and walls alone: on a
flat held bed the path is horizontal whatever the row's arrangement, and the wave that the
water's path grew in the periodic channel from the start is gone (docs/granular.md, "What
carries the wave").

**Spreading of the conveyed row** (``materials.<sand>.conveyed_spreading`` = A [-], 0 = off;
not in the paper). A conveyed particle's speed follows the water's stress on it, and that stress
depends on where it sits among the water particles above it; its pressure does not hold it at
its spacing, since it moves at u_b whatever the force on it. In the periodic channel at
theta = 0.4 (dx = 12.5 mm) the row's spacing is then unstable from round-off, a wave of 4 dx
growing by about 1.6 decades per second until the row breaks up at 7 s; with the speed of every
particle set to the law's value at theta = 0.4 it does not grow (docs/granular.md, "The conveyed
row's spacing"). With A > 0 each conveyed particle's speed is corrected down the gradient of its
row's concentration, as Fickian shifting moves a particle (Lind et al. 2012, J. Comput. Phys.
231:1499, with the diffusion A h U of Sun et al. 2017 at U = u_b):

    u_b,i <- u_b,i (1 - A h grad C_i . e_i),   grad C_i = dx^2 sum_j grad W_ij     [m/s]

over the sediment neighbours j in its own row (offset along the bed normal under dx / 2:
conveyed, held or free, so that the end of a conveyed stretch beside a held particle is not a
gap; needs ``numerics.bed_continuity: normal`` for the normal), the factor held within [0, 2].
A uniform row has grad C . e = 0 and keeps the law's speed; a particle nearer its neighbour
ahead than the one behind slows, and the corrections of a pair are equal and opposite
(grad W_ij = -grad W_ji), so a conveyed row at one speed keeps its total flux while a spacing
disturbance diffuses at a rate proportional to A h u_b. A = 16 is the smallest of 1, 4 and 16
at which the channel's row grew no faster than with one speed for all (docs/granular.md).
"""
import math

from numba import njit, prange

from .forces import pair_kernel
from .integrator import wrap_into_period
from .pore_pressure import column_of
from .release_impulse import still_held

CONVEYED = 2            # the value of ``frozen`` that marks a conveyed particle

# (A, theta_c) of q* = A (theta - theta_c)^1.5
LAWS = {"wong_parker": (3.97, 0.0495),            # Wong & Parker 2006, J. Hydraul. Eng. 132:1159
        "meyer_peter_mueller": (8.0, 0.047)}      # Meyer-Peter & Mueller 1948


@njit(inline="always", cache=True)
def bed_load_number(theta, coefficient, critical_shields):
    """q* = A (theta - theta_c)^1.5, zero at and below theta_c. [-]"""
    excess = theta - critical_shields
    return coefficient * excess ** 1.5 if excess > 0.0 else 0.0


@njit(parallel=True, cache=True)
def convey_released_surface(n, wet_surface, flow_stress, critical_stress, ax, az,
                            static_limit, flow_u, flow_w, stress_to_shields, coefficient,
                            critical_shields, speed_scale, normal_x, normal_z, frozen,
                            convey_u, convey_w, relaxed_number, travel, travel_limit,
                            excess):
    """The surface-layer bed particles under water (wet_surface = 1, from
    ``rheology.held_by_water_stress``, which also gives the water's stress flow_stress [Pa]
    on them and the kernel mean (flow_u, flow_w) [m/s] of its velocity) that the Shields test
    released (flow_stress > critical_stress) and the water moves (|(flow_u, flow_w)| > 0): with
    e = (flow_u, flow_w) / |(flow_u, flow_w)|, conveyed (frozen = 2) at u_b e [m/s] if
    |a . e| <= static_limit [m/s^2], else free (frozen = 0, Eqs. 4-6). With a bed normal n
    (normal_x, normal_z; ``conveyed_path: bed_tangent`` or ``held_bed_tangent``, zero
    otherwise) e is first projected
    on the bed's tangent, e - (e . n) n, and normalised; a particle whose water moves along n
    alone keeps the freezing rule's state. Module docstring;
    stress_to_shields = 1 / ((rho_s - rho_w) |g| d50) [1/Pa], speed_scale = sqrt((s - 1) |g|
    d50^3) / ((1 - n) dx) [m/s]. The particles the Shields test holds keep the freezing
    rule's state (the full static test). convey_u, convey_w are zero for every particle not
    conveyed. relaxed_number: None (q* of each particle's own stress), or q* [-] per particle
    relaxed along the bed over the saturation length (``relaxed_bed_load_number``).
    travel [m], travel_limit [m], excess [m/s^2]: a particle whose |a . e|
    exceeds the limit is still conveyed while its travel is below travel_limit
    (``release_impulse``; 0: freed at once), and excess receives |a . e| - static_limit
    (with travel_limit > 0).
    Returns the number conveyed."""
    conveyed = 0
    for i in prange(n):
        convey_u[i] = 0.0
        convey_w[i] = 0.0
        if wet_surface[i] == 0 or flow_stress[i] <= critical_stress:
            continue
        into_normal = flow_u[i] * normal_x[i] + flow_w[i] * normal_z[i]
        path_u = flow_u[i] - into_normal * normal_x[i]
        path_w = flow_w[i] - into_normal * normal_z[i]
        norm = (path_u * path_u + path_w * path_w) ** 0.5
        if norm == 0.0:
            continue
        along_u, along_w = path_u / norm, path_w / norm
        along = ax[i] * along_u + az[i] * along_w
        if travel_limit > 0.0:
            excess[i] = abs(along) - static_limit
        if along * along > static_limit * static_limit and not still_held(travel[i],
                                                                         travel_limit):
            continue        # free: the freezing rule left it at 0 (released)
        frozen[i] = CONVEYED
        conveyed += 1
        if relaxed_number is None:
            number = bed_load_number(flow_stress[i] * stress_to_shields, coefficient,
                                     critical_shields)
        else:
            number = relaxed_number[i]
        speed = speed_scale * number
        convey_u[i] = speed * along_u
        convey_w[i] = speed * along_w
    return conveyed


@njit(cache=True)
def relax_along(equilibrium, count, keep, periodic, direction, out):
    """out[b] = q* at the downstream end of column b for a flow along +x (direction 1) or -x
    (-1): q* <- q*_eq + (q* - q*_eq) keep over each column with count > 0, q* = 0 over one
    without (no bed: clear water). Periodic: the columns wrap, and the pass starts from its
    own periodic value q*_0 = S / (1 - P), S the value one round gives from 0 and P the
    product of the keeps since the last column without bed (0 if there is one), so that the
    result is the exact periodic solution."""
    bins = equilibrium.size
    start = 0.0
    if periodic:
        carried = 0.0
        product = 1.0
        for t in range(bins):
            b = t if direction > 0 else bins - 1 - t
            if count[b] > 0.0:
                carried = equilibrium[b] + (carried - equilibrium[b]) * keep
                product *= keep
            else:
                carried = 0.0
                product = 0.0
        start = carried / (1.0 - product)
    carried = start
    for t in range(bins):
        b = t if direction > 0 else bins - 1 - t
        carried = (equilibrium[b] + (carried - equilibrium[b]) * keep if count[b] > 0.0
                   else 0.0)
        out[b] = carried


@njit(cache=True)
def relaxed_bed_load_number(n, x, wet_surface, flow_stress, flow_u, stress_to_shields,
                            coefficient, critical_shields, x0, bin_width, length, period_x,
                            bin_number, bin_count, bin_flow, downstream, upstream, out):
    """q* [-] of the bed's surface relaxed over the saturation length L = ``length`` [m]
    (``materials.<sand>.saturation_length``, module docstring): out[i] for every particle i
    of the wet surface (wet_surface = 1), 0 for the others.

    The wet surface is binned into columns of ``bin_width`` [m] from x0 (the number of bins
    is bin_number.size); each column's equilibrium q*_eq is the mean of its particles' law
    values at their own stress, and its flow direction the sign of their mean flow_u. Along
    the flow, q* relaxes towards q*_eq over L, L dq*/ds = q*_eq - q*, solved exactly column
    by column (q* <- q*_eq + (q* - q*_eq) exp(-bin_width / L)), from q* = 0 where the flow
    enters the bed (a column without wet surface upstream: clear water, as over a rigid
    sill); a column whose mean flow runs towards -x takes the relaxation from the +x side.
    With period_x > 0 the columns wrap (``relax_along``). bin_count, bin_flow, downstream,
    upstream: work arrays of bin_number's size."""
    bins = bin_number.size
    for b in range(bins):
        bin_number[b] = 0.0
        bin_count[b] = 0.0
        bin_flow[b] = 0.0
    for i in range(n):
        out[i] = 0.0
        if wet_surface[i] == 0:
            continue
        b = column_of(x[i], x0, bin_width, bins)
        bin_number[b] += bed_load_number(flow_stress[i] * stress_to_shields, coefficient,
                                         critical_shields)
        bin_count[b] += 1.0
        bin_flow[b] += flow_u[i]
    for b in range(bins):
        if bin_count[b] > 0.0:
            bin_number[b] /= bin_count[b]
    keep = math.exp(-bin_width / length)
    relax_along(bin_number, bin_count, keep, period_x > 0.0, 1, downstream)
    relax_along(bin_number, bin_count, keep, period_x > 0.0, -1, upstream)
    for i in range(n):
        if wet_surface[i] == 0:
            continue
        b = column_of(x[i], x0, bin_width, bins)
        out[i] = downstream[b] if bin_flow[b] >= 0.0 else upstream[b]


@njit(parallel=True, cache=True)
def spread_conveyed_row(n, frozen, x, z, phase, sediment_phase, neighbours, moving_count, h,
                        period_x, dx, coefficient, normal_x, normal_z, convey_u, convey_w):
    """The conveyed particles' velocity (convey_u, convey_w) [m/s] times
    1 - coefficient h grad C_i . e_i, held within [0, 2], e_i its direction and grad C_i =
    dx^2 sum_j grad W_ij [1/m] over its sediment neighbours in its own row: those whose offset
    along its bed normal (normal_x, normal_z) (``bed_interface.bed_normals``) is under dx / 2,
    conveyed, held or free (module docstring, "Spreading of the conveyed row"); a particle
    without a normal (free when this evaluation's normals were taken) keeps its speed.
    Reads only positions, so the result does not depend on the order."""
    volume = dx * dx
    for i in prange(n):
        if frozen[i] != CONVEYED:
            continue
        speed = (convey_u[i] * convey_u[i] + convey_w[i] * convey_w[i]) ** 0.5
        if speed == 0.0 or (normal_x[i] == 0.0 and normal_z[i] == 0.0):
            continue        # no row without a normal (free when the normals were taken)
        gradient_x = 0.0
        gradient_z = 0.0
        for m in range(moving_count[i]):
            j = neighbours[i, m]
            if phase[j] != sediment_phase:
                continue
            offset_x, offset_z, _, _, _, grad_x, grad_z = pair_kernel(x, z, i, j, period_x, h)
            if abs(offset_x * normal_x[i] + offset_z * normal_z[i]) >= 0.5 * dx:
                continue        # the row below or above
            gradient_x += volume * grad_x
            gradient_z += volume * grad_z
        along = (gradient_x * convey_u[i] + gradient_z * convey_w[i]) / speed
        factor = min(max(1.0 - coefficient * h * along, 0.0), 2.0)
        convey_u[i] *= factor
        convey_w[i] *= factor


@njit(parallel=True, cache=True)
def advance_conveyed(n, frozen, x, z, x_old, z_old, convey_u, convey_w, fraction_dt, x_min,
                     period_x, carry_velocity, u, w):
    """x = x^n + fraction_dt u_b for the conveyed particles (the integrator has held them, as
    every frozen particle, at velocity zero) [m]; with carry_velocity = 1
    (``conveyed_velocity: conveying``) their velocity (u, w) is set to u_b [m/s], which the
    next evaluation's pair sums read, else it stays zero."""
    for i in prange(n):
        if frozen[i] != CONVEYED:
            continue
        x[i] = wrap_into_period(x_old[i] + fraction_dt * convey_u[i], x_min, period_x)
        z[i] = z_old[i] + fraction_dt * convey_w[i]
        if carry_velocity:
            u[i] = convey_u[i]
            w[i] = convey_w[i]


def speed_scale(grain_density: float, water_density: float, bed_density: float, gravity,
                d50: float, dx: float) -> float:
    """sqrt((s - 1) |g| d50^3) / ((1 - n) dx): u_b per unit q* [m/s], with the porosity n from
    the saturated bed's bulk density, n = (rho_s - rho_b) / (rho_s - rho_w)."""
    g = math.hypot(*gravity)
    porosity = (grain_density - bed_density) / (grain_density - water_density)
    return (math.sqrt((grain_density / water_density - 1.0) * g * d50 ** 3)
            / ((1.0 - porosity) * dx))
