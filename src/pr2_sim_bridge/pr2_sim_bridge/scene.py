"""Scene building of the simulated kitchen: kitchen.yaml and the PR2 URDF into PyBullet bodies.

Config and URDF lookup, the object record (:class:`WorldObject`), and :class:`Scene`, the part of
:class:`~pr2_sim_bridge.world.World` that creates the robot, the furniture, the door appliances, the
mixing bowl, the cookie sheet, the cutting board and the utensils. What changes while the robot works
(particles, clock, oven, grasps) is in ``world.py``.
"""
from __future__ import annotations

import contextlib
import glob
import math
import os
import re
import site
import sys
from dataclasses import dataclass, field
from pathlib import Path

import pybullet as p
import yaml
from bakebot_config import find_config

ARMS = ('r', 'l')
ARM_JOINTS = ('shoulder_pan', 'shoulder_lift', 'upper_arm_roll', 'elbow_flex',
              'forearm_roll', 'wrist_flex', 'wrist_roll')


# ----------------------------------------------------------------------------------------------- config
def package_root() -> Path:
    """Return the pr2_sim_bridge Python package folder."""
    return Path(__file__).resolve().parent


def find_config_file(name: str) -> Path:
    """Find ``pr2_sim_bridge/config/<name>`` (see :func:`bakebot_config.find_config`)."""
    return find_config('pr2_sim_bridge', name)


def load_kitchen_config(path: str | Path | None = None) -> dict:
    """Load ``pr2_sim_bridge/config/kitchen.yaml`` (or ``path``) into a dict."""
    path = Path(path) if path else find_config_file('kitchen.yaml')
    with open(path, encoding='utf-8') as f:
        cfg = yaml.safe_load(f)
    if not isinstance(cfg, dict):
        raise ValueError(f'{path}: not a mapping')
    return cfg


def find_pr2_urdf() -> Path:
    """Locate the PR2 URDF of example-robot-data (env PR2_URDF overrides)."""
    if os.environ.get('PR2_URDF'):
        return Path(os.environ['PR2_URDF'])
    rel = 'cmeel.prefix/share/example-robot-data/robots/pr2_description/urdf/pr2.urdf'
    roots = list(site.getsitepackages()) + [p_ for p_ in sys.path if p_.endswith('site-packages')]
    for r in roots:
        c = Path(r) / rel
        if c.is_file():
            return c
    hits = glob.glob(os.path.join(sys.prefix, 'lib', 'python*', 'site-packages', rel))
    if hits:
        return Path(hits[0])
    raise FileNotFoundError('PR2 URDF of example-robot-data not found (pip install example-robot-data)')


def urdf_with_mesh_paths(urdf_path: Path, scheme: str = '') -> str:
    """Return the URDF text with ``package://example-robot-data/`` mapped to absolute file paths.

    ``scheme='file://'`` gives URIs usable by RViz; ``''`` gives plain paths for PyBullet.
    """
    share = urdf_path.parents[4]  # .../share (example-robot-data/robots/pr2_description/urdf/pr2.urdf)
    text = urdf_path.read_text(encoding='utf-8')
    return text.replace('package://example-robot-data/', f'{scheme}{share}/example-robot-data/')


@contextlib.contextmanager
def suppress_c_stdout():
    """Silence C-level stdout/stderr (PyBullet's URDF inertia warnings)."""
    try:
        fds = [sys.stdout.fileno(), sys.stderr.fileno()]
    except (AttributeError, ValueError, OSError):
        yield
        return
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(fd) for fd in fds]
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        for fd in fds:
            os.dup2(devnull, fd)
        yield
    finally:
        for fd, s in zip(fds, saved):
            os.dup2(s, fd)
            os.close(s)
        os.close(devnull)


def normalize_name(name: str) -> str:
    """World object name of an ingredient: lowercase, spaces -> '_'."""
    return re.sub(r'[^a-z0-9_]+', '_', name.strip().lower().replace(' ', '_')).strip('_')


# ----------------------------------------------------------------------------------------------- objects
@dataclass
class WorldObject:
    """One object of the kitchen (a PyBullet body plus what we know about it)."""

    name: str
    kind: str
    body: int
    geometry: dict = field(default_factory=dict)
    holder: str = 'table'
    ingredient: str = ''
    consistency: str = ''
    state: str = ''             # e.g. 'raw', 'baked', 'cut'
    perceived_pose: tuple | None = None


CONTAINER_KINDS = ('ingredient_bowl', 'mixing_bowl', 'cookie_sheet')
FIXED_KINDS = ('table', 'counter', 'stand', 'bin', 'oven', 'cutting_board', 'fridge',
               'cooling_rack')   # static bodies (mass 0)
DOOR_APPLIANCES = ('oven', 'fridge')   # boxes with a drop-down door on a hinge (kitchen.yaml sections)


class Scene:
    """Builds the kitchen's bodies from ``self.cfg`` into ``self.client`` (a mixin of World, whose
    ``reset_joints`` holds the robot at its home pose)."""

    def _build_scene(self) -> None:
        """A fresh PyBullet scene: physics settings, the robot, the furniture and the fixed objects."""
        ph = self.cfg['physics']
        self.dt = float(ph['time_step_s'])
        p.resetSimulation(physicsClientId=self.client)
        p.setGravity(0, 0, ph['gravity_m_s2'], physicsClientId=self.client)
        p.setTimeStep(self.dt, physicsClientId=self.client)
        p.setPhysicsEngineParameter(numSolverIterations=int(ph['solver_iterations']),
                                    deterministicOverlappingPairs=1, physicsClientId=self.client)
        if self.gui:
            p.configureDebugVisualizer(p.COV_ENABLE_GUI, 0, physicsClientId=self.client)
        self.objects.clear()
        self.door_bodies.clear()
        self._build_robot()
        self._build_furniture()
        for key in DOOR_APPLIANCES:
            if key in self.cfg:
                self._build_door_appliance(key)
        self.oven_body = self.door_bodies['oven']
        self._build_fixed_objects()

    def _build_robot(self) -> None:
        flags = p.URDF_USE_INERTIA_FROM_FILE | p.URDF_MERGE_FIXED_LINKS
        with suppress_c_stdout():
            self.robot = p.loadURDF(str(self._pb_urdf), [self.base_xy[0], self.base_xy[1], 0.0],
                                    p.getQuaternionFromEuler([0, 0, self.base_yaw]),
                                    useFixedBase=True, flags=flags, physicsClientId=self.client)
        self.joint_index: dict[str, int] = {}
        self.link_index: dict[str, int] = {}
        self.joint_names: list[str] = []
        self.joint_limits: dict[str, tuple[float, float, float]] = {}
        for j in range(p.getNumJoints(self.robot, physicsClientId=self.client)):
            info = p.getJointInfo(self.robot, j, physicsClientId=self.client)
            name, jtype = info[1].decode(), info[2]
            self.link_index[info[12].decode()] = j
            if jtype != p.JOINT_FIXED:
                self.joint_index[name] = j
                self.joint_names.append(name)
                lo, hi = float(info[8]), float(info[9])
                if hi < lo:   # continuous
                    lo, hi = -math.pi * 4, math.pi * 4
                self.joint_limits[name] = (lo, hi, float(info[11]) or 1.0)
        # the robot does not collide with itself; turn off joint damping motors
        for j in self.joint_index.values():
            p.changeDynamics(self.robot, j, linearDamping=0, angularDamping=0, physicsClientId=self.client)
        # grasps are fixed constraints made after a world check of the finger placement, so the
        # (coarse convex-hull) finger links do not collide: they would shove bowls while closing
        for name, j in self.link_index.items():
            if 'finger' in name:
                p.setCollisionFilterGroupMask(self.robot, j, 0, 0, physicsClientId=self.client)
        rc = self.cfg['robot']
        self.targets: dict[str, float] = {n: 0.0 for n in self.joint_names}
        self.targets['torso_lift_joint'] = rc['torso_lift_m']
        self.targets['head_pan_joint'] = rc['head_pan_rad']
        self.targets['head_tilt_joint'] = rc['head_tilt_rad']
        for arm in ARMS:
            for jn, q in zip(ARM_JOINTS, rc[f'{arm}_arm_home']):
                self.targets[f'{arm}_{jn}_joint'] = q
            for g in self.gripper_joints(arm):
                self.targets[g] = rc['gripper_open']
        self.reset_joints(self.targets)

    def gripper_joints(self, arm: str) -> list[str]:
        """Finger joints of one gripper."""
        return [n for n in self.joint_names if n.startswith(f'{arm}_gripper_') and 'finger' in n
                or n.startswith(f'{arm}_gripper_') and 'parallel' in n]

    def arm_joint_names(self, arm: str) -> list[str]:
        """The 7 joints of ``arm`` ('r' or 'l'), shoulder to wrist."""
        return [f'{arm}_{j}_joint' for j in ARM_JOINTS]

    def _box(self, half, pos, mass=0.0, colour=(0.7, 0.7, 0.7, 1), orn=(0, 0, 0, 1), friction=0.8) -> int:
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=self.client)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=colour, physicsClientId=self.client)
        b = p.createMultiBody(mass, col, vis, pos, orn, physicsClientId=self.client)
        p.changeDynamics(b, -1, lateralFriction=friction, physicsClientId=self.client)
        return b

    def _compound(self, parts, pos, mass, colour, orn=(0, 0, 0, 1)) -> int:
        """A body made of boxes: parts = [(half_extents, position, orientation)].

        PyBullet keeps at most 16 shapes per compound, so larger part lists become extra links on fixed
        joints (16 shapes each); the mass is shared by part count.
        """
        chunks = [parts[i:i + 16] for i in range(0, len(parts), 16)]
        cols, viss = [], []
        for ch in chunks:
            halfs = [list(h) for h, _, _ in ch]
            poss = [list(q) for _, q, _ in ch]
            orns = [list(o) for _, _, o in ch]
            cols.append(p.createCollisionShapeArray([p.GEOM_BOX] * len(ch), halfExtents=halfs,
                                                    collisionFramePositions=poss,
                                                    collisionFrameOrientations=orns, physicsClientId=self.client))
            # (rgbaColors in createVisualShapeArray segfaults PyBullet: colour set below)
            viss.append(p.createVisualShapeArray([p.GEOM_BOX] * len(ch), halfExtents=halfs,
                                                 visualFramePositions=poss, visualFrameOrientations=orns,
                                                 physicsClientId=self.client))
        share = [len(ch) / len(parts) * mass for ch in chunks]
        n = len(chunks) - 1
        b = p.createMultiBody(share[0], cols[0], viss[0], pos, orn,
                              linkMasses=share[1:], linkCollisionShapeIndices=cols[1:],
                              linkVisualShapeIndices=viss[1:], linkPositions=[[0, 0, 0]] * n,
                              linkOrientations=[[0, 0, 0, 1]] * n, linkInertialFramePositions=[[0, 0, 0]] * n,
                              linkInertialFrameOrientations=[[0, 0, 0, 1]] * n, linkParentIndices=[0] * n,
                              linkJointTypes=[p.JOINT_FIXED] * n, linkJointAxis=[[0, 0, 1]] * n,
                              physicsClientId=self.client)
        for link in range(-1, n):
            p.changeVisualShape(b, link, rgbaColor=list(colour), physicsClientId=self.client)
        return b

    def _build_furniture(self) -> None:
        for key, colour in (('table', (0.55, 0.4, 0.25, 1)), ('counter', (0.5, 0.5, 0.55, 1))):
            t = self.cfg[key]
            h = t['height_m']
            b = self._box([t['size_m'][0] / 2, t['size_m'][1] / 2, h / 2],
                          [t['center_xy'][0], t['center_xy'][1], h / 2], colour=colour)
            self.objects[key] = WorldObject(key, key, b, {'height': h, 'size': t['size_m'],
                                                          'center': t['center_xy']}, holder='floor')
        self.floor = self._box([5, 5, 0.01], [0, 0, -0.01], colour=(0.9, 0.9, 0.9, 1))
        d = self.cfg['discard_bin']
        sx, sy, sz = d['size_m']
        w = 0.01
        parts = [([sx / 2, sy / 2, w], [0, 0, w], (0, 0, 0, 1)),
                 ([w, sy / 2, sz / 2], [sx / 2, 0, sz / 2], (0, 0, 0, 1)),
                 ([w, sy / 2, sz / 2], [-sx / 2, 0, sz / 2], (0, 0, 0, 1)),
                 ([sx / 2, w, sz / 2], [0, sy / 2, sz / 2], (0, 0, 0, 1)),
                 ([sx / 2, w, sz / 2], [0, -sy / 2, sz / 2], (0, 0, 0, 1))]
        b = self._compound(parts, [d['position_xy'][0], d['position_xy'][1], 0], 0.0, (0.2, 0.2, 0.2, 1))
        self.objects['discard_bin'] = WorldObject('discard_bin', 'bin', b, {'size': d['size_m'],
                                                                            'top_z': sz}, holder='floor')
        if 'cooling_rack' in self.cfg:
            self._build_cooling_rack()

    def _build_cooling_rack(self) -> None:
        """A wire rack on the counter: four feet and parallel wires the sheet rests on."""
        r = self.cfg['cooling_rack']
        sx, sy = r['size_m']
        h, wire = float(r['height_m']), 0.003
        n = int(r.get('wires', 7))
        parts = [([0.006, 0.006, (h - wire) / 2], [fx * (sx / 2 - 0.01), fy * (sy / 2 - 0.01), (h - wire) / 2],
                  (0, 0, 0, 1)) for fx in (-1, 1) for fy in (-1, 1)]
        parts += [([sx / 2, wire, wire / 2], [0, -sy / 2 + sy * k / (n - 1), h - wire / 2], (0, 0, 0, 1))
                  for k in range(n)]
        parts += [([wire, sy / 2, wire / 2], [fx * (sx / 2 - wire), 0, h - wire / 2], (0, 0, 0, 1))
                  for fx in (-1, 1)]
        top = self.cfg['counter']['height_m']
        x, y = r['position_xy']
        b = self._compound(parts, [x, y, top], 0.0, (0.75, 0.75, 0.78, 1))
        self.objects['cooling_rack'] = WorldObject('cooling_rack', 'cooling_rack', b, {
            'size': [sx, sy], 'top_z': top + h, 'home_xy': [x, y]}, holder='counter')

    def _build_door_appliance(self, key: str) -> None:
        """The oven or the fridge: a box open at the front with a door hinged at its bottom edge."""
        o = self.cfg[key]
        top = self.cfg['counter']['height_m'] + float(o.get('feet_m', 0.0))
        dx, dy, dz = o['outer_m']
        w = o['wall_m']
        fx = o['front_x_m']
        cy = o['center_y_m']
        # housing: base frame at the front-bottom-centre of the oven
        fl = w + float(o.get('rack_m', 0.0))   # floor + rack the sheet slides on
        parts = [([dx / 2, dy / 2, fl / 2], [dx / 2, 0, fl / 2], (0, 0, 0, 1)),                # floor
                 ([dx / 2, dy / 2, w / 2], [dx / 2, 0, dz - w / 2], (0, 0, 0, 1)),             # roof
                 ([w / 2, dy / 2, dz / 2], [dx - w / 2, 0, dz / 2], (0, 0, 0, 1)),             # back
                 ([dx / 2, w / 2, dz / 2], [dx / 2, dy / 2 - w / 2, dz / 2], (0, 0, 0, 1)),    # left
                 ([dx / 2, w / 2, dz / 2], [dx / 2, -dy / 2 + w / 2, dz / 2], (0, 0, 0, 1))]   # right
        halfs = [list(h) for h, _, _ in parts]
        poss = [list(q) for _, q, _ in parts]
        hcol = p.createCollisionShapeArray([p.GEOM_BOX] * 5, halfExtents=halfs, collisionFramePositions=poss,
                                           physicsClientId=self.client)
        hvis = p.createVisualShapeArray([p.GEOM_BOX] * 5, halfExtents=halfs, visualFramePositions=poss,
                                        physicsClientId=self.client)
        # door (link frame at the hinge = bottom front edge; closed door spans z in [0, dz])
        t = o['door_thickness_m']
        hh, ho, hw = o['handle_height_m'], o['handle_offset_m'], o['handle_width_m']
        dparts = [([t / 2, dy / 2, dz / 2], [-t / 2, 0, dz / 2]),                       # door panel
                  ([0.01, 0.01, 0.01], [-t - ho / 2, hw / 2 - 0.01, hh]),               # handle posts
                  ([0.01, 0.01, 0.01], [-t - ho / 2, -hw / 2 + 0.01, hh]),
                  ([0.01, hw / 2, 0.01], [-t - ho + 0.01, 0, hh])]                      # handle bar
        dh = [list(h) for h, _ in dparts]
        dpos = [list(q) for _, q in dparts]
        dcol = p.createCollisionShapeArray([p.GEOM_BOX] * 4, halfExtents=dh, collisionFramePositions=dpos,
                                           physicsClientId=self.client)
        dvis = p.createVisualShapeArray([p.GEOM_BOX] * 4, halfExtents=dh, visualFramePositions=dpos,
                                        physicsClientId=self.client)
        body = p.createMultiBody(
            baseMass=0, baseCollisionShapeIndex=hcol, baseVisualShapeIndex=hvis,
            basePosition=[fx, cy, top], baseOrientation=[0, 0, 0, 1],
            linkMasses=[o['door_mass_kg']], linkCollisionShapeIndices=[dcol], linkVisualShapeIndices=[dvis],
            linkPositions=[[0, 0, 0]], linkOrientations=[[0, 0, 0, 1]],
            linkInertialFramePositions=[[-t / 2, 0, dz / 2]], linkInertialFrameOrientations=[[0, 0, 0, 1]],
            linkParentIndices=[0], linkJointTypes=[p.JOINT_REVOLUTE], linkJointAxis=[[0, -1, 0]],
            physicsClientId=self.client)
        housing, door = ([0.25, 0.25, 0.28, 1], [0.6, 0.6, 0.65, 1]) if key == 'oven' else \
            ([0.92, 0.93, 0.95, 1], [0.85, 0.88, 0.92, 1])
        p.changeVisualShape(body, -1, rgbaColor=housing, physicsClientId=self.client)
        p.changeVisualShape(body, 0, rgbaColor=door, physicsClientId=self.client)
        p.changeDynamics(body, 0, jointLowerLimit=0.0, jointUpperLimit=o['door_max_rad'],
                         physicsClientId=self.client)
        p.setJointMotorControl2(body, 0, p.VELOCITY_CONTROL, targetVelocity=0,
                                force=o['door_friction_nm'], physicsClientId=self.client)
        self.door_bodies[key] = body
        self.objects[key] = WorldObject(key, key, body, {
            'front_x': fx, 'center_y': cy, 'floor_z': top + fl, 'outer': o['outer_m'], 'wall': w,
            'handle_height': hh, 'handle_offset': ho, 'door_thickness': t, 'hinge_z': top}, holder='counter')

    def _bowl_parts(self, g: dict) -> list:
        r, h, wt = g['inner_radius_m'], g['wall_height_m'], g['wall_thickness_m']
        fw, ft, n = g['flange_width_m'], g['flange_thickness_m'], int(g['segments'])
        fl = float(g.get('floor_thickness_m', wt))
        # a square bottom plate, thick enough that a pile of grains cannot be pressed through it
        parts = [([r + wt, r + wt, fl / 2], [0, 0, fl / 2], (0, 0, 0, 1))]
        # the bottom as n rotated boxes would be rounder; a square plate under a round wall is fine
        for i in range(n):
            a = 2 * math.pi * i / n
            q = p.getQuaternionFromEuler([0, 0, a])
            rr = r + wt / 2
            # walls start above the plate's underside so only the plate touches the table (fewer contacts)
            parts.append(([wt / 2, math.pi * (r + wt) / n * 1.05, (h - fl / 2) / 2],
                          [rr * math.cos(a), rr * math.sin(a), fl / 2 + (h - fl / 2) / 2], q))
            rf = r + wt + fw / 2
            parts.append(([fw / 2, math.pi * (r + wt + fw) / n * 1.05, ft / 2],
                          [rf * math.cos(a), rf * math.sin(a), h - ft / 2], q))
        return parts

    def add_bowl(self, name: str, kind: str, xy, geom: dict, colour=(0.8, 0.8, 0.85, 1)) -> WorldObject:
        """Create a bowl (bottom, wall segments, horizontal rim flange) standing on the table."""
        top = self.cfg['table']['height_m']
        parts = self._bowl_parts(geom)
        # bottom plate as a disc would be better; keep the plate inside the flange footprint
        b = self._compound(parts, [xy[0], xy[1], top + 0.0005], geom['mass_kg'], colour)
        p.changeDynamics(b, -1, lateralFriction=0.9, spinningFriction=0.01, physicsClientId=self.client)
        obj = WorldObject(name, kind, b, {
            'inner_radius': geom['inner_radius_m'], 'height': geom['wall_height_m'],
            'wall': geom['wall_thickness_m'], 'flange_width': geom['flange_width_m'],
            'floor': float(geom.get('floor_thickness_m', geom['wall_thickness_m'])),
            'flange_thickness': geom['flange_thickness_m'],
            'outer_radius': geom['inner_radius_m'] + geom['wall_thickness_m'] + geom['flange_width_m'],
            'home_xy': list(xy)})
        self.objects[name] = obj
        return obj

    def _build_fixed_objects(self) -> None:
        top = self.cfg['table']['height_m']
        self.add_bowl('mixing_bowl', 'mixing_bowl', self.cfg['mixing_bowl']['position_xy'],
                      self.cfg['mixing_bowl'], colour=(0.75, 0.8, 0.9, 1))
        s = self.cfg['cookie_sheet']
        sx, sy = s['size_m']
        th, rh = s['thickness_m'], s['rim_height_m']
        lh = float(s.get('lip_height_m', rh))
        parts = [([sx / 2, sy / 2, th / 2], [0, 0, th / 2], (0, 0, 0, 1)),
                 ([sx / 2, 0.003, rh / 2], [0, sy / 2 - 0.003, rh / 2], (0, 0, 0, 1)),
                 ([sx / 2, 0.003, rh / 2], [0, -sy / 2 + 0.003, rh / 2], (0, 0, 0, 1)),
                 ([0.003, sy / 2, rh / 2], [sx / 2 - 0.003, 0, rh / 2], (0, 0, 0, 1)),
                 # near edge: a raised horizontal lip (handle) the gripper pinches
                 ([0.015, sy / 2, th / 2], [-sx / 2 - 0.015, 0, lh - th / 2], (0, 0, 0, 1)),
                 ([0.003, sy / 2, (lh - rh) / 2], [-sx / 2 - 0.003, 0, rh + (lh - rh) / 2], (0, 0, 0, 1)),
                 ([0.003, sy / 2, rh / 2], [-sx / 2 + 0.003, 0, rh / 2], (0, 0, 0, 1))]
        b = self._compound(parts, [s['position_xy'][0], s['position_xy'][1], top + 0.0005], s['mass_kg'],
                           (0.55, 0.55, 0.6, 1))
        p.changeDynamics(b, -1, lateralFriction=0.9, physicsClientId=self.client)
        self.objects['cookie_sheet'] = WorldObject('cookie_sheet', 'cookie_sheet', b, {
            'size': [sx, sy], 'rim_height': rh, 'thickness': th, 'lip': 0.03,
            'lip_x': -sx / 2 - 0.015, 'lip_z': lh - th / 2, 'home_xy': list(s['position_xy'])})
        c = self.cfg['cutting_board']
        bx, by, bz = c['size_m']
        b = self._box([bx / 2, by / 2, bz / 2], [c['position_xy'][0], c['position_xy'][1], top + bz / 2],
                      colour=(0.8, 0.65, 0.4, 1))
        self.objects['cutting_board'] = WorldObject('cutting_board', 'cutting_board', b,
                                                    {'size': c['size_m'], 'top_z': top + bz})
        for tool, colour in (('spatula', (0.9, 0.3, 0.2, 1)), ('knife', (0.75, 0.75, 0.8, 1))):
            self._add_utensil(tool, colour)

    def _add_utensil(self, tool: str, colour) -> None:
        """A utensil standing upright (blade down, handle up) in a small stand on the table."""
        top = self.cfg['table']['height_m']
        u = self.cfg[tool]
        bx, by, bz = u['blade_m']
        hx, hy, hz = u['handle_m']
        sh = self.cfg['utensil_stand_height_m']
        x, y = u['position_xy']
        # stand: a small open box (static) the blade hangs in
        stand = self._compound([([0.04, 0.005, sh / 2], [0, 0.03, sh / 2], (0, 0, 0, 1)),
                                ([0.04, 0.005, sh / 2], [0, -0.03, sh / 2], (0, 0, 0, 1)),
                                ([0.005, 0.03, sh / 2], [0.04, 0, sh / 2], (0, 0, 0, 1)),
                                ([0.005, 0.03, sh / 2], [-0.04, 0, sh / 2], (0, 0, 0, 1))],
                               [x, y, top], 0.0, (0.3, 0.3, 0.3, 1))
        # utensil frame at the handle top; blade below the handle
        parts = [([hx / 2, hy / 2, hz / 2], [0, 0, -hz / 2], (0, 0, 0, 1)),
                 ([bx / 2, by / 2, bz / 2], [0, 0, -hz - bz / 2], (0, 0, 0, 1))]
        length = hz + bz
        # static while it stands in the stand; dynamic (0.08 kg) while held
        b = self._compound(parts, [x, y, top + 0.004 + length], 0.0, colour)
        p.changeDynamics(b, -1, lateralFriction=0.8, physicsClientId=self.client)
        self.objects[tool] = WorldObject(tool, tool, b, {'length': length, 'handle': hz, 'blade': list(u['blade_m']),
                                                         'home_xy': [x, y], 'stand_body': stand})
        self.objects[tool + '_stand'] = WorldObject(tool + '_stand', 'stand', stand, {}, holder='table')

