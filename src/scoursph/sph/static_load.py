"""The load that the static test of the freezing rule reads (``materials.<sand>.static_load``;
not in the paper, whose bed is not frozen).

The static half of the freezing rule (``rheology``) and the conveyed row's test along its path
(``bed_load``) compare an acceleration with the Coulomb limit of the submerged weight,
g' sin phi. With ``particle`` (the default) that acceleration is the particle's own a_i, the
reaction the force sweep asks of the hold. With ``bed_patch`` it is the Shepard mean of the
reactions over the bed grains within the kernel's support (the particle itself included),

    a^P_i = sum_j V_j a_j W_ij / sum_j V_j W_ij,   j = i and every bed neighbour of i [m/s^2],

the bed neighbours being the sediment particles with c > c_bed (the freezing rule's bed, held
or not; walls are not grains). A grain of the bed is held by its contacts with the grains
around it. A load that pushes neighbouring grains in opposite directions, as the odd-even
(2 dx) mode of the pressure that a disordered flow over the bed carries (docs/granular.md,
"The channel from a disordered start": held rows' |a| 4-34 m/s^2 against g' sin phi =
3.2 m/s^2 where the bed broke up), loads the contacts between them, not the patch's friction
against the bed beneath; the kernel mean keeps 7 % of such a mode along one lattice axis and
3 % of the checkerboard (Wendland C2, h = 1.5 dx, a full lattice). A load common to the
patch passes whole: on a uniform slope at rest every grain's a_i is the same and a^P_i = a_i,
so the slope's verdict is the particle test's.
"""
from numba import njit, prange

from .kernel import wendland_c2
from .neighbours import pair_offset
from .rheology import is_bed_particle


@njit(parallel=True, cache=True)
def bed_patch_acceleration(n, kind, moving_kind, phase, granular_phase, conc, c_bed, x, z,
                           mass, rho, ax, az, neighbours, moving_count, h, period_x,
                           patch_ax, patch_az):
    """(patch_ax, patch_az) [m/s^2]: the Shepard mean a^P_i of the module docstring for every
    bed particle i (``rheology.is_bed_particle``); a_i itself for every other particle."""
    self_weight = wendland_c2(0.0, h)
    for i in prange(n):
        patch_ax[i] = ax[i]
        patch_az[i] = az[i]
        if not is_bed_particle(i, kind, moving_kind, phase, granular_phase, conc, c_bed):
            continue
        volume = mass[i] / rho[i] * self_weight
        weights = volume
        sum_x = volume * ax[i]
        sum_z = volume * az[i]
        for m in range(moving_count[i]):
            j = neighbours[i, m]
            if not is_bed_particle(j, kind, moving_kind, phase, granular_phase, conc, c_bed):
                continue
            dx, dz = pair_offset(x, z, i, j, period_x)
            volume = mass[j] / rho[j] * wendland_c2((dx * dx + dz * dz) ** 0.5, h)
            weights += volume
            sum_x += volume * ax[j]
            sum_z += volume * az[j]
        patch_ax[i] = sum_x / weights
        patch_az[i] = sum_z / weights
