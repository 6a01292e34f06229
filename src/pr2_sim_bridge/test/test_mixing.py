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
