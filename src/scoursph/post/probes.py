"""Point probes: kernel (Shepard) averages of particle fields at fixed points (Figs. 5-6).

    f(x_p) = sum_j f_j V_j W(|x_p - x_j|, h) / sum_j V_j W(|x_p - x_j|, h)

over the particles given (the caller passes the water), with the 2-D Wendland C2 kernel
(paper Eq. 1) and V_j = m_j / rho_j. A probe with no particle within 2h (in the bed, in the
air) reads NaN.
"""
import numpy as np

from scoursph.sph.kernel import SUPPORT_RADIUS_IN_H, wendland_c2


def probe_averages(px, pz, x, z, volume, fields: dict, h: float) -> dict:
    """name -> values at the probes (px, pz) [m] of each field in ``fields`` (per particle)."""
    px, pz = np.asarray(px, dtype=float), np.asarray(pz, dtype=float)
    out = {name: np.full(px.size, np.nan) for name in fields}
    support = SUPPORT_RADIUS_IN_H * h
    for p in range(px.size):
        near = np.flatnonzero((np.abs(x - px[p]) < support) & (np.abs(z - pz[p]) < support))
        if near.size == 0:
            continue
        r = np.hypot(x[near] - px[p], z[near] - pz[p])
        weight = volume[near] * np.array([wendland_c2(ri, h) for ri in r])
        total = weight.sum()
        if total <= 0.0:
            continue
        for name, values in fields.items():
            out[name][p] = float(np.dot(weight, values[near]) / total)
    return out
