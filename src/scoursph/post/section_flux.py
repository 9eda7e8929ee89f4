"""The sediment carried across a vertical section of the bed, split by how the particles move.

The granular component marks every sediment particle with ``frozen`` (``sph.state``): 1 held
in place by the freezing rule, 2 conveyed along the bed at a bed-load law's speed
(``sph.bed_load``), 0 free, moving by Eqs. 4-6 (a released face, a slide, suspension). A run
that writes ``frozen`` in its snapshots (``output.fields: [frozen]``) tells which of these
carried the sand out of a scour hole. Between two snapshots a sediment particle that crossed
the section x = x_s is counted with the sign of its crossing (downstream +) under the first
state that applies: free at either snapshot, else conveyed at either, else held at both (a
particle released and held again between the snapshots).
"""
from __future__ import annotations

import numpy as np

from ..sph.bed_load import CONVEYED
from .bank import sediment_by_pid

STATES = ("free", "conveyed", "held")
FREE = 0                       # the value of ``frozen`` of a particle moving by Eqs. 4-6


def sediment_columns(snapshot) -> dict:
    """pid, x [m], z [m], mass [kg/m] and frozen of the moving sediment particles of a
    snapshot, ordered by pid (``bank.sediment_by_pid``)."""
    return sediment_by_pid(snapshot, ("pid", "x", "z", "mass", "frozen"))


def crossing_state(frozen_before: np.ndarray, frozen_after: np.ndarray) -> np.ndarray:
    """Index into STATES of each particle's state over an interval (module docstring)."""
    free = (frozen_before == FREE) | (frozen_after == FREE)
    conveyed = ~free & ((frozen_before == CONVEYED) | (frozen_after == CONVEYED))
    return np.where(free, 0, np.where(conveyed, 1, 2))


def section_crossings(before: dict, after: dict, sections) -> np.ndarray:
    """Mass [kg/m] carried downstream (net) across each x of ``sections`` between two
    snapshots' ``sediment_columns``, by state: array (len(sections), len(STATES)). Particles
    present in only one of them (removed at the outlet) are left out."""
    _, index_before, index_after = np.intersect1d(before["pid"], after["pid"],
                                                  return_indices=True)
    x0, x1 = before["x"][index_before], after["x"][index_after]
    mass = after["mass"][index_after]
    state = crossing_state(before["frozen"][index_before], after["frozen"][index_after])
    carried = np.zeros((len(sections), len(STATES)))
    for row, x_section in enumerate(sections):
        sign = (x1 >= x_section).astype(float) - (x0 >= x_section).astype(float)
        carried[row] = np.bincount(state, weights=sign * mass, minlength=len(STATES))
    return carried
