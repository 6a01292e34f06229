"""Collision checking of PR2 arm configurations against the world and the robot itself (PyBullet).

The checker owns a private PyBullet client in DIRECT mode with its own copy of the PR2 (the URDF
with resolved mesh paths; PyBullet turns each link mesh into its convex hull) and static copies of
the obstacles. It never touches the simulation the world half runs.

Public API (stable, used by the world half)::

    checker = CollisionChecker(obstacles=[Box(half_extents=(0.4, 0.6, 0.02),
                                              position=(0.8, 0, 0.72))], margin_m=0.0)
    checker.add_obstacle(Cylinder(radius=0.08, height=0.1, position=(0.7, -0.2, 0.79)), name='bowl')
    checker.mirror_bodies(world_client_id, [table_id, bowl_id, ...])  # copy another client's bodies
    checker.update_mirrored_poses(world_client_id)                    # after they moved
    checker.remove_obstacle(name) / checker.clear_obstacles()
    checker.set_base_pose(position, quat_xyzw)     # where the PR2 base_footprint is in the world
    checker.set_joint_positions({'torso_lift_joint': 0.2, 'l_shoulder_pan_joint': 1.0, ...})
    checker.attach(arm, Box(...), position_in_tool, quat_in_tool) / checker.detach(arm)
    checker.is_valid(arm, q7, margin_m=None) -> bool
    checker.collisions(arm, q7) -> list[Contact]   # what touches what, for diagnostics
    checker.path_is_valid(arm, path, max_step_m=0.01, max_step_rad=np.deg2rad(1))
    checker.segment_is_valid(arm, q_a, q_b, max_step_m, max_step_rad)
    checker.set_inflation_margin(m)                # fast is_valid(..., margin_m=m)
    checker.n_checks                                # configurations checked so far
    checker.close()

Obstacle shapes: Box(half_extents), Sphere(radius), Cylinder(radius, height), Mesh(path, scale),
each with position / quat_xyzw in the world frame. Self-collision uses every link pair except those
the PR2 SRDF disables (adjacent links, and pairs that can never or always touch); only contacts that
involve a link of the arm being checked (or the object it holds) count, so the static base,
torso and head never make a configuration invalid on their own. A contact counts when the signed
distance is below zero (penetration), or, for world obstacles only, below ``margin_m`` when a
margin is asked for: with the inflated obstacle copies of ``set_inflation_margin`` when the
margin equals it (as fast as a zero-margin check, slightly conservative), otherwise with exact
closest-point queries for nearby link/obstacle pairs (slower). Joint values outside the URDF
limits are invalid. The other arm, torso, head and grippers stay where ``set_joint_positions``
put them; a held object moves with its arm and collides with everything but its own gripper.

Speed: one check is ~0.05-0.1 ms (joint reset + PyBullet broad/narrow phase, arm links only).
Paths are checked by sampling straight joint-space segments so that no joint moves more than
``max_step_rad`` and no arm point more than ``max_step_m`` (bound: sum |dq_i| * ARM_LEVER_M[i]).
"""
from __future__ import annotations

import contextlib
import math
import os
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pybullet as pb

from . import robot_model as rm

# collision filter groups
_G_RIGHT = 1
_G_LEFT = 2
_G_ROBOT_STATIC = 4
_G_OBSTACLE = 8
_G_ALL = _G_RIGHT | _G_LEFT | _G_ROBOT_STATIC | _G_OBSTACLE

# Largest distance (m) of any point of the arm (up to the finger tips, fingers open) from the
# axis of each arm joint, shoulder pan ... wrist roll; rounded up from the URDF geometry.
ARM_LEVER_M = np.array([1.10, 1.00, 0.60, 0.60, 0.25, 0.25, 0.12])


def _bisection_order(n: int) -> list[int]:
    """Indices 1..n, the last (segment end) first, then midpoints of ever finer halvings."""
    order = [n]
    seen = {n, 0}
    step = n
    while step > 1:
        half = step / 2.0
        k = half
        while k < n:
            i = int(round(k))
            if i not in seen:
                seen.add(i)
                order.append(i)
            k += step
        step = half
    for i in range(1, n):
        if i not in seen:
            order.append(i)
    return order


@dataclass(frozen=True)
class Box:
    """Box obstacle: half extents (m), pose in the world frame."""

    half_extents: tuple
    position: tuple = (0.0, 0.0, 0.0)
    quat_xyzw: tuple = (0.0, 0.0, 0.0, 1.0)


@dataclass(frozen=True)
class Sphere:
    """Sphere obstacle: radius (m), centre in the world frame."""

    radius: float
    position: tuple = (0.0, 0.0, 0.0)
    quat_xyzw: tuple = (0.0, 0.0, 0.0, 1.0)


@dataclass(frozen=True)
class Cylinder:
    """Cylinder obstacle (axis = local z): radius and height (m), pose in the world frame."""

    radius: float
    height: float
    position: tuple = (0.0, 0.0, 0.0)
    quat_xyzw: tuple = (0.0, 0.0, 0.0, 1.0)


@dataclass(frozen=True)
class Mesh:
    """Mesh obstacle (OBJ/STL; PyBullet uses its convex hull): file, scale, pose in the world."""

    path: str
    scale: tuple = (1.0, 1.0, 1.0)
    position: tuple = (0.0, 0.0, 0.0)
    quat_xyzw: tuple = (0.0, 0.0, 0.0, 1.0)


@dataclass
class Contact:
    """One contact found by :meth:`CollisionChecker.collisions`."""

    link: str
    other: str
    distance_m: float


@dataclass
class Scene:
    """A checker's scene as plain data (see :meth:`CollisionChecker.scene`).

    ``obstacles``: (name, parts, world position, world quat xyzw), each part (PyBullet geometry
    type, shape kwargs, local position, local quat); ``base``: base_footprint pose in the world;
    ``joints``: every movable PR2 joint; ``held``: arm -> (shape spec, position and quat in the
    tool frame)."""

    obstacles: tuple
    base: tuple
    joints: dict
    held: dict


@dataclass
class _Obstacle:
    name: str
    parts: list          # (geom type, createCollisionShape kwargs, local pos, local quat)
    position: tuple
    quat: tuple
    body: int
    twin: int | None     # inflated copy (set_inflation_margin)
    source: tuple | None  # (body, link) in the mirrored client


_PARK = (1.0e3, 1.0e3, 1.0e3)  # where hidden obstacle copies wait


def _part_from_spec(spec) -> tuple:
    ident = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)
    if isinstance(spec, Box):
        return (pb.GEOM_BOX, {'halfExtents': [float(h) for h in spec.half_extents]}, *ident)
    if isinstance(spec, Sphere):
        return (pb.GEOM_SPHERE, {'radius': float(spec.radius)}, *ident)
    if isinstance(spec, Cylinder):
        return (pb.GEOM_CYLINDER, {'radius': float(spec.radius), 'height': float(spec.height)},
                *ident)
    if isinstance(spec, Mesh):
        if not Path(spec.path).is_file():
            raise FileNotFoundError(f'mesh not found: {spec.path}')
        return (pb.GEOM_MESH, {'fileName': str(spec.path),
                               'meshScale': [float(x) for x in spec.scale]}, *ident)
    raise TypeError(f'unsupported obstacle type {type(spec).__name__}: use Box, Sphere, '
                    'Cylinder or Mesh')


def _inflate_part(part: tuple, m: float) -> tuple:
    gtype, kw, lpos, lorn = part
    kw = dict(kw)
    if gtype == pb.GEOM_BOX:
        kw['halfExtents'] = [h + m for h in kw['halfExtents']]
    elif gtype == pb.GEOM_SPHERE:
        kw['radius'] = kw['radius'] + m
    elif gtype in (pb.GEOM_CYLINDER, pb.GEOM_CAPSULE):
        kw['radius'] = kw['radius'] + m
        kw['height'] = kw['height'] + 2.0 * m
    elif gtype == pb.GEOM_MESH:
        # scale about the mesh origin so that a 5 cm feature grows by about m
        f = 1.0 + m / 0.05
        kw['meshScale'] = [s * f for s in kw['meshScale']]
    return (gtype, kw, lpos, lorn)


@contextlib.contextmanager
def _quiet_c_stdout():
    """Silence PyBullet's C-level prints (URDF inertia warnings) while loading."""
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, ValueError, OSError):
        yield
        return
    sys.stdout.flush()
    saved = os.dup(fd)
    try:
        with open(os.devnull, 'w') as devnull:
            os.dup2(devnull.fileno(), fd)
        yield
    finally:
        os.dup2(saved, fd)
        os.close(saved)


def _shape_from_spec(client: int, spec) -> int:
    if isinstance(spec, Box):
        return pb.createCollisionShape(pb.GEOM_BOX, halfExtents=list(spec.half_extents),
                                       physicsClientId=client)
    if isinstance(spec, Sphere):
        return pb.createCollisionShape(pb.GEOM_SPHERE, radius=float(spec.radius),
                                       physicsClientId=client)
    if isinstance(spec, Cylinder):
        return pb.createCollisionShape(pb.GEOM_CYLINDER, radius=float(spec.radius),
                                       height=float(spec.height), physicsClientId=client)
    if isinstance(spec, Mesh):
        if not Path(spec.path).is_file():
            raise FileNotFoundError(f'mesh not found: {spec.path}')
        return pb.createCollisionShape(pb.GEOM_MESH, fileName=str(spec.path),
                                       meshScale=list(spec.scale), physicsClientId=client)
    raise TypeError(f'unsupported obstacle type {type(spec).__name__}: use Box, Sphere, '
                    'Cylinder or Mesh')


class CollisionChecker:
    """Validity of PR2 arm configurations in a static world (own PyBullet DIRECT client)."""

    def __init__(self, obstacles=(), urdf_path: str | Path | None = None,
                 margin_m: float = 0.0, base_position=(0.0, 0.0, 0.0),
                 base_quat_xyzw=(0.0, 0.0, 0.0, 1.0), joint_positions: dict | None = None,
                 merge_fixed_links: bool = True):
        """Start the private client, load the PR2 and add the given obstacles.

        ``merge_fixed_links`` loads the PR2 with links on fixed joints merged into their
        parents (30 instead of 81 links: about twice as fast per check, same geometry); contact
        names then use the parent link (``r_wrist_roll_link`` for the palm)."""
        self.client = pb.connect(pb.DIRECT)
        self.margin_m = float(margin_m)
        path = Path(urdf_path) if urdf_path is not None else rm.pr2_urdf_resolved_path()
        with _quiet_c_stdout():
            self.robot = pb.loadURDF(str(path), basePosition=list(base_position),
                                     baseOrientation=list(base_quat_xyzw), useFixedBase=True,
                                     flags=pb.URDF_USE_SELF_COLLISION | (
                                         pb.URDF_MERGE_FIXED_LINKS if merge_fixed_links
                                         else 0),
                                     physicsClientId=self.client)
        c = self.client
        self._joint_index: dict[str, int] = {}
        self._link_index: dict[str, int] = {}
        self._link_name: dict[int, str] = {-1: pb.getBodyInfo(self.robot, physicsClientId=c)[0]
                                           .decode()}
        self._parent: dict[int, int] = {}
        for j in range(pb.getNumJoints(self.robot, physicsClientId=c)):
            info = pb.getJointInfo(self.robot, j, physicsClientId=c)
            self._joint_index[info[1].decode()] = j
            self._link_index[info[12].decode()] = j
            self._link_name[j] = info[12].decode()
            self._parent[j] = info[16]
        self._link_index[self._link_name[-1]] = -1
        # every URDF link -> the link that carries its geometry here (itself unless merged)
        self._merged_into: dict[str, str] = {}
        for link in set(rm.joint_child_links().values()) | {self._link_name[-1]}:
            cur = link
            for parent, _, _ in rm.fixed_parent_chain(link):
                if cur in self._link_index:
                    break
                cur = parent
            self._merged_into[link] = cur
        self._tool = {arm: self._frame_offset(rm.TOOL_LINKS[arm]) for arm in ('right', 'left')}
        self._arm_joint_idx = {arm: [self._joint_index[n] for n in rm.ARM_JOINTS[arm]]
                               for arm in ('right', 'left')}
        self._arm_links = {arm: self._descendants(self._arm_joint_idx[arm][0])
                           for arm in ('right', 'left')}
        lo_r, hi_r = rm.joint_limits(rm.RIGHT_ARM_JOINTS)
        lo_l, hi_l = rm.joint_limits(rm.LEFT_ARM_JOINTS)
        cont = np.array([n in rm.CONTINUOUS_JOINTS for n in rm.RIGHT_ARM_JOINTS])
        self._limits = {'right': (np.where(cont, -np.inf, lo_r), np.where(cont, np.inf, hi_r)),
                        'left': (np.where(cont, -np.inf, lo_l), np.where(cont, np.inf, hi_l))}
        self._setup_filters()
        self._obstacles: dict[str, _Obstacle] = {}
        self._obstacle_name: dict[int, str] = {}
        self._inflation = 0.0
        self._mode_inflated = False
        self._attached: dict[str, int] = {}
        self._attached_spec: dict[str, tuple] = {}
        self._n_checks = 0
        self._counter = 0
        self._lever = ARM_LEVER_M.copy()
        self._version = 0
        self._aabb_cache = None
        self._arm_geom_links = {
            arm: sorted(link for link in self._arm_links[arm]
                        if pb.getCollisionShapeData(self.robot, link, physicsClientId=self.client))
            for arm in ('right', 'left')}
        if joint_positions:
            self.set_joint_positions(joint_positions)
        for spec in obstacles:
            self.add_obstacle(spec)

    # ------------------------------------------------------------------ set-up
    def _descendants(self, root_joint: int) -> set[int]:
        out = {root_joint}
        changed = True
        while changed:
            changed = False
            for j, par in self._parent.items():
                if par in out and j not in out:
                    out.add(j)
                    changed = True
        return out

    def _frame_offset(self, frame: str):
        """(link index here, position, quaternion) of a URDF frame relative to the link that
        carries it after merging."""
        pos, orn = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)
        cur = frame
        for parent, xyz, rpy in rm.fixed_parent_chain(frame):
            if cur in self._link_index:
                break
            q = pb.getQuaternionFromEuler(rpy)
            pos, orn = pb.multiplyTransforms(xyz, q, pos, orn)
            cur = parent
        return self._link_index[cur], pos, orn

    def _group_of(self, link: int) -> int:
        if link in self._arm_links['right']:
            return _G_RIGHT
        if link in self._arm_links['left']:
            return _G_LEFT
        return _G_ROBOT_STATIC

    def _setup_filters(self) -> None:
        c, r = self.client, self.robot
        links = list(self._link_name)
        for link in links:
            g = self._group_of(link)
            if g == _G_ROBOT_STATIC:
                mask = _G_RIGHT | _G_LEFT          # static robot parts only matter vs the arms
            else:
                mask = _G_ALL
            pb.setCollisionFilterGroupMask(r, link, g, mask, physicsClientId=c)
        # a pair of (possibly merged) links is skipped only if the SRDF disables every pair of
        # original links with geometry inside them
        disabled = rm.srdf_disabled_collision_pairs()
        geom = rm.links_with_collision_geometry()
        members: dict[str, list[str]] = {}
        for link, into in self._merged_into.items():
            if link in geom:
                members.setdefault(into, []).append(link)
        present = sorted(members)
        for i, a in enumerate(present):
            for b in present[i + 1:]:
                if all(frozenset((x, y)) in disabled for x in members[a] for y in members[b]):
                    pb.setCollisionFilterPair(r, r, self._link_index[a], self._link_index[b], 0,
                                              physicsClientId=c)
        # a link and its direct parent always touch through the joint
        for j, par in self._parent.items():
            pb.setCollisionFilterPair(r, r, j, par, 0, physicsClientId=c)
        # links without collision geometry cost nothing; links of the two arms at the shoulder
        # are covered by the SRDF list

    # ------------------------------------------------------------------ obstacles
    def _new_name(self, prefix: str) -> str:
        self._counter += 1
        return f'{prefix}_{self._counter}'

    def add_obstacle(self, spec, name: str | None = None) -> str:
        """Add a static obstacle (Box, Sphere, Cylinder, Mesh); returns its name."""
        parts = [_part_from_spec(spec)]
        name = name or self._new_name(type(spec).__name__.lower())
        self._add(name, parts, tuple(spec.position), tuple(spec.quat_xyzw))
        return name

    def _add(self, name: str, parts: list, pos, orn, source=None) -> None:
        if name in self._obstacles:
            self.remove_obstacle(name)
        body = self._build(parts, pos, orn, inflate=0.0)
        ob_ = _Obstacle(name, parts, tuple(pos), tuple(orn), body, None, source)
        self._obstacles[name] = ob_
        self._obstacle_name[body] = name
        if self._inflation > 0:
            self._make_twin(ob_)
        self._version += 1

    def _build(self, parts: list, pos, orn, inflate: float) -> int:
        c = self.client
        if inflate > 0:
            parts = [_inflate_part(pt, inflate) for pt in parts]
        if len(parts) == 1:
            gtype, kw, lpos, lorn = parts[0]
            shape = pb.createCollisionShape(gtype, collisionFramePosition=list(lpos),
                                            collisionFrameOrientation=list(lorn),
                                            physicsClientId=c, **kw)
        else:
            shape = pb.createCollisionShapeArray(
                shapeTypes=[pt[0] for pt in parts],
                halfExtents=[pt[1].get('halfExtents', [0, 0, 0]) for pt in parts],
                radii=[pt[1].get('radius', 0.0) for pt in parts],
                lengths=[pt[1].get('height', 0.0) for pt in parts],
                fileNames=[pt[1].get('fileName', '') for pt in parts],
                meshScales=[pt[1].get('meshScale', [1, 1, 1]) for pt in parts],
                collisionFramePositions=[list(pt[2]) for pt in parts],
                collisionFrameOrientations=[list(pt[3]) for pt in parts],
                physicsClientId=c)
        shown = (inflate > 0) == self._mode_inflated
        body = pb.createMultiBody(0.0, shape, basePosition=list(pos if shown else _PARK),
                                  baseOrientation=list(orn), physicsClientId=c)
        pb.setCollisionFilterGroupMask(body, -1, _G_OBSTACLE, _G_RIGHT | _G_LEFT,
                                       physicsClientId=c)
        return body

    def _make_twin(self, ob_: '_Obstacle') -> None:
        ob_.twin = self._build(ob_.parts, ob_.position, ob_.quat, inflate=self._inflation)
        self._obstacle_name[ob_.twin] = ob_.name

    def remove_obstacle(self, name: str) -> None:
        """Remove an obstacle by name (KeyError if unknown)."""
        ob_ = self._obstacles.pop(name)
        for b in (ob_.body, ob_.twin):
            if b is not None:
                self._obstacle_name.pop(b, None)
                pb.removeBody(b, physicsClientId=self.client)
        self._version += 1

    def clear_obstacles(self) -> None:
        """Remove every obstacle, including mirrored bodies."""
        for name in list(self._obstacles):
            self.remove_obstacle(name)

    @property
    def obstacle_names(self) -> list[str]:
        """Names of the current obstacles."""
        return list(self._obstacles)

    # -- inflated copies: fast clearance checks for one margin
    @property
    def inflation_margin_m(self) -> float:
        """Margin of the inflated obstacle copies (0: none)."""
        return self._inflation

    def set_inflation_margin(self, margin_m: float) -> None:
        """Keep a copy of every obstacle grown by margin_m, so is_valid(..., margin_m) costs
        the same as a zero-margin check. Spheres grow exactly; boxes and cylinders grow by
        margin_m along each axis, which contains their Minkowski sum with a ball (conservative:
        box corners grow by up to sqrt(3) * margin_m); meshes are scaled about their origin
        (approximate). Other margins still use exact closest-point queries."""
        margin_m = float(margin_m)
        if margin_m < 0:
            raise ValueError('margin_m must be >= 0')
        if margin_m == self._inflation:
            return
        self._set_mode(False)
        for ob_ in self._obstacles.values():
            if ob_.twin is not None:
                self._obstacle_name.pop(ob_.twin, None)
                pb.removeBody(ob_.twin, physicsClientId=self.client)
                ob_.twin = None
        self._inflation = margin_m
        if margin_m > 0:
            for ob_ in self._obstacles.values():
                self._make_twin(ob_)
        self._version += 1

    def _set_mode(self, inflated: bool) -> None:
        """Show the exact obstacles or their inflated copies (the others wait far away)."""
        if inflated == self._mode_inflated:
            return
        c = self.client
        for ob_ in self._obstacles.values():
            shown, hidden = (ob_.twin, ob_.body) if inflated else (ob_.body, ob_.twin)
            if hidden is not None:
                pb.resetBasePositionAndOrientation(hidden, _PARK, ob_.quat, physicsClientId=c)
            if shown is not None:
                pb.resetBasePositionAndOrientation(shown, ob_.position, ob_.quat,
                                                   physicsClientId=c)
        self._mode_inflated = inflated
        self._version += 1

    def _move(self, ob_: '_Obstacle', pos, orn) -> None:
        ob_.position, ob_.quat = tuple(pos), tuple(orn)
        c = self.client
        if self._mode_inflated and ob_.twin is not None:
            pb.resetBasePositionAndOrientation(ob_.twin, ob_.position, ob_.quat,
                                               physicsClientId=c)
        else:
            pb.resetBasePositionAndOrientation(ob_.body, ob_.position, ob_.quat,
                                               physicsClientId=c)

    # -- copies of another client's bodies
    def mirror_bodies(self, source_client: int, body_ids, names=None) -> list[str]:
        """Copy the collision shapes of bodies of another PyBullet client (e.g. the world).

        Every link with collision geometry becomes one static obstacle here, at its current pose;
        boxes, spheres, cylinders, capsules and file meshes are copied exactly, meshes made from
        vertex data fall back to their bounding box, planes become a thin 100 m box. Returns
        the obstacle names created (``name`` for the base, ``name/<link>`` for links).
        """
        created = []
        for k, bid in enumerate(body_ids):
            base = names[k] if names is not None else self._body_label(source_client, bid)
            n_links = pb.getNumJoints(bid, physicsClientId=source_client)
            for link in range(-1, n_links):
                shapes = pb.getCollisionShapeData(bid, link, physicsClientId=source_client)
                if not shapes:
                    continue
                parts = self._parts_of_link(source_client, bid, link, shapes)
                if not parts:
                    continue
                name = base if link == -1 else f'{base}/{link}'
                pos, orn = self._com_pose(source_client, bid, link)
                self._add(name, parts, pos, orn, source=(bid, link))
                created.append(name)
        return created

    @staticmethod
    def _body_label(client: int, bid: int) -> str:
        try:
            return pb.getBodyInfo(bid, physicsClientId=client)[1].decode() + f'#{bid}'
        except pb.error:
            return f'body#{bid}'

    @staticmethod
    def _com_pose(client: int, bid: int, link: int):
        if link == -1:
            return pb.getBasePositionAndOrientation(bid, physicsClientId=client)
        st = pb.getLinkState(bid, link, computeForwardKinematics=True, physicsClientId=client)
        return st[0], st[1]

    def _parts_of_link(self, src: int, bid: int, link: int, shapes) -> list:
        parts = []
        for s in shapes:
            gtype, dims, fname, lpos, lorn = s[2], s[3], s[4], s[5], s[6]
            if gtype == pb.GEOM_BOX:
                kw = {'halfExtents': [0.5 * d for d in dims]}
            elif gtype == pb.GEOM_SPHERE:
                kw = {'radius': dims[0]}
            elif gtype in (pb.GEOM_CYLINDER, pb.GEOM_CAPSULE):
                kw = {'height': dims[0], 'radius': dims[1]}
            elif gtype == pb.GEOM_MESH:
                fn = fname.decode() if isinstance(fname, bytes) else str(fname)
                if fn and Path(fn).is_file():
                    kw = {'fileName': fn, 'meshScale': list(dims)}
                else:
                    lo, hi = pb.getAABB(bid, link, physicsClientId=src)
                    pos, orn = self._com_pose(src, bid, link)
                    he = [max(1e-3, 0.5 * (h - l_)) for l_, h in zip(lo, hi)]
                    centre = [0.5 * (h + l_) for l_, h in zip(lo, hi)]
                    inv_p, inv_o = pb.invertTransform(pos, orn)
                    lpos, lorn = pb.multiplyTransforms(inv_p, inv_o, centre, [0, 0, 0, 1])
                    gtype, kw = pb.GEOM_BOX, {'halfExtents': he}
            elif gtype == pb.GEOM_PLANE:
                gtype, kw = pb.GEOM_BOX, {'halfExtents': [50.0, 50.0, 0.001]}
                lpos = (lpos[0], lpos[1], lpos[2] - 0.001)
            else:
                continue
            parts.append((gtype, kw, tuple(lpos), tuple(lorn)))
        return parts

    def update_mirrored_poses(self, source_client: int) -> None:
        """Move mirrored obstacles to their bodies' current poses in the source client."""
        for ob_ in self._obstacles.values():
            if ob_.source is not None:
                pos, orn = self._com_pose(source_client, *ob_.source)
                self._move(ob_, pos, orn)
        self._version += 1

    def set_obstacle_pose(self, name: str, position, quat_xyzw=(0.0, 0.0, 0.0, 1.0)) -> None:
        """Move one obstacle."""
        self._move(self._obstacles[name], position, quat_xyzw)
        self._version += 1

    # ------------------------------------------------------------------ robot state
    def set_base_pose(self, position, quat_xyzw=(0.0, 0.0, 0.0, 1.0)) -> None:
        """Place the PR2 base_footprint in the world frame."""
        pb.resetBasePositionAndOrientation(self.robot, list(position), list(quat_xyzw),
                                           physicsClientId=self.client)
        self._place_all_attached()

    def set_joint_positions(self, joint_positions: dict) -> None:
        """Set any PR2 joints (torso, the other arm, head, grippers) by URDF name."""
        for name, val in joint_positions.items():
            if name not in self._joint_index:
                raise ValueError(f'unknown PR2 joint {name!r}')
            pb.resetJointState(self.robot, self._joint_index[name], float(val),
                               physicsClientId=self.client)
        self._place_all_attached()

    def joint_position(self, name: str) -> float:
        """Current value of one PR2 joint in the checker's copy."""
        return pb.getJointState(self.robot, self._joint_index[name],
                                physicsClientId=self.client)[0]

    def attach(self, arm: str, spec, position_in_tool=(0.0, 0.0, 0.0),
               quat_in_tool=(0.0, 0.0, 0.0, 1.0)) -> None:
        """Attach a held object (shape spec, pose relative to the tool frame) to an arm."""
        arm = rm.arm_name(arm)
        self.detach(arm)
        shape = _shape_from_spec(self.client, spec)
        c = self.client
        tool_link, tool_pos, tool_orn = self._tool[arm]
        body = pb.createMultiBody(0.0, shape, physicsClientId=c)
        g = _G_RIGHT if arm == 'right' else _G_LEFT
        pb.setCollisionFilterGroupMask(body, -1, g, _G_ALL, physicsClientId=c)
        # the held object touches its own gripper
        for link in self._arm_links[arm]:
            if 'gripper' in self._link_name[link] or 'wrist' in self._link_name[link]:
                pb.setCollisionFilterPair(body, self.robot, -1, link, 0, physicsClientId=c)
        self._attached[arm] = body
        self._attached_spec[arm] = (spec, tuple(position_in_tool), tuple(quat_in_tool))
        self._attach_pose = getattr(self, '_attach_pose', {})
        # object pose relative to the link carrying the tool frame
        rel_p, rel_o = pb.multiplyTransforms(tool_pos, tool_orn, list(position_in_tool),
                                             list(quat_in_tool))
        self._attach_pose[arm] = (rel_p, rel_o, tool_link)
        self._place_attached(arm)
        lo, hi = pb.getAABB(body, -1, physicsClientId=c)
        size = 0.5 * float(np.linalg.norm(np.subtract(hi, lo)))
        self._lever = ARM_LEVER_M + size + float(np.linalg.norm(position_in_tool))

    def detach(self, arm: str) -> None:
        """Forget the object held by an arm."""
        arm = rm.arm_name(arm)
        body = self._attached.pop(arm, None)
        self._attached_spec.pop(arm, None)
        if body is not None:
            pb.removeBody(body, physicsClientId=self.client)
        if not self._attached:
            self._lever = ARM_LEVER_M.copy()

    def _place_all_attached(self) -> None:
        for arm in list(self._attached):
            self._place_attached(arm)

    def _place_attached(self, arm: str) -> None:
        body = self._attached.get(arm)
        if body is None:
            return
        pos, orn, tool = self._attach_pose[arm]
        st = pb.getLinkState(self.robot, tool, computeForwardKinematics=True,
                             physicsClientId=self.client)
        wp, wo = pb.multiplyTransforms(st[4], st[5], pos, orn)
        pb.resetBasePositionAndOrientation(body, wp, wo, physicsClientId=self.client)

    def scene(self) -> 'Scene':
        """What this checker checks against, as plain data, so a second collision library can
        be given the same scene (:mod:`coal_check`)."""
        c = self.client
        base = pb.getBasePositionAndOrientation(self.robot, physicsClientId=c)
        joints = {}
        for name, j in self._joint_index.items():
            if pb.getJointInfo(self.robot, j, physicsClientId=c)[2] != pb.JOINT_FIXED:
                joints[name] = pb.getJointState(self.robot, j, physicsClientId=c)[0]
        obstacles = tuple((ob_.name, tuple(ob_.parts), ob_.position, ob_.quat)
                          for ob_ in self._obstacles.values())
        return Scene(obstacles, (tuple(base[0]), tuple(base[1])), joints,
                     dict(self._attached_spec))

    # ------------------------------------------------------------------ queries
    @property
    def n_checks(self) -> int:
        """How many configurations were checked so far."""
        return self._n_checks

    def _set_arm(self, arm: str, q) -> None:
        pb.resetJointStatesMultiDof(self.robot, self._arm_joint_idx[arm],
                                    targetValues=[[float(v)] for v in q],
                                    physicsClientId=self.client)
        if arm in self._attached:
            self._place_attached(arm)

    def _contacts(self, arm: str, margin: float) -> list:
        """Contact tuples (PyBullet layout) of the arm's links / held object: penetrations
        (signed distance < 0) with anything, plus world obstacles closer than ``margin``
        (inflated copies when margin is the inflation margin, else closest-point queries)."""
        inflated = margin > 0.0 and abs(margin - self._inflation) < 1e-12
        self._set_mode(inflated)
        if inflated:
            margin = 0.0
        c = self.client
        pb.performCollisionDetection(physicsClientId=c)
        mine = self._arm_links[arm]
        held = self._attached.get(arm)
        out = []
        for cp in pb.getContactPoints(physicsClientId=c):
            if cp[8] >= 0.0:
                continue
            a_body, b_body, la, lb = cp[1], cp[2], cp[3], cp[4]
            if ((a_body == self.robot and la in mine) or (b_body == self.robot and lb in mine)
                    or (held is not None and held in (a_body, b_body))):
                out.append(cp)
        if out or margin <= 0.0:
            return out
        # clearance to the world. PyBullet's contact threshold scales with shape size, so
        # margins use closest-point queries, only for (arm link, obstacle) pairs whose AABBs,
        # grown by the margin, overlap
        bodies, olo, ohi = self._obstacle_aabbs()
        if not bodies:
            return out
        movers = [(self.robot, link) for link in self._arm_geom_links[arm]]
        if held is not None:
            movers.append((held, -1))
        for body_a, link in movers:
            lo, hi = pb.getAABB(body_a, link, physicsClientId=c)
            near = np.nonzero(np.all(olo <= np.add(hi, margin), axis=1)
                              & np.all(ohi >= np.subtract(lo, margin), axis=1))[0]
            for k in near:
                cps = pb.getClosestPoints(body_a, bodies[k], margin, linkIndexA=link,
                                          physicsClientId=c)
                hits = [cp for cp in cps if cp[8] < margin]
                if hits:
                    return hits
        return out

    def _obstacle_aabbs(self):
        if self._aabb_cache is None or self._aabb_cache[0] != self._version:
            bodies = [ob_.body for ob_ in self._obstacles.values()]
            lo = np.empty((len(bodies), 3))
            hi = np.empty((len(bodies), 3))
            for i, b in enumerate(bodies):
                a0, a1 = pb.getAABB(b, -1, physicsClientId=self.client)
                lo[i], hi[i] = a0, a1
            self._aabb_cache = (self._version, bodies, lo, hi)
        return self._aabb_cache[1:]

    def is_valid(self, arm: str, q, margin_m: float | None = None) -> bool:
        """True when the arm at q is within limits, penetrates neither the world nor the robot,
        and (margin_m > 0) stays at least margin_m from every world obstacle."""
        arm = rm.arm_name(arm)
        q = np.asarray(q, dtype=float)
        lo, hi = self._limits[arm]
        if q.shape != (7,) or not np.all(np.isfinite(q)):
            return False
        if np.any(q < lo - 1e-9) or np.any(q > hi + 1e-9):
            return False
        self._n_checks += 1
        self._set_arm(arm, q)
        margin = self.margin_m if margin_m is None else float(margin_m)
        return not self._contacts(arm, margin)

    def collisions(self, arm: str, q, margin_m: float | None = None) -> list[Contact]:
        """Contacts of the arm at q (link names, other body/link, signed distance)."""
        arm = rm.arm_name(arm)
        self._set_arm(arm, np.asarray(q, dtype=float))
        margin = self.margin_m if margin_m is None else float(margin_m)
        out = []
        for cp in self._contacts(arm, margin):
            out.append(Contact(self._describe(cp[1], cp[3]), self._describe(cp[2], cp[4]),
                               float(cp[8])))
        return out

    def _describe(self, body: int, link: int) -> str:
        if body == self.robot:
            return self._link_name.get(link, str(link))
        if body in self._obstacle_name:
            return self._obstacle_name[body]
        for arm, b in self._attached.items():
            if b == body:
                return f'held_by_{arm}'
        return f'body#{body}'

    def interpolation_steps(self, q_a, q_b, max_step_rad: float = np.deg2rad(1.0),
                            max_step_m: float = 0.01) -> int:
        """Segments needed between q_a and q_b so that, between two checked configurations, no
        joint moves more than max_step_rad and no point of the arm more than max_step_m.

        The Cartesian bound is rigorous for straight joint-space segments: a point moves at most
        sum_i |dq_i| * r_i, with r_i the largest distance of any arm point (gripper included)
        from joint i's axis (``ARM_LEVER_M``) plus the held object's size.
        """
        dq = np.abs(np.asarray(q_b, dtype=float) - np.asarray(q_a, dtype=float))
        n_rad = float(dq.max()) / max_step_rad
        n_m = float(dq @ self._lever) / max_step_m
        return max(1, int(math.ceil(max(n_rad, n_m) - 1e-9)))

    def path_is_valid(self, arm: str, path, max_step_m: float = 0.01,
                      max_step_rad: float = np.deg2rad(1.0), margin_m: float | None = None
                      ) -> bool:
        """Check every waypoint and the straight joint-space segments between them, sampled so
        that no joint moves more than ``max_step_rad`` and no arm point more than
        ``max_step_m`` between two checks."""
        return self.first_invalid_segment(arm, path, max_step_m, max_step_rad,
                                          margin_m) is None

    def first_invalid_segment(self, arm: str, path, max_step_m: float = 0.01,
                              max_step_rad: float = np.deg2rad(1.0),
                              margin_m: float | None = None) -> int | None:
        """Index i of the first invalid waypoint (0) or segment (i-1 -> i); None when valid."""
        arm = rm.arm_name(arm)
        path = np.asarray(path, dtype=float)
        if path.ndim != 2 or path.shape[1] != 7 or path.shape[0] == 0:
            raise ValueError('path must be an (N, 7) array of arm configurations')
        if not self.is_valid(arm, path[0], margin_m):
            return 0
        for i in range(1, path.shape[0]):
            if not self.segment_is_valid(arm, path[i - 1], path[i], max_step_m, max_step_rad,
                                         margin_m):
                return i
        return None

    def segment_is_valid(self, arm: str, q_a, q_b, max_step_m: float = 0.01,
                         max_step_rad: float = np.deg2rad(1.0),
                         margin_m: float | None = None, check_ends: bool = False) -> bool:
        """Check the straight segment q_a -> q_b (q_a assumed checked unless check_ends).

        Samples are visited in bisection order (midpoint first) so collisions are found early.
        """
        qa = np.asarray(q_a, dtype=float)
        qb = np.asarray(q_b, dtype=float)
        n = self.interpolation_steps(qa, qb, max_step_rad, max_step_m)
        if check_ends and not self.is_valid(arm, qa, margin_m):
            return False
        d = qb - qa
        for k in _bisection_order(n):
            if not self.is_valid(arm, qa + d * (k / n), margin_m):
                return False
        return True

    def close(self) -> None:
        """Disconnect the private PyBullet client."""
        if self.client is not None and pb.isConnected(self.client):
            pb.disconnect(self.client)
        self.client = None

    def __del__(self):
        with contextlib.suppress(Exception):
            self.close()
