"""Open-channel quantities from particles: water depth, depth-averaged velocity, jump toe.

The depth at x is the top of the water column in a bin of width ``bin_width`` (highest water
particle centre + dx/2) minus the bed elevation; the depth-averaged velocity is the mean u of
the water particles in the bin. The momentum function per unit width and density,
M(x) = int (p/rho + u^2) dz [m^3/s^2], is summed over the particles of a bin (area m/rho each);
between two sections of a jump on a frictionless horizontal bed it is conserved (Belanger).
Units: m, m/s, m^3/s^2.
"""
import numpy as np


def depth_profile(x, z, u, bins, bed: float, dx: float):
    """Depth h(x) [m] and depth-averaged velocity U(x) [m/s] at the bin centres (NaN where a
    bin holds no water)."""
    index = np.digitize(x, bins) - 1
    nbin = len(bins) - 1
    inside = (index >= 0) & (index < nbin)
    index = index[inside]
    top = np.full(nbin, -np.inf)
    np.maximum.at(top, index, z[inside])
    count = np.bincount(index, minlength=nbin)
    total_u = np.bincount(index, weights=u[inside], minlength=nbin)
    filled = count > 0
    depth = np.where(filled, top + 0.5 * dx - bed, np.nan)
    velocity = np.where(filled, total_u / np.maximum(count, 1), np.nan)
    return 0.5 * (bins[:-1] + bins[1:]), depth, velocity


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


def first_deeper_than(centres, depth, threshold: float) -> float:
    """First bin centre where the depth exceeds threshold [m] (NaN if none)."""
    above = np.flatnonzero(depth > threshold)
    return float(centres[above[0]]) if above.size else float("nan")
