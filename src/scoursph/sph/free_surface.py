"""Water depth from particles: the top of the water column in bins along x. Units: m, m/s.

The depth at x is the top of the water column in a bin of width ``bin_width`` (highest water
particle centre + dx/2) minus the bed elevation; the depth-averaged velocity is the mean u of
the water particles in the bin.

Home: the solver needs this measure at run time (the outflow buffer's depth law and the
tailgate's toe, ``sph/open_boundaries.py``), and post-processing needs the same measure to
report the depth those controls hold. ``sph`` may not import ``post`` (DESIGN.md, Sect. 1),
so the function lives here and ``post.depth`` re-exports it: one definition of the depth, so
that a diagnostic measures exactly what the controller holds. It is a compiled function of
plain arrays with no solver state, the same kind of exception to "post uses nothing of the
solver" as ``sph.kernel``.
"""
import numpy as np
from numba import njit


@njit(cache=True)
def depth_profile(x, z, u, bins, bed: float, dx: float):
    """Depth h(x) [m] and depth-averaged velocity U(x) [m/s] at the bin centres (NaN where a
    bin holds no water). A particle at x lies in bin b where bins[b] <= x < bins[b + 1]
    (``np.digitize``). Compiled: the outflow buffer's depth law calls it at every step."""
    nbin = len(bins) - 1
    top = np.full(nbin, -np.inf)
    count = np.zeros(nbin, dtype=np.int64)
    total_u = np.zeros(nbin)
    for i in range(x.size):
        b = np.searchsorted(bins, x[i], side="right") - 1
        if 0 <= b < nbin:
            top[b] = max(top[b], z[i])
            count[b] += 1
            total_u[b] += u[i]
    depth = np.full(nbin, np.nan)
    velocity = np.full(nbin, np.nan)
    for b in range(nbin):
        if count[b] > 0:
            depth[b] = top[b] + 0.5 * dx - bed
            velocity[b] = total_u[b] / count[b]
    return 0.5 * (bins[:-1] + bins[1:]), depth, velocity


def first_deeper_than(centres, depth, threshold: float) -> float:
    """First bin centre where the depth exceeds threshold [m] (NaN if none)."""
    above = np.flatnonzero(depth > threshold)
    return float(centres[above[0]]) if above.size else float("nan")
