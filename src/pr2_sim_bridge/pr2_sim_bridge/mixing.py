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

import math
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


def stir_path(rho: float, reps: int, motion: str = 'circular', n: int = 16,
              blade: str = 'fixed', alternate: bool = True, radii=(1.0,),
              max_turn: float = 0.5, orbit_small: float = 0.5,
              orbit_circles: float = 1.5) -> tuple[np.ndarray, np.ndarray]:
    """Waypoints of the stirring blade in the bowl's horizontal plane: offsets (N, 2) from the centre and
    the blade's yaw (N,) for the gripper frame.

    Circles (or orbits: a small circle whose centre travels round the bowl) alternate direction every
    repetition, as a cook's do: one-way circles spin the contents up into a solid-body swirl that carries
    every grain along its own circle, and a reversal breaks it (``alternate=False``: all one way). With ``blade='tangent'`` the yaw turns the
    blade so its face stays normal to the direction of motion (yaw 0 = face normal along +y at the +x point
    of the circle); a blade held at one world yaw (``blade='fixed'``, yaw 0) moves edge-on for half of each
    circle and sweeps few grains there. The blade is symmetric, so a yaw is kept within pi of the previous
    one and the wrist winds back with the alternating circles instead of accumulating turns; it turns by at
    most ``max_turn`` (rad) from one waypoint to the next. ``radii`` (fractions of ``rho``, cycled one per
    repetition) take the blade inwards too: one circle sweeps only an annulus a blade wide, and the grains at
    the centre move only when something pushes them there. An orbit's small circle has ``orbit_small`` of the
    radius, and its centre goes once round the bowl every ``orbit_circles`` small circles (pr2-bench mixing:
    small circles of 0.3 of the radius, three to a turn, pushed the grains round in a ring and levelled off below 0.85).
    """
    if reps < 1 or n < 4:
        raise ValueError('reps must be >= 1 and n >= 4')
    if not (0.0 < orbit_small < 1.0 and orbit_circles > 0):
        raise ValueError('orbit_small is a fraction in (0, 1) and orbit_circles > 0')
    if blade not in ('tangent', 'fixed'):
        raise ValueError(f"blade must be 'tangent' or 'fixed', not {blade!r}")
    radii = [float(f) for f in radii] or [1.0]
    if not all(0.0 < f <= 1.0 for f in radii):
        raise ValueError('radii are fractions of rho in (0, 1]')
    orbital = motion in ('orbital', 'folding')
    offs, yaws = [], []
    prev_yaw = 0.0
    for r in range(reps):
        s = -1.0 if alternate and r % 2 else 1.0
        rr = rho * radii[r % len(radii)]
        r_small = orbit_small * rr
        big = rr - r_small
        for k in range(1, n + 1):
            a = s * 2 * math.pi * k / n
            if orbital:
                # the orbit's centre keeps travelling round the bowl, once every orbit_circles circles
                b = 2 * math.pi * (r + k / n) / orbit_circles
                off = (big * math.cos(b) + r_small * math.cos(a), big * math.sin(b) + r_small * math.sin(a))
                tan = (-big / orbit_circles * math.sin(b) - s * r_small * math.sin(a),
                       big / orbit_circles * math.cos(b) + s * r_small * math.cos(a))
            else:
                off = (rr * math.cos(a), rr * math.sin(a))
                tan = (-s * math.sin(a), s * math.cos(a))
            offs.append(off)
            if blade == 'fixed':
                yaws.append(0.0)
                continue
            yaw = math.atan2(-tan[0], tan[1])           # face normal (gripper y) along the motion
            yaw += math.pi * round((prev_yaw - yaw) / math.pi)
            # where an orbit's small circle turns against its travel the tangent swings fast: the blade
            # lags there rather than ask the wrist for a jump
            yaw = prev_yaw + max(-max_turn, min(max_turn, yaw - prev_yaw))
            yaws.append(yaw)
            prev_yaw = yaw
    return np.array(offs, float), np.array(yaws, float)


def blade_face_on(tips, normals, min_step_m: float = 0.002) -> float:
    """How squarely the blade met the grains: mean |cos| between its face normal and the horizontal motion of
    its tip, over moves of at least ``min_step_m`` (1 = face-on throughout; ~0.64 for a blade held at one yaw
    on circles). NaN when the tip hardly moved."""
    tips = np.asarray(tips, float).reshape(-1, 3)
    normals = np.asarray(normals, float).reshape(-1, 3)
    cos, last = [], 0
    for i in range(1, len(tips)):
        d = tips[i, :2] - tips[last, :2]
        dist = float(np.linalg.norm(d))
        if dist < min_step_m:
            continue
        nrm = normals[i, :2]
        if np.linalg.norm(nrm) > 1e-9:
            cos.append(abs(float(nrm @ d)) / (dist * float(np.linalg.norm(nrm))))
        last = i
    return float(np.mean(cos)) if cos else float('nan')


def turns_each_way(tips, centre) -> tuple[float, float]:
    """Full turns the blade tip made about the bowl's vertical axis through ``centre``: (anticlockwise,
    clockwise), from the tip positions recorded while stirring."""
    tips = np.asarray(tips, float).reshape(-1, 3)
    if len(tips) < 2:
        return 0.0, 0.0
    ang = np.unwrap(np.arctan2(tips[:, 1] - centre[1], tips[:, 0] - centre[0]))
    d = np.diff(ang)
    return float(d[d > 0].sum() / (2 * math.pi)), float(-d[d < 0].sum() / (2 * math.pi))
