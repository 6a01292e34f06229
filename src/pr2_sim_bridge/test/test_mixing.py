"""Mixing indices (pure numpy): a segregated pile reads low, a random mixture reads about 1."""
import numpy as np
import pytest

from pr2_sim_bridge.mixing import lacey_index, neighbour_index


def _pile(rng, n=120):
    """Two ingredients in two layers (segregated) and the same grains shuffled (random)."""
    xy = rng.uniform(-0.08, 0.08, (n, 2))
    z = np.where(np.arange(n) < n // 2, rng.uniform(0.0, 0.03, n), rng.uniform(0.04, 0.07, n))
    pts = np.column_stack([xy, z])
    labels = np.array(['butter'] * (n // 2) + ['sugar'] * (n - n // 2))
    return pts, labels, rng.permutation(labels)


@pytest.mark.parametrize('index', [lacey_index, neighbour_index])
def test_segregated_low_random_high(index):
    rng = np.random.default_rng(4)
    pts, layered, shuffled = _pile(rng)
    seg = index(pts, layered)
    mix = index(pts, shuffled)
    assert seg.value < 0.35, seg
    assert mix.value > 0.8, mix
    assert set(mix.per_ingredient) == {'butter', 'sugar'}
    assert mix.passed(0.75) and not seg.passed(0.75)


def test_one_ingredient_or_nothing():
    one = neighbour_index(np.zeros((5, 3)) + np.arange(5)[:, None] * 0.01, ['flour'] * 5)
    assert one.value is None and one.passed(0.9)        # nothing to mix
    empty = lacey_index(np.zeros((0, 3)), [])
    assert empty.value is None and not empty.passed(0.9)
    with pytest.raises(ValueError):
        lacey_index(np.zeros((3, 3)), ['a', 'b'])
    with pytest.raises(ValueError):
        neighbour_index(np.zeros((3, 3)), ['a', 'b', 'a'], k=0)


def _face_on(offsets, yaws):
    """blade_face_on of a planned path: the tip at each offset, the face normal (gripper y) at each yaw."""
    from pr2_sim_bridge.mixing import blade_face_on
    tips = np.column_stack([offsets, np.zeros(len(offsets))])
    return blade_face_on(tips, np.column_stack([-np.sin(yaws), np.cos(yaws), np.zeros(len(yaws))]))


def test_stir_path_alternates_and_a_tangent_blade_turns_face_on_and_unwinds():
    from pr2_sim_bridge.mixing import stir_path
    # (orbits of small circles three to a turn: the tangent of the default orbit, half-radius circles 1.5 to
    # a turn, winds the wrist; the tangent blade is an option, off by default)
    for motion in ('circular', 'orbital'):
        offs, yaws = stir_path(0.05, 10, motion, blade='tangent', orbit_small=0.3, orbit_circles=3)
        start = np.array([[0.05, 0.0]])
        assert np.all(np.linalg.norm(offs, axis=1) <= 0.05 + 1e-9)
        # face normal along the motion nearly throughout (16 waypoints a circle: cos(11.25 deg) at worst)
        assert _face_on(np.vstack([start, offs]), np.concatenate([[0.0], yaws])) > 0.9
        # the wrist winds back with the alternating circles: no ten full turns to undo at the end
        assert np.max(np.abs(yaws)) < 3 * np.pi
        # the yaw changes smoothly (a blade flipping by pi would sweep the bowl sideways)
        assert np.max(np.abs(np.diff(yaws))) < 0.6
    # the old stir: the blade at one world yaw goes edge-on for half of each circle
    offs, yaws = stir_path(0.05, 10, 'circular', blade='fixed', alternate=False)
    assert np.all(yaws == 0.0)
    assert _face_on(np.vstack([[[0.05, 0.0]], offs]), np.concatenate([[0.0], yaws])) < 0.7
    # circles alternate direction (by default), every other one smaller with radii
    one, yaws = stir_path(0.05, 2, 'circular', n=16)
    assert one[3, 1] > 0 > one[16 + 3, 1] and np.all(yaws == 0.0)
    one, _ = stir_path(0.05, 4, 'circular', n=16, radii=[1.0, 0.5])
    assert np.allclose(np.linalg.norm(one, axis=1), np.repeat([0.05, 0.025, 0.05, 0.025], 16))
    with pytest.raises(ValueError):
        stir_path(0.05, 2, blade='sideways')
