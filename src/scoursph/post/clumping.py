"""Clumped particles and the water they carry into the bed (docs/t21_scour.md, "Clumped
particles").

Two particles of the paper's scheme that meet stay together: the Wendland C2 gradient
vanishes at r = 0, so the pair's pressure term does too. ``clumping`` counts, in one snapshot,
the fluid particles of each phase whose nearest fluid neighbour is closer than
``fraction`` dx, and the water particles that lie more than ``depth_in_dx`` dx below the top
of the sand in their column (columns ``column_width`` m wide), the water that has entered the
bed. Units: m; counts are numbers of particles.
"""
from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from scoursph.sph.state import KIND_FLUID, PHASE_SEDIMENT, PHASE_WATER


def nearest_distances(x: np.ndarray, z: np.ndarray, period_x: float = 0.0) -> np.ndarray:
    """Distance [m] from each point to its nearest other point; periodic in x with period
    period_x [m] if it is > 0."""
    if len(x) < 2:
        return np.full(len(x), np.inf)
    boxsize = None
    if period_x > 0.0:
        # periodic in x only: z shifted to start at 0 in a box too tall to wrap
        x, z = np.mod(x, period_x), z - z.min()
        x[x >= period_x] = 0.0       # np.mod of a tiny negative x rounds to the period
        boxsize = (period_x, 3.0 * z.max() + 1.0)
    points = np.column_stack((x, z))
    distances, _ = cKDTree(points, boxsize=boxsize).query(points, k=2)
    return distances[:, 1]


def water_below_the_sand_top(x, z, is_water, is_sand, column_width: float,
                             depth: float) -> np.ndarray:
    """Mask of the water particles more than ``depth`` [m] below the highest sand particle
    of their column (columns of ``column_width`` [m] from the leftmost particle)."""
    column = np.floor((x - x.min()) / column_width).astype(int)
    top = np.full(column.max() + 1, -np.inf)
    np.maximum.at(top, column[is_sand], z[is_sand])
    return is_water & (z < top[column] - depth)


def clumping(snapshot, dx: float, fraction: float = 0.2, column_width: float | None = None,
             depth_in_dx: float = 2.0) -> dict:
    """Counts of clumped particles and of water in the bed in one snapshot (module doc)."""
    fluid = snapshot["kind"].values == KIND_FLUID
    x, z = snapshot["x"].values[fluid], snapshot["z"].values[fluid]
    phase = snapshot["phase"].values[fluid]
    water, sand = phase == PHASE_WATER, phase == PHASE_SEDIMENT
    clumped = nearest_distances(x, z) < fraction * dx
    in_bed = (water_below_the_sand_top(x, z, water, sand, column_width or 2.0 * dx,
                                       depth_in_dx * dx)
              if sand.any() else np.zeros_like(water))
    return {"water_clumped": int(np.count_nonzero(clumped & water)),
            "sand_clumped": int(np.count_nonzero(clumped & sand)),
            "water_in_bed": int(np.count_nonzero(in_bed)),
            "water_in_bed_clumped": int(np.count_nonzero(in_bed & clumped))}
