"""Resting sediment (sph/resting_sediment.py): which particles rest, which wake, on a
neighbour table written by hand, and the model's sweep lists with and without the option."""
import numpy as np
import pytest

from scoursph.scene import SceneError, load_scene
from scoursph.run import prepare
from scoursph.sph.resting_sediment import (RestingSediment, resting_flags, set_zero,
                                           wake_disturbed, walls_of)
from scoursph.sph.state import KIND_FLUID, KIND_WALL

from ..conftest import SCENES

# a column of five sediment particles (0 top ... 4 bottom), each next to the ones above and
# below, the bottom one on two wall particles (5, 6); each row lists its non-wall neighbours
# first (moving_count), then its walls
NEIGHBOURS = np.array([[1, 0, 0],
                       [0, 2, 0],
                       [1, 3, 0],
                       [2, 4, 0],
                       [3, 5, 6],
                       [4, 6, 0],
                       [4, 5, 0]], dtype=np.uint32)
MOVING_COUNT = np.array([1, 2, 2, 2, 1, 1, 1], dtype=np.int32)
COUNT = np.array([1, 2, 2, 2, 3, 2, 2], dtype=np.int32)
KIND = np.array([KIND_FLUID] * 5 + [KIND_WALL] * 2, dtype=np.int8)


def flags(frozen):
    resting = np.zeros(7, dtype=np.int8)
    resting_flags(7, KIND, KIND_FLUID, np.array(frozen, dtype=np.int8), NEIGHBOURS,
                  MOVING_COUNT, resting)
    rate = np.ones(7)
    set_zero(np.flatnonzero(resting).astype(np.uint32), (rate, rate))
    return resting, rate


def test_a_particle_rests_when_it_and_its_non_wall_neighbours_are_frozen():
    # the top particle is not frozen: it and its neighbour 1 cannot rest, 2, 3 and 4 do
    resting, rate = flags([0, 1, 1, 1, 1, 0, 0])
    assert resting.tolist() == [0, 0, 1, 1, 1, 0, 0]
    assert rate.tolist() == [1, 1, 0, 0, 0, 1, 1]        # rates zeroed where it rests


def test_walls_never_rest_and_a_frozen_column_rests_whole():
    resting, _ = flags([1, 1, 1, 1, 1, 0, 0])
    assert resting.tolist() == [1, 1, 1, 1, 1, 0, 0]


def test_a_neighbour_that_unfreezes_wakes_exactly_its_resting_neighbours():
    resting = np.array([0, 0, 1, 1, 1, 0, 0], dtype=np.int8)
    ids = np.array([2, 3, 4], dtype=np.uint32)
    woken = np.zeros(7, dtype=np.uint32)
    frozen = np.array([0, 1, 0, 1, 1, 0, 0], dtype=np.int8)   # particle 2 started to move
    kept, count = wake_disturbed(ids, frozen, NEIGHBOURS, MOVING_COUNT, resting, woken)
    assert (kept, count) == (1, 2)
    assert woken[:2].tolist() == [2, 3] and ids[0] == 4        # 4 does not see 2
    assert resting.tolist() == [0, 0, 0, 0, 1, 0, 0]


def test_the_walls_of_woken_particles_join_the_geometry_sweep_once():
    near_active = np.array([0, 0, 0, 0, 0, 0, 0], dtype=np.int8)
    added = walls_of(np.array([3, 4], dtype=np.uint32), NEIGHBOURS, MOVING_COUNT, COUNT,
                     near_active)
    assert added.tolist() == [5, 6] and near_active[5] == near_active[6] == 1


def test_the_model_leaves_resting_particles_out_of_both_sweeps():
    """T21 at dx = 12.5 mm after its first steps: the resting particles are in neither sweep
    list, every other non-wall particle is."""
    scene = load_scene(SCENES / "t21_scour.yaml",
                       ["resolution.dx=0.0125", "materials.sand.skip_resting=true"])
    state, model = prepare(scene)
    model.evaluate(state)
    for _ in range(20):
        model.step(state)
    model.rebuild_neighbours(state)
    resting = next(c for c in model.components if isinstance(c, RestingSediment))
    ids = resting.resting_ids
    non_wall = np.flatnonzero(state.live("kind") != KIND_WALL)
    assert ids.size > 0
    assert not np.isin(ids, model.moving_ids).any() and not np.isin(ids, model.geometry_ids).any()
    assert np.array_equal(np.sort(np.concatenate((model.moving_ids, ids))), non_wall)
    assert np.all(state.live("drho")[ids] == 0.0) and np.all(state.live("frozen")[ids] == 1)


def test_skipping_resting_sediment_without_freezing_is_refused_by_name():
    with pytest.raises(SceneError, match=r"materials\.sand\.skip_resting.*freeze_unyielded"):
        load_scene(SCENES / "sediment_bed_still_water.yaml",
                   ["materials.sand.skip_resting=true", "materials.sand.freeze_unyielded=false"])


def test_a_scene_without_the_option_builds_no_resting_component():
    scene = load_scene(SCENES / "sediment_bed_still_water.yaml", ["resolution.dx=0.0125"])
    _, model = prepare(scene)
    assert model.resting_mask is None
    assert not any(isinstance(c, RestingSediment) for c in model.components)
