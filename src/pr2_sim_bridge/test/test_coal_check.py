"""The second collision checker (coal on Pinocchio's URDF meshes) and its use by the planner."""
import dataclasses

import numpy as np
import pybullet as pb
import pytest

from pr2_sim_bridge.bench import LEFT_ARM_TUCKED
from pr2_sim_bridge.coal_check import CoalChecker
from pr2_sim_bridge.collision import Box, CollisionChecker
from pr2_sim_bridge.kinematics import PR2Kinematics
from pr2_sim_bridge.planning import ArmPlanner

Q_RIGHT_SIDE = np.array([-1.3, 0.3, 0.0, -0.5, 0.0, -0.5, 0.0])
Q_FRONT = np.array([0.1, 0.3, 0.0, -0.5, 0.0, -0.5, 0.0])


@pytest.fixture(scope='module')
def kin():
    return PR2Kinematics(seed_table_size=2000)


@pytest.fixture(scope='module')
def coal_checker():
    return CoalChecker()


@pytest.fixture()
def box_scene(kin):
    """A box where the straight sweep from Q_RIGHT_SIDE to Q_FRONT passes."""
    pts = kin.arm_points('right', 0.5 * (Q_RIGHT_SIDE + Q_FRONT))
    centre = tuple(0.5 * (pts[1] + pts[2]))
    cc = CollisionChecker(joint_positions=LEFT_ARM_TUCKED)
    cc.add_obstacle(Box((0.08, 0.08, 0.08), centre), 'box')
    yield cc, centre
    cc.close()


def test_path_through_an_obstacle_collides_and_a_planned_path_is_free(kin, box_scene,
                                                                       coal_checker):
    cc, _ = box_scene
    coal_checker.sync(cc.scene())
    assert not coal_checker.collisions('right', Q_RIGHT_SIDE)
    assert not coal_checker.collisions('right', Q_FRONT)
    hits = coal_checker.path_collisions('right', [Q_RIGHT_SIDE, Q_FRONT])
    assert hits and hits[0].segment == 1 and 0.0 < hits[0].fraction < 1.0
    assert any(c.other == 'box' or c.link == 'box' for c in hits[0].contacts)
    assert all(c.distance_m < 0 for c in hits[0].contacts)
    planner = ArmPlanner(kin, cc, seed=3, second_checker=coal_checker)
    res = planner.plan('right', Q_RIGHT_SIDE, Q_FRONT, timeout_s=5.0)
    assert res.success and res.method.startswith('ompl')
    assert res.second_check == 'passed' and res.second_check_time_s > 0
    assert coal_checker.path_collisions('right', res.path) == []


def test_moved_obstacle_and_held_object_follow_the_scene(kin, box_scene, coal_checker):
    cc, centre = box_scene
    mid = 0.5 * (Q_RIGHT_SIDE + Q_FRONT)
    coal_checker.sync(cc.scene())
    assert coal_checker.collides('right', mid)
    cc.set_obstacle_pose('box', (centre[0], centre[1], centre[2] + 1.5))
    coal_checker.sync(cc.scene())
    assert not coal_checker.collides('right', mid)
    # a box 22 cm under the tool: free until the gripper holds a 50 cm cube
    tool = kin.fk('right', Q_FRONT)[0]
    cc.set_obstacle_pose('box', (tool[0], tool[1], tool[2] - 0.30))
    coal_checker.sync(cc.scene())
    assert not coal_checker.collides('right', Q_FRONT) and cc.is_valid('right', Q_FRONT)
    cc.attach('right', Box((0.25, 0.25, 0.25)))
    coal_checker.sync(cc.scene())
    assert not cc.is_valid('right', Q_FRONT)
    assert any('held_by_right' in (c.link, c.other) and 'box' in (c.link, c.other)
               for c in coal_checker.collisions('right', Q_FRONT))
    cc.detach('right')
    coal_checker.sync(cc.scene())
    assert not coal_checker.collides('right', Q_FRONT)


def test_agrees_with_pybullet_on_random_configurations(kin, box_scene, coal_checker):
    """coal never reports a collision where PyBullet (convex hulls) sees none."""
    cc, _ = box_scene
    coal_checker.sync(cc.scene())
    rng = np.random.default_rng(7)
    both = 0
    for _ in range(300):
        q = kin.random_configuration('right', rng)
        hit = coal_checker.collides('right', q)
        assert not (hit and cc.is_valid('right', q)), coal_checker.collisions('right', q)
        both += hit
    assert both > 20   # the check is not vacuous


class _SeesAWall(CoalChecker):
    """A second checker whose scene has a wall the first one lacks: the libraries disagree."""

    def sync(self, scene):
        wall = ('wall', ((pb.GEOM_BOX, {'halfExtents': [0.02, 2.0, 2.0]}, (0, 0, 0),
                          (0, 0, 0, 1)),), (0.45, 0.0, 1.0), (0.0, 0.0, 0.0, 1.0))
        super().sync(dataclasses.replace(scene, obstacles=scene.obstacles + (wall,)))


def test_planner_replans_then_rejects_what_the_second_checker_finds_colliding(kin, box_scene):
    cc, _ = box_scene
    planner = ArmPlanner(kin, cc, seed=5, second_checker=_SeesAWall(), second_check_retries=1)
    res = planner.plan('right', Q_RIGHT_SIDE, Q_FRONT, timeout_s=5.0)
    assert not res.success
    assert res.second_check == 'rejected' and res.second_rejections == 2
    assert 'second collision checker' in res.message and 'wall' in res.message
