"""The simulated kitchen: PyBullet world with a PR2, a preparation table, particles and a toaster oven.

No ROS here. ``World`` owns one PyBullet client (DIRECT by default, GUI optional) and everything in it:

* the PR2 from example-robot-data (fixed base, moved kinematically between the table and the oven);
* the preparation table with labelled ingredient bowls on a grid (``config/kitchen.yaml``), the mixing
  bowl, the cookie sheet, a cutting board, a knife and a spatula standing in small stands, a discard bin;
* a counter with a toaster oven: the door is a revolute joint (bottom hinge) with a handle bar;
* ingredients as spherical particles (one colour per ingredient) so pouring and scraping move real matter;
* an oven temperature model (lumped heat capacity, thermostat) integrated with the sim clock; long waits
  (preheat, bake, cool) advance the clock with :meth:`World.advance_clock` without stepping the physics.

Thread-safety: every PyBullet call goes through ``World.lock`` (an RLock held per step), and the joint
snapshot used by ``/joint_states`` is a plain copy refreshed every ``joint_snapshot_period_s`` of wall time.

This module holds the runtime state (particles, grasps, clock, oven, ground-truth queries); building the
bodies from kitchen.yaml and the URDF is :class:`~pr2_sim_bridge.scene.Scene`.
"""
from __future__ import annotations

import contextlib
import math
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pybullet as p

from .scene import (ARM_JOINTS, ARMS, CONTAINER_KINDS, DOOR_APPLIANCES, FIXED_KINDS, Scene, WorldObject,
                    find_config_file, find_pr2_urdf, load_kitchen_config, normalize_name, package_root,
                    suppress_c_stdout, urdf_with_mesh_paths)

__all__ = ['ARMS', 'ARM_JOINTS', 'CONTAINER_KINDS', 'DOOR_APPLIANCES', 'FIXED_KINDS', 'INGREDIENT_COLOURS',
           'OvenModel', 'Particle', 'TOOL_OFFSET_M', 'World', 'WorldObject', 'find_config_file', 'find_pr2_urdf',
           'load_kitchen_config', 'normalize_name', 'package_root', 'suppress_c_stdout', 'urdf_with_mesh_paths']

TOOL_OFFSET_M = 0.18          # r_gripper_tool_frame is 0.18 m along x of the palm (URDF)
INGREDIENT_COLOURS = [
    (0.98, 0.92, 0.55, 1), (0.95, 0.95, 0.95, 1), (0.93, 0.87, 0.75, 1), (0.40, 0.25, 0.15, 1),
    (0.95, 0.75, 0.30, 1), (0.85, 0.20, 0.20, 1), (0.30, 0.70, 0.30, 1), (0.60, 0.40, 0.80, 1),
]


@dataclass
class Particle:
    """One grain of an ingredient: a dynamic sphere, or dormant (visual only) inside a container."""

    ingredient: str
    colour: tuple
    body: int
    active: bool
    container: str | None = None
    local: np.ndarray | None = None
    consistency: str = 'powder'
    state: str = 'raw'


@dataclass
class OvenModel:
    """Lumped thermal model of the toaster oven with a bang-bang thermostat."""

    ambient_c: float = 22.0
    heater_power_w: float = 1500.0
    heat_capacity_j_per_k: float = 2500.0
    loss_closed_w_per_k: float = 4.0
    loss_open_w_per_k: float = 25.0
    hysteresis_c: float = 2.0
    temperature_c: float = 22.0
    setpoint_c: float = 0.0
    heater_on: bool = False

    def step(self, dt: float, door_open: bool) -> None:
        """Integrate the oven temperature over ``dt`` seconds (sub-stepped at <= 1 s)."""
        n = max(1, int(math.ceil(dt / 1.0)))
        h = self.loss_open_w_per_k if door_open else self.loss_closed_w_per_k
        for _ in range(n):
            d = dt / n
            if self.setpoint_c <= 0.0:
                self.heater_on = False
            elif self.temperature_c < self.setpoint_c - self.hysteresis_c:
                self.heater_on = True
            elif self.temperature_c > self.setpoint_c:
                self.heater_on = False
            power = self.heater_power_w if self.heater_on else 0.0
            self.temperature_c += d * (power - h * (self.temperature_c - self.ambient_c)) \
                / self.heat_capacity_j_per_k

    def steady_state_c(self, door_open: bool = False) -> float:
        """Highest temperature the heater can reach."""
        h = self.loss_open_w_per_k if door_open else self.loss_closed_w_per_k
        return self.ambient_c + self.heater_power_w / h


class World(Scene):
    """The PyBullet kitchen: the scene (built by :class:`Scene` in the constructor) and its runtime state."""

    def __init__(self, config: dict | None = None, gui: bool = False):
        self.cfg = config if config is not None else load_kitchen_config()
        self.gui = gui
        self.lock = threading.RLock()
        self.client = p.connect(p.GUI if gui else p.DIRECT)
        self.urdf_path = find_pr2_urdf()
        self.robot_description = urdf_with_mesh_paths(self.urdf_path, 'file://')
        self._tmpdir = tempfile.TemporaryDirectory(prefix='pr2_sim_bridge_')
        self._pb_urdf = Path(self._tmpdir.name) / 'pr2.urdf'
        self._pb_urdf.write_text(urdf_with_mesh_paths(self.urdf_path, ''), encoding='utf-8')
        self.objects: dict[str, WorldObject] = {}
        self.door_bodies: dict[str, int] = {}          # oven / fridge -> body (door = link 0)
        self.particles: list[Particle] = []
        self._particle_col = -1
        self._particle_vis: dict[tuple, int] = {}
        self.constraints: dict[str, tuple[int, str]] = {}   # arm -> (constraint id, object name)
        #: arm -> (wrist link, object pose in the link's frame) of a fixed grasp of a movable object
        self.rigid_grasps: dict[str, tuple[int, tuple, tuple]] = {}
        self.physics_everywhere = False   # a baseline (pr2-bench rtf --baseline): every motion physics-stepped
        self.sim_time = 0.0
        self.physics_steps = 0
        self.base_location = 'table'
        self.base_xy = tuple(self.cfg['robot']['table_base_xy'])
        self.base_yaw = float(self.cfg['robot'].get('base_yaw_rad', 0.0))
        oc = self.cfg['oven']
        self.oven = OvenModel(ambient_c=oc['ambient_c'], heater_power_w=oc['heater_power_w'],
                              heat_capacity_j_per_k=oc['heat_capacity_j_per_k'],
                              loss_closed_w_per_k=oc['loss_closed_w_per_k'],
                              loss_open_w_per_k=oc['loss_open_w_per_k'],
                              hysteresis_c=oc['thermostat_hysteresis_c'], temperature_c=oc['ambient_c'])
        self.bake_log: dict[str, float] = {}           # object -> seconds baked at >= target fraction
        self.bake_target_c = 0.0
        self.step_hooks: list = []                     # callables(world) run after each physics step
        self._snapshot_lock = threading.Lock()
        self._snapshot: tuple[list[str], list[float], list[float], float] = ([], [], [], 0.0)
        self._scene_snapshot: tuple = ((0.0, 0.0, 0.0), {})
        self._last_snapshot_wall = 0.0
        self._build()

    # ---------------------------------------------------------------- construction
    def _build(self) -> None:
        """Rebuild everything: runtime state emptied, the scene built afresh."""
        with self.lock:
            self.particles.clear()
            self._particle_col = -1
            self._particle_vis.clear()
            self.constraints.clear()
            self.rigid_grasps.clear()
            self.bake_log.clear()
            #: ingredient bowls of the mise en place that wait off the table for a free slot:
            #: (ingredient, consistency), in the order they are set out
            self.pantry: list[tuple[str, str]] = []
            self._build_scene()
            self._take_snapshot()

    # ---------------------------------------------------------------- ingredients
    def clear_ingredients(self) -> None:
        """Remove ingredient bowls, particles and solid ingredients."""
        with self.lock:
            for arm in list(self.constraints):
                self.detach(arm)
            for pt in self.particles:
                p.removeBody(pt.body, physicsClientId=self.client)
            self.particles.clear()
            for name in [n for n, o in self.objects.items() if o.kind in ('ingredient_bowl', 'solid_ingredient')]:
                p.removeBody(self.objects[name].body, physicsClientId=self.client)
                del self.objects[name]

    def grid_slot(self, i: int) -> tuple[float, float]:
        """Table position of ingredient slot ``i``."""
        g = self.cfg['ingredient_grid']
        cols = int(g['cols'])
        r, c = divmod(i, cols)
        if r >= int(g['rows']):
            raise ValueError(f'only {int(g["rows"]) * cols} ingredient slots on the table')
        return (g['origin_xy'][0] + r * g['row_step_m'][0] + c * g['col_step_m'][0],
                g['origin_xy'][1] + r * g['row_step_m'][1] + c * g['col_step_m'][1])

    def remove_object(self, name: str) -> None:
        """Take a (movable) object out of the kitchen: an emptied ingredient bowl whose slot is set again."""
        with self.lock:
            obj = self.objects.pop(name)
            p.removeBody(obj.body, physicsClientId=self.client)

    def return_to_pantry(self, name: str) -> None:
        """Take a full ingredient bowl off the table, back to the waiting bowls (``pantry``), its grains
        with it: it is set out again, full, when a step needs it."""
        with self.lock:
            obj = self.objects[name]
            self.sleep(name)
            keep = []
            for pt in self.particles:
                if not pt.active and pt.container == name:
                    p.removeBody(pt.body, physicsClientId=self.client)
                else:
                    keep.append(pt)
            self.particles = keep
            self.pantry.append((name, obj.consistency or 'powder'))
            self.remove_object(name)

    def freeze(self, name: str) -> None:
        """Object ``name`` lies still where it is from now on (a static body): an emptied bowl in the
        discard bin is out of the recipe, and left dynamic it rattles against the bowls under it, so the
        world is never quiet again and every later robot motion is physics-stepped."""
        with self.lock:
            obj = self.objects[name]
            p.resetBaseVelocity(obj.body, [0, 0, 0], [0, 0, 0], physicsClientId=self.client)
            p.changeDynamics(obj.body, -1, mass=0.0, physicsClientId=self.client)
            obj.geometry['frozen'] = True

    def add_ingredient_bowl(self, ingredient: str, slot: int, consistency: str = 'powder',
                            n_particles: int | None = None, colour_index: int | None = None) -> WorldObject:
        """Put a labelled bowl in grid ``slot`` and fill it with particles (colour by colour_index, else slot)."""
        name = normalize_name(ingredient)
        xy = self.grid_slot(slot)
        obj = self.add_bowl(name, 'ingredient_bowl', xy, self.cfg['ingredient_bowl'])
        obj.ingredient = name
        obj.consistency = consistency
        obj.state = 'raw'
        obj.geometry['slot'] = slot
        colour = INGREDIENT_COLOURS[(slot if colour_index is None else colour_index) % len(INGREDIENT_COLOURS)]
        self.fill_with_particles(obj, name, n_particles or int(self.cfg['particles']['per_bowl']), colour,
                                 consistency)
        return obj

    def fill_with_particles(self, obj: WorldObject, ingredient: str, n: int, colour, consistency: str) -> None:
        """Spawn ``n`` particles in a hexagonal packing inside bowl ``obj``."""
        pc = self.cfg['particles']
        rad = float(pc['radius_m'])
        pos, _ = p.getBasePositionAndOrientation(obj.body, physicsClientId=self.client)
        rin = obj.geometry['inner_radius'] - rad * 1.1
        pts = []
        layer = 0
        while len(pts) < n:
            z = pos[2] + obj.geometry['floor'] + rad * 1.05 + layer * rad * 2.02
            off = (layer % 2) * rad
            k = int(rin / (2.05 * rad)) + 1
            for i in range(-k, k + 1):
                for j in range(-k, k + 1):
                    x = i * 2.05 * rad + off
                    y = j * 2.05 * rad * 0.866 * 2 / 1.732 + off
                    if x * x + y * y <= rin * rin and len(pts) < n:
                        pts.append((pos[0] + x, pos[1] + y, z))
            layer += 1
        for q in pts:
            pt = Particle(ingredient, tuple(colour), -1, False, consistency=consistency)
            self._make_dynamic(pt, q)
            self.particles.append(pt)
        self.sleep(obj.name)

    # particles are dynamic only while their container takes part in a motion; otherwise they are
    # "dormant": a visual-only body at the same place (costs nothing per physics step)
    def _make_dynamic(self, pt: Particle, pos) -> None:
        pc = self.cfg['particles']
        if self._particle_col < 0:
            self._particle_col = p.createCollisionShape(p.GEOM_SPHERE, radius=float(pc['radius_m']),
                                                        physicsClientId=self.client)
        if pt.body >= 0:
            p.removeBody(pt.body, physicsClientId=self.client)
        # maximal coordinates: a plain rigid body (cheaper than a multibody, and CCD applies)
        pt.body = p.createMultiBody(float(pc['mass_kg']), self._particle_col, self._vis(pt.colour), list(pos),
                                    useMaximalCoordinates=True, physicsClientId=self.client)
        liquid = pt.consistency == 'liquid'
        batter = pt.state in ('mixed', 'baked')   # mixed batter is sticky: it does not roll off a tray
        lateral = float(pc['lateral_friction']) * (0.3 if liquid else 1.0) * (2.0 if batter else 1.0)
        rolling = float(pc['rolling_friction']) * (0.2 if liquid else 1.0) * (40.0 if batter else 1.0)
        p.changeDynamics(pt.body, -1, lateralFriction=lateral, rollingFriction=rolling, spinningFriction=rolling,
                         restitution=0.0, ccdSweptSphereRadius=float(pc["radius_m"]) * 0.8,
                         activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING, physicsClientId=self.client)
        pt.active = True
        pt.container = None
        pt.local = None

    def dormant_body(self, colour, pos) -> int:
        """A visual-only sphere: a static rigid body (maximal coordinates cost ~40% less per step than a
        multibody, and there are hundreds of these)."""
        return p.createMultiBody(0, -1, self._vis(colour), list(pos), useMaximalCoordinates=True,
                                 physicsClientId=self.client)

    def _vis(self, colour) -> int:
        key = tuple(round(c, 3) for c in colour)
        if key not in self._particle_vis:
            self._particle_vis[key] = p.createVisualShape(
                p.GEOM_SPHERE, radius=float(self.cfg['particles']['radius_m']), rgbaColor=list(key),
                physicsClientId=self.client)
        return self._particle_vis[key]

    def _container_frame(self, name: str):
        pos, orn = p.getBasePositionAndOrientation(self.objects[name].body, physicsClientId=self.client)
        return np.array(pos), np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)

    def sleep(self, container: str | None = None) -> int:
        """Make active particles dormant (all, or those inside ``container``); returns how many."""
        with self.lock:
            active = [pt for pt in self.particles if pt.active]
            if not active:
                return 0
            pts = np.array([p.getBasePositionAndOrientation(pt.body, physicsClientId=self.client)[0]
                            for pt in active])
            names = [container] if container else [n for n, o in self.objects.items()
                                                    if o.kind in CONTAINER_KINDS]
            assigned = np.full(len(active), '', dtype=object)
            for n in names:
                m = self.inside_bowl(n, pts) & (assigned == '')
                assigned[m] = n
            count = 0
            for pt, q, where in zip(active, pts, assigned):
                if not where:
                    if container:
                        continue
                    where = 'world'
                if where == 'world':
                    local = q
                else:
                    cpos, rot = self._container_frame(where)
                    local = (q - cpos) @ rot
                p.removeBody(pt.body, physicsClientId=self.client)
                pt.body = self.dormant_body(pt.colour, q.tolist())
                pt.active, pt.container, pt.local = False, where, local
                count += 1
            self.weigh_the_sheet()
            return count

    def weigh_the_sheet(self) -> None:
        """The sheet weighs what its dormant dough weighs: resting dough has no body of its own, and a sheet
        without its weight is pushed about by a gripper closing on its lip or a bowl set down beside it."""
        sheet = self.objects.get('cookie_sheet')
        if sheet is None or sheet.kind not in CONTAINER_KINDS:
            return
        n = sum(1 for pt in self.particles if not pt.active and pt.container == 'cookie_sheet')
        mass = float(self.cfg['cookie_sheet']['mass_kg']) + n * float(self.cfg['particles']['mass_kg'])
        p.changeDynamics(sheet.body, -1, mass=mass, physicsClientId=self.client)

    def wake(self, container: str) -> int:
        """Make the dormant particles of ``container`` dynamic again (at its current pose)."""
        with self.lock:
            count = 0
            for pt in self.particles:
                if not pt.active and pt.container == container:
                    if container == 'world':
                        q = pt.local
                    else:
                        cpos, rot = self._container_frame(container)
                        q = cpos + rot @ pt.local
                    self._make_dynamic(pt, q)
                    count += 1
            self.weigh_the_sheet()
            return count

    def move_dormant(self, containers: list) -> None:
        """Put the dormant (visual) particles of ``containers`` where their container is now."""
        if not containers:
            return
        with self.lock:
            frames = {c: self._container_frame(c) for c in containers}
            for pt in self.particles:
                if not pt.active and pt.container in frames:
                    cpos, rot = frames[pt.container]
                    p.resetBasePositionAndOrientation(pt.body, (cpos + rot @ pt.local).tolist(), [0, 0, 0, 1],
                                                      physicsClientId=self.client)

    def follow_resting_grains(self, max_tilt_rad: float = 0.6) -> list[str]:
        """Resting grains go where their container went; returns the containers that spilled theirs.

        Dormant grains are visual bodies that touch nothing: a bowl pushed across the table (by an arm, or a
        bowl set down against it) left them floating where it had stood, and the world said it was empty. Now
        they follow it, and a container tipped past ``max_tilt_rad`` spills them: they wake and fall.
        """
        with self.lock:
            holders = {pt.container for pt in self.particles
                       if not pt.active and pt.container in self.objects}
            spilled = [c for c in sorted(holders) if self._container_frame(c)[1][2, 2] < math.cos(max_tilt_rad)]
        for c in spilled:
            self.wake(c)
        if spilled:
            self.step(int(1.0 / self.dt))
        self.move_dormant(sorted(holders - set(spilled)))
        return spilled

    def set_batter_dynamics(self, pt: Particle) -> None:
        """Give an active particle the sticky dynamics of batter."""
        pc = self.cfg['particles']
        r = float(pc['rolling_friction']) * 40.0
        p.changeDynamics(pt.body, -1, lateralFriction=float(pc['lateral_friction']) * 2.0, rollingFriction=r,
                         spinningFriction=r, physicsClientId=self.client)

    def set_particle_colour(self, pt: Particle, colour) -> None:
        """Recolour one particle (mixed batter, baked dough)."""
        pt.colour = tuple(colour)
        p.changeVisualShape(pt.body, -1, rgbaColor=list(colour), physicsClientId=self.client)

    def add_solid_ingredient(self, ingredient: str, slot: int = 0) -> WorldObject:
        """A small solid body (e.g. an apple block) on the cutting board, to be cut; ``slot`` is
        its place on the board (``solid_ingredient.board_offsets_y_m``)."""
        name = normalize_name(ingredient)
        s = self.cfg['solid_ingredient']
        offsets = s.get('board_offsets_y_m', [0.0])
        if not 0 <= slot < len(offsets):
            raise ValueError(f'only {len(offsets)} solid ingredients fit on the cutting board')
        board = self.objects['cutting_board']
        bpos, _ = p.getBasePositionAndOrientation(board.body, physicsClientId=self.client)
        half = [s['size_m'][0] / 2, s['size_m'][1] / 2, s['size_m'][2] / 2]
        xy = [bpos[0], bpos[1] + float(offsets[slot])]
        b = self._box(half, [xy[0], xy[1], board.geometry['top_z'] + half[2] + 0.001], s['mass_kg'],
                      colour=INGREDIENT_COLOURS[(5 + slot) % len(INGREDIENT_COLOURS)])
        self._knife_passes(b)
        obj = WorldObject(name, 'solid_ingredient', b, {'size': list(s['size_m']), 'home_xy': xy,
                                                        'slot': slot}, holder='cutting_board',
                          ingredient=name, consistency='solid', state='whole')
        obj.geometry['pieces'] = [b]
        self.objects[name] = obj
        return obj

    def _knife_passes(self, body: int) -> None:
        """The knife blade goes through solid food (the cut is made by :meth:`split_solid`)."""
        if 'knife' in self.objects:
            p.setCollisionFilterPair(self.objects['knife'].body, body, -1, -1, 0, physicsClientId=self.client)

    def pose_of_body(self, body: int) -> np.ndarray:
        """World position of a PyBullet body."""
        with self.lock:
            return np.array(p.getBasePositionAndOrientation(body, physicsClientId=self.client)[0])

    def split_solid(self, name: str, x: float) -> int:
        """A knife went through solid ``name`` at world x: split the piece there. Returns 1 if cut."""
        obj = self.objects[name]
        with self.lock:
            for b in list(obj.geometry['pieces']):
                lo, hi = p.getAABB(b, physicsClientId=self.client)
                if lo[0] + 0.004 < x < hi[0] - 0.004:
                    pos, orn = p.getBasePositionAndOrientation(b, physicsClientId=self.client)
                    half = [(hi[i] - lo[i]) / 2 - 0.0005 for i in range(3)]
                    p.removeBody(b, physicsClientId=self.client)
                    obj.geometry['pieces'].remove(b)
                    for a0, a1 in ((lo[0], x - 0.001), (x + 0.001, hi[0])):
                        hx = (a1 - a0) / 2
                        nb = self._box([hx, half[1], half[2]], [(a0 + a1) / 2, pos[1], pos[2]],
                                       self.cfg['solid_ingredient']['mass_kg'] * hx / half[0] / 2,
                                       colour=(0.9, 0.2, 0.2, 1))
                        self._knife_passes(nb)
                        obj.geometry['pieces'].append(nb)
                    obj.body = obj.geometry['pieces'][0]
                    return 1
        return 0

    # ---------------------------------------------------------------- stepping
    def step(self, n: int = 1) -> None:
        """Advance the physics by ``n`` fixed steps (and the oven model with it)."""
        for _ in range(n):
            with self.lock:
                p.stepSimulation(physicsClientId=self.client)
                self.physics_steps += 1
                self.sim_time += self.dt
                self._oven_tick(self.dt)
                for hook in self.step_hooks:
                    hook(self)
                now = time.monotonic()
                if now - self._last_snapshot_wall >= self.cfg['physics']['joint_snapshot_period_s']:
                    self._last_snapshot_wall = now
                    self._take_snapshot()

    def quiet(self, lin_tol: float = 2e-3, ang_tol: float = 2e-2, carrying: bool = False) -> bool:
        """Nothing can move but the robot: no grasp, no active particle, every object and the door at rest.

        Then an arm, gripper, torso or base motion needs no physics (the paths are collision-checked):
        :meth:`tick_kinematic` only advances the clock. With ``carrying``, the grippers may hold things
        in fixed grasps (not a door's handle) as long as what they hold touches nothing: held things
        then follow the gripper (:meth:`follow_grasps`), their dormant contents with them."""
        if self.physics_everywhere:
            return False
        with self.lock:
            if any(pt.active for pt in self.particles):
                return False
            held = set()
            if self.constraints:
                if not carrying or set(self.constraints) != set(self.rigid_grasps) or self.held_in_contact():
                    return False
                held = {name for _, name in self.constraints.values()}
            for obj in self.objects.values():
                if obj.kind in FIXED_KINDS or obj.name in held:
                    continue
                for b in obj.geometry.get('pieces', [obj.body]):
                    lin, ang = p.getBaseVelocity(b, physicsClientId=self.client)
                    if max(map(abs, lin)) > lin_tol or max(map(abs, ang)) > ang_tol:
                        return False
            return all(abs(p.getJointState(b, 0, physicsClientId=self.client)[1]) <= ang_tol
                       for b in self.door_bodies.values())

    def held_in_contact(self, distance_m: float = 0.001) -> bool:
        """Something the grippers hold touches (within ``distance_m``) anything but the robot."""
        with self.lock:
            p.performCollisionDetection(physicsClientId=self.client)
            for _, name in self.constraints.values():
                for c in p.getContactPoints(bodyA=self.objects[name].body, physicsClientId=self.client):
                    if c[2] != self.robot and c[8] < distance_m:
                        return True
            return False

    def follow_grasps(self) -> None:
        """Put what the grippers hold rigidly where its grasp puts it now (after a kinematic robot move)."""
        with self.lock:
            for arm, (link, rel_pos, rel_orn) in self.rigid_grasps.items():
                ls = p.getLinkState(self.robot, link, computeForwardKinematics=True, physicsClientId=self.client)
                pos, orn = p.multiplyTransforms(ls[0], ls[1], rel_pos, rel_orn)
                body = self.objects[self.constraints[arm][1]].body
                p.resetBasePositionAndOrientation(body, pos, orn, physicsClientId=self.client)
                p.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0], physicsClientId=self.client)

    def tick_kinematic(self, n: int = 1) -> None:
        """``n`` physics periods pass for a robot moved kinematically while the world is quiet."""
        with self.lock:
            for _ in range(n):
                self._oven_tick(self.dt)
                self.sim_time += self.dt
            now = time.monotonic()
            if now - self._last_snapshot_wall >= self.cfg['physics']['joint_snapshot_period_s']:
                self._last_snapshot_wall = now
                self._take_snapshot()

    def set_joints_kinematic(self, values: dict) -> None:
        """Put joints there directly and make the controllers hold them (no physics step)."""
        with self.lock:
            for n, q in values.items():
                p.resetJointState(self.robot, self.joint_index[n], q, 0.0, physicsClientId=self.client)
                self.targets[n] = q
            self.apply_targets(list(values))

    def advance_clock(self, seconds: float) -> None:
        """Let time pass without stepping the physics (nothing moves): oven model, baking, clock."""
        if seconds < 0:
            raise ValueError('cannot go back in time')
        with self.lock:
            remaining = seconds
            while remaining > 1e-9:
                d = min(1.0, remaining)
                self._oven_tick(d)
                self.sim_time += d
                remaining -= d
            self._take_snapshot()

    def _oven_tick(self, dt: float) -> None:
        angle = self.door_angle()
        self.oven.step(dt, door_open=angle > self.cfg['oven']['door_closed_max_rad'])
        if self.bake_target_c > 0 and angle <= self.cfg['oven']['door_closed_max_rad'] and \
                self.oven.temperature_c >= self.bake_target_c * self.cfg['oven']['bake_min_fraction_of_setpoint']:
            for name in self.objects_in_oven():
                self.bake_log[name] = self.bake_log.get(name, 0.0) + dt

    def _take_snapshot(self) -> None:
        states = p.getJointStates(self.robot, [self.joint_index[n] for n in self.joint_names],
                                  physicsClientId=self.client)
        snap = (list(self.joint_names), [s[0] for s in states], [s[1] for s in states], self.sim_time)
        poses = {}
        for name, obj in self.objects.items():
            if obj.kind not in FIXED_KINDS:
                pos, orn = p.getBasePositionAndOrientation(obj.body, physicsClientId=self.client)
                poses[name] = (pos, orn)
        for key, body in self.door_bodies.items():
            door = p.getJointState(body, 0, physicsClientId=self.client)[0]
            poses[f'{key}_door'] = ((0.0, 0.0, 0.0), (0.0, -math.sin(door / 2), 0.0, math.cos(door / 2)))
        scene = (self.base_xy[0], self.base_xy[1], self.base_yaw), poses
        with self._snapshot_lock:
            self._snapshot = snap
            self._scene_snapshot = scene

    def joint_snapshot(self) -> tuple[list[str], list[float], list[float], float]:
        """(names, positions, velocities, sim_time) of every PR2 joint; safe from any thread."""
        with self._snapshot_lock:
            return self._snapshot

    def scene_snapshot(self) -> tuple[tuple[float, float, float], dict]:
        """((x, y, yaw) of the base, {object: (xyz, quat_xyzw)}) taken with the joint snapshot.

        Movable objects are in the world frame; ``oven_door`` is in the oven's frame (hinge). The fixed
        furniture is in :meth:`fixed_object_poses`."""
        with self._snapshot_lock:
            return self._scene_snapshot

    def fixed_object_poses(self) -> dict:
        """{object: (xyz, quat_xyzw)} of what never moves (table, counter, stands, bin, oven, board)."""
        with self.lock:
            return {name: p.getBasePositionAndOrientation(obj.body, physicsClientId=self.client)
                    for name, obj in self.objects.items() if obj.kind in FIXED_KINDS}

    # ---------------------------------------------------------------- robot state
    def reset_joints(self, values: dict[str, float]) -> None:
        """Teleport joints (and hold them there with the position controllers)."""
        with self.lock:
            for n, q in values.items():
                p.resetJointState(self.robot, self.joint_index[n], q, 0.0, physicsClientId=self.client)
                self.targets[n] = q
            self.apply_targets()
            self._take_snapshot()

    def apply_targets(self, names: list[str] | None = None) -> None:
        """Send the position targets to PyBullet's joint controllers."""
        names = names or list(self.targets)
        idx = [self.joint_index[n] for n in names]
        forces = []
        for n in names:
            if n == 'torso_lift_joint':
                forces.append(10000.0)
            elif 'gripper' in n:
                forces.append(100.0)
            else:
                forces.append(400.0)
        p.setJointMotorControlArray(self.robot, idx, p.POSITION_CONTROL,
                                    targetPositions=[self.targets[n] for n in names], forces=forces,
                                    positionGains=[0.3] * len(idx), physicsClientId=self.client)

    def joint_positions(self, names: list[str]) -> list[float]:
        """Current positions of joints ``names``."""
        with self.lock:
            return [s[0] for s in p.getJointStates(self.robot, [self.joint_index[n] for n in names],
                                                   physicsClientId=self.client)]

    def tool_pose(self, arm: str) -> tuple[np.ndarray, np.ndarray]:
        """World pose (position, quaternion xyzw) of ``<arm>_gripper_tool_frame``."""
        with self.lock:
            ls = p.getLinkState(self.robot, self.link_index[f'{arm}_wrist_roll_link'],
                                computeForwardKinematics=True, physicsClientId=self.client)
        pos, orn = np.array(ls[4]), np.array(ls[5])
        rot = np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
        return pos + rot[:, 0] * TOOL_OFFSET_M, orn

    def base_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """World pose of base_footprint."""
        with self.lock:
            pos, orn = p.getBasePositionAndOrientation(self.robot, physicsClientId=self.client)
        return np.array(pos), np.array(orn)

    def set_base_pose(self, x: float, y: float, yaw: float) -> None:
        """Teleport the base (one increment of a base motion)."""
        with self.lock:
            p.resetBasePositionAndOrientation(self.robot, [x, y, 0.0], p.getQuaternionFromEuler([0, 0, yaw]),
                                              physicsClientId=self.client)
            self.base_xy = (x, y)
            self.base_yaw = yaw

    # ---------------------------------------------------------------- attach / detach (grasps)
    def attach(self, arm: str, name: str, p2p: bool = False) -> None:
        """Rigidly hold object ``name`` in ``arm``'s gripper where it is now (fixed constraint)."""
        with self.lock:
            if arm in self.constraints:
                raise RuntimeError(f'{arm} gripper already holds {self.constraints[arm][1]}')
            obj = self.objects[name]
            link = self.link_index[f'{arm}_wrist_roll_link']
            ls = p.getLinkState(self.robot, link, computeForwardKinematics=True, physicsClientId=self.client)
            # constraint frames are relative to the centre-of-mass frames of parent and child
            if obj.kind in DOOR_APPLIANCES:
                opos, oorn = p.getLinkState(obj.body, 0, computeForwardKinematics=True,
                                            physicsClientId=self.client)[0:2]
                child_link = 0
            else:
                opos, oorn = p.getBasePositionAndOrientation(obj.body, physicsClientId=self.client)
                child_link = -1
            inv_pos, inv_orn = p.invertTransform(ls[0], ls[1])
            rel_pos, rel_orn = p.multiplyTransforms(inv_pos, inv_orn, opos, oorn)
            if p2p:
                tool, _ = self.tool_pose(arm)
                parent_pivot, _ = p.multiplyTransforms(inv_pos, inv_orn, tool.tolist(), [0, 0, 0, 1])
                ip, io = p.invertTransform(opos, oorn)
                child_pivot, _ = p.multiplyTransforms(ip, io, tool.tolist(), [0, 0, 0, 1])
                cid = p.createConstraint(self.robot, link, obj.body, child_link, p.JOINT_POINT2POINT, [0, 0, 0],
                                         parent_pivot, child_pivot, physicsClientId=self.client)
            else:
                cid = p.createConstraint(self.robot, link, obj.body, child_link, p.JOINT_FIXED, [0, 0, 0],
                                         rel_pos, [0, 0, 0], parentFrameOrientation=rel_orn,
                                         childFrameOrientation=[0, 0, 0, 1], physicsClientId=self.client)
            p.changeConstraint(cid, maxForce=2000, physicsClientId=self.client)
            if obj.kind in ('spatula', 'knife'):
                p.changeDynamics(obj.body, -1, mass=0.08, physicsClientId=self.client)
            self.constraints[arm] = (cid, name)
            if not p2p and obj.kind not in DOOR_APPLIANCES:
                self.rigid_grasps[arm] = (link, tuple(rel_pos), tuple(rel_orn))
            if obj.kind not in DOOR_APPLIANCES:
                obj.holder = f'{arm}_gripper'

    def detach(self, arm: str) -> str | None:
        """Release whatever ``arm`` holds; returns its name."""
        with self.lock:
            if arm not in self.constraints:
                return None
            cid, name = self.constraints.pop(arm)
            self.rigid_grasps.pop(arm, None)
            p.removeConstraint(cid, physicsClientId=self.client)
            obj = self.objects.get(name)
            if obj is not None and obj.kind in ('spatula', 'knife'):
                pos, _ = p.getBasePositionAndOrientation(obj.body, physicsClientId=self.client)
                hx, hy = obj.geometry['home_xy']
                if math.hypot(pos[0] - hx, pos[1] - hy) < 0.03:   # back in its stand: it stands there
                    top = self.cfg['table']['height_m']
                    p.changeDynamics(obj.body, -1, mass=0.0, physicsClientId=self.client)
                    p.resetBasePositionAndOrientation(obj.body, [hx, hy, top + 0.004 + obj.geometry['length']],
                                                      [0, 0, 0, 1], physicsClientId=self.client)
                    obj.holder = 'stand'
                else:
                    obj.holder = self.support_of(name)
            elif obj is not None and obj.kind not in DOOR_APPLIANCES:
                obj.holder = self.support_of(name)
            return name

    def held(self, arm: str) -> str | None:
        """Name of the object held by ``arm``."""
        c = self.constraints.get(arm)
        return c[1] if c else None

    # ---------------------------------------------------------------- queries (ground truth)
    def pose(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """Ground-truth world pose of object ``name``."""
        with self.lock:
            pos, orn = p.getBasePositionAndOrientation(self.objects[name].body, physicsClientId=self.client)
        return np.array(pos), np.array(orn)

    def door_angle(self, appliance: str = 'oven') -> float:
        """Door opening angle of the oven (or the fridge), 0 = closed (rad)."""
        with self.lock:
            return float(p.getJointState(self.door_bodies[appliance], 0, physicsClientId=self.client)[0])

    def handle_position(self, appliance: str = 'oven') -> np.ndarray:
        """Ground-truth centre of the oven's (or the fridge's) handle bar."""
        g = self.objects[appliance].geometry
        with self.lock:
            ls = p.getLinkState(self.door_bodies[appliance], 0, computeForwardKinematics=True,
                                physicsClientId=self.client)
        rot = np.array(p.getMatrixFromQuaternion(ls[5])).reshape(3, 3)
        local = np.array([-g['door_thickness'] - g['handle_offset'] + 0.01, 0, g['handle_height']])
        return np.array(ls[4]) + rot @ local

    def particle_positions(self, ingredient: str | None = None) -> tuple[list[Particle], np.ndarray]:
        """Particles (of one ingredient) and their world positions, dormant ones included."""
        with self.lock:
            sel = [pt for pt in self.particles if ingredient is None or pt.ingredient == ingredient]
            pos = np.array([p.getBasePositionAndOrientation(pt.body, physicsClientId=self.client)[0]
                            for pt in sel])
        return sel, pos.reshape(-1, 3)

    def inside_bowl(self, name: str, points: np.ndarray, margin: float = 0.0) -> np.ndarray:
        """Boolean mask: which ``points`` lie inside bowl ``name`` (its own frame, up to the rim)."""
        if len(points) == 0:
            return np.zeros(0, bool)
        obj = self.objects[name]
        pos, orn = self.pose(name)
        rot = np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
        local = (points - pos) @ rot
        g = obj.geometry
        r = np.hypot(local[:, 0], local[:, 1])
        if obj.kind == 'cookie_sheet':
            sx, sy = g['size']
            return (np.abs(local[:, 0]) <= sx / 2 + margin) & (np.abs(local[:, 1]) <= sy / 2 + margin) & \
                (local[:, 2] >= -0.01) & (local[:, 2] <= 0.08)
        return (r <= g['inner_radius'] + margin) & (local[:, 2] >= -0.005) & \
            (local[:, 2] <= g['height'] + 0.03 + margin)

    def contents(self, name: str) -> dict[str, int]:
        """Ingredient -> particle count inside container ``name`` (ground truth)."""
        sel, pts = self.particle_positions()
        if not sel:
            return {}
        mask = self.inside_bowl(name, pts)
        out: dict[str, int] = {}
        for pt, m in zip(sel, mask):
            if m:
                out[pt.ingredient] = out.get(pt.ingredient, 0) + 1
        return out

    def mixing_index(self, name: str):
        """Lacey's mixing index of what is inside bowl ``name`` (kitchen.yaml ``mixing``), from the
        particles' ground-truth positions in the bowl's frame."""
        from .mixing import lacey_index, neighbour_index
        sel, pts = self.particle_positions()
        mask = self.inside_bowl(name, pts)
        pos, orn = self.pose(name)
        rot = np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
        local = (pts[mask] - pos) @ rot
        labels = [pt.ingredient for pt, m in zip(sel, mask) if m]
        mc = self.cfg.get('mixing', {})
        if mc.get('index', 'lacey') == 'neighbour':
            return neighbour_index(local, labels, int(mc.get('neighbours', 6)))
        return lacey_index(local, labels, float(mc.get('cell_m', 0.03)),
                           int(mc.get('min_per_cell', 3)))

    def objects_in_oven(self) -> list[str]:
        """Objects whose AABB lies inside the oven cavity."""
        return self.objects_in('oven')

    def aabb(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """Axis-aligned bounds of an object's body."""
        with self.lock:
            lo, hi = p.getAABB(self.objects[name].body, physicsClientId=self.client)
        return np.array(lo), np.array(hi)

    def objects_in(self, appliance: str) -> list[str]:
        """Objects whose AABB lies inside the cavity of the oven or the fridge."""
        if appliance not in self.objects:
            return []
        g = self.objects[appliance].geometry
        fx, cy = g['front_x'], g['center_y']
        dx, dy, dz = g['outer']
        lo = np.array([fx, cy - dy / 2, g['hinge_z']])
        hi = np.array([fx + dx, cy + dy / 2, g['hinge_z'] + dz])
        out = []
        for name, obj in self.objects.items():
            if obj.kind in ('cookie_sheet', 'ingredient_bowl', 'mixing_bowl', 'solid_ingredient'):
                a, b = p.getAABB(obj.body, physicsClientId=self.client)
                if np.all(np.array(a) >= lo - 0.01) and np.all(np.array(b) <= hi + 0.01):
                    out.append(name)
        return out

    def support_of(self, name: str) -> str:
        """What object ``name`` rests on: 'table', 'counter', 'oven', 'fridge', 'cooling_rack',
        'discard_bin', 'floor' or 'air'."""
        for appliance in self.door_bodies:
            if name in self.objects_in(appliance):
                return appliance
        pos, _ = self.pose(name)
        rack = self.objects.get('cooling_rack')
        if rack is not None and name != 'cooling_rack':
            rp, _ = self.pose('cooling_rack')
            g = rack.geometry
            if abs(pos[0] - rp[0]) <= g['size'][0] / 2 and abs(pos[1] - rp[1]) <= g['size'][1] / 2 \
                    and abs(pos[2] - g['top_z']) < 0.05:
                return 'cooling_rack'
        for k in ('table', 'counter'):
            g = self.objects[k].geometry
            if abs(pos[0] - g['center'][0]) <= g['size'][0] / 2 and abs(pos[1] - g['center'][1]) <= g['size'][1] / 2 \
                    and abs(pos[2] - g['height']) < 0.05:
                return k
        b = self.objects['discard_bin']
        bp, _ = self.pose('discard_bin')
        if abs(pos[0] - bp[0]) < b.geometry['size'][0] / 2 and abs(pos[1] - bp[1]) < b.geometry['size'][1] / 2 \
                and pos[2] < b.geometry['top_z'] + 0.05:
            return 'discard_bin'
        return 'floor' if pos[2] < 0.1 else 'air'

    def state(self) -> dict[str, Any]:
        """The world state as plain data (what /pr2/world_state returns)."""
        with self.lock:
            objs = []
            for name, obj in self.objects.items():
                if obj.kind in ('table', 'counter', 'stand', 'bin'):
                    continue
                pos, orn = self.pose(name)
                contents = self.contents(name) if obj.kind in ('ingredient_bowl', 'mixing_bowl',
                                                               'cookie_sheet') else {}
                objs.append({
                    'name': name, 'kind': obj.kind, 'position': pos.tolist(), 'orientation': orn.tolist(),
                    'perceived': obj.perceived_pose is not None,
                    'perceived_position': list(obj.perceived_pose[0]) if obj.perceived_pose else None,
                    'perceived_orientation': list(obj.perceived_pose[1]) if obj.perceived_pose else None,
                    'contents': sorted(contents), 'content_counts': contents,
                    'particle_count': int(sum(contents.values())),
                    'holder': obj.holder, 'state': obj.state,
                    'baked_s': round(self.bake_log.get(name, 0.0), 2)})
            objs += self._pantry_state()
            return {
                'sim_time_s': self.sim_time, 'base_location': self.base_location,
                'base_xy': list(self.base_xy), 'objects': objs,
                'oven': {'temperature_c': self.oven.temperature_c, 'setpoint_c': self.oven.setpoint_c,
                         'heater_on': self.oven.heater_on, 'door_angle_rad': self.door_angle(),
                         'contents': self.objects_in_oven()},
                'fridge': {'door_angle_rad': self.door_angle('fridge'), 'contents': self.objects_in('fridge')}
                if 'fridge' in self.door_bodies else {},
                'held': {arm: self.held(arm) for arm in ARMS},
            }

    def _pantry_state(self) -> list[dict]:
        """The bowls waiting off the table (``pantry``) as world-state objects: holder 'pantry', at their
        nominal places beyond the table's far edge (kitchen.yaml ``pantry``), with the ingredient and the
        particles they will be filled with when set out on a slot."""
        pc = self.cfg.get('pantry', {})
        ox, oy = pc.get('origin_xy', [1.40, -0.28])
        sx, sy = pc.get('step_m', [0.0, -0.22])
        z = float(self.cfg['table']['height_m'])
        n = int(self.cfg['particles']['per_bowl'])
        out = []
        for k, (ingredient, consistency) in enumerate(self.pantry):
            out.append({
                'name': ingredient, 'kind': 'ingredient_bowl', 'position': [ox + k * sx, oy + k * sy, z],
                'orientation': [0.0, 0.0, 0.0, 1.0], 'perceived': False, 'perceived_position': None,
                'perceived_orientation': None, 'contents': [ingredient], 'content_counts': {ingredient: n},
                'particle_count': n, 'holder': 'pantry', 'state': 'raw', 'baked_s': 0.0,
                'consistency': consistency})
        return out

    # ---------------------------------------------------------------- reset / close
    def reset(self) -> None:
        """Rebuild the kitchen from the configuration (no ingredients)."""
        with self.lock:
            self.sim_time = 0.0
            self.physics_steps = 0
            self.base_location = 'table'
            self.base_xy = tuple(self.cfg['robot']['table_base_xy'])
            self.base_yaw = float(self.cfg['robot'].get('base_yaw_rad', 0.0))
            oc = self.cfg['oven']
            self.oven.temperature_c = oc['ambient_c']
            self.oven.setpoint_c = 0.0
            self.oven.heater_on = False
            self.bake_target_c = 0.0
            self._build()

    def close(self) -> None:
        """Disconnect PyBullet."""
        with self.lock:
            with contextlib.suppress(Exception):
                p.disconnect(physicsClientId=self.client)
        self._tmpdir.cleanup()
