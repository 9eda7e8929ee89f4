"""Effective pressure of Eq. 4 from the depth below the local bed surface.

The Mohr-Coulomb yield stress of the paper's Eq. 4 takes the pressure of the grain skeleton.
``yield_pressure: effective`` takes it from the SPH pressure less the pore pressure
(``pore_pressure``), so the weakly compressible method's pressure noise and any pressure
jump at the water-sediment interface go straight into the yield stress: at the top bed row
the submerged weight is only (rho_b - rho_w) |g| dx / 2 = 49 Pa at dx = 10 mm. Following
Ghaitanellis et al. (2018, Adv. Water Resour. 111:156), ``yield_pressure: bed_depth`` takes
it from the geometry instead, as the submerged weight of the bed above the particle,

    p'(x, z) = (rho_b - rho_w) |g| max(z_bed(x) - z, 0)      [Pa],

with z_bed the local bed surface: per column one particle spacing wide, the highest sediment
particle plus dx/2, columns without sediment interpolated, a 3-column running median against
single grains carried above the bed (``pore_pressure.surface_from_tops``). It is the
effective stress of a bed at rest by construction (exact on a flat bed), and on a moving bed
it ignores the stress the flow transmits into the skeleton (seepage, the dynamic pressure of
a jet), which the SPH pressure carries.
"""
import numpy as np
from numba import njit

from .pore_pressure import column_value, columns_of_the_domain, sediment_tops, surface_from_tops
from .state import PHASE_SEDIMENT


@njit(cache=True)
def pressure_below_bed(n, x, z, kind, moving_kind, bed, x0, bin_width, submerged_weight,
                       out, periodic):
    """out[i] = submerged_weight max(z_bed(x_i) - z_i, 0) [Pa] for moving particles (0 for
    the others), z_bed linear between column centres (across the seam if ``periodic``);
    submerged_weight = (rho_b - rho_w) |g| [Pa/m]."""
    for i in range(n):
        if kind[i] != moving_kind:
            out[i] = 0.0
            continue
        out[i] = submerged_weight * max(column_value(x[i], x0, bin_width, bed, periodic)
                                        - z[i], 0.0)


class BedDepthPressure:
    """The skeleton pressure of Eq. 4 from the depth below the local bed surface (module
    docstring), updated once per step."""

    def __init__(self, x_min: float, x_max: float, dx: float, submerged_weight: float,
                 periodic: bool = False):
        """periodic: the domain is periodic in x, and the columns tile its period with the
        column after the last one the first (``pore_pressure.columns_of_the_domain``)."""
        self.x0 = x_min
        self.periodic = periodic
        columns, self.bin_width = columns_of_the_domain(x_min, x_max, dx, periodic)
        self.half_spacing = 0.5 * dx
        self.submerged_weight = submerged_weight
        self.tops = np.empty(columns)
        self.bed = np.full(self.tops.size, np.nan)

    def update(self, s, moving_kind: int, wall_kind: int, out: np.ndarray) -> bool:
        """Skeleton pressure of the live particles into ``out``; False (and out 0) if no
        column holds sediment."""
        sediment_tops(s.n, s.x, s.z, s.kind, s.phase, wall_kind, PHASE_SEDIMENT, self.x0,
                      self.bin_width, self.tops)
        if not surface_from_tops(self.tops, self.half_spacing, self.bed, self.periodic):
            out[:s.n] = 0.0
            return False
        pressure_below_bed(s.n, s.x, s.z, s.kind, moving_kind, self.bed, self.x0,
                           self.bin_width, self.submerged_weight, out, self.periodic)
        return True
