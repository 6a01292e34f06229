"""The PR2's frame tree for /tf and /tf_static, computed with Pinocchio from the URDF the bridge loads.

No ROS here. ``FrameTree`` does what robot_state_publisher does, from the same model as the IK:

* ``static_transforms()``: one transform per fixed URDF joint (parent link -> child link), constant;
* ``moving_transforms(names, positions)``: one per moving joint, from one Pinocchio forward-kinematics
  pass over the joint positions of ``/joint_states``;
* ``base_transform(x, y, yaw)``: ``world_frame`` (REP-105 ``odom``) -> ``base_footprint``.

Kitchen objects are published by the node next to them (``object_transforms``): each is a frame named
after the object, in ``world_frame``. A transform is ``(parent, child, xyz, quat_xyzw)``.
"""
from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin


@dataclass(frozen=True)
class Transform:
    """``child`` in ``parent``: translation (m) and unit quaternion (x, y, z, w)."""

    parent: str
    child: str
    xyz: tuple
    quat_xyzw: tuple


def _se3_to_tuple(M: pin.SE3) -> tuple[tuple, tuple]:
    q = pin.Quaternion(M.rotation).coeffs()          # x, y, z, w
    return tuple(float(v) for v in M.translation), tuple(float(v) for v in q)


def frame_id(name: str) -> str:
    """A valid tf frame id for a kitchen object name (letters, digits, '_')."""
    out = re.sub(r'[^A-Za-z0-9_]+', '_', name).strip('_')
    if not out:
        raise ValueError(f'object name {name!r} gives an empty frame id')
    return out


class FrameTree:
    """Every URDF joint as a parent -> child link transform, evaluated with Pinocchio."""

    def __init__(self, urdf_path: str | Path, world_frame: str = 'odom'):
        self.urdf_path = Path(urdf_path)
        self.world_frame = world_frame
        self.model = pin.buildModelFromUrdf(str(self.urdf_path))
        self.data = self.model.createData()
        root = ET.parse(self.urdf_path).getroot()
        children = {j.find('child').get('link') for j in root.findall('joint')}
        roots = [link.get('name') for link in root.findall('link') if link.get('name') not in children]
        if len(roots) != 1:
            raise ValueError(f'{self.urdf_path}: expected one root link, found {roots}')
        self.root_link = roots[0]
        self._fid = {f.name: i for i, f in enumerate(self.model.frames) if f.type == pin.FrameType.BODY}
        self._fixed: list[tuple[str, str]] = []
        self._moving: list[tuple[str, str]] = []
        for j in root.findall('joint'):
            pair = (j.find('parent').get('link'), j.find('child').get('link'))
            for link in pair:
                if link not in self._fid:
                    raise ValueError(f'link {link!r} of joint {j.get("name")!r} is not a Pinocchio frame')
            (self._fixed if j.get('type') == 'fixed' else self._moving).append(pair)
        # joint name -> (idx_q, nq) to fill q from /joint_states (continuous joints are cos/sin)
        self._q_slot = {self.model.names[i]: (self.model.joints[i].idx_q, self.model.joints[i].nq)
                        for i in range(1, self.model.njoints)}
        self._q = pin.neutral(self.model)
        self._pairs_fid = [(self._fid[a], self._fid[b]) for a, b in self._moving]
        self._static = self._evaluate(self._fixed, pin.neutral(self.model))

    @property
    def links(self) -> list[str]:
        """Every URDF link (a frame of the tree)."""
        return list(self._fid)

    def _evaluate(self, pairs, q) -> list[Transform]:
        pin.framesForwardKinematics(self.model, self.data, q)
        out = []
        for parent, child in pairs:
            M = self.data.oMf[self._fid[parent]].actInv(self.data.oMf[self._fid[child]])
            xyz, quat = _se3_to_tuple(M)
            out.append(Transform(parent, child, xyz, quat))
        return out

    def q_from_joint_states(self, names, positions) -> np.ndarray:
        """Pinocchio configuration of joint values by name (unknown names are an error, missing ones 0)."""
        q = self._q
        q[:] = pin.neutral(self.model)
        for name, val in zip(names, positions):
            try:
                idx, nq = self._q_slot[name]
            except KeyError:
                raise ValueError(f'joint {name!r} is not in {self.urdf_path.name}') from None
            if nq == 2:
                q[idx], q[idx + 1] = math.cos(val), math.sin(val)
            else:
                q[idx] = val
        return q

    def static_transforms(self) -> list[Transform]:
        """Fixed joints (for /tf_static): independent of the joint positions."""
        return list(self._static)

    def moving_transforms(self, names, positions) -> list[Transform]:
        """Moving joints (for /tf) at these joint positions."""
        return self._evaluate(self._moving, self.q_from_joint_states(names, positions))

    def base_transform(self, x: float, y: float, yaw: float) -> Transform:
        """``world_frame`` -> root link (the base on the floor, REP-105)."""
        return Transform(self.world_frame, self.root_link, (float(x), float(y), 0.0),
                         (0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0)))

    def link_pose(self, link: str, names, positions) -> pin.SE3:
        """Forward kinematics of one link in the root link (what the composed tf must equal)."""
        q = self.q_from_joint_states(names, positions)
        pin.framesForwardKinematics(self.model, self.data, q)
        return pin.SE3(self.data.oMf[self._fid[link]])


def optical_frame(parent: str, child: str, xyz) -> Transform:
    """A camera's optical frame (x right, y down, z forward) on a link that looks along its x axis."""
    return Transform(parent, child, tuple(float(v) for v in xyz), (-0.5, 0.5, -0.5, 0.5))


def object_transforms(world_frame: str, poses: dict) -> list[Transform]:
    """Kitchen objects: ``{name: (xyz, quat_xyzw)}`` -> transforms from ``world_frame``."""
    return [Transform(world_frame, frame_id(name), tuple(float(v) for v in xyz),
                      tuple(float(v) for v in quat)) for name, (xyz, quat) in poses.items()]


def compose(transforms, target: str, root: str) -> np.ndarray:
    """4x4 pose of frame ``target`` in ``root`` by walking child -> parent through ``transforms``."""
    by_child = {t.child: t for t in transforms}
    T = np.eye(4)
    cur = target
    seen = set()
    while cur != root:
        if cur in seen or cur not in by_child:
            raise KeyError(f'no tf path from {root!r} to {target!r} (stuck at {cur!r})')
        seen.add(cur)
        t = by_child[cur]
        x, y, z, w = t.quat_xyzw
        M = np.eye(4)
        M[:3, :3] = pin.Quaternion(w, x, y, z).toRotationMatrix()
        M[:3, 3] = t.xyz
        T = M @ T
        cur = t.parent
    return T
