"""Collision checking (PyBullet) and OMPL arm planning, no ROS."""
import math

import numpy as np
import pybullet as pb
import pytest

from pr2_sim_bridge.bench import LEFT_ARM_TUCKED
from pr2_sim_bridge.collision import Box, CollisionChecker, Cylinder, Sphere, _bisection_order
from pr2_sim_bridge.kinematics import PR2Kinematics
from pr2_sim_bridge.planning import ArmPlanner

Q_RIGHT_SIDE = np.array([-1.3, 0.3, 0.0, -0.5, 0.0, -0.5, 0.0])
Q_FRONT = np.array([0.1, 0.3, 0.0, -0.5, 0.0, -0.5, 0.0])


@pytest.fixture(scope='module')
def kin():
    return PR2Kinematics(seed_table_size=2000)


@pytest.fixture(scope='module')
def box_scene(kin):
    """A box right where the straight sweep from Q_RIGHT_SIDE to Q_FRONT passes."""
    pts = kin.arm_points('right', 0.5 * (Q_RIGHT_SIDE + Q_FRONT))
    centre = tuple(0.5 * (pts[1] + pts[2]))
    cc = CollisionChecker(obstacles=[Box((0.08, 0.08, 0.08), centre)],
                          joint_positions=LEFT_ARM_TUCKED)
    yield cc, centre
    cc.close()


def test_bisection_order_covers_all():
    for n in (1, 2, 3, 7, 16, 33):
        order = _bisection_order(n)
        assert sorted(order) == list(range(1, n + 1))
        assert order[0] == n


def test_checker_world_and_limits(box_scene):
    cc, _ = box_scene
    assert cc.is_valid('right', Q_RIGHT_SIDE)
    assert cc.is_valid('right', Q_FRONT)
    mid = 0.5 * (Q_RIGHT_SIDE + Q_FRONT)
    assert not cc.is_valid('right', mid)
    hits = cc.collisions('right', mid)
    assert hits and all(h.distance_m < 0 for h in hits)
    assert any(h.other.startswith('box') for h in hits)
    assert not cc.path_is_valid('right', [Q_RIGHT_SIDE, Q_FRONT])
    # outside joint limits is never valid (shoulder lift upper limit 1.3963)
    q = Q_FRONT.copy()
    q[1] = 1.5
    assert not cc.is_valid('right', q)
    assert not cc.is_valid('right', np.zeros(6))
    # margin (world clearance), compared with PyBullet's own closest-point distance
    cc._set_arm('right', Q_FRONT)
    box = cc._obstacles[cc.obstacle_names[0]].body
    d = min(cp[8] for cp in pb.getClosestPoints(cc.robot, box, 2.0, physicsClientId=cc.client)
            if cp[3] in cc._arm_links['right'])
    assert 0.0 < d < 1.0
    assert cc.is_valid('right', Q_FRONT, margin_m=0.0)
    assert cc.is_valid('right', Q_FRONT, margin_m=d - 0.005)
    assert not cc.is_valid('right', Q_FRONT, margin_m=d + 0.005)


def test_self_collision_detected_without_obstacles():
    cc = CollisionChecker()
    try:
        # right forearm folded into the base (found by random search, see report)
        q = np.array([0.21, 0.99, -2.77, -0.29, -2.77, -1.39, -2.2])
        hits = cc.collisions('right', q)
        assert not cc.is_valid('right', q)
        # base_link is merged into base_footprint (fixed joint)
        assert any({h.link, h.other} & {'base_link', 'base_footprint'} for h in hits)
        # the default pose of the arms (only SRDF-allowed contacts) is valid
        assert cc.is_valid('right', np.zeros(7)) and cc.is_valid('left', np.zeros(7))
    finally:
        cc.close()


def test_obstacle_management_and_attach(kin):
    cc = CollisionChecker(joint_positions=LEFT_ARM_TUCKED)
    try:
        pos, _ = kin.fk('right', Q_FRONT)
        T = kin.fk_matrix('right', Q_FRONT)
        # a ball 0.3 m along the tool's -z axis, clear of the arm
        ball = T[:3, 3] - 0.3 * T[:3, 2]
        name = cc.add_obstacle(Sphere(0.05, tuple(ball)), 'ball')
        assert cc.is_valid('right', Q_FRONT)
        # a long held box hanging along the tool's -z axis reaches the ball
        cc.attach('right', Box((0.02, 0.02, 0.15)), (0.0, 0.0, -0.17))
        assert not cc.is_valid('right', Q_FRONT)
        # the held box is an obstacle for the other arm too, wherever the right arm is
        cc.set_joint_positions(dict(zip(
            ['r_shoulder_pan_joint', 'r_shoulder_lift_joint', 'r_upper_arm_roll_joint',
             'r_elbow_flex_joint', 'r_forearm_roll_joint', 'r_wrist_flex_joint',
             'r_wrist_roll_joint'], Q_FRONT)))
        held = cc._attached['right']
        box_pos = pb.getBasePositionAndOrientation(held, physicsClientId=cc.client)[0]
        assert np.linalg.norm(np.subtract(box_pos, T[:3, 3] - 0.17 * T[:3, 2])) < 1e-6
        cc.detach('right')
        assert cc.is_valid('right', Q_FRONT)
        cc.set_obstacle_pose(name, pos)
        assert not cc.is_valid('right', Q_FRONT)
        cc.remove_obstacle(name)
        assert cc.is_valid('right', Q_FRONT)
        assert cc.obstacle_names == []
        with pytest.raises(TypeError):
            cc.add_obstacle('not a shape')
    finally:
        cc.close()


def test_mirror_bodies_from_another_client(kin):
    world = pb.connect(pb.DIRECT)
    cc = CollisionChecker(joint_positions=LEFT_ARM_TUCKED)
    try:
        pos, _ = kin.fk('right', Q_FRONT)
        col = pb.createCollisionShape(pb.GEOM_CYLINDER, radius=0.06, height=0.1,
                                      physicsClientId=world)
        body = pb.createMultiBody(0.5, col, basePosition=list(pos + [0, 0, 0.5]),
                                  physicsClientId=world)
        names = cc.mirror_bodies(world, [body], names=['bowl'])
        assert names == ['bowl']
        assert cc.is_valid('right', Q_FRONT)
        pb.resetBasePositionAndOrientation(body, list(pos), [0, 0, 0, 1], physicsClientId=world)
        cc.update_mirrored_poses(world)
        assert not cc.is_valid('right', Q_FRONT)
        assert any(h.other == 'bowl' for h in cc.collisions('right', Q_FRONT))
    finally:
        cc.close()
        pb.disconnect(world)


def test_plan_around_box_is_collision_free(kin, box_scene):
    cc, centre = box_scene
    planner = ArmPlanner(kin, cc, seed=3)
    res = planner.plan('right', Q_RIGHT_SIDE, Q_FRONT, timeout_s=5.0)
    assert res.success, res.message
    assert res.status == 'Exact solution'
    assert res.method != 'straight line'
    assert res.path.shape[1] == 7 and len(res.path) >= 3
    assert np.allclose(res.path[0], Q_RIGHT_SIDE) and np.allclose(res.path[-1], Q_FRONT)
    assert res.verified
    # independent re-check with a fresh checker at 1 cm / 1 degree, zero margin
    fresh = CollisionChecker(obstacles=[Box((0.08, 0.08, 0.08), centre)],
                             joint_positions=LEFT_ARM_TUCKED)
    try:
        assert fresh.path_is_valid('right', res.path, 0.01, math.radians(1.0), 0.0)
    finally:
        fresh.close()
    for q in res.path:
        assert kin.within_limits('right', q)


def test_plan_straight_line_and_invalid_queries(kin, box_scene):
    cc, _ = box_scene
    planner = ArmPlanner(kin, cc, seed=4)
    q2 = Q_RIGHT_SIDE + np.array([0.2, 0.1, 0.0, 0.0, 0.3, 0.0, 0.0])
    res = planner.plan('right', Q_RIGHT_SIDE, q2)
    assert res.success and res.method == 'straight line' and len(res.path) == 2
    mid = 0.5 * (Q_RIGHT_SIDE + Q_FRONT)
    res = planner.plan('right', mid, Q_FRONT)
    assert not res.success and res.status == 'Invalid start state'
    assert 'collision' in res.message
    res = planner.plan('right', Q_FRONT, mid)
    assert not res.success and res.status == 'Invalid goal state'
    with pytest.raises(ValueError):
        planner.plan('right', np.zeros(6), Q_FRONT)
    with pytest.raises(ValueError):
        ArmPlanner(kin, cc, planner='NoSuchPlanner')


def test_plan_to_pose(kin):
    cc = CollisionChecker(obstacles=[Box((0.3, 0.6, 0.02), (0.85, 0.0, 0.55))],
                          joint_positions=LEFT_ARM_TUCKED)
    try:
        planner = ArmPlanner(kin, cc, seed=5)
        target = np.array([0.7, -0.3, 0.75])
        down = np.array([0.0, math.sin(math.pi / 4), 0.0, math.cos(math.pi / 4)])
        res = planner.plan_to_pose('right', Q_RIGHT_SIDE, target, down, timeout_s=3.0)
        assert res.success, res.message
        pos, _ = kin.fk('right', res.path[-1])
        assert np.linalg.norm(pos - target) <= 1e-3 + 1e-9
    finally:
        cc.close()


def test_cylinder_obstacle_blocks(kin):
    cc = CollisionChecker(joint_positions=LEFT_ARM_TUCKED)
    try:
        pos, _ = kin.fk('right', Q_FRONT)
        cc.add_obstacle(Cylinder(0.05, 0.3, tuple(pos)))
        assert not cc.is_valid('right', Q_FRONT)
    finally:
        cc.close()


def test_continuous_joints_outside_pi_are_shifted_back(kin, box_scene):
    cc, _ = box_scene
    planner = ArmPlanner(kin, cc, seed=6)
    qs = Q_RIGHT_SIDE.copy()
    qs[4] += 2 * np.pi  # forearm roll one turn further: the same pose
    qg = Q_FRONT.copy()
    qg[4] += 2 * np.pi
    res = planner.plan('right', qs, qg, timeout_s=5.0)
    assert res.success
    assert np.allclose(res.path[0], qs) and np.allclose(res.path[-1], qg)
    assert cc.path_is_valid('right', res.path)


def test_inflation_margin_matches_closest_point_margin(kin):
    """Inflated obstacle copies: conservative (grown boxes: corners grow by up to sqrt(3) m),
    never optimistic, compared with exact clearance queries."""
    cc = CollisionChecker(joint_positions=LEFT_ARM_TUCKED)
    try:
        T = kin.fk_matrix('right', Q_FRONT)
        cc.add_obstacle(Box((0.05, 0.05, 0.05), tuple(T[:3, 3] - 0.2 * T[:3, 2])), 'b')
        cc._set_arm('right', Q_FRONT)
        body = cc._obstacles['b'].body
        d = min(cp[8] for cp in pb.getClosestPoints(cc.robot, body, 2.0,
                                                     physicsClientId=cc.client)
                if cp[3] in cc._arm_links['right'])
        assert 0.01 < d < 0.5
        lo, hi = 0.5 * d, d + 0.004
        assert cc.is_valid('right', Q_FRONT, lo) and not cc.is_valid('right', Q_FRONT, hi)
        for m, expect in ((lo, True), (hi, False)):
            cc.set_inflation_margin(m)
            assert cc.inflation_margin_m == m
            assert cc.is_valid('right', Q_FRONT, m) is expect
            assert cc.is_valid('right', Q_FRONT, 0.0)  # exact copies are back for margin 0
            assert cc.is_valid('right', Q_FRONT, m) is expect
        # moving an obstacle moves its inflated copy too
        cc.set_obstacle_pose('b', T[:3, 3] - 2.0 * T[:3, 2])
        assert cc.is_valid('right', Q_FRONT, hi)
    finally:
        cc.close()


def test_merged_fixed_links_give_the_same_answers(kin):
    """The merged-link robot (the fast default) agrees with the full 81-link robot."""
    from pr2_sim_bridge.bench import tabletop_obstacles
    full = CollisionChecker(joint_positions=LEFT_ARM_TUCKED, merge_fixed_links=False)
    merged = CollisionChecker(joint_positions=LEFT_ARM_TUCKED)
    try:
        for name, spec in tabletop_obstacles().items():
            full.add_obstacle(spec, name)
            merged.add_obstacle(spec, name)
        rng = np.random.default_rng(11)
        n_valid = 0
        for _ in range(300):
            q = kin.random_configuration('right', rng)
            v = full.is_valid('right', q)
            assert merged.is_valid('right', q) == v
            n_valid += v
        assert 30 < n_valid < 290  # both outcomes were exercised
        # the tool frame sits 0.18 m in front of the wrist roll link in both
        assert merged._tool['right'][1] == pytest.approx((0.18, 0.0, 0.0), abs=1e-6)
    finally:
        full.close()
        merged.close()


def test_left_arm_plans_around_box(kin):
    mirror = np.array([-1, 1, -1, 1, -1, 1, -1])
    qa, qb = Q_RIGHT_SIDE * mirror, Q_FRONT * mirror
    right_tucked = {'r_' + k[2:]: v * (-1 if 'pan' in k or 'roll' in k else 1)
                    for k, v in LEFT_ARM_TUCKED.items()}
    pts = kin.arm_points('left', 0.5 * (qa + qb))
    centre = tuple(0.5 * (pts[1] + pts[2]))
    cc = CollisionChecker(obstacles=[Box((0.08, 0.08, 0.08), centre)],
                          joint_positions=right_tucked)
    try:
        assert cc.is_valid('left', qa) and cc.is_valid('left', qb)
        assert not cc.path_is_valid('left', [qa, qb])
        res = ArmPlanner(kin, cc, seed=8).plan('left', qa, qb, timeout_s=5.0)
        assert res.success and res.verified and res.method != 'straight line'
        assert cc.path_is_valid('left', res.path)
    finally:
        cc.close()
