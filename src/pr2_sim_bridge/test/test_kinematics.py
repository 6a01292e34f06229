"""FK/IK of the PR2 arms (Pinocchio), no ROS."""
import numpy as np
import pytest

from pr2_sim_bridge import robot_model as rm
from pr2_sim_bridge.kinematics import (PR2Kinematics, matrix_to_quat_xyzw, quat_xyzw_to_matrix,
                                       wrap_angle)


@pytest.fixture(scope='module')
def kin():
    return PR2Kinematics(seed_table_size=3000)


def test_description_files_found():
    assert rm.pr2_urdf_path().is_file()
    assert rm.pr2_srdf_path().is_file()
    mesh = rm.resolve_package_uri(
        'package://example-robot-data/robots/pr2_description/meshes/base_v0/base.stl')
    assert mesh.endswith('base.stl')
    text = rm.pr2_urdf_resolved_path().read_text()
    assert 'package://' not in text


def test_limits_from_urdf():
    lo, hi = rm.joint_limits(rm.RIGHT_ARM_JOINTS)
    assert lo[0] == pytest.approx(-2.2853981634) and hi[0] == pytest.approx(0.714601836603)
    assert lo[4] == pytest.approx(-np.pi) and hi[4] == pytest.approx(np.pi)  # continuous
    assert rm.velocity_limits(rm.RIGHT_ARM_JOINTS)[0] == pytest.approx(2.088)
    with pytest.raises(ValueError):
        rm.joint_limits(['no_such_joint'])


def test_arm_names():
    assert rm.arm_name('R') == 'right' and rm.arm_name('left_arm') == 'left'
    with pytest.raises(ValueError):
        rm.arm_name('middle')


def test_fk_zero_pose_matches_geometry(kin):
    # at q = 0 the right arm points straight ahead: tool x = shoulder x + 0.1 + 0.4 + 0.321 + 0.18
    pos, quat = kin.fk('right', np.zeros(7), torso=0.0)
    sh, _ = kin.frame_pose('r_shoulder_pan_link', {})
    assert pos[0] == pytest.approx(sh[0] + 1.001, abs=1e-6)
    assert pos[1] == pytest.approx(sh[1], abs=1e-6)
    assert np.allclose(np.abs(quat), [0, 0, 0, 1], atol=1e-9)
    # the torso lifts the tool by exactly its travel
    pos2, _ = kin.fk('right', np.zeros(7), torso=0.2)
    assert pos2[2] - pos[2] == pytest.approx(0.2, abs=1e-9)
    # left arm mirrored in y
    posl, _ = kin.fk('left', np.zeros(7))
    assert posl[1] == pytest.approx(-pos[1], abs=1e-9)


def test_quaternion_helpers_round_trip():
    rng = np.random.default_rng(1)
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    q2 = matrix_to_quat_xyzw(quat_xyzw_to_matrix(q))
    assert min(np.linalg.norm(q - q2), np.linalg.norm(q + q2)) < 1e-9
    with pytest.raises(ValueError):
        quat_xyzw_to_matrix([0, 0, 0, 0])


@pytest.mark.parametrize('arm', ['right', 'left'])
def test_ik_round_trip_full_pose(kin, arm):
    rng = np.random.default_rng(7 if arm == 'right' else 8)
    n_ok = 0
    for _ in range(40):
        q = kin.random_configuration(arm, rng)
        torso = rng.uniform(0.0, 0.31)
        pos, quat = kin.fk(arm, q, torso)
        res = kin.solve_ik(arm, pos, quat, torso=torso)
        if not res.success:
            continue
        n_ok += 1
        pos2, quat2 = kin.fk(arm, res.q, torso)
        assert np.linalg.norm(pos2 - pos) <= 1e-3 + 1e-9
        dq = abs(float(np.dot(quat, quat2)))
        assert 2.0 * np.arccos(min(1.0, dq)) <= 1e-2 + 1e-9
        assert kin.within_limits(arm, res.q)
        assert np.all(np.abs(res.q[[4, 6]]) <= np.pi + 1e-12)  # continuous joints wrapped
        assert res.pos_error_m <= 1e-3 and res.rot_error_rad <= 1e-2
    assert n_ok >= 39


def test_ik_position_only(kin):
    rng = np.random.default_rng(3)
    for _ in range(20):
        q = kin.random_configuration('right', rng)
        pos, _ = kin.fk('right', q)
        res = kin.solve_ik('right', pos)
        assert res.success
        assert np.linalg.norm(kin.fk('right', res.q)[0] - pos) <= 1e-3 + 1e-9
        assert kin.within_limits('right', res.q)


def test_ik_respects_joint_limits_for_targets_near_limits(kin):
    lo, hi = kin.lower['right'], kin.upper['right']
    q = np.where([False, False, False, False, True, False, True], 0.3, lo + 1e-3)
    pos, quat = kin.fk('right', q)
    res = kin.solve_ik('right', pos, quat)
    assert res.success
    assert np.all(res.q[[0, 1, 2, 3, 5]] >= lo[[0, 1, 2, 3, 5]] - 1e-12)
    assert np.all(res.q[[0, 1, 2, 3, 5]] <= hi[[0, 1, 2, 3, 5]] + 1e-12)


def test_ik_unreachable_fails_quickly(kin):
    res = kin.solve_ik('right', [2.5, -0.2, 0.8], [0, 0, 0, 1])
    assert not res.success
    assert res.time_s < 0.05
    # inside the reach sphere but not attainable (tool 0.25 m behind the shoulder, pointing
    # forward): must give up within the solver's time budget, not hang
    res = kin.solve_ik('right', [-0.3, -0.188, 0.79], [0, 0, 0, 1], timeout_s=0.05)
    assert not res.success
    assert res.pos_error_m > 0.05
    assert res.time_s < 0.3


def test_ik_bad_input_raises(kin):
    with pytest.raises(ValueError):
        kin.solve_ik('right', [0.5, 0.0])
    with pytest.raises(ValueError):
        kin.solve_ik('right', [0.5, 0.0, np.nan])
    with pytest.raises(ValueError):
        kin.fk('left', np.zeros(6))
    with pytest.raises(ValueError):
        kin.solve_ik('right', [0.5, 0.0, 0.8], torso=1.0)


def test_ik_local_mode_stays_near_seed(kin):
    rng = np.random.default_rng(21)
    for _ in range(10):
        q = kin.random_configuration('right', rng)
        q[[0, 1, 2, 3, 5]] = np.clip(q[[0, 1, 2, 3, 5]], kin.lower['right'][[0, 1, 2, 3, 5]] + 0.1,
                                     kin.upper['right'][[0, 1, 2, 3, 5]] - 0.1)
        pos, quat = kin.fk('right', q)
        # a 1 cm move of the target from a seed at q: the answer is a small joint change
        res = kin.solve_ik('right', pos + [0.0, 0.0, 0.01], quat, q_seed=q, max_restarts=0)
        assert res.success and res.restarts == 0
        assert np.max(np.abs(wrap_angle(res.q - q))) < 0.2
