"""The robot drawn from `/robot_description` and `/joint_states`: URDF kinematic tree and forward kinematics.

Pure numpy + defusedxml (no rclpy). `RobotModel.from_urdf(text)` parses the joint tree once; `model.frame(positions)`
gives every link origin in the root frame and the parent->child segments to draw, in metres.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from defusedxml import ElementTree

MOVING = ('revolute', 'continuous', 'prismatic')


def _floats(text: str | None, default: tuple[float, float, float]) -> np.ndarray:
    if not text:
        return np.array(default, dtype=float)
    parts = text.split()
    if len(parts) != 3:
        raise ValueError(f'expected three numbers, got {text!r}')
    return np.array([float(p) for p in parts], dtype=float)


def rpy_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Rotation of URDF roll-pitch-yaw (fixed axes x, y, z): Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def axis_angle_matrix(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rotation by `angle` (rad) about the unit `axis` (Rodrigues)."""
    x, y, z = axis
    c, s = math.cos(angle), math.sin(angle)
    t = 1.0 - c
    return np.array([[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
                     [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
                     [t * x * z - s * y, t * y * z + s * x, t * z * z + c]])


@dataclass(frozen=True)
class Joint:
    """One URDF joint: origin transform from the parent link, motion axis, mimic."""

    name: str
    kind: str
    parent: str
    child: str
    origin: np.ndarray          # 4x4
    axis: np.ndarray            # unit vector in the joint frame
    mimic: tuple[str, float, float] | None = None   # (joint, multiplier, offset)


@dataclass
class RobotModel:
    """A URDF joint tree ready for forward kinematics."""

    name: str
    root: str
    joints: list[Joint]                      # in topological order (parents before children)
    links: list[str] = field(default_factory=list)

    @staticmethod
    def from_urdf(text: str) -> 'RobotModel':
        """Parse URDF XML text; ValueError on anything that is not a single tree of links and joints."""
        if not isinstance(text, str) or not text.strip():
            raise ValueError('empty robot description')
        try:
            root_el = ElementTree.fromstring(text)
        except Exception as exc:  # noqa: BLE001 - defusedxml raises several types
            raise ValueError(f'robot description is not valid XML: {exc}') from None
        if root_el.tag != 'robot':
            raise ValueError(f'robot description root is <{root_el.tag}>, not <robot>')
        links = [el.get('name') for el in root_el.findall('link')]
        joints: dict[str, Joint] = {}
        for el in root_el.findall('joint'):
            parent, child = el.find('parent'), el.find('child')
            if parent is None or child is None:
                raise ValueError(f'joint {el.get("name")!r} lacks parent or child')
            org = el.find('origin')
            xyz = _floats(org.get('xyz') if org is not None else None, (0.0, 0.0, 0.0))
            rpy = _floats(org.get('rpy') if org is not None else None, (0.0, 0.0, 0.0))
            tf = np.eye(4)
            tf[:3, :3] = rpy_matrix(*rpy)
            tf[:3, 3] = xyz
            ax_el = el.find('axis')
            axis = _floats(ax_el.get('xyz') if ax_el is not None else None, (1.0, 0.0, 0.0))
            norm = float(np.linalg.norm(axis))
            axis = axis / norm if norm > 0 else np.array([1.0, 0.0, 0.0])
            mim = el.find('mimic')
            mimic = None
            if mim is not None:
                mimic = (mim.get('joint'), float(mim.get('multiplier', 1.0)), float(mim.get('offset', 0.0)))
            joint = Joint(el.get('name'), el.get('type', 'fixed'), parent.get('link'), child.get('link'),
                          tf, axis, mimic)
            joints[joint.child] = joint
        children = set(joints)
        roots = [name for name in links if name not in children]
        if len(roots) != 1:
            raise ValueError(f'robot description must have one root link, found {len(roots)}')
        by_parent: dict[str, list[Joint]] = {}
        for j in joints.values():
            by_parent.setdefault(j.parent, []).append(j)
        ordered, stack = [], [roots[0]]
        while stack:
            link = stack.pop()
            for j in sorted(by_parent.get(link, []), key=lambda j: j.name, reverse=True):
                ordered.append(j)
                stack.append(j.child)
        return RobotModel(root_el.get('name', ''), roots[0], ordered, links)

    @property
    def moving_joints(self) -> list[str]:
        """Names of the joints that move (revolute, continuous, prismatic)."""
        return [j.name for j in self.joints if j.kind in MOVING]

    def link_transforms(self, positions: dict[str, float]) -> dict[str, np.ndarray]:
        """4x4 pose of every link in the root frame; joints missing from `positions` stay at 0."""
        poses = {self.root: np.eye(4)}
        for j in self.joints:
            if j.parent not in poses:
                continue
            q = positions.get(j.name, 0.0)
            if j.mimic is not None and j.mimic[0] in positions:
                q = positions[j.mimic[0]] * j.mimic[1] + j.mimic[2]
            motion = np.eye(4)
            if j.kind in ('revolute', 'continuous'):
                motion[:3, :3] = axis_angle_matrix(j.axis, float(q))
            elif j.kind == 'prismatic':
                motion[:3, 3] = j.axis * float(q)
            poses[j.child] = poses[j.parent] @ j.origin @ motion
        return poses

    def frame(self, positions: dict[str, float], min_segment_m: float = 1e-4) -> dict:
        """JSON-ready drawing: link origins and the parent->child segments longer than `min_segment_m`."""
        poses = self.link_transforms(positions)
        segments = []
        for j in self.joints:
            a, b = poses.get(j.parent), poses.get(j.child)
            if a is None or b is None:
                continue
            pa, pb = a[:3, 3], b[:3, 3]
            if float(np.linalg.norm(pb - pa)) < min_segment_m:
                continue
            segments.append({'joint': j.name, 'child': j.child,
                             'a': [round(float(v), 4) for v in pa], 'b': [round(float(v), 4) for v in pb]})
        points = {name: [round(float(v), 4) for v in tf[:3, 3]] for name, tf in poses.items()}
        return {'robot': self.name, 'root': self.root, 'segments': segments, 'links': points}
