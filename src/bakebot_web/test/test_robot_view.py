"""URDF parsing and forward kinematics of the robot drawing (no ROS); checked against Pinocchio on the PR2."""
import math

import numpy as np
import pytest

from bakebot_web.robot_view import RobotModel, axis_angle_matrix, rpy_matrix

ARM = """<robot name="arm">
  <link name="base"/><link name="upper"/><link name="lower"/><link name="tool"/>
  <joint name="lift" type="prismatic"><parent link="base"/><child link="upper"/>
    <origin xyz="0 0 1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="lower"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="tip" type="fixed"><parent link="lower"/><child link="tool"/>
    <origin xyz="0.3 0 0" rpy="0 0 1.5707963"/></joint>
</robot>"""


def test_planar_arm_fk():
    model = RobotModel.from_urdf(ARM)
    assert model.root == 'base' and model.moving_joints == ['lift', 'elbow']
    tf = model.link_transforms({'lift': 0.2, 'elbow': math.pi / 2})
    np.testing.assert_allclose(tf['upper'][:3, 3], [0, 0, 1.2], atol=1e-9)
    np.testing.assert_allclose(tf['tool'][:3, 3], [0.5, 0.3, 1.2], atol=1e-9)
    frame = model.frame({'lift': 0.0, 'elbow': 0.0})
    assert [s['joint'] for s in frame['segments']] == ['lift', 'elbow', 'tip']
    assert frame['links']['tool'] == [0.8, 0.0, 1.0]


def test_rotations():
    np.testing.assert_allclose(rpy_matrix(0, 0, math.pi / 2) @ [1, 0, 0], [0, 1, 0], atol=1e-12)
    np.testing.assert_allclose(rpy_matrix(0.3, -0.2, 0.1), axis_angle_matrix(np.array([0, 0, 1.0]), 0.1)
                               @ axis_angle_matrix(np.array([0, 1.0, 0]), -0.2)
                               @ axis_angle_matrix(np.array([1.0, 0, 0]), 0.3), atol=1e-12)


@pytest.mark.parametrize('text, msg', [
    ('', 'empty'), ('<robot', 'XML'), ('<model/>', 'not <robot>'),
    ('<robot><link name="a"/><link name="b"/></robot>', 'one root'),
    ('<robot><link name="a"/><link name="b"/><joint name="j"><parent link="a"/></joint></robot>', 'parent or child'),
    ('<!DOCTYPE r [<!ENTITY x "y">]><robot/>', 'XML'),
])
def test_bad_descriptions_are_refused(text, msg):
    with pytest.raises(ValueError, match=msg):
        RobotModel.from_urdf(text)


def test_pr2_matches_pinocchio():
    pin = pytest.importorskip('pinocchio')
    robot_model = pytest.importorskip('pr2_sim_bridge.robot_model')
    text = robot_model.pr2_urdf_path().read_text()
    model = RobotModel.from_urdf(text)
    pmodel = pin.buildModelFromXML(text)
    pdata = pmodel.createData()
    rng = np.random.default_rng(3)
    for _ in range(3):
        q = pin.neutral(pmodel)
        positions = {}
        for jid in range(1, pmodel.njoints):
            name = pmodel.names[jid]
            j = pmodel.joints[jid]
            lo = pmodel.lowerPositionLimit[j.idx_q]
            hi = pmodel.upperPositionLimit[j.idx_q]
            if j.nq == 1:
                v = float(rng.uniform(max(lo, -2.0), min(hi, 2.0)))
                q[j.idx_q] = v
            else:  # continuous joints: cos, sin
                v = float(rng.uniform(-3.0, 3.0))
                q[j.idx_q], q[j.idx_q + 1] = math.cos(v), math.sin(v)
            positions[name] = v
        pin.framesForwardKinematics(pmodel, pdata, q)
        tf = model.link_transforms(positions)
        for link in ('r_gripper_tool_frame', 'l_gripper_tool_frame', 'head_plate_frame', 'r_forearm_link'):
            fid = pmodel.getFrameId(link)
            np.testing.assert_allclose(tf[link][:3, 3], pdata.oMf[fid].translation, atol=1e-6, err_msg=link)
    frame = model.frame({})
    assert len(frame['segments']) > 40 and 'r_gripper_tool_frame' in frame['links']


def test_bench_runs_on_a_small_model():
    from bakebot_web import bench
    fk = bench.bench_fk(ARM, samples=5, seed=0)
    assert fk['links'] == 4 and fk['moving_joints'] == 2 and fk['frame_ms'] > 0
    snap = bench.bench_snapshot(steps=4, statuses_per_step=2, repeat=2)
    assert snap['statuses'] == 8 and snap['snapshot_ms'] > 0 and snap['ratio_vs_json'] > 0
