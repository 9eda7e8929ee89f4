"""The particle state's bookkeeping: persistent ids survive removal and re-sorting."""
import numpy as np

from scoursph.sph.state import ParticleState


def columns(count, x0=0.0):
    return {"x": x0 + np.arange(count, dtype=float), "z": np.zeros(count)}


def test_ids_stay_unique_when_particles_are_removed_and_appended():
    # an inflow buffer appends and an outflow buffer removes particles all run long: the
    # ids (what tracking by particle reads) must never repeat. Removing 3 of 10 and then
    # appending 5 must give 12 distinct ids, the new ones after the old ones.
    s = ParticleState.allocate(20)
    s.append(**columns(10))
    s.permute(np.arange(10)[::-1])
    mask = np.zeros(10, dtype=bool)
    mask[[1, 4, 7]] = True
    s.remove(mask)
    s.append(**columns(5, x0=100.0))
    ids = s.live("pid")
    assert len(np.unique(ids)) == s.n == 12
    assert ids[-5:].tolist() == [10, 11, 12, 13, 14]
    # the initial particles keep the ids of their creation order, through the permutation
    initial = s.live("x") < 100.0
    assert np.array_equal(np.sort(ids[initial]), np.sort(s.live("x")[initial]).astype(int))
