"""A second, independent collision check of planned arm paths: coal (hpp-fcl) through Pinocchio.

The planner's own checker (:mod:`collision`) is PyBullet: Bullet's GJK/EPA on the convex hulls
of the PR2 link meshes, paths sampled at 1 cm / 1 degree. Re-checking a path with the same
library at a finer step only tests the sampling. This checker shares nothing with it but the
scene description:

* the robot is Pinocchio's GeometryModel built from the URDF (``pin.buildGeomFromUrdf``): the
  link meshes as coal BVH models (OBBRSS trees of the triangles themselves, not hulls), placed by
  Pinocchio's forward kinematics;
* the obstacles and held objects of the PyBullet checker's :class:`collision.Scene` become coal
  primitives (Box, Sphere, Cylinder, Capsule) or, for mesh files, the convex hull coal builds;
* collisions are coal's narrow phase (``pin.computeCollisions``), on the same pairs as the
  first checker (arm links and held object against everything except the SRDF's disabled
  pairs and a held object's own gripper);
* each straight joint-space segment is sampled at its own, finer resolution (default 5 mm of
  motion of any arm point and 0.5 degree of any joint), with a lever bound from this model's
  geometry (triangle inequality along the kinematic chain), not from ``collision.ARM_LEVER_M``.

A contact counts when coal reports a penetration deeper than ``penetration_tol_m`` (the two
libraries disagree by fractions of a millimetre on touching contacts, e.g. a grasped rim).

Usage::

    second = CoalChecker()
    second.sync(pybullet_checker.scene())
    second.collisions('right', q7) -> list[Contact]
    second.path_collisions('right', path) -> list[PathCollision]   # [] when the path is free
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
import coal
import pybullet as pb

from . import robot_model as rm
from .collision import Box, Contact, Cylinder, Mesh, Sphere


@dataclass
class PathCollision:
    """First colliding configuration found on one segment of a path."""

    segment: int          # segment i-1 -> i (0: the first waypoint)
    fraction: float       # where on the segment (0..1)
    q: np.ndarray
    contacts: list        # list[Contact]


def _se3(position, quat_xyzw) -> pin.SE3:
    x, y, z, w = (float(v) for v in quat_xyzw)
    return pin.SE3(pin.Quaternion(w, x, y, z).normalized().toRotationMatrix(),
                   np.asarray(position, dtype=float))


def _geometry_of_part(gtype, kw):
    """coal geometry of one PyBullet-style part (type, createCollisionShape kwargs)."""
    if gtype == pb.GEOM_BOX:
        return coal.Box(*(2.0 * float(h) for h in kw['halfExtents']))
    if gtype == pb.GEOM_SPHERE:
        return coal.Sphere(float(kw['radius']))
    if gtype == pb.GEOM_CYLINDER:
        return coal.Cylinder(float(kw['radius']), float(kw['height']))
    if gtype == pb.GEOM_CAPSULE:
        return coal.Capsule(float(kw['radius']), float(kw['height']))
    if gtype == pb.GEOM_MESH:
        # PyBullet collides with the mesh's convex hull; coal's BVH of a mesh is hollow (a link
        # entirely inside would not count), so compare volumes: coal's own hull
        bvh = coal.MeshLoader().load(kw['fileName'], np.asarray(kw.get('meshScale', (1, 1, 1)),
                                                                 dtype=float))
        bvh.buildConvexHull(True, 'Qt')
        return bvh.convex
    raise TypeError(f'no coal geometry for PyBullet shape type {gtype}')


def _spec_part(spec) -> tuple:
    if isinstance(spec, Box):
        return pb.GEOM_BOX, {'halfExtents': spec.half_extents}
    if isinstance(spec, Sphere):
        return pb.GEOM_SPHERE, {'radius': spec.radius}
    if isinstance(spec, Cylinder):
        return pb.GEOM_CYLINDER, {'radius': spec.radius, 'height': spec.height}
    if isinstance(spec, Mesh):
        return pb.GEOM_MESH, {'fileName': spec.path, 'meshScale': spec.scale}
    raise TypeError(f'unsupported held object type {type(spec).__name__}')


class CoalChecker:
    """Collision check of PR2 arm configurations and paths with coal on Pinocchio's geometry."""

    def __init__(self, penetration_tol_m: float = 1e-4, step_m: float = 0.005,
                 step_rad: float = math.radians(0.5)):
        """Load the URDF's collision meshes (~0.1 s)."""
        if step_m <= 0 or step_rad <= 0 or penetration_tol_m < 0:
            raise ValueError('step sizes must be > 0 and penetration_tol_m >= 0')
        self.penetration_tol_m = float(penetration_tol_m)
        self.step_m = float(step_m)
        self.step_rad = float(step_rad)
        urdf = str(rm.pr2_urdf_path())
        self.model = pin.buildModelFromUrdf(urdf)
        self.data = self.model.createData()
        self._robot_geom = pin.buildGeomFromUrdf(self.model, urdf, pin.GeometryType.COLLISION,
                                                 package_dirs=rm.pr2_package_dirs())
        self._n_robot = self._robot_geom.ngeoms
        self.q = pin.neutral(self.model)
        self._arm_joint_ids = {arm: [self.model.getJointId(n) for n in rm.ARM_JOINTS[arm]]
                               for arm in ('right', 'left')}
        self._arm_q_index = {arm: self._q_index(ids) for arm, ids in self._arm_joint_ids.items()}
        self._subtree = {arm: set(self.model.subtrees[ids[0]])
                         for arm, ids in self._arm_joint_ids.items()}
        self._link_of = [self.model.frames[g.parentFrame].name
                         for g in self._robot_geom.geometryObjects]
        self._disabled = rm.srdf_disabled_collision_pairs()
        self._base = pin.SE3.Identity()
        self._scene_key = None
        self._held_key = None
        self._obstacle_index: list[int] = []
        self._lever_robot = {arm: self._lever(arm, self._robot_geom) for arm in ('right', 'left')}
        self._build(obstacles=(), held={})

    # ------------------------------------------------------------------ scene
    def sync(self, scene) -> None:
        """Take the obstacles, base pose, joint values and held objects of a
        :class:`collision.Scene` (rebuilding coal objects only when shapes changed)."""
        self._base = _se3(*scene.base)
        for name, value in scene.joints.items():
            self._set_joint(name, value)
        shape_key = tuple((name, repr(parts)) for name, parts, _, _ in scene.obstacles)
        held_key = repr(sorted(scene.held.items(), key=lambda kv: kv[0]))
        if shape_key != self._scene_key or held_key != self._held_key:
            self._build(scene.obstacles, scene.held)
            self._scene_key, self._held_key = shape_key, held_key
        else:
            self._place_obstacles(scene.obstacles)

    def _q_index(self, joint_ids) -> tuple:
        """Where each arm joint goes in Pinocchio's q: (revolute mask, their q indices,
        continuous mask, index of their cos; sin follows)."""
        nq = np.array([self.model.joints[j].nq for j in joint_ids])
        idx = np.array([self.model.joints[j].idx_q for j in joint_ids])
        return nq == 1, idx[nq == 1], nq == 2, idx[nq == 2]

    def _set_joint(self, name: str, value: float) -> None:
        if not self.model.existJointName(name):
            return
        j = self.model.joints[self.model.getJointId(name)]
        if j.nq == 2:   # continuous joint: (cos, sin)
            self.q[j.idx_q:j.idx_q + 2] = (math.cos(value), math.sin(value))
        else:
            self.q[j.idx_q] = value

    def _place_obstacles(self, obstacles) -> None:
        inv_base = self._base.inverse()
        k = 0
        for _, parts, pos, quat in obstacles:
            body = inv_base * _se3(pos, quat)
            for _, _, lpos, lquat in parts:
                self.gmodel.geometryObjects[self._obstacle_index[k]].placement = \
                    body * _se3(lpos, lquat)
                k += 1

    def _build(self, obstacles, held: dict) -> None:
        gm = self._robot_geom.clone()
        self._obstacle_index = []
        self._kind = ['robot'] * self._n_robot
        self._names = list(self._link_of)
        for name, parts, _, _ in obstacles:
            for i, (gtype, kw, _, _) in enumerate(parts):
                geo = pin.GeometryObject(f'{name}#{i}', 0, 0, pin.SE3.Identity(),
                                         _geometry_of_part(gtype, kw))
                self._obstacle_index.append(gm.addGeometryObject(geo))
                self._kind.append('obstacle')
                self._names.append(name)
        self.gmodel = gm
        self._place_obstacles(obstacles)
        self._held_index = {}
        for arm, (spec, pos, quat) in held.items():
            fid = self.model.getFrameId(rm.TOOL_LINKS[arm])
            frame = self.model.frames[fid]
            geo = pin.GeometryObject(f'held_by_{arm}', int(frame.parentJoint), fid,
                                     frame.placement * _se3(pos, quat),
                                     _geometry_of_part(*_spec_part(spec)))
            self._held_index[arm] = gm.addGeometryObject(geo)
            self._kind.append('held')
            self._names.append(f'held_by_{arm}')
        self._pairs = {arm: self._pairs_of(arm) for arm in ('right', 'left')}
        for pairs in self._pairs.values():
            for a, b in pairs:
                gm.addCollisionPair(pin.CollisionPair(a, b))
        # one GeometryData per arm, with only that arm's pairs active (computeCollisions in C++)
        self._gdata = {}
        index = {(cp.first, cp.second): k for k, cp in enumerate(gm.collisionPairs)}
        self._pair_ids = {}
        for arm, pairs in self._pairs.items():
            gd = pin.GeometryData(gm)
            gd.deactivateAllCollisionPairs()
            ids = [index[p] for p in pairs]
            for k in ids:
                gd.activateCollisionPair(k)
            for req in gd.collisionRequests:
                req.num_max_contacts = 1   # coal takes no negative margin for BVHs: depth below
                req.enable_contact = True
            self._gdata[arm] = gd
            self._pair_ids[arm] = ids
        # broad phase (coal's dynamic AABB tree) for the yes/no query: ~5x fewer narrow phases
        self._broad = {arm: pin.BroadPhaseManager_DynamicAABBTreeCollisionManager(
            self.model, gm, gd) for arm, gd in self._gdata.items()}
        self._lever_arm = {}
        for arm in ('right', 'left'):
            lever = self._lever_robot[arm].copy()
            if arm in self._held_index:
                lever = np.maximum(lever, self._lever(arm, gm, [self._held_index[arm]]))
            self._lever_arm[arm] = lever

    def _on_arm(self, g: int, arm: str) -> bool:
        if self._kind[g] == 'held':
            return self._names[g] == f'held_by_{arm}'
        return (self._kind[g] == 'robot'
                and self.gmodel.geometryObjects[g].parentJoint in self._subtree[arm])

    def _pairs_of(self, arm: str) -> list[tuple[int, int]]:
        """Pairs with at least one geometry moving with the arm, as the first checker counts."""
        n = self.gmodel.ngeoms
        out = []
        for a in range(n):
            for b in range(a + 1, n):
                on_a, on_b = self._on_arm(a, arm), self._on_arm(b, arm)
                if not (on_a or on_b):
                    continue
                ka, kb = self._kind[a], self._kind[b]
                if ka == kb == 'robot':
                    if frozenset((self._names[a], self._names[b])) in self._disabled:
                        continue
                    ja = self.gmodel.geometryObjects[a].parentJoint
                    jb = self.gmodel.geometryObjects[b].parentJoint
                    if ja == jb or self.model.parents[ja] == jb or self.model.parents[jb] == ja:
                        continue   # links joined by a joint touch by construction
                if 'held' in (ka, kb):
                    other = b if ka == 'held' else a
                    if self._kind[other] == 'robot' and self._on_arm(other, arm) and (
                            'gripper' in self._names[other] or 'wrist' in self._names[other]):
                        continue   # the held object touches its own gripper
                out.append((a, b))
        return out

    def _lever(self, arm: str, gm, geoms=None) -> np.ndarray:
        """Per arm joint: an upper bound on the distance of any arm geometry point from the joint
        origin (chain of fixed joint offsets + each geometry's bounding sphere)."""
        ids = self._arm_joint_ids[arm]
        geoms = geoms if geoms is not None else [
            g for g in range(gm.ngeoms)
            if gm.geometryObjects[g].parentJoint in self._subtree[arm]]
        out = np.zeros(len(ids))
        for i, jid in enumerate(ids):
            for g in geoms:
                obj = gm.geometryObjects[g]
                geo = obj.geometry
                geo.computeLocalAABB()
                r = float(np.linalg.norm(obj.placement.act(np.asarray(geo.aabb_center)))
                          + geo.aabb_radius)
                j = obj.parentJoint
                while j != jid and j > 0:   # up the chain to joint i
                    r += float(np.linalg.norm(self.model.jointPlacements[j].translation))
                    j = self.model.parents[j]
                if j == jid:
                    out[i] = max(out[i], r)
        return out

    # ------------------------------------------------------------------ queries
    def _set_arm(self, arm: str, q7) -> None:
        rev, rev_q, cont, cos_q = self._arm_q_index[arm]
        self.q[rev_q] = q7[rev]
        self.q[cos_q] = np.cos(q7[cont])
        self.q[cos_q + 1] = np.sin(q7[cont])

    def collides(self, arm: str, q7) -> bool:
        """True when the arm at q7 penetrates anything deeper than the tolerance."""
        arm = rm.arm_name(arm)
        self._set_arm(arm, np.asarray(q7, dtype=float))
        if not pin.computeCollisions(self.model, self.data, self._broad[arm], self.q, True):
            return False
        return bool(self.collisions(arm, q7))   # the pair by pair pass measures the depths

    def collisions(self, arm: str, q7) -> list[Contact]:
        """Contacts (penetration deeper than the tolerance) of the arm at q7; [] when free."""
        arm = rm.arm_name(arm)
        self._set_arm(arm, np.asarray(q7, dtype=float))
        gd = self._gdata[arm]
        if not pin.computeCollisions(self.model, self.data, self.gmodel, gd, self.q, False):
            return []
        out = []
        for k in self._pair_ids[arm]:
            res = gd.collisionResults[k]
            if not res.isCollision():
                continue
            depth = abs(float(res.getContact(0).penetration_depth))
            if depth > self.penetration_tol_m:
                cp = self.gmodel.collisionPairs[k]
                out.append(Contact(self._names[cp.first], self._names[cp.second], -depth))
        return out

    def steps(self, arm: str, q_a, q_b) -> int:
        """Samples on the segment q_a -> q_b for this checker's step sizes."""
        dq = np.abs(np.asarray(q_b, dtype=float) - np.asarray(q_a, dtype=float))
        n = max(float(dq.max()) / self.step_rad, float(dq @ self._lever_arm[arm]) / self.step_m)
        return max(1, int(math.ceil(n - 1e-9)))

    def path_collisions(self, arm: str, path, first_only: bool = True) -> list[PathCollision]:
        """Colliding configurations on a joint-space path (waypoints and straight segments),
        the first per segment (or only the first of all); [] when the path is free."""
        arm = rm.arm_name(arm)
        path = np.asarray(path, dtype=float)
        if path.ndim != 2 or path.shape[1] != 7 or not len(path):
            raise ValueError('path must be an (N, 7) array of arm configurations')
        out = []
        if self.collides(arm, path[0]):
            out.append(PathCollision(0, 0.0, path[0].copy(), self.collisions(arm, path[0])))
            if first_only:
                return out
        for i in range(1, len(path)):
            n = self.steps(arm, path[i - 1], path[i])
            for k in range(1, n + 1):
                q = path[i - 1] + (path[i] - path[i - 1]) * (k / n)
                if self.collides(arm, q):
                    out.append(PathCollision(i, k / n, q, self.collisions(arm, q)))
                    break
            if out and first_only:
                return out
        return out

    def path_is_free(self, arm: str, path) -> bool:
        """True when no sample of the path collides."""
        return not self.path_collisions(arm, path, first_only=True)
