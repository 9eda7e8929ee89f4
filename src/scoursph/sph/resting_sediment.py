"""Resting sediment: bed particles left out of the step (``materials.<sand>.skip_resting``).

A speed option, not in the paper. Deep in a bed at rest, a sediment particle's rates are
computed at every step only to be discarded: the freezing rule (``rheology.freeze_unyielded``)
holds its velocity at zero, and with all its neighbours at rest nothing changes around it.

A sediment particle *rests* when it is frozen and every non-wall particle of its
neighbour-list row (all within 2h + skin, ``neighbours``) is frozen too. A resting particle
is no target of the force and geometry sweeps: its position and velocity stay (as a frozen
particle's), its density, k and epsilon stay at the values they had when it came to rest (its
rates are set to zero), and it still acts as a neighbour of the particles around it with that
state, as a wall particle does. A wall particle whose non-wall neighbours all rest leaves the
geometry sweep too and keeps its M and velocity gradient, which only resting particles read
(it stays in the wall sweep).

A resting particle wakes at the end of the first step in which it, or one of its non-wall
neighbours, is no longer frozen (``end_of_step``): it and the wall particles next to it are
appended to the sweep lists (``Model.activate``) until the next neighbour-list rebuild
classifies anew. The one step of delay is the step in which the neighbour started to move;
the resting particle's concentration (Eq. 3) cannot change before a neighbour moves.

Built by ``model.build_components`` only for a scene whose sediment asks for it: a scene
without sediment has no such component and pays nothing.
"""
import numpy as np
from numba import njit, prange

from .state import KIND_FLUID


@njit(parallel=True, cache=True)
def resting_flags(n, kind, fluid_kind, frozen, neighbours, moving_count, resting):
    """resting[i] = 1 for the frozen fluid particles i whose non-wall neighbours (the first
    moving_count[i] entries of row i) are all frozen, 0 for every other particle."""
    for i in prange(n):
        rests = kind[i] == fluid_kind and frozen[i] == 1
        k = 0
        while rests and k < moving_count[i]:
            rests = frozen[neighbours[i, k]] == 1
            k += 1
        resting[i] = 1 if rests else 0


@njit(cache=True)
def set_zero(ids, arrays):
    """arrays[.][ids] = 0 for each array of the tuple ``arrays``. (Serial: inside a prange,
    numba 0.68.1 drops the writes of a loop over a tuple of arrays.)"""
    for t in range(ids.size):
        for values in arrays:
            values[ids[t]] = 0.0


@njit(parallel=True, cache=True)
def walls_near_active(wall_ids, resting, neighbours, moving_count, near_active):
    """near_active[w] = 1 for the wall particles w of ``wall_ids`` with a non-wall neighbour
    that does not rest, 0 for the others."""
    for t in prange(wall_ids.size):
        w = wall_ids[t]
        found = 0
        for k in range(moving_count[w]):
            if resting[neighbours[w, k]] == 0:
                found = 1
                break
        near_active[w] = found


@njit(cache=True)
def walls_of(woken, neighbours, moving_count, count, near_active):
    """The wall neighbours of the particles ``woken`` that are not yet marked near_active,
    each once (uint32); marks them."""
    found = np.empty(woken.size * neighbours.shape[1], dtype=np.uint32)
    added = 0
    for t in range(woken.size):
        i = woken[t]
        for k in range(moving_count[i], count[i]):
            w = neighbours[i, k]
            if near_active[w] == 0:
                near_active[w] = 1
                found[added] = w
                added += 1
    return found[:added]


@njit(parallel=True, cache=True)
def wake_disturbed(resting_ids, frozen, neighbours, moving_count, resting, woken):
    """Wake the resting particles of ``resting_ids`` that are no longer frozen or have a
    non-wall neighbour that is not: resting[i] = 0 and i written to ``woken``; the others are
    kept, in order, at the front of resting_ids. Returns (kept, number woken). The test runs
    in parallel, the compaction in order."""
    disturbed = np.empty(resting_ids.size, dtype=np.int8)
    for t in prange(resting_ids.size):
        i = resting_ids[t]
        moved = frozen[i] != 1
        k = 0
        while not moved and k < moving_count[i]:
            moved = frozen[neighbours[i, k]] != 1
            k += 1
        disturbed[t] = 1 if moved else 0
    kept = 0
    count = 0
    for t in range(resting_ids.size):
        i = resting_ids[t]
        if disturbed[t]:
            resting[i] = 0
            woken[count] = i
            count += 1
        else:
            resting_ids[kept] = i
            kept += 1
    return kept, count


class RestingSediment:
    """Model component: which sediment particles rest, and when they wake (module docstring)."""

    def __init__(self):
        self.resting = np.zeros(0, dtype=np.int8)
        self.woken_ids = np.zeros(0, dtype=np.uint32)
        self.wall_near_active = np.zeros(0, dtype=np.int8)
        self.resting_ids = np.zeros(0, dtype=np.uint32)
        self.woken = 0          # particles woken between sweep-list updates, over the run

    def resting_mask(self, model, s, walls_near_fluid) -> tuple[np.ndarray, np.ndarray]:
        """(the particles that rest now, as a boolean array over the live ones; which of the
        wall particles ``walls_near_fluid`` the geometry sweep still needs: those near a
        particle that does not rest, whose M and velocity gradient a pair sweep reads). The
        resting particles' rates are set to zero. Called by ``Model.update_sweep_lists``."""
        if self.resting.size < s.capacity:
            self.resting = np.zeros(s.capacity, dtype=np.int8)
            self.woken_ids = np.zeros(s.capacity, dtype=np.uint32)
            self.wall_near_active = np.zeros(s.capacity, dtype=np.int8)
        n = s.n
        resting_flags(n, s.kind, KIND_FLUID, s.frozen, model.neighbours, model.moving_count,
                      self.resting)
        mask = self.resting[:n] == 1
        self.resting_ids = np.flatnonzero(mask).astype(np.uint32)
        set_zero(self.resting_ids, (s.ax, s.az, s.drho, s.xsph_u, s.xsph_w, s.dk, s.deps))
        walls_near_active(walls_near_fluid, self.resting, model.neighbours, model.moving_count,
                          self.wall_near_active)
        return mask, self.wall_near_active[walls_near_fluid] == 1

    def end_of_step(self, model, s) -> None:
        """Wake the resting particles whose neighbourhood moved in this step."""
        if self.resting_ids.size == 0 or s.layout != model.layout_at_build:
            return      # nothing rests, or the next evaluation rebuilds the lists anyway
        kept, count = wake_disturbed(self.resting_ids, s.frozen, model.neighbours,
                                     model.moving_count, self.resting, self.woken_ids)
        if count:
            woken = self.woken_ids[:count].copy()
            self.resting_ids = self.resting_ids[:kept]
            self.woken += count
            model.activate(woken, walls_of(woken, model.neighbours, model.moving_count,
                                           model.count, self.wall_near_active))

    def log_fields(self, model, s) -> dict:
        return {"n_resting": int(self.resting_ids.size), "resting_woken": self.woken}
