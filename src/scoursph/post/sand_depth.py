"""How deep the sand that moves reaches: the depth a scene's sand layer needs.

``moving_sand_depths`` follows every sediment particle by its id from the first snapshot of a
run through the later ones and records its largest displacement from where it started; for
each threshold it gives the lowest starting height z [m] among the particles whose largest
displacement exceeded it. A scene's sand layer must reach below the deepest sand that moves,
with a margin; the layer's bottom is rigid.
"""
from __future__ import annotations

import numpy as np

from scoursph.sph.state import KIND_FLUID, PHASE_SEDIMENT


def sediment_by_id(snapshot) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(pid, x, z) of the sediment particles of a snapshot, sorted by pid."""
    keep = (snapshot["phase"].values == PHASE_SEDIMENT) & (snapshot["kind"].values == KIND_FLUID)
    pid = snapshot["pid"].values[keep]
    order = np.argsort(pid)
    return pid[order], snapshot["x"].values[keep][order], snapshot["z"].values[keep][order]


def largest_displacements(snapshots) -> tuple[np.ndarray, np.ndarray]:
    """(z at the start [m], largest displacement from the start [m]) of each sediment
    particle of the first snapshot, over the later ones. A particle that left the domain
    (the outlet) counts from its last snapshot."""
    snapshots = iter(snapshots)
    pid0, x0, z0 = sediment_by_id(next(snapshots))
    largest = np.zeros(pid0.size)
    for snapshot in snapshots:
        pid, x, z = sediment_by_id(snapshot)
        where = np.searchsorted(pid0, pid)
        found = (where < pid0.size) & (pid0[np.minimum(where, pid0.size - 1)] == pid)
        where, x, z = where[found], x[found], z[found]
        moved = np.hypot(x - x0[where], z - z0[where])
        largest[where] = np.maximum(largest[where], moved)
    return z0, largest


def moving_sand_depths(snapshots, thresholds) -> dict:
    """{threshold [m]: the lowest starting z [m] of a particle that moved more than it (NaN
    if none did)} over the snapshots of a run."""
    z0, largest = largest_displacements(snapshots)
    return {float(t): float(z0[largest > t].min()) if np.any(largest > t) else float("nan")
            for t in thresholds}
