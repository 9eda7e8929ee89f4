"""A submerged sediment bank (``config/scenes/sediment_slope_*.yaml``): how far its particles
moved and the angle of its face (mobile-bed issue, section 1).

Criterion (infinite cohesionless Mohr-Coulomb slope): a bank is stable iff its face is milder
than the friction angle phi. A bank *holds* when no particle moved 0.5 dx; it *fails* when the
largest displacement exceeds 1 dx, at least 15 particles moved beyond 0.5 dx and the face is
4 deg flatter (the criteria of ``tests/verification/test_granular_slopes.py``).
"""
import numpy as np

from ..sph.state import KIND_FLUID, PHASE_SEDIMENT


def sediment_by_pid(snapshot, names=("x", "z", "p", "mass", "pid")) -> dict:
    """The snapshot's columns ``names`` (by default x, z, p, mass, pid [m, m, Pa, kg/m, -]) of
    the moving sediment particles, ordered by pid."""
    keep = (snapshot.phase.values == PHASE_SEDIMENT) & (snapshot.kind.values == KIND_FLUID)
    order = np.argsort(snapshot.pid.values[keep])
    return {name: snapshot[name].values[keep][order] for name in names}


def displacement(first, last) -> np.ndarray:
    """|x_last - x_first| [m] of every sediment particle (the same particles in both)."""
    a, b = sediment_by_pid(first), sediment_by_pid(last)
    assert np.array_equal(a["pid"], b["pid"])          # same particles, none created or lost
    return np.hypot(b["x"] - a["x"], b["z"] - a["z"])


def face_angle(snapshot, dx: float, floor: float, top: float) -> float:
    """Slope of the bank face [deg]: line fit of the column tops (columns dx wide) between
    20 % and 80 % of the bank's height above its bed layer, floor < z < top [m]."""
    sed = sediment_by_pid(snapshot)
    column = np.floor(sed["x"] / dx).astype(int)
    xs = np.array([(c + 0.5) * dx for c in np.unique(column)])
    zs = np.array([sed["z"][column == c].max() + 0.5 * dx for c in np.unique(column)])
    low, high = floor + 0.2 * (top - floor), floor + 0.8 * (top - floor)
    face = (zs > low) & (zs < high)
    return float(np.degrees(np.arctan(-np.polyfit(xs[face], zs[face], 1)[0])))


def holds(moved: np.ndarray, dx: float) -> bool:
    """No particle moved 0.5 dx."""
    return bool(moved.max() < 0.5 * dx)


def fails(moved: np.ndarray, dx: float, face_before: float, face_after: float) -> bool:
    """More than 1 dx, at least 15 particles beyond 0.5 dx, the face 4 deg flatter."""
    return bool(moved.max() > dx and (moved > 0.5 * dx).sum() >= 15
                and face_after < face_before - 4.0)
