"""How well a bowl is mixed: Lacey's mixing index over the particles of each ingredient.

Lacey (1954): split the bowl into cells, take the concentration c of one component in each cell
(``n_c`` particles), and compare its variance across cells with the two limits

    sigma0^2 = p (1 - p)            fully segregated (every cell holds one component)
    sigmaR^2 = p (1 - p) / n        random mixture (cells of n particles)
    M = (sigma0^2 - sigma^2) / (sigma0^2 - sigmaR^2)     0 = segregated, 1 = random

with ``p`` the component's overall fraction and ``sigma^2`` the particle-weighted variance of c.
With several ingredients each one is a component against the rest; the bowl's index is their
mean weighted by p (M is clipped to [0, 1]: an ordered, better-than-random mixture reads 1).

Cells are cubes of ``cell_m`` in the bowl's own frame (so tilting the bowl does not change the
index); cells with fewer than ``min_per_cell`` particles are left out (their concentration is
noise). Pure numpy: no world, no ROS.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class MixingIndex:
    """Lacey's index of one bowl's contents."""

    value: float | None              # None: fewer than two ingredients or too few filled cells
    per_ingredient: dict
    n_particles: int
    n_cells: int

    def passed(self, threshold: float) -> bool:
        """Mixed enough (a single ingredient is trivially mixed)."""
        if len(self.per_ingredient) < 2 and self.n_particles:
            return True
        return self.value is not None and self.value >= threshold


def lacey_index(points, labels, cell_m: float = 0.03, min_per_cell: int = 3) -> MixingIndex:
    """Lacey's index of particles ``points`` (N, 3; any fixed frame) labelled by ingredient."""
    if cell_m <= 0 or min_per_cell < 1:
        raise ValueError('cell_m must be > 0 and min_per_cell >= 1')
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    labels = np.asarray(labels)
    if len(labels) != len(pts):
        raise ValueError('one label per point')
    names = sorted(set(labels.tolist()))
    if len(pts) == 0 or len(names) < 2:
        return MixingIndex(None, {n: None for n in names}, len(pts), 0)
    cells = np.floor((pts - pts.min(axis=0)) / cell_m).astype(int)
    _, cell_of, counts = np.unique(cells, axis=0, return_inverse=True, return_counts=True)
    cell_of = cell_of.reshape(-1)
    keep = counts >= min_per_cell
    if keep.sum() < 2:
        return MixingIndex(None, {n: None for n in names}, len(pts), int(keep.sum()))
    n_c = counts[keep].astype(float)
    n_mean = float(n_c.mean())
    per, weights = {}, {}
    for name in names:
        hits = np.bincount(cell_of, weights=(labels == name).astype(float),
                           minlength=len(counts))[keep]
        c = hits / n_c
        p = float(hits.sum() / n_c.sum())
        s0 = p * (1.0 - p)
        sr = s0 / n_mean
        if s0 - sr <= 1e-12:
            continue
        s2 = float(np.sum(n_c * (c - p) ** 2) / n_c.sum())
        per[name] = float(np.clip((s0 - s2) / (s0 - sr), 0.0, 1.0))
        weights[name] = p
    if not per:
        return MixingIndex(None, {n: None for n in names}, len(pts), int(keep.sum()))
    total = sum(weights.values())
    value = sum(per[n] * weights[n] for n in per) / total
    return MixingIndex(float(value), per, len(pts), int(keep.sum()))


def neighbour_index(points, labels, k: int = 6) -> MixingIndex:
    """Nearest-neighbour mixing index: the fraction of each particle's ``k`` nearest neighbours
    that belong to another ingredient, summed over particles, over what a random mixture gives
    ((N - N_own) / (N - 1) per particle). 0 = segregated, 1 = random (clipped)."""
    if k < 1:
        raise ValueError('k must be >= 1')
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    labels = np.asarray(labels)
    if len(labels) != len(pts):
        raise ValueError('one label per point')
    names = sorted(set(labels.tolist()))
    n = len(pts)
    if n < 2 or len(names) < 2:
        return MixingIndex(None, {name: None for name in names}, n, 0)
    k = min(k, n - 1)
    d2 = np.sum((pts[:, None, :] - pts[None, :, :]) ** 2, axis=-1)
    np.fill_diagonal(d2, np.inf)
    nearest = np.argpartition(d2, k - 1, axis=1)[:, :k]
    other = (labels[nearest] != labels[:, None]).mean(axis=1)
    own = np.array([np.count_nonzero(labels == lab) for lab in labels])
    expected = (n - own) / (n - 1)
    per = {}
    for name in names:
        m = labels == name
        per[name] = float(np.clip(other[m].sum() / expected[m].sum(), 0.0, 1.0))
    value = float(np.clip(other.sum() / expected.sum(), 0.0, 1.0))
    return MixingIndex(value, per, n, 0)
