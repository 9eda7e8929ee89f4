"""Point probes: kernel (Shepard) averages of particle fields at fixed points (Figs. 5-6).

    f(x_p) = sum_j f_j V_j W(|x_p - x_j|, h) / sum_j V_j W(|x_p - x_j|, h)

over the particles given (the caller passes the water), with the 2-D Wendland C2 kernel
(paper Eq. 1) and V_j = m_j / rho_j. A probe with no particle within 2h (in the bed, in the
air) reads NaN.
"""
import numpy as np
from numba import njit

from scoursph.sph.kernel import SUPPORT_RADIUS_IN_H, wendland_c2


@njit(cache=True)
def _shepard_at_points(px, pz, x, z, volume, values, h, out):
    """out[f, p] = Shepard average of values[f] at probe p (NaN without a particle near)."""
    support = SUPPORT_RADIUS_IN_H * h
    for p in range(px.shape[0]):
        total = 0.0
        sums = np.zeros(values.shape[0])
        for j in range(x.shape[0]):
            dx = x[j] - px[p]
            dz = z[j] - pz[p]
            if abs(dx) >= support or abs(dz) >= support:
                continue
            weight = volume[j] * wendland_c2((dx * dx + dz * dz) ** 0.5, h)
            total += weight
            for f in range(values.shape[0]):
                sums[f] += weight * values[f, j]
        for f in range(values.shape[0]):
            out[f, p] = sums[f] / total if total > 0.0 else np.nan


def probe_averages(px, pz, x, z, volume, fields: dict, h: float) -> dict:
    """name -> values at the probes (px, pz) [m] of each field in ``fields`` (per particle)."""
    px, pz = np.asarray(px, dtype=float), np.asarray(pz, dtype=float)
    names = list(fields)
    values = np.array([np.asarray(fields[name], dtype=float) for name in names])
    out = np.empty((len(names), px.size))
    _shepard_at_points(px, pz, np.asarray(x, dtype=float), np.asarray(z, dtype=float),
                       np.asarray(volume, dtype=float), values.reshape(len(names), -1),
                       float(h), out)
    return {name: out[k] for k, name in enumerate(names)}
