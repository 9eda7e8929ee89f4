"""Open-channel quantities from particles: water depth, depth-averaged velocity, jump toe.

The depth profile is the solver's (``sph/free_surface.py``, re-exported here: the outflow
buffer and the tailgate hold the depth by the same measure that the diagnostics report).
The momentum function per unit width and density, M(x) = int (p/rho + u^2) dz [m^3/s^2], is summed over the particles of a bin (area m/rho each);
between two sections of a jump on a frictionless horizontal bed it is conserved (Belanger).
Units: m, m/s, m^3/s^2.
"""
import numpy as np

from ..sph.free_surface import depth_profile, first_deeper_than

__all__ = ["belanger_ratio", "depth_crossing", "depth_profile", "first_deeper_than",
           "jump_toe", "momentum_function_profile"]


def momentum_function_profile(x, u, p, rho, mass, bins):
    """M(x) = sum over the bin's particles of (p/rho + u^2) m/rho, divided by the bin width
    [m^3/s^2]; returns (pressure part, velocity part), zero where a bin holds no water."""
    index = np.digitize(x, bins) - 1
    nbin = len(bins) - 1
    inside = (index >= 0) & (index < nbin)
    area = mass[inside] / rho[inside]
    width = np.diff(bins)
    pressure = np.bincount(index[inside], weights=p[inside] / rho[inside] * area, minlength=nbin)
    velocity = np.bincount(index[inside], weights=u[inside] ** 2 * area, minlength=nbin)
    return pressure / width, velocity / width


def belanger_ratio(froude: float) -> float:
    """Sequent depth ratio h2/h1 = (sqrt(1 + 8 Fr1^2) - 1) / 2 (Belanger)."""
    return 0.5 * (np.sqrt(1.0 + 8.0 * froude**2) - 1.0)


def jump_toe(centres, depth, h1: float, h2: float) -> float:
    """First x where the depth exceeds the mean of the two sequent depths [m] (NaN if none)."""
    return first_deeper_than(centres, depth, 0.5 * (h1 + h2))


def depth_crossing(centres, depth, threshold: float) -> float:
    """x [m] where the depth first rises through threshold [m], interpolated linearly between
    the bin centres on either side (the first centre if it is already deeper; NaN if none):
    a position that moves continuously, not in steps of a bin."""
    above = np.flatnonzero(depth > threshold)
    if not above.size:
        return float("nan")
    k = above[0]
    if k == 0 or not np.isfinite(depth[k - 1]):
        return float(centres[k])
    share = (threshold - depth[k - 1]) / (depth[k] - depth[k - 1])
    return float(centres[k - 1] + share * (centres[k] - centres[k - 1]))
