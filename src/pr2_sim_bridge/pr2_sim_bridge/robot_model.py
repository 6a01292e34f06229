"""Where the PR2 description lives and what its arms are made of.

The PR2 comes from the ``example-robot-data`` wheel (6.0.0), which installs it under its cmeel
prefix (``<site-packages>/cmeel.prefix/share/example-robot-data/robots/pr2_description``). Version
6.0.0 has no ``load()`` helper, so this module finds the files itself. Meshes in the URDF are named
``package://example-robot-data/robots/pr2_description/meshes/...``; :func:`pr2_package_dirs` returns
the folder that contains ``example-robot-data`` (give it to Pinocchio as ``package_dirs``) and
:func:`resolve_package_uri` turns one such URI into a file path. :func:`pr2_urdf_resolved_path`
writes (once, cached) a copy of the URDF whose mesh names are absolute paths, for PyBullet.

Public API (stable, used by the world half):
    pr2_urdf_path() -> Path, pr2_srdf_path() -> Path, pr2_package_dirs() -> list[str],
    resolve_package_uri(uri) -> str, pr2_urdf_resolved_path() -> Path,
    RIGHT_ARM_JOINTS, LEFT_ARM_JOINTS, ARM_JOINTS[arm], TOOL_LINKS[arm], TORSO_JOINT,
    CONTINUOUS_JOINTS, arm_name(arm) -> 'right' | 'left',
    joint_limits(names) -> (lower, upper), velocity_limits(names) -> ndarray,
    srdf_disabled_collision_pairs() -> set[frozenset[str]].

Environment override: ``BAKEBOT_PR2_DESCRIPTION`` may point at a ``pr2_description`` folder.
"""
from __future__ import annotations

import functools
import hashlib
import importlib.metadata
import os
import re
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

PACKAGE_NAME = 'example-robot-data'
_REL_DESCRIPTION = Path('share') / PACKAGE_NAME / 'robots' / 'pr2_description'

RIGHT_ARM_JOINTS: tuple[str, ...] = (
    'r_shoulder_pan_joint', 'r_shoulder_lift_joint', 'r_upper_arm_roll_joint',
    'r_elbow_flex_joint', 'r_forearm_roll_joint', 'r_wrist_flex_joint', 'r_wrist_roll_joint',
)
LEFT_ARM_JOINTS: tuple[str, ...] = tuple('l_' + n[2:] for n in RIGHT_ARM_JOINTS)
ARM_JOINTS: dict[str, tuple[str, ...]] = {'right': RIGHT_ARM_JOINTS, 'left': LEFT_ARM_JOINTS}
TOOL_LINKS: dict[str, str] = {'right': 'r_gripper_tool_frame', 'left': 'l_gripper_tool_frame'}
TORSO_JOINT = 'torso_lift_joint'
TORSO_LINK = 'torso_lift_link'
BASE_FRAME = 'base_footprint'
CONTINUOUS_JOINTS = frozenset({
    'r_forearm_roll_joint', 'r_wrist_roll_joint', 'l_forearm_roll_joint', 'l_wrist_roll_joint',
})

_ARM_ALIASES = {'right': 'right', 'r': 'right', 'right_arm': 'right',
                'left': 'left', 'l': 'left', 'left_arm': 'left'}


def arm_name(arm: str) -> str:
    """Normalise an arm name ('right', 'r', 'right_arm', ...) to 'right' or 'left'."""
    if not isinstance(arm, str):
        raise TypeError(f'arm must be a str, got {type(arm).__name__}')
    try:
        return _ARM_ALIASES[arm.strip().lower()]
    except KeyError:
        raise ValueError(f"unknown arm {arm!r}: use 'right' or 'left'") from None


def _candidate_prefixes() -> list[Path]:
    out: list[Path] = []
    try:
        dist = importlib.metadata.distribution(PACKAGE_NAME)
        for f in dist.files or ():
            s = str(f)
            if s.endswith('pr2_description/urdf/pr2.urdf'):
                urdf = Path(dist.locate_file(f))
                out.append(urdf.parents[5])  # .../cmeel.prefix
                break
    except importlib.metadata.PackageNotFoundError:
        pass
    for entry in sys.path:
        if entry:
            out.append(Path(entry) / 'cmeel.prefix')
    out.append(Path(sys.prefix) / 'lib' / f'python{sys.version_info[0]}.{sys.version_info[1]}'
               / 'site-packages' / 'cmeel.prefix')
    return out


@functools.lru_cache(maxsize=1)
def pr2_description_dir() -> Path:
    """The ``pr2_description`` folder (urdf/, srdf/, meshes/)."""
    env = os.environ.get('BAKEBOT_PR2_DESCRIPTION')
    if env:
        p = Path(env)
        if (p / 'urdf' / 'pr2.urdf').is_file():
            return p
        raise FileNotFoundError(f'BAKEBOT_PR2_DESCRIPTION={env} has no urdf/pr2.urdf')
    for prefix in _candidate_prefixes():
        p = prefix / _REL_DESCRIPTION
        if (p / 'urdf' / 'pr2.urdf').is_file():
            return p
    raise FileNotFoundError(
        'PR2 description not found: install example-robot-data==6.0.0 into this Python '
        'environment or set BAKEBOT_PR2_DESCRIPTION')


def pr2_urdf_path() -> Path:
    """Path of the PR2 URDF shipped by example-robot-data."""
    return pr2_description_dir() / 'urdf' / 'pr2.urdf'


def pr2_srdf_path() -> Path:
    """Path of the PR2 SRDF (groups and disabled collision pairs)."""
    return pr2_description_dir() / 'srdf' / 'pr2.srdf'


def pr2_package_dirs() -> list[str]:
    """Folders that contain the ``example-robot-data`` package (Pinocchio ``package_dirs``)."""
    return [str(pr2_description_dir().parents[2])]


def resolve_package_uri(uri: str) -> str:
    """Turn ``package://example-robot-data/...`` into an absolute file path (others unchanged)."""
    if not uri.startswith('package://'):
        return uri
    rest = uri[len('package://'):]
    for d in pr2_package_dirs():
        p = Path(d) / rest
        if p.exists():
            return str(p)
    raise FileNotFoundError(f'cannot resolve {uri}')


@functools.lru_cache(maxsize=1)
def pr2_urdf_resolved_path() -> Path:
    """A cached copy of the URDF with absolute mesh paths (PyBullet cannot read package://)."""
    src = pr2_urdf_path()
    text = src.read_text()

    def sub(m: re.Match) -> str:
        return 'filename="' + resolve_package_uri(m.group(1)) + '"'

    out_text = re.sub(r'filename="(package://[^"]+)"', sub, text)
    digest = hashlib.sha1(out_text.encode()).hexdigest()[:12]
    out = Path(tempfile.gettempdir()) / f'bakebot_pr2_{digest}.urdf'
    if not out.exists():
        tmp = out.with_suffix(f'.{os.getpid()}.tmp')
        tmp.write_text(out_text)
        tmp.replace(out)
    return out


@functools.lru_cache(maxsize=1)
def _urdf_joints() -> dict[str, dict]:
    root = ET.parse(pr2_urdf_path()).getroot()
    joints: dict[str, dict] = {}
    for j in root.findall('joint'):
        lim = j.find('limit')
        info = {'type': j.get('type'), 'parent': j.find('parent').get('link'),
                'child': j.find('child').get('link'), 'xyz': (0.0, 0.0, 0.0),
                'rpy': (0.0, 0.0, 0.0)}
        origin = j.find('origin')
        if origin is not None:
            info['xyz'] = tuple(float(v) for v in origin.get('xyz', '0 0 0').split())
            info['rpy'] = tuple(float(v) for v in origin.get('rpy', '0 0 0').split())
        if lim is not None:
            for key in ('lower', 'upper', 'velocity', 'effort'):
                if lim.get(key) is not None:
                    info[key] = float(lim.get(key))
        joints[j.get('name')] = info
    return joints


def joint_limits(names) -> tuple[np.ndarray, np.ndarray]:
    """Position limits (rad or m) of the named joints; continuous joints get [-pi, pi]."""
    joints = _urdf_joints()
    lo, hi = [], []
    for n in names:
        if n not in joints:
            raise ValueError(f'unknown joint {n!r}')
        j = joints[n]
        if j['type'] == 'continuous':
            lo.append(-np.pi)
            hi.append(np.pi)
        else:
            lo.append(j.get('lower', -np.pi))
            hi.append(j.get('upper', np.pi))
    return np.array(lo), np.array(hi)


def velocity_limits(names) -> np.ndarray:
    """URDF velocity limits (rad/s or m/s) of the named joints."""
    joints = _urdf_joints()
    out = []
    for n in names:
        if n not in joints or 'velocity' not in joints[n]:
            raise ValueError(f'joint {n!r} has no velocity limit in the URDF')
        out.append(joints[n]['velocity'])
    return np.array(out)


@functools.lru_cache(maxsize=1)
def links_with_collision_geometry() -> frozenset:
    """Names of the URDF links that have at least one <collision> element."""
    root = ET.parse(pr2_urdf_path()).getroot()
    return frozenset(link.get('name') for link in root.findall('link')
                     if link.find('collision') is not None)


def fixed_parent_chain(link: str) -> list[tuple[str, tuple, tuple]]:
    """From ``link`` up through fixed joints: [(parent link, xyz, rpy) of each fixed joint]."""
    by_child = {j['child']: j for j in _urdf_joints().values()}
    out = []
    cur = link
    while cur in by_child and by_child[cur]['type'] == 'fixed':
        j = by_child[cur]
        out.append((j['parent'], j['xyz'], j['rpy']))
        cur = j['parent']
    return out


def joint_child_links() -> dict[str, str]:
    """Map joint name -> child link name for every URDF joint."""
    return {n: j['child'] for n, j in _urdf_joints().items()}


@functools.lru_cache(maxsize=1)
def srdf_disabled_collision_pairs() -> frozenset:
    """Link pairs the SRDF says never need collision checking (adjacent, never, default)."""
    root = ET.parse(pr2_srdf_path()).getroot()
    return frozenset(frozenset((e.get('link1'), e.get('link2')))
                     for e in root.iter('disable_collisions'))
