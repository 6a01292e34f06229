"""World continuity: the kitchen as plain data after each primitive, on disk atomically, and back.

No ROS here. A respawned bridge must find the dish where the killed one left it, so after every
completed primitive the node calls :func:`capture` and :func:`save`; at start-up :func:`load` and
:func:`restore` rebuild the world from it. Between primitives every particle is dormant (``World.sleep``
after each primitive): a particle is its ingredient, colour, state and position in its container's frame,
so the checkpoint reconstructs the matter exactly, not approximately.

What is kept: the clock and step count, the base pose and location, the joint targets, the oven model
(temperature, setpoint, heater, bake target, door angle) and what was baked for how long, every movable
object (pose, holder, state, perceived pose; ingredient bowls by grid slot; solid ingredients piece by
piece), every particle, what each gripper holds, and the primitives' bookkeeping (initial counts, metrics,
perception errors). Furniture comes from the kitchen config, as at any start.
"""
from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import numpy as np
import pybullet as p

from .world import FIXED_KINDS, Particle, World, WorldObject

VERSION = 1
_OWN_KINDS = ('mixing_bowl', 'cookie_sheet', 'spatula', 'knife')   # built with the kitchen, then moved


class CheckpointError(ValueError):
    """A checkpoint that cannot be restored (other version, damaged, another kitchen)."""


def _floats(v) -> list:
    return [float(x) for x in v]


def capture(world: World, prims=None) -> dict:
    """The world (and the primitives' bookkeeping) as JSON-ready data."""
    w = world
    with w.lock:
        c = w.client
        objects = []
        for name, obj in w.objects.items():
            if obj.kind in FIXED_KINDS:
                continue
            pos, orn = p.getBasePositionAndOrientation(obj.body, physicsClientId=c)
            rec = {'name': name, 'kind': obj.kind, 'position': _floats(pos), 'orientation': _floats(orn),
                   'holder': obj.holder, 'ingredient': obj.ingredient, 'consistency': obj.consistency,
                   'state': obj.state,
                   'perceived_pose': [_floats(obj.perceived_pose[0]), _floats(obj.perceived_pose[1])]
                   if obj.perceived_pose else None}
            if obj.kind == 'ingredient_bowl':
                rec['slot'] = int(obj.geometry['slot'])
            if obj.kind == 'solid_ingredient':
                rec['slot'] = int(obj.geometry.get('slot', 0))
                rec['home_xy'] = _floats(obj.geometry.get('home_xy', pos[:2]))
                rec['pieces'] = []
                for b in obj.geometry['pieces']:
                    bpos, born = p.getBasePositionAndOrientation(b, physicsClientId=c)
                    extents = p.getCollisionShapeData(b, -1, physicsClientId=c)[0][3]
                    rec['pieces'].append({'half': [float(e) / 2 for e in extents], 'position': _floats(bpos),
                                          'orientation': _floats(born),
                                          'mass': float(p.getDynamicsInfo(b, -1, physicsClientId=c)[0])})
            if obj.kind in ('spatula', 'knife'):
                rec['mass'] = float(p.getDynamicsInfo(obj.body, -1, physicsClientId=c)[0])
            if obj.geometry.get('frozen'):
                rec['frozen'] = True
            objects.append(rec)
        if any(pt.active for pt in w.particles):
            w.sleep()                       # a primitive always ends so; make sure (capture is exact then)
        particles = [{'ingredient': pt.ingredient, 'colour': _floats(pt.colour), 'container': pt.container,
                      'local': _floats(pt.local), 'consistency': pt.consistency, 'state': pt.state}
                     for pt in w.particles]
        data = {
            'version': VERSION, 'sim_time_s': w.sim_time, 'physics_steps': w.physics_steps,
            'base_location': w.base_location, 'base_xy': _floats(w.base_xy), 'base_yaw': float(w.base_yaw),
            'joint_targets': {n: float(v) for n, v in w.targets.items()},
            'oven': {'temperature_c': w.oven.temperature_c, 'setpoint_c': w.oven.setpoint_c,
                     'heater_on': bool(w.oven.heater_on), 'bake_target_c': w.bake_target_c,
                     'door_angle_rad': w.door_angle()},
            'doors': {k: w.door_angle(k) for k in w.door_bodies},
            'bake_log': dict(w.bake_log),
            'objects': objects, 'particles': particles,
            'held': {arm: name for arm, (_, name) in w.constraints.items()},
            'pantry': [list(item) for item in w.pantry],
        }
    if prims is not None:
        data['primitives'] = {'initial_counts': dict(prims.initial_counts),
                              'metrics': {k: list(v) for k, v in prims.metrics.items()},
                              'perception_errors': dict(prims.perception_errors)}
    return data


def restore(world: World, data: dict, prims=None, motion=None) -> None:
    """Rebuild ``world`` as ``data`` describes it (raises CheckpointError, leaving a fresh kitchen)."""
    if not isinstance(data, dict) or data.get('version') != VERSION:
        raise CheckpointError(f'checkpoint version {data.get("version") if isinstance(data, dict) else None!r}, '
                              f'this bridge reads {VERSION}')
    w = world
    try:
        with w.lock:
            w.reset()
            _restore_locked(w, data)
    except CheckpointError:
        w.reset()
        raise
    except (KeyError, TypeError, ValueError, IndexError, p.error) as exc:
        w.reset()
        raise CheckpointError(f'damaged checkpoint: {type(exc).__name__}: {exc}') from exc
    finally:
        if motion is not None:
            motion.reset_planner()          # the checker mirrors the rebuilt bodies
    if prims is not None and 'primitives' in data:
        d = data['primitives']
        prims.initial_counts = {k: int(v) for k, v in d['initial_counts'].items()}
        prims.metrics = {k: list(v) for k, v in d['metrics'].items()}
        prims.perception_errors.clear()
        prims.perception_errors.update({k: float(v) for k, v in d['perception_errors'].items()})


def _restore_locked(w: World, data: dict) -> None:
    c = w.client
    w.sim_time = float(data['sim_time_s'])
    w.physics_steps = int(data['physics_steps'])
    w.base_location = str(data['base_location'])
    bx, by = data['base_xy']
    w.set_base_pose(float(bx), float(by), float(data['base_yaw']))
    unknown = set(data['joint_targets']) - set(w.joint_index)
    if unknown:
        raise CheckpointError(f'checkpoint of another robot: joints {sorted(unknown)}')
    w.reset_joints({n: float(v) for n, v in data['joint_targets'].items()})
    o = data['oven']
    w.oven.temperature_c = float(o['temperature_c'])
    w.oven.setpoint_c = float(o['setpoint_c'])
    w.oven.heater_on = bool(o['heater_on'])
    w.bake_target_c = float(o['bake_target_c'])
    p.resetJointState(w.oven_body, 0, float(o['door_angle_rad']), 0.0, physicsClientId=c)
    for key, angle in data.get('doors', {}).items():   # the fridge's (older checkpoints: the oven's only)
        if key in w.door_bodies:
            p.resetJointState(w.door_bodies[key], 0, float(angle), 0.0, physicsClientId=c)
    w.bake_log.clear()
    w.bake_log.update({k: float(v) for k, v in data['bake_log'].items()})
    w.pantry = [(str(i), str(c)) for i, c in data.get('pantry', [])]
    for rec in data['objects']:
        obj = _object(w, rec)
        obj.holder, obj.state = rec['holder'], rec['state']
        obj.ingredient, obj.consistency = rec['ingredient'], rec['consistency']
        pp = rec['perceived_pose']
        obj.perceived_pose = (tuple(pp[0]), tuple(pp[1])) if pp else None
        if rec['kind'] != 'solid_ingredient':
            p.resetBasePositionAndOrientation(obj.body, rec['position'], rec['orientation'], physicsClientId=c)
        if 'mass' in rec:
            p.changeDynamics(obj.body, -1, mass=float(rec['mass']), physicsClientId=c)
        if rec.get('frozen'):
            w.freeze(obj.name)
    frames = {}
    for rec in data['particles']:
        where = rec['container']
        if where != 'world' and where not in w.objects:
            raise CheckpointError(f'particle of {rec["ingredient"]!r} in unknown container {where!r}')
        if where not in frames:
            frames[where] = w._container_frame(where) if where != 'world' else None
        local = [float(v) for v in rec['local']]
        if frames[where] is None:
            pos = local
        else:
            cpos, rot = frames[where]
            pos = (cpos + rot @ local).tolist()
        pt = Particle(rec['ingredient'], tuple(rec['colour']), -1, False, container=where,
                      consistency=rec['consistency'], state=rec['state'])
        pt.local = np.array(local)
        pt.body = w.dormant_body(pt.colour, pos)
        w.particles.append(pt)
    w.weigh_the_sheet()
    for arm, name in data['held'].items():
        w.attach(arm, name)
    w._take_snapshot()


def _object(w: World, rec: dict) -> WorldObject:
    kind, name = rec['kind'], rec['name']
    if kind in _OWN_KINDS:
        if name not in w.objects or w.objects[name].kind != kind:
            raise CheckpointError(f'the kitchen has no {kind} named {name!r}')
        return w.objects[name]
    if kind == 'ingredient_bowl':
        obj = w.add_bowl(name, kind, w.grid_slot(int(rec['slot'])), w.cfg['ingredient_bowl'])
        obj.geometry['slot'] = int(rec['slot'])
        return obj
    if kind == 'solid_ingredient':
        pieces = []
        for pc in rec['pieces']:
            b = w._box(pc['half'], pc['position'], pc['mass'], colour=(0.9, 0.2, 0.2, 1), orn=pc['orientation'])
            w._knife_passes(b)
            pieces.append(b)
        obj = WorldObject(name, kind, pieces[0], {'size': list(w.cfg['solid_ingredient']['size_m']),
                                                  'pieces': pieces, 'slot': int(rec.get('slot', 0)),
                                                  'home_xy': list(rec.get('home_xy')
                                                                  or rec['pieces'][0]['position'][:2])})
        w.objects[name] = obj
        return obj
    raise CheckpointError(f'cannot restore object {name!r} of kind {kind!r}')


def save(path: str | Path, data: dict) -> None:
    """Write ``data`` to ``path`` atomically: a reader sees the old file or the new one, never half."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=path.name + '.', suffix='.tmp', dir=path.parent)
    try:
        with os.fdopen(fd, 'w', encoding='utf-8') as f:
            json.dump(data, f, separators=(',', ':'))
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    dfd = os.open(path.parent, os.O_RDONLY)
    try:
        os.fsync(dfd)
    finally:
        os.close(dfd)


def load(path: str | Path) -> dict | None:
    """The checkpoint at ``path``, or None if there is none (a damaged file raises CheckpointError)."""
    path = Path(path)
    try:
        text = path.read_text(encoding='utf-8')
    except FileNotFoundError:
        return None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise CheckpointError(f'{path}: not JSON ({exc})') from exc


def clear(path: str | Path) -> None:
    """Forget the checkpoint (after /pr2/reset)."""
    Path(path).unlink(missing_ok=True)
