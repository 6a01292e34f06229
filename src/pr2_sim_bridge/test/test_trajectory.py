"""Time parameterization within URDF velocity limits, no ROS."""
import numpy as np
import pytest

from pr2_sim_bridge.trajectory import DEFAULT_ACC_PER_VEL, arm_velocity_limits, time_parameterize


def test_velocity_limits_come_from_urdf():
    v = arm_velocity_limits('right')
    assert v.shape == (7,)
    assert v[0] == pytest.approx(2.088) and v[3] == pytest.approx(3.3)
    assert np.allclose(arm_velocity_limits('left'), v)


@pytest.mark.parametrize('seed', [0, 1, 2])
def test_respects_limits_and_follows_path(seed):
    rng = np.random.default_rng(seed)
    path = rng.uniform(-1.5, 1.5, size=(6, 7))
    path[2] = path[1]  # a repeated waypoint is allowed
    vel = arm_velocity_limits('right')
    acc = 1.5 * vel
    dt = 0.005
    tr = time_parameterize(path, vel, acc, dt=dt)
    assert np.all(np.diff(tr.times) > 0)
    assert np.allclose(tr.positions[0], path[0]) and np.allclose(tr.positions[-1], path[-1])
    assert np.allclose(tr.velocities[0], 0) and np.allclose(tr.velocities[-1], 0)
    # analytic velocities within limits
    assert np.all(np.abs(tr.velocities) <= vel + 1e-9)
    # finite-difference velocities too (what a controller tracking the samples would see)
    fd = np.diff(tr.positions, axis=0) / np.diff(tr.times)[:, None]
    assert np.all(np.abs(fd) <= vel * (1 + 1e-6))
    fa = np.diff(tr.velocities, axis=0) / np.diff(tr.times)[:, None]
    assert np.all(np.abs(fa) <= acc * (1 + 1e-6) + 1e-9)
    # some joint reaches (close to) its limit on a long segment: the profile is not overly slow
    assert np.max(np.abs(tr.velocities) / vel) > 0.5
    # every waypoint is passed at its time
    for q, t in zip(path, tr.waypoint_times):
        qt, _ = tr.sample(t)
        assert np.allclose(qt, q, atol=1e-6)
    # samples stay on the piecewise-linear path: each lies on its segment
    for k in range(0, len(tr.times), 25):
        t = tr.times[k]
        i = min(int(np.searchsorted(tr.waypoint_times, t, side='right')), len(path) - 1)
        a, b = path[i - 1], path[i]
        d = b - a
        if np.linalg.norm(d) < 1e-12:
            continue
        s = np.dot(tr.positions[k] - a, d) / np.dot(d, d)
        assert -1e-9 <= s <= 1 + 1e-9
        assert np.allclose(a + s * d, tr.positions[k], atol=1e-9)


def test_default_acceleration_and_scale():
    vel = arm_velocity_limits('right')
    path = np.array([np.zeros(7), np.full(7, 2.0)])
    full = time_parameterize(path, vel)
    slow = time_parameterize(path, vel, velocity_scale=0.5)
    assert slow.duration > full.duration
    assert np.all(np.abs(slow.velocities) <= 0.5 * vel + 1e-9)
    assert np.all(np.abs(full.accelerations) <= DEFAULT_ACC_PER_VEL * vel + 1e-9)
    # the slowest joint (shoulder lift, 2.082 rad/s over 2 rad) limits the segment
    assert full.duration >= 2.0 / np.min(vel) - 1e-9


def test_single_point_and_bad_input():
    tr = time_parameterize(np.zeros((1, 7)), arm_velocity_limits('right'))
    assert tr.duration == 0.0 and tr.positions.shape == (1, 7)
    with pytest.raises(ValueError):
        time_parameterize(np.zeros((3, 7)), np.ones(6))
    with pytest.raises(ValueError):
        time_parameterize(np.zeros((3, 7)), -np.ones(7))
    with pytest.raises(ValueError):
        time_parameterize(np.zeros(7), np.ones(7))
    with pytest.raises(ValueError):
        time_parameterize(np.zeros((3, 7)), np.ones(7), dt=0.0)
