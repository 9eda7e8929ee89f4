"""The sediment bed as a boundary of the water's continuity equation
(``numerics.bed_continuity: normal``; not in the paper, whose Eq. 1 takes the whole relative
velocity of every pair).

The held bed (sediment frozen by the freezing rule, ``rheology``, or conveyed as the surface
layer, ``bed_load``: particles that stand still in the force sweep) is a discrete surface that
the water slides over. For a wall the continuity equation takes the
mirror velocity, which keeps the fluid's tangential velocity (Adami, Hu & Adams 2012,
J. Comput. Phys. 231:7057, ``walls``): fluid sliding along a wall sees no divergence. A water
particle sliding over the bed with the whole relative velocity v_i - v_s does see one: over
the discrete bed its sum sum_j V_j (v_i - v_j) . grad W_ij rises and falls as it passes each
bed particle. In the periodic channel over an immobile bed (``docs/granular.md``, "The water's
continuity at the bed") that divergence, with the bed's log-law pair viscosity, is a linear
instability of the uniform flow: a wave of about 3.2 dx, travelling downstream at about 0.4
times the first water row's speed, grows from round-off by 4 decades per second at
theta = 0.2 under the multiphase pair (0.75 under the paper's pair) until the water near the
bed crowds (theta >= 0.15) or the bed lifts (theta = 0.4).

With this option a pair of a water particle and a held particle takes, in both particles'
continuity equations, only the relative velocity's component along the bed normal n at the
held particle,

    (v_i - v_j)_n = ((v_i - v_j) . n) n,    n = sum_k (x_s - x_k) W_sk / |sum_k (x_s - x_k) W_sk|

over the held particles and walls k beside the held particle s: the outward normal of the bed,
which the water passing over it does not move (from the water neighbours' positions instead, n
swung with each particle that passed and fed the same divergence back: the instability grew 4
times faster). Water that approaches the bed is still compressed and pushed back, water that
slides along it is not. Pairs within one phase, and pairs with sediment that is not held
(creeping or suspended, whose motion relative to the water is the flow's), keep the whole
relative velocity. (Extended to the moving sediment at c >= c2, the bed of the periodic
channel's bed-load runs mixed into the water at theta = 0.2 and 0.4: 19 and 32 % of the sand
above the bed by 25-40 s, against 1.6 % at 0.4 with the held bed alone.)
"""
from numba import njit, prange

from .kernel import wendland_c2
from .neighbours import pair_offset
from .rheology import is_bed_particle


@njit(cache=True)
def water_within_support(i, x, z, phase, frozen, water_phase, neighbours, moving_count, h,
                         period_x):
    """True if a water particle that is not held lies within the kernel's support 2h of
    particle i (tested first, and alone: below the bed's surface row most held particles have
    none, and their normal is not summed)."""
    for m in range(moving_count[i]):
        j = neighbours[i, m]
        if phase[j] != water_phase or frozen[j] != 0:
            continue
        dx, dz = pair_offset(x, z, i, j, period_x)
        if wendland_c2((dx * dx + dz * dz) ** 0.5, h) > 0.0:
            return True
    return False


@njit(inline="always", cache=True)
def held_neighbour_normal(i, x, z, members, neighbours, moving_count, count, h, period_x):
    """(n_x, n_z): the unit outward normal sum_k (x_i - x_k) W_ik / |...| over the
    neighbours k of particle i that ``members`` marks (members[k] != 0: the held ones, with
    ``frozen``, or the whole bed, ``bed_members``) and its wall neighbours; (0, 0) if they sum
    to nothing."""
    sum_x = 0.0
    sum_z = 0.0
    for m in range(count[i]):
        j = neighbours[i, m]
        if m < moving_count[i] and members[j] == 0:      # not a member
            continue
        dx, dz = pair_offset(x, z, i, j, period_x)        # x_s - x_k
        weight = wendland_c2((dx * dx + dz * dz) ** 0.5, h)
        sum_x += dx * weight
        sum_z += dz * weight
    norm = (sum_x * sum_x + sum_z * sum_z) ** 0.5
    if norm > 0.0:
        return sum_x / norm, sum_z / norm
    return 0.0, 0.0


@njit(parallel=True, cache=True)
def bed_members(n, frozen, kind, moving_kind, phase, granular_phase, conc, c_bed, member):
    """member[i] = 1 for the particles that a bed normal sums (``numerics.bed_normal_from:
    bed``): the held ones (frozen != 0) and the rest of the freezing rule's bed, the moving
    sediment with c > c_bed, held or not; 0 for every other particle."""
    for i in prange(n):
        member[i] = 1 if (frozen[i] != 0 or is_bed_particle(
            i, kind, moving_kind, phase, granular_phase, conc, c_bed)) else 0


@njit(parallel=True, cache=True)
def bed_normals(n, ids, x, z, phase, frozen, water_phase, neighbours, moving_count, count, h,
                period_x, normal_x, normal_z, member):
    """The unit bed normal n [-] (module docstring) of every held particle of ``ids``
    (frozen != 0) with a water particle within the kernel's support 2h; zero for every other
    particle 0..n-1 (so that a pair reads the sum of its two particles' values: the held
    one's). The rigid neighbours k are the walls and the particles with member != 0: the
    held ones (member = frozen, ``numerics.bed_normal_from: held``) or the freezing rule's
    whole bed (``bed_members``, ``bed``)."""
    for i in prange(n):
        normal_x[i] = 0.0
        normal_z[i] = 0.0
    for a in prange(ids.size):
        i = ids[a]
        if frozen[i] == 0 or not water_within_support(i, x, z, phase, frozen, water_phase,
                                                      neighbours, moving_count, h, period_x):
            continue
        normal_x[i], normal_z[i] = held_neighbour_normal(i, x, z, member, neighbours,
                                                         moving_count, count, h, period_x)


@njit(parallel=True, cache=True)
def normals_of_the_bed_beneath(n, marked, x, z, frozen, neighbours, moving_count, count, h,
                               period_x, normal_x, normal_z):
    """The unit outward normal [-] of the held bed beneath each marked particle (marked = 1:
    the wet surface layer of ``rheology.held_by_water_stress``), from its held neighbours
    (frozen != 0) and walls alone; zero for the others. Called between the freezing rule and
    the conveying of ``bed_load`` (``materials.<sand>.conveyed_path: held_bed_tangent``),
    when the surface particles that the Shields test released are not held (frozen = 0): the
    normal is that of the bed they rest on, which their own arrangement does not tilt."""
    for i in prange(n):
        normal_x[i] = 0.0
        normal_z[i] = 0.0
        if marked[i] == 1:
            normal_x[i], normal_z[i] = held_neighbour_normal(i, x, z, frozen, neighbours,
                                                             moving_count, count, h, period_x)
