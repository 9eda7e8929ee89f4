"""Hydrostatic pore pressure from the local free surface (the effective pressure of Eq. 4).

The Mohr-Coulomb yield stress of the bed (paper Eq. 4) is carried by the grain skeleton, so
the pressure in it is the effective pressure p' = p - p_pore, with the pore water hydrostatic
below the free surface *above the particle*:

    p_pore(x, z) = rho_w |g| max(eta(x) - z, 0)      [Pa]

eta(x) [m] is the free surface: in columns one particle spacing wide across the domain, the
highest material particle (water or sediment, buffers included, walls not) plus half a
particle spacing (a particle centre lies dx/2 below the surface it bounds). A column
without particles takes the surface of its neighbours by linear interpolation, and a
3-column running median removes single splash particles flying above the surface. Over a
scour hole the surface runs from h_c = 0.048 m over the crest to 0.14 m above the deepest
bed point; a fixed still-water level would put an error of order rho_w g 0.05 m = 500 Pa
into an effective stress of about 900 Pa at 0.1 m depth (issue 14).

Under a bed at rest with total pressure p = rho_w g (eta - z_b) + rho_sat g (z_b - z), this
gives p' = (rho_sat - rho_w) g (z_b - z), the submerged weight of the bed above the particle.
"""
import numpy as np
from numba import njit

from .state import PHASE_SEDIMENT

NO_SURFACE = -1.0e300


def column_count(x_min: float, x_max: float, bin_width: float) -> int:
    """The number of columns of width bin_width [m] that cover [x_min, x_max] (at least 1)."""
    return max(1, int(np.ceil((x_max - x_min) / bin_width)))


@njit(inline="always", cache=True)
def column_of(x, x0, bin_width, columns):
    """The column of position x [m] among ``columns`` of width bin_width from x0, those
    beyond either end taken into the end column."""
    return min(max(int((x - x0) / bin_width), 0), columns - 1)


@njit(cache=True)
def column_tops(n, x, z, kind, wall_kind, x0, bin_width, tops):
    """tops[b] = highest z [m] of the non-wall particles with x in bin b (NO_SURFACE if none).
    Serial: one pass over the particles with a max into a small array."""
    nb = tops.shape[0]
    for b in range(nb):
        tops[b] = NO_SURFACE
    for i in range(n):
        if kind[i] == wall_kind:
            continue
        b = int((x[i] - x0) / bin_width)
        if 0 <= b < nb and z[i] > tops[b]:
            tops[b] = z[i]


@njit(inline="always", cache=True)
def median_of_three(a, b, c):
    """The middle one of three values (exact: a selection, no arithmetic)."""
    return max(min(a, b), min(max(a, b), c))


@njit(cache=True)
def interpolate_missing(values, valid, out):
    """out = values where valid, linearly interpolated from the valid neighbours elsewhere (the
    ends held), as np.interp over the column index. False if no column is valid."""
    index = np.arange(values.size).astype(np.float64)
    where = np.flatnonzero(valid)
    if where.size == 0:
        return False
    out[:] = np.interp(index, index[where], values[where])
    return True


@njit(cache=True)
def surface_from_tops(tops, half_spacing, surface, periodic):
    """Free surface per column [m] into ``surface``, from the column tops: empty columns
    interpolated from their neighbours, a 3-column running median (the end columns padded
    with themselves, or with the columns across the seam if ``periodic``: the columns then
    tile one period of x), plus half a particle spacing. All NaN, and False, if every column
    is empty."""
    if not interpolate_missing(tops, tops > NO_SURFACE / 2, surface):
        surface[:] = np.nan
        return False
    nb = surface.size
    if nb >= 3:
        previous = surface[nb - 1] if periodic else surface[0]
        first = surface[0]
        for b in range(nb):
            here = surface[b]
            if b + 1 < nb:
                following = surface[b + 1]
            else:
                following = first if periodic else here
            surface[b] = median_of_three(previous, here, following)
            previous = here
    for b in range(nb):
        surface[b] += half_spacing
    return True


@njit(inline="always", cache=True)
def column_value(x, x0, bin_width, values, periodic):
    """A per-column value at x [m], linear between column centres and held beyond the end
    centres (np.interp over the centres), or, if ``periodic`` (the columns tile one period),
    linear across the seam between the last column's centre and the first's."""
    nb = values.shape[0]
    s = (x - x0) / bin_width - 0.5
    b = int(np.floor(s))
    f = s - b
    if periodic:
        return (1.0 - f) * values[b % nb] + f * values[(b + 1) % nb]
    if b < 0:
        return values[0]
    if b >= nb - 1:
        return values[nb - 1]
    return (1.0 - f) * values[b] + f * values[b + 1]


def columns_of_the_domain(x_min: float, x_max: float, dx: float, periodic: bool):
    """(count, width [m]) of the bed and surface columns: width dx over [x_min, x_max], or,
    in a domain periodic in x, the nearest whole number of columns that tile the period (at
    least 3), so that the column after the last one is the first."""
    if not periodic:
        return column_count(x_min, x_max, dx), dx
    count = max(3, int(round((x_max - x_min) / dx)))
    return count, (x_max - x_min) / count


@njit(cache=True)
def pore_pressure_below(n, x, z, kind, moving_kind, surface, x0, bin_width, pore_weight,
                        pore, periodic):
    """pore[i] = pore_weight max(eta(x_i) - z_i, 0) [Pa] for moving particles, eta linearly
    interpolated between column centres (pore_weight = rho_w |g| [Pa/m])."""
    for i in range(n):
        if kind[i] != moving_kind:
            pore[i] = 0.0
            continue
        eta = column_value(x[i], x0, bin_width, surface, periodic)
        pore[i] = pore_weight * max(eta - z[i], 0.0)


class LocalSurfacePorePressure:
    """Pore pressure under the free surface found from the particles, every step."""

    def __init__(self, x_min: float, x_max: float, dx: float, pore_weight: float,
                 periodic: bool = False):
        self.x0 = x_min
        self.periodic = periodic
        columns, self.bin_width = columns_of_the_domain(x_min, x_max, dx, periodic)
        self.half_spacing = 0.5 * dx
        self.tops = np.empty(columns)
        self.pore_weight = pore_weight
        self.surface = np.full(self.tops.size, np.nan)

    def update(self, s, moving_kind: int, wall_kind: int, pore: np.ndarray) -> bool:
        """Pore pressure of the live particles into ``pore``; False (and pore 0) if no column
        holds a particle."""
        found = free_surface_pore_pressure(s.n, s.x, s.z, s.kind, moving_kind, wall_kind,
                                           self.x0, self.bin_width, self.half_spacing,
                                           self.pore_weight, self.tops, self.surface, pore,
                                           self.periodic)
        if not found:
            pore[:s.n] = 0.0
        return found


@njit(cache=True)
def free_surface_pore_pressure(n, x, z, kind, moving_kind, wall_kind, x0, bin_width,
                               half_spacing, pore_weight, tops, surface, pore, periodic):
    """The free-surface rule in one compiled call: column tops, surface, pore pressure below
    it [Pa]. False (pore unset) if no column holds a particle."""
    column_tops(n, x, z, kind, wall_kind, x0, bin_width, tops)
    if not surface_from_tops(tops, half_spacing, surface, periodic):
        return False
    pore_pressure_below(n, x, z, kind, moving_kind, surface, x0, bin_width, pore_weight, pore,
                        periodic)
    return True


@njit(cache=True)
def sediment_tops(n, x, z, kind, phase, wall_kind, sediment_phase, x0, bin_width, bed_top):
    """bed_top[b] = highest z [m] of the non-wall sediment particles with x in column b
    (NO_SURFACE if none). Serial."""
    nb = bed_top.shape[0]
    for b in range(nb):
        bed_top[b] = NO_SURFACE
    for i in range(n):
        if kind[i] != wall_kind and phase[i] == sediment_phase:
            b = int((x[i] - x0) / bin_width)
            if 0 <= b < nb and z[i] > bed_top[b]:
                bed_top[b] = z[i]


@njit(cache=True)
def bed_surface_water_pressure(n, x, z, p, kind, phase, wall_kind, sediment_phase, x0,
                               bin_width, band, rho_g_w, bed_top, pressure_sum, counts):
    """Per column: bed_top[b] = highest sediment particle [m] (NO_SURFACE if none), and the
    water pressure at that level, the mean of p + rho_w g (z - bed_top) over the water
    particles less than ``band`` above it (pressure_sum / counts) [Pa]. Serial."""
    nb = bed_top.shape[0]
    for b in range(nb):
        pressure_sum[b] = 0.0
        counts[b] = 0
    sediment_tops(n, x, z, kind, phase, wall_kind, sediment_phase, x0, bin_width, bed_top)
    for i in range(n):
        if kind[i] == wall_kind or phase[i] == sediment_phase:
            continue
        b = int((x[i] - x0) / bin_width)
        if 0 <= b < nb and bed_top[b] > NO_SURFACE / 2 and bed_top[b] < z[i] < bed_top[b] + band:
            pressure_sum[b] += p[i] + rho_g_w * (z[i] - bed_top[b])
            counts[b] += 1


@njit(cache=True)
def pore_pressure_below_bed(n, x, z, kind, phase, moving_kind, sediment_phase, surface, x0,
                            bin_width, pore_weight, bed_top, pressure_sum, counts, bed,
                            at_bed, pore, periodic):
    """The bed-surface rule for the sediment particles (``BedSurfacePorePressure``), given the
    free surface and the columns' bed tops and water pressures: pore = p_w(z_bed) + rho_w |g|
    (z_bed - z) [Pa], both interpolated in x between column centres. bed and at_bed are work
    arrays (one per column)."""
    nb = bed_top.size
    if not interpolate_missing(bed_top, bed_top > NO_SURFACE / 2, bed):
        return
    for b in range(nb):
        if counts[b] > 0:
            at_bed[b] = pressure_sum[b] / counts[b]
        else:    # the free-surface value at the bed where no water particle lies on it
            at_bed[b] = pore_weight * max(surface[b] - bed[b], 0.0)
    for i in range(n):          # in place: no work arrays allocated per step
        if kind[i] == moving_kind and phase[i] == sediment_phase:
            pore[i] = (column_value(x[i], x0, bin_width, at_bed, periodic)
                       + pore_weight * (column_value(x[i], x0, bin_width, bed, periodic)
                                        - z[i]))


class BedSurfacePorePressure(LocalSurfacePorePressure):
    """Pore water in hydraulic contact with the water on the bed: at the bed surface the pore
    pressure is the water pressure there, below it hydrostatic,

        p_pore(x, z) = p_w(x, z_bed) + rho_w |g| (z_bed(x) - z)      [Pa],

    with z_bed the highest sediment particle of the column (one particle spacing wide) and
    p_w(x, z_bed) the mean pressure of the water particles within 2 dx above it, carried
    hydrostatically to z_bed. This includes what a hydrostatic pore pressure under the free
    surface misses: the dynamic pressure of a jet on the bed and the non-hydrostatic pressure
    under a jump (measured in the T21 scene at dx = 12.5 mm, t = 9 s: the water on the bed
    was 70-180 Pa above rho_w g (eta - z), and the effective pressure of the top bed layer
    200-555 Pa against a submerged weight of about 60 Pa). Columns without water on the bed
    take the free-surface rule; columns without sediment are interpolated."""

    def __init__(self, x_min: float, x_max: float, dx: float, pore_weight: float,
                 periodic: bool = False):
        super().__init__(x_min, x_max, dx, pore_weight, periodic)
        self.band = 2.0 * dx
        self.bed_top = np.empty(self.tops.size)
        self.pressure_sum = np.empty(self.tops.size)
        self.counts = np.zeros(self.tops.size, dtype=np.int64)
        self.bed = np.empty(self.tops.size)
        self.at_bed = np.empty(self.tops.size)

    def update(self, s, moving_kind: int, wall_kind: int, pore: np.ndarray) -> bool:
        if not super().update(s, moving_kind, wall_kind, pore):   # the free-surface rule
            return False
        bed_surface_water_pressure(s.n, s.x, s.z, s.p, s.kind, s.phase, wall_kind,
                                   PHASE_SEDIMENT, self.x0, self.bin_width, self.band,
                                   self.pore_weight, self.bed_top, self.pressure_sum,
                                   self.counts)
        pore_pressure_below_bed(s.n, s.x, s.z, s.kind, s.phase, moving_kind, PHASE_SEDIMENT,
                                self.surface, self.x0, self.bin_width, self.pore_weight,
                                self.bed_top, self.pressure_sum, self.counts, self.bed,
                                self.at_bed, pore, self.periodic)
        return True


class FixedLevelPorePressure:
    """Pore pressure below a fixed still-water level (``pore_water_level``)."""

    def __init__(self, level: float, pore_weight: float):
        self.level = level
        self.pore_weight = pore_weight

    def update(self, s, moving_kind: int, wall_kind: int, pore: np.ndarray) -> bool:
        n = s.n
        pore[:n] = self.pore_weight * np.maximum(self.level - s.z[:n], 0.0)
        pore[:n][s.kind[:n] != moving_kind] = 0.0
        return True
