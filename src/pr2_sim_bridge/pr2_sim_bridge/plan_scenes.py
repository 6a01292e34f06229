"""Planning benchmark scenes with narrow passages, and their queries (``pr2-bench plan``).

Every scene is in base_footprint (the robot's base at the origin, x forward, z up), torso at
``TORSO_M``, and has a table. Queries are (start, goal) arm configurations found by IK for tool
poses typical of the scene, each collision free with at least ``CLEARANCE_M`` to the world (the
PyBullet checker's closest points), so a query is hard because of the way between, not because
its ends touch something.

* ``tabletop``: the original scene (five bowls, a bottle, a tall box), pre-grasps over bowls;
* ``toaster_oven``: a toaster oven open to the robot (inside 0.27 m deep, 0.41 m wide, 0.23 m
  high): the gripper goes in horizontally, from the side pose, from in front, from inside;
* ``crowded_table``: twelve bowls 4 cm apart with bottles between them: the gripper points down
  into the gaps, fingers below the rims;
* ``under_shelf``: a shelf 0.26 m above the table, with side panels, bowls under it and a jar on it:
  goals under the shelf and on top of it (gripper horizontal);
* ``both_arms``: the tabletop scene with the other arm working over the table (a random pre-grasp
  configuration per query); queries alternate the right and the left arm, ending near the
  other gripper.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .collision import Box, Cylinder

TORSO_M = 0.2
TABLE_Z = 0.75
CLEARANCE_M = 0.01
LEFT_ARM_TUCKED = {'l_shoulder_pan_joint': 1.5, 'l_shoulder_lift_joint': 1.2,
                   'l_upper_arm_roll_joint': 1.5, 'l_elbow_flex_joint': -2.0,
                   'l_forearm_roll_joint': 0.0, 'l_wrist_flex_joint': -0.5}
RIGHT_ARM_SIDE = (-1.4, 0.9, -1.2, -2.1, 0.0, -1.0, 0.0)
LEFT_ARM_SIDE = (1.4, 0.9, 1.2, -2.1, 0.0, -1.0, 0.0)
TABLETOP_BOWLS_XY = ((0.62, -0.42), (0.62, -0.12), (0.84, -0.30), (0.80, 0.12), (0.60, 0.28))

OVEN_FRONT_X, OVEN_Y = 0.52, -0.15
OVEN_OUTER = (0.30, 0.44, 0.26)      # depth x, width y, height z
OVEN_WALL = 0.015
SHELF_Z = TABLE_Z + 0.26             # underside of the shelf board


@dataclass
class Query:
    """One planning query: arm, start, goal, and joints of the rest of the robot."""

    arm: str
    start: np.ndarray
    goal: np.ndarray
    joints: dict = field(default_factory=dict)


@dataclass
class PlanScene:
    """A named set of obstacles with the robot's posture."""

    name: str
    obstacles: dict
    joints: dict


def _table(x_c=0.85, half_x=0.35, y_c=-0.1) -> dict:
    return {'table': Box((half_x, 0.7, 0.025), (x_c, y_c, TABLE_Z - 0.025))}


def tabletop() -> PlanScene:
    obs = _table(y_c=0.0)
    for i, (x, y) in enumerate(TABLETOP_BOWLS_XY):
        obs[f'bowl{i}'] = Cylinder(0.07, 0.08, (x, y, TABLE_Z + 0.04))
    obs['bottle'] = Cylinder(0.04, 0.30, (0.72, -0.27, TABLE_Z + 0.15))
    obs['tall_box'] = Box((0.05, 0.12, 0.16), (0.74, -0.0, TABLE_Z + 0.16))
    return PlanScene('tabletop', obs, dict(LEFT_ARM_TUCKED, torso_lift_joint=TORSO_M))


def toaster_oven() -> PlanScene:
    obs = _table(0.80, 0.32)
    d, w, h = OVEN_OUTER
    t = OVEN_WALL
    xc, z0 = OVEN_FRONT_X + d / 2, TABLE_Z
    obs['oven_bottom'] = Box((d / 2, w / 2, t / 2), (xc, OVEN_Y, z0 + t / 2))
    obs['oven_top'] = Box((d / 2, w / 2, t / 2), (xc, OVEN_Y, z0 + h - t / 2))
    obs['oven_back'] = Box((t / 2, w / 2, h / 2), (OVEN_FRONT_X + d - t / 2, OVEN_Y, z0 + h / 2))
    for side, sy in (('left', 1), ('right', -1)):
        obs[f'oven_{side}'] = Box((d / 2, t / 2, h / 2),
                                  (xc, OVEN_Y + sy * (w / 2 - t / 2), z0 + h / 2))
    obs['oven_rack'] = Box((d / 2 - t, w / 2 - t, 0.003), (xc, OVEN_Y, z0 + 0.07))
    obs['bowl'] = Cylinder(0.07, 0.08, (0.62, 0.25, TABLE_Z + 0.04))
    return PlanScene('toaster_oven', obs, dict(LEFT_ARM_TUCKED, torso_lift_joint=TORSO_M))


CROWDED_XS = (0.56, 0.72, 0.88)
CROWDED_YS = (-0.50, -0.34, -0.18, -0.02)


def crowded_table() -> PlanScene:
    obs = _table()
    k = 0
    for x in CROWDED_XS:
        for y in CROWDED_YS:
            obs[f'bowl{k}'] = Cylinder(0.06, 0.08, (x, y, TABLE_Z + 0.04))
            k += 1
    for i, (x, y) in enumerate(((0.64, -0.26), (0.80, -0.42), (0.80, -0.10))):
        obs[f'bottle{i}'] = Cylinder(0.03, 0.26, (x, y, TABLE_Z + 0.13))
    return PlanScene('crowded_table', obs, dict(LEFT_ARM_TUCKED, torso_lift_joint=TORSO_M))


def under_shelf() -> PlanScene:
    obs = _table()
    obs['shelf'] = Box((0.25, 0.45, 0.01), (0.80, -0.25, SHELF_Z + 0.01))
    for side, y in (('left', 0.20), ('right', -0.70)):
        obs[f'shelf_{side}'] = Box((0.25, 0.01, 0.13), (0.80, y, TABLE_Z + 0.13))
    obs['shelf_back'] = Box((0.01, 0.45, 0.13), (1.04, -0.25, TABLE_Z + 0.13))
    obs['bowl_under0'] = Cylinder(0.06, 0.08, (0.88, -0.45, TABLE_Z + 0.04))
    obs['bowl_under1'] = Cylinder(0.06, 0.08, (0.90, -0.10, TABLE_Z + 0.04))
    obs['jar_on_top'] = Cylinder(0.05, 0.15, (0.90, -0.30, SHELF_Z + 0.02 + 0.075))
    return PlanScene('under_shelf', obs, dict(LEFT_ARM_TUCKED, torso_lift_joint=TORSO_M))


def both_arms() -> PlanScene:
    s = tabletop()
    return PlanScene('both_arms', s.obstacles, {'torso_lift_joint': TORSO_M})


SCENES = {'tabletop': tabletop, 'toaster_oven': toaster_oven, 'crowded_table': crowded_table,
          'under_shelf': under_shelf, 'both_arms': both_arms}


def make_checker(scene: PlanScene, merge_fixed_links: bool = True):
    """A PyBullet CollisionChecker holding the scene."""
    from .collision import CollisionChecker
    cc = CollisionChecker(joint_positions=scene.joints, merge_fixed_links=merge_fixed_links)
    for name, spec in scene.obstacles.items():
        cc.add_obstacle(spec, name)
    return cc


# ---------------------------------------------------------------------- tool poses
def _quat(R) -> np.ndarray:
    import pinocchio as pin
    return pin.Quaternion(R).coeffs()


def _down(yaw: float) -> np.ndarray:
    import pinocchio as pin
    return _quat(pin.utils.rotate('z', yaw) @ pin.utils.rotate('y', math.pi / 2))


def _forward(yaw: float, roll: float) -> np.ndarray:
    import pinocchio as pin
    return _quat(pin.utils.rotate('z', yaw) @ pin.utils.rotate('x', roll))


def _pose_sampler(scene_name: str, rng, arm: str):
    """A function kind -> (position, quat) of a random tool pose of the given kind."""
    u = rng.uniform

    def oven_inside():
        d, w, h = OVEN_OUTER
        return ([OVEN_FRONT_X + u(0.08, 0.17), OVEN_Y + u(-0.07, 0.07),
                 TABLE_Z + u(0.13, 0.17)], _forward(u(-0.2, 0.2), u(-0.5, 0.5)))

    def oven_front():
        return ([OVEN_FRONT_X - u(0.03, 0.08), OVEN_Y + u(-0.08, 0.08),
                 TABLE_Z + u(0.12, 0.22)], _forward(u(-0.3, 0.3), u(-0.5, 0.5)))

    def crowded_gap():
        x = rng.choice(CROWDED_XS[:-1]) + 0.08
        y = rng.choice(CROWDED_YS[:-1]) + 0.08
        return ([x + u(-0.01, 0.01), y + u(-0.01, 0.01), TABLE_Z + u(0.07, 0.12)],
                _down(rng.choice([math.pi / 4, -math.pi / 4]) + u(-0.15, 0.15)))

    def crowded_over():
        x, y = rng.choice(CROWDED_XS), rng.choice(CROWDED_YS)
        return ([x + u(-0.02, 0.02), y + u(-0.02, 0.02), TABLE_Z + u(0.17, 0.24)],
                _down(u(-math.pi, math.pi)))

    def shelf_under():
        return ([u(0.62, 0.78), u(-0.45, -0.05), TABLE_Z + u(0.10, 0.16)],
                _forward(u(-0.3, 0.3), u(-0.5, 0.5)))

    def shelf_top():
        return ([u(0.60, 0.72), u(-0.55, -0.05), SHELF_Z + u(0.07, 0.12)],
                _forward(u(-0.3, 0.3), u(-0.5, 0.5)))

    def bowl_over():
        x, y = TABLETOP_BOWLS_XY[int(rng.integers(len(TABLETOP_BOWLS_XY)))]
        return ([x + u(-0.03, 0.03), y + u(-0.03, 0.03), TABLE_Z + 0.08 + u(0.08, 0.20)],
                _down(u(-math.pi, math.pi)))

    return {'oven_inside': oven_inside, 'oven_front': oven_front, 'crowded_gap': crowded_gap,
            'crowded_over': crowded_over, 'shelf_under': shelf_under, 'shelf_top': shelf_top,
            'bowl_over': bowl_over}


# which (start kind, goal kind) pairs each scene's queries cycle through; 'side' = arm at the side
QUERY_KINDS = {
    'tabletop': [('bowl_over', 'bowl_over'), ('bowl_over', 'bowl_over'), ('side', 'bowl_over')],
    'toaster_oven': [('side', 'oven_inside'), ('oven_front', 'oven_inside'),
                     ('oven_inside', 'oven_inside'), ('oven_inside', 'side')],
    'crowded_table': [('crowded_gap', 'crowded_gap'), ('side', 'crowded_gap'),
                      ('crowded_over', 'crowded_gap'), ('crowded_gap', 'side')],
    'under_shelf': [('side', 'shelf_under'), ('shelf_under', 'shelf_top'),
                    ('shelf_top', 'shelf_under'), ('shelf_under', 'shelf_under')],
    'both_arms': [('bowl_over', 'bowl_over'), ('side', 'bowl_over')],
}


def configuration(kin, checker, rng, arm: str, kind: str, max_tries: int = 300) -> np.ndarray:
    """An arm configuration of the given kind, collision free with CLEARANCE_M to the world."""
    if kind == 'side':
        return np.array(RIGHT_ARM_SIDE if arm == 'right' else LEFT_ARM_SIDE)
    sample = _pose_sampler('', rng, arm)[kind]
    for _ in range(max_tries):
        pos, quat = sample()
        res = kin.solve_ik(arm, pos, quat, q_seed=kin.random_configuration(arm, rng),
                           torso=TORSO_M)
        if res.success and checker.is_valid(arm, res.q, CLEARANCE_M):
            return res.q
    raise RuntimeError(f'no collision-free {kind} configuration of the {arm} arm found')


def queries(scene: PlanScene, kin, checker, rng, n: int) -> list[Query]:
    """n queries of the scene (start and goal distinct kinds or distinct samples)."""
    kinds = QUERY_KINDS[scene.name]
    out = []
    for i in range(n):
        a_kind, b_kind = kinds[i % len(kinds)]
        arm, joints = 'right', dict(scene.joints)
        if scene.name == 'both_arms':
            arm = 'right' if i % 2 == 0 else 'left'
            other = 'left' if arm == 'right' else 'right'
            checker.set_joint_positions(_tucked(other))
            q_other = configuration(kin, checker, rng, other, 'bowl_over')
            from . import robot_model as rm
            joints.update(dict(zip(rm.ARM_JOINTS[other], q_other)))
        checker.set_joint_positions(joints)
        side_ok = checker.is_valid(arm, configuration(kin, checker, rng, arm, 'side'))
        if not side_ok and 'side' in (a_kind, b_kind):
            a_kind, b_kind = 'bowl_over', 'bowl_over'
        start = configuration(kin, checker, rng, arm, a_kind)
        goal = configuration(kin, checker, rng, arm, b_kind)
        out.append(Query(arm, start, goal, joints))
    return out


def _tucked(arm: str) -> dict:
    if arm == 'left':
        return dict(LEFT_ARM_TUCKED, l_wrist_roll_joint=0.0)
    return {'r' + k[1:]: (-v if k[2:] in ('shoulder_pan_joint', 'upper_arm_roll_joint') else v)
            for k, v in LEFT_ARM_TUCKED.items()} | {'r_wrist_roll_joint': 0.0}
