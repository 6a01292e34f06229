"""Perception from the PR2 head camera, as BakeBot did it (tabletop segmentation, handle detection).

Pure numpy functions (testable without a simulator):

* :func:`depth_to_points` - PyBullet depth buffer + intrinsics -> camera-frame points (optical frame);
* :func:`ransac_plane` - dominant plane (optionally constrained to a normal direction);
* :func:`euclidean_clusters` - connected components on a voxel grid (neighbour distance ~ voxel size);
* :func:`fit_circle` - algebraic least-squares circle in the plane (bowl rims);
* :func:`segment_tabletop` - plane + clusters above it -> :class:`Cluster` list;
* :func:`match_layout` - clusters -> configured objects (nearest expected position, greedy, gated);
* :func:`locate_handle` - the oven handle: points standing out in front of the oven's front plane.

:class:`HeadCamera` renders RGB + depth from the head (``getCameraImage``, TINY renderer: works headless)
and turns them into a world-frame point cloud with :meth:`HeadCamera.capture`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


# ------------------------------------------------------------------------------------------ geometry
def intrinsics(width: int, height: int, fov_deg: float) -> tuple[float, float, float, float]:
    """(fx, fy, cx, cy) of a PyBullet perspective camera (vertical field of view, square pixels)."""
    fy = (height / 2.0) / math.tan(math.radians(fov_deg) / 2.0)
    return fy, fy, (width - 1) / 2.0, (height - 1) / 2.0


def linearize_depth(depth_buffer: np.ndarray, near: float, far: float) -> np.ndarray:
    """PyBullet's non-linear depth buffer (0..1) -> metric depth along the optical axis (m)."""
    d = np.asarray(depth_buffer, dtype=np.float64)
    return far * near / (far - (far - near) * d)


def depth_to_points(depth_m: np.ndarray, fx: float, fy: float, cx: float, cy: float,
                    max_depth: float = np.inf, stride: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Back-project a metric depth image into optical-frame points (x right, y down, z forward).

    Returns (points (N, 3), pixel indices (N, 2) as (row, col)).
    """
    depth_m = np.asarray(depth_m, dtype=np.float64)
    if depth_m.ndim != 2:
        raise ValueError('depth image must be 2-D')
    rows, cols = np.mgrid[0:depth_m.shape[0]:stride, 0:depth_m.shape[1]:stride]
    z = depth_m[rows, cols]
    ok = np.isfinite(z) & (z > 0) & (z < max_depth)
    z = z[ok]
    r = rows[ok]
    c = cols[ok]
    x = (c - cx) / fx * z
    y = (r - cy) / fy * z
    return np.column_stack([x, y, z]), np.column_stack([r, c])


def ransac_plane(points: np.ndarray, threshold: float = 0.006, iterations: int = 200,
                 normal_hint: np.ndarray | None = None, max_angle_rad: float = 0.3,
                 rng: np.random.Generator | None = None) -> tuple[np.ndarray, float, np.ndarray]:
    """Fit a plane n.x + d = 0 by RANSAC (+ least-squares refit on the inliers).

    ``normal_hint`` restricts candidate normals to within ``max_angle_rad`` of it (sign-free).
    Returns (unit normal, d, inlier mask). Raises ValueError when no plane is found.
    """
    pts = np.asarray(points, dtype=np.float64)
    if len(pts) < 3:
        raise ValueError('need at least 3 points for a plane')
    rng = rng or np.random.default_rng(0)
    best_n, best_d, best_count = None, 0.0, -1
    hint = None if normal_hint is None else np.asarray(normal_hint, float) / np.linalg.norm(normal_hint)
    sample = pts if len(pts) <= 20000 else pts[rng.choice(len(pts), 20000, replace=False)]
    for _ in range(iterations):
        a, b, c = sample[rng.choice(len(sample), 3, replace=False)]
        n = np.cross(b - a, c - a)
        norm = np.linalg.norm(n)
        if norm < 1e-9:
            continue
        n /= norm
        if hint is not None and abs(float(n @ hint)) < math.cos(max_angle_rad):
            continue
        d = -float(n @ a)
        count = int(np.count_nonzero(np.abs(sample @ n + d) < threshold))
        if count > best_count:
            best_n, best_d, best_count = n, d, count
    if best_n is None:
        raise ValueError('no plane found')
    inliers = np.abs(pts @ best_n + best_d) < threshold
    if np.count_nonzero(inliers) >= 3:   # least-squares refit
        q = pts[inliers]
        centroid = q.mean(axis=0)
        _, _, vt = np.linalg.svd(q - centroid, full_matrices=False)
        n = vt[2]
        if n @ best_n < 0:
            n = -n
        best_n, best_d = n, -float(n @ centroid)
        inliers = np.abs(pts @ best_n + best_d) < threshold
    return best_n, best_d, inliers


def euclidean_clusters(points: np.ndarray, tolerance: float = 0.012, min_size: int = 20) -> list[np.ndarray]:
    """Euclidean clustering on a voxel grid: points in touching voxels (26-neighbourhood) join.

    Returns index arrays into ``points``, largest cluster first.
    """
    pts = np.asarray(points, dtype=np.float64)
    if len(pts) == 0:
        return []
    keys = np.floor(pts / tolerance).astype(np.int64)
    uniq, inverse = np.unique(keys, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    index = {tuple(k): i for i, k in enumerate(uniq.tolist())}
    label = -np.ones(len(uniq), dtype=np.int64)
    offsets = [(a, b, c) for a in (-1, 0, 1) for b in (-1, 0, 1) for c in (-1, 0, 1) if (a, b, c) != (0, 0, 0)]
    current = 0
    for start in range(len(uniq)):
        if label[start] >= 0:
            continue
        label[start] = current
        stack = [start]
        while stack:
            v = stack.pop()
            kx, ky, kz = uniq[v]
            for a, b, c in offsets:
                nb = index.get((kx + a, ky + b, kz + c))
                if nb is not None and label[nb] < 0:
                    label[nb] = current
                    stack.append(nb)
        current += 1
    point_label = label[inverse]
    clusters = [np.flatnonzero(point_label == k) for k in range(current)]
    clusters = [c for c in clusters if len(c) >= min_size]
    clusters.sort(key=len, reverse=True)
    return clusters


def fit_circle(xy: np.ndarray) -> tuple[float, float, float]:
    """Algebraic (Kasa) least-squares circle through 2-D points -> (cx, cy, radius)."""
    xy = np.asarray(xy, dtype=np.float64)
    if len(xy) < 3:
        raise ValueError('need at least 3 points for a circle')
    a = np.column_stack([2 * xy[:, 0], 2 * xy[:, 1], np.ones(len(xy))])
    b = (xy ** 2).sum(axis=1)
    sol, *_ = np.linalg.lstsq(a, b, rcond=None)
    cx, cy, c = sol
    r2 = c + cx * cx + cy * cy
    return float(cx), float(cy), float(math.sqrt(max(r2, 0.0)))


# ------------------------------------------------------------------------------------------ tabletop
@dataclass
class Cluster:
    """One object candidate above the table."""

    indices: np.ndarray
    centroid: np.ndarray
    extent_min: np.ndarray
    extent_max: np.ndarray
    top_z: float
    centre_xy: np.ndarray          # rim-circle centre (round things) or bounding-box centre
    radius: float                  # rim-circle radius (0 if not round)
    shape: str                     # 'round' or 'box'
    n_points: int = 0


@dataclass
class TabletopResult:
    """Plane and clusters of one tabletop segmentation."""

    plane_normal: np.ndarray
    plane_d: float
    table_z: float
    clusters: list[Cluster] = field(default_factory=list)


def describe_cluster(pts: np.ndarray, idx: np.ndarray, table_z: float, rim_band: float = 0.012) -> Cluster:
    """Centre/shape of one cluster: circle fit on the rim band when it is round, else the box centre."""
    c = pts[idx]
    top = float(c[:, 2].max())
    band = c[c[:, 2] >= top - rim_band]
    lo, hi = c.min(axis=0), c.max(axis=0)
    shape, radius, centre = 'box', 0.0, (lo[:2] + hi[:2]) / 2
    if len(band) >= 10:
        cx, cy, r = fit_circle(band[:, :2])
        resid = np.abs(np.hypot(band[:, 0] - cx, band[:, 1] - cy) - r)
        # round: the rim band lies on a circle whose size matches the cluster footprint
        span = float(max(hi[0] - lo[0], hi[1] - lo[1]))
        if np.median(resid) < 0.012 and 0.25 * span < r < 0.8 * span:
            shape, radius, centre = 'round', r, np.array([cx, cy])
    return Cluster(idx, c.mean(axis=0), lo, hi, top, np.asarray(centre, float), radius, shape, len(idx))


def segment_tabletop(points_world: np.ndarray, region_min=None, region_max=None,
                     min_height: float = 0.008, max_height: float = 0.35, tolerance: float = 0.02,
                     min_cluster: int = 25, rng: np.random.Generator | None = None) -> TabletopResult:
    """Find the horizontal support plane and the clusters standing on it (world-frame points)."""
    pts = np.asarray(points_world, dtype=np.float64)
    if region_min is not None:
        m = np.all(pts >= np.asarray(region_min), axis=1) & np.all(pts <= np.asarray(region_max), axis=1)
        pts_r = pts[m]
    else:
        pts_r = pts
    if len(pts_r) < 50:
        raise ValueError('too few points in the table region')
    n, d, inl = ransac_plane(pts_r, normal_hint=np.array([0, 0, 1.0]), rng=rng)
    if n[2] < 0:
        n, d = -n, -d
    table_z = float(-d / n[2])
    inliers = pts_r[inl]
    lo, hi = inliers.min(axis=0), inliers.max(axis=0)
    height = pts_r @ n + d
    above = (height > min_height) & (height < max_height) & \
        np.all(pts_r[:, :2] >= lo[:2] - 0.01, axis=1) & np.all(pts_r[:, :2] <= hi[:2] + 0.01, axis=1)
    obj_pts = pts_r[above]
    clusters = [describe_cluster(obj_pts, idx, table_z)
                for idx in euclidean_clusters(obj_pts, tolerance, min_cluster)]
    res = TabletopResult(n, d, table_z, clusters)
    res.points = obj_pts  # type: ignore[attr-defined]
    return res


def match_layout(clusters: list[Cluster], expected: dict[str, np.ndarray],
                 gate_m: float = 0.08) -> dict[str, Cluster]:
    """Assign clusters to expected object positions (xy): globally nearest pairs first, gated."""
    pairs = []
    for name, xy in expected.items():
        for i, c in enumerate(clusters):
            dist = float(np.linalg.norm(c.centre_xy - np.asarray(xy)[:2]))
            if dist <= gate_m:
                pairs.append((dist, name, i))
    pairs.sort()
    out: dict[str, Cluster] = {}
    used: set[int] = set()
    for dist, name, i in pairs:
        if name in out or i in used:
            continue
        out[name] = clusters[i]
        used.add(i)
    return out


def find_displaced(clusters: list[Cluster], taken: list[Cluster], others_xy: list, footprint_radius: float,
                   top_z: float, gate_m: float = 0.08, tol_m: float = 0.02) -> Cluster | None:
    """The one cluster that can be an object pushed away from where it was expected, or None.

    A candidate is a cluster no asked-for object took, no other object is expected at (within ``gate_m``), and
    of the object's footprint radius and top height (within ``tol_m``). Only a unique candidate is returned:
    two of them (two bowls of one size, pushed) are not told apart.
    """
    ids = {id(c) for c in taken}
    cands = [c for c in clusters
             if id(c) not in ids
             and all(np.linalg.norm(c.centre_xy - np.asarray(o)[:2]) > gate_m for o in others_xy)
             and abs(max(c.extent_max[0] - c.extent_min[0], c.extent_max[1] - c.extent_min[1]) / 2
                     - footprint_radius) <= tol_m
             and abs(c.top_z - top_z) <= tol_m]
    return cands[0] if len(cands) == 1 else None


def refine_round(points: np.ndarray, guess_xy, outer_radius: float, rim_z: float,
                 band: float = 0.008) -> tuple[np.ndarray, float, int]:
    """Bowl centre from its rim: circle fit on the points near the known rim height around a guess.

    Returns (centre xy, fitted radius, points used). Raises ValueError with too few rim points.
    """
    pts = np.asarray(points, dtype=np.float64)
    g = np.asarray(guess_xy, float)[:2]
    near = np.hypot(pts[:, 0] - g[0], pts[:, 1] - g[1]) <= outer_radius + 0.025
    rim = pts[near & (np.abs(pts[:, 2] - rim_z) <= band)]
    if len(rim) < 12:
        raise ValueError(f'only {len(rim)} rim points')
    cx, cy, r = fit_circle(rim[:, :2])
    # second pass: drop points far from the first circle (neighbours, handles, utensils)
    resid = np.abs(np.hypot(rim[:, 0] - cx, rim[:, 1] - cy) - r)
    keep = rim[resid < max(0.01, 2.5 * float(np.median(resid)))]
    if len(keep) >= 12:
        cx, cy, r = fit_circle(keep[:, :2])
    return np.array([cx, cy]), r, len(rim)


def refine_box(points: np.ndarray, guess_xy, size_xy, z_lo: float, z_hi: float,
               anchor: str = 'far_x') -> tuple[np.ndarray, int]:
    """Centre of a known-size tray from its points; 'far_x' anchors x on the far edge (the near edge
    carries the lip the gripper holds). Raises ValueError with too few points."""
    pts = np.asarray(points, dtype=np.float64)
    g = np.asarray(guess_xy, float)[:2]
    sx, sy = size_xy
    m = (np.abs(pts[:, 0] - g[0]) <= sx / 2 + 0.05) & (np.abs(pts[:, 1] - g[1]) <= sy / 2 + 0.05) & \
        (pts[:, 2] >= z_lo) & (pts[:, 2] <= z_hi)
    q = pts[m]
    if len(q) < 20:
        raise ValueError(f'only {len(q)} tray points')
    lo = np.percentile(q[:, :2], 0.5, axis=0)
    hi = np.percentile(q[:, :2], 99.5, axis=0)
    cx = hi[0] - sx / 2 if anchor == 'far_x' else (lo[0] + hi[0]) / 2
    return np.array([cx, (lo[1] + hi[1]) / 2]), len(q)


def refine_tray(points: np.ndarray, guess_xy, size_xy, lip_top_z: float, lip_x: float, lip_len: float,
                band: float = 0.004) -> tuple[np.ndarray, int]:
    """Tray centre from its raised lip (the handle along the near edge): robust to batter spilled around.

    ``lip_x`` is the lip centre's x offset from the tray centre (negative: near side), ``lip_len`` its
    extent in x. x comes from the lip's near edge alone: batter piled on the tray as high as the lip lies
    only beyond it (its far side taken with the lip put the centre 1.5-2 cm too far, and three bakes in a row
    grasped inside the lip). The window round the guess is moved to the estimate until it stays put: a tray
    pushed 4 cm from its expected place had its near edge cut off by the window, and was found 1-3 cm
    too far (the grasp then closed inside the lip). Raises ValueError with too few lip points.
    """
    pts = np.asarray(points, dtype=np.float64)
    g = np.asarray(guess_xy, float)[:2]
    sx, sy = size_xy
    for _ in range(4):
        m = (np.abs(pts[:, 0] - (g[0] + lip_x)) <= lip_len / 2 + 0.03) & \
            (np.abs(pts[:, 1] - g[1]) <= sy / 2 + 0.04) & (np.abs(pts[:, 2] - lip_top_z) <= band)
        q = pts[m]
        if len(q) < 15:
            raise ValueError(f'only {len(q)} lip points')
        lo = np.percentile(q[:, :2], 2, axis=0)
        hi = np.percentile(q[:, :2], 98, axis=0)
        est = np.array([lo[0] + lip_len / 2 - lip_x, (lo[1] + hi[1]) / 2])
        if np.max(np.abs(est - g)) < 0.002:
            break
        g = est
    return est, len(q)


def locate_handle(points_world: np.ndarray, region_min, region_max, facing=np.array([-1.0, 0, 0]),
                  min_offset: float = 0.015, max_offset: float = 0.08, tolerance: float = 0.012,
                  min_cluster: int = 8, min_width: float = 0.1, max_height: float = 0.06,
                  bar_half_depth: float = 0.01,
                  rng: np.random.Generator | None = None) -> tuple[np.ndarray, dict]:
    """Locate the oven handle: fit the (vertical) front plane, keep what stands out in front of it.

    ``facing`` is the direction the oven front faces (towards the robot). Returns (handle centre, info).
    Raises ValueError when nothing handle-like is found.
    """
    pts = np.asarray(points_world, dtype=np.float64)
    m = np.all(pts >= np.asarray(region_min), axis=1) & np.all(pts <= np.asarray(region_max), axis=1)
    pts = pts[m]
    if len(pts) < 50:
        raise ValueError('too few points in front of the oven')
    facing = np.asarray(facing, float) / np.linalg.norm(facing)
    n, d, inl = ransac_plane(pts, normal_hint=facing, max_angle_rad=0.35, rng=rng)
    if n @ facing < 0:
        n, d = -n, -d
    dist = pts @ n + d             # > 0: in front of the front plane
    cand = pts[(dist > min_offset) & (dist < max_offset)]
    clusters = euclidean_clusters(cand, tolerance, min_cluster)
    if not clusters:
        raise ValueError('no handle in front of the oven door')
    front = pts[inl]
    best = None
    side = np.cross(facing, [0.0, 0.0, 1.0])
    for idx in clusters:
        c = cand[idx]
        across = float(np.ptp(c @ side))
        height = float(np.ptp(c[:, 2]))
        # a handle is a horizontal bar: wide across, thin vertically (an arm in view is neither)
        if across < min_width or height > max_height:
            continue
        score = across - height
        if best is None or score > best[0]:
            best = (score, c)
    if best is None:
        raise ValueError('nothing bar-shaped in front of the oven door')
    c = best[1]
    lo, hi = c.min(axis=0), c.max(axis=0)
    # the camera sees the bar's front face: its centre line is half a bar depth behind it
    centre = np.array([np.median(c[:, 0]), (lo[1] + hi[1]) / 2, np.median(c[:, 2])]) - facing * bar_half_depth
    return centre, {'plane_normal': n, 'plane_d': d, 'n_points': len(c), 'front_points': len(front),
                    'width_m': float(hi[1] - lo[1])}


# ------------------------------------------------------------------------------------------ camera
class HeadCamera:
    """The PR2 head camera rendered by PyBullet (works in DIRECT mode via the TINY renderer)."""

    def __init__(self, world, width: int | None = None, height: int | None = None):
        self.world = world
        c = world.cfg['camera']
        self.width = int(width or c['width_px'])
        self.height = int(height or c['height_px'])
        self.fov_deg = float(c['fov_deg'])
        self.near = float(c['near_m'])
        self.far = float(c['far_m'])
        self.mount = np.array(c['mount_offset_m'], float)
        self.fx, self.fy, self.cx, self.cy = intrinsics(self.width, self.height, self.fov_deg)

    def pose(self) -> tuple[np.ndarray, np.ndarray]:
        """World position and rotation (columns: optical x right, y down, z forward) of the camera."""
        import pybullet as p
        w = self.world
        with w.lock:
            ls = p.getLinkState(w.robot, w.link_index['head_tilt_link'], computeForwardKinematics=True,
                                physicsClientId=w.client)
        rot = np.array(p.getMatrixFromQuaternion(ls[5])).reshape(3, 3)
        eye = np.array(ls[4]) + rot @ self.mount
        fwd, left, up = rot[:, 0], rot[:, 1], rot[:, 2]
        return eye, np.column_stack([-left, -up, fwd])

    def capture(self, stride: int = 1) -> dict:
        """Render; returns rgb (H, W, 3) uint8, depth (H, W) m, points_world (N, 3), pose, intrinsics."""
        import pybullet as p
        w = self.world
        eye, r_opt = self.pose()
        fwd, up = r_opt[:, 2], -r_opt[:, 1]
        view = p.computeViewMatrix(eye.tolist(), (eye + fwd).tolist(), up.tolist())
        proj = p.computeProjectionMatrixFOV(self.fov_deg, self.width / self.height, self.near, self.far)
        with w.lock:
            _, _, rgba, depth_buf, _ = p.getCameraImage(self.width, self.height, view, proj,
                                                        renderer=p.ER_TINY_RENDERER,
                                                        flags=p.ER_NO_SEGMENTATION_MASK,
                                                        physicsClientId=w.client)
        rgb = np.reshape(np.asarray(rgba, dtype=np.uint8), (self.height, self.width, 4))[:, :, :3]
        depth = linearize_depth(np.reshape(np.asarray(depth_buf), (self.height, self.width)), self.near, self.far)
        pts_cam, _ = depth_to_points(depth, self.fx, self.fy, self.cx, self.cy, max_depth=self.far * 0.98,
                                     stride=stride)
        pts_world = pts_cam @ r_opt.T + eye
        return {'rgb': rgb, 'depth': depth, 'points_world': pts_world, 'points_camera': pts_cam,
                'eye': eye, 'rotation': r_opt, 'fx': self.fx, 'fy': self.fy, 'cx': self.cx, 'cy': self.cy,
                'stamp_sim_s': w.sim_time}
