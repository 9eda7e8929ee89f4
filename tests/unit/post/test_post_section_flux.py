"""The sediment carried across a section by state, against particles moved by hand."""
import numpy as np
import xarray as xr

from scoursph.post.section_flux import STATES, crossing_state, section_crossings, sediment_columns


def snapshot(x, frozen, phase=None, pid=None):
    count = len(x)
    return xr.Dataset({
        "x": ("particle", np.asarray(x, float)), "z": ("particle", np.zeros(count)),
        "mass": ("particle", np.full(count, 2.0)),
        "frozen": ("particle", np.asarray(frozen, np.int8)),
        "phase": ("particle", np.ones(count, np.int8) if phase is None else np.asarray(phase)),
        "kind": ("particle", np.zeros(count, np.int8)),
        "pid": ("particle", np.arange(count) if pid is None else np.asarray(pid))})


def test_a_state_over_an_interval_is_free_first_then_conveyed_then_held():
    before = np.array([0, 1, 2, 1, 2, 1])
    after = np.array([1, 0, 1, 2, 2, 1])
    assert [STATES[s] for s in crossing_state(before, after)] == [
        "free", "free", "conveyed", "conveyed", "conveyed", "held"]


def test_crossings_count_each_particle_once_with_its_direction_and_state():
    # pid 0 free 0.05 -> 0.15 (crosses 0.1 downstream); pid 1 conveyed 0.12 -> 0.08 (crosses
    # 0.1 upstream); pid 2 conveyed 0.09 -> 0.25 (crosses 0.1 and 0.2); pid 3 a water
    # particle that crosses (left out); pid 4 held, not moving; pid 5 removed at the outlet
    first = snapshot([0.05, 0.12, 0.09, 0.05, 0.3, 0.19], [0, 2, 2, 0, 1, 2],
                     phase=[1, 1, 1, 0, 1, 1])
    second = snapshot([0.15, 0.08, 0.25, 0.15, 0.3], [0, 2, 2, 0, 1], phase=[1, 1, 1, 0, 1])
    carried = section_crossings(sediment_columns(first), sediment_columns(second), [0.1, 0.2])
    free, conveyed, held = (STATES.index(s) for s in ("free", "conveyed", "held"))
    assert carried[0, free] == 2.0 and carried[0, conveyed] == 0.0 and carried[0, held] == 0.0
    assert carried[1, conveyed] == 2.0 and carried[1, free] == 0.0
    # the totals: mass is conserved across each section's count (two particles of 2 kg/m
    # downstream and one upstream at x = 0.1)
    assert carried[0].sum() == 2.0 + 2.0 - 2.0
