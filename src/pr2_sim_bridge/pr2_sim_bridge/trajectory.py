"""Time parameterization of joint-space paths within the URDF velocity limits.

Public API (stable, used by the world half)::

    vel = arm_velocity_limits('right')                     # (7,) rad/s, read from the URDF
    traj = time_parameterize(path, vel, acc_limits=None, dt=0.01, velocity_scale=1.0)
    traj.times (M,), traj.positions (M, n), traj.velocities (M, n), traj.accelerations (M, n),
    traj.duration, traj.sample(t) -> (q, qd), traj.waypoint_times (N,)

Each straight segment of the path (as the planner returns it: the robot moves on straight
joint-space lines between waypoints) is executed with a synchronized trapezoidal velocity
profile, from rest to rest: all joints start and stop together, the path geometry is followed
exactly, and no joint exceeds ``velocity_scale * vel_limits`` or ``acc_limits``. The profile of a
segment is time-optimal for those bounds; stopping at the waypoints is the price of following a
piecewise-linear path exactly (shortcut paths have few waypoints). The URDF has no acceleration
limits: by default ``acc_limits = DEFAULT_ACC_PER_VEL * vel_limits`` (full speed in 0.5 s).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import robot_model as rm

DEFAULT_ACC_PER_VEL = 2.0  # 1/s: acceleration limit = 2 * velocity limit unless given


@dataclass
class Trajectory:
    """A sampled, time-parameterized joint trajectory."""

    times: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray
    accelerations: np.ndarray
    waypoint_times: np.ndarray
    _segments: list = field(default_factory=list, repr=False)

    @property
    def duration(self) -> float:
        """Total time (s)."""
        return float(self.times[-1]) if len(self.times) else 0.0

    def sample(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Position and velocity at time t (exact profile; clamped to [0, duration])."""
        t = min(max(float(t), 0.0), self.duration)
        if self._segments:
            starts = [sg.t_start for sg in self._segments]
            j = min(max(int(np.searchsorted(starts, t, side='right') - 1), 0),
                    len(self._segments) - 1)
            q, v, _ = self._segments[j].eval(t - self._segments[j].t_start)
            return q, v
        i = int(np.searchsorted(self.times, t, side='right') - 1)
        i = min(max(i, 0), len(self.times) - 2) if len(self.times) > 1 else 0
        if len(self.times) == 1:
            return self.positions[0].copy(), self.velocities[0].copy()
        t0, t1 = self.times[i], self.times[i + 1]
        w = 0.0 if t1 <= t0 else (t - t0) / (t1 - t0)
        q = self.positions[i] + w * (self.positions[i + 1] - self.positions[i])
        v = self.velocities[i] + w * (self.velocities[i + 1] - self.velocities[i])
        return q, v


def arm_velocity_limits(arm: str) -> np.ndarray:
    """URDF velocity limits (rad/s) of an arm's 7 joints."""
    return rm.velocity_limits(rm.ARM_JOINTS[rm.arm_name(arm)])


@dataclass
class _Segment:
    q0: np.ndarray
    dq: np.ndarray
    t_start: float
    t_acc: float
    t_flat: float
    v_peak: float   # peak of ds/dt (s in [0, 1])
    acc: float      # d2s/dt2 during the ramps

    @property
    def duration(self) -> float:
        return 2.0 * self.t_acc + self.t_flat

    def eval(self, tau: float):
        ta, tf, a, vp = self.t_acc, self.t_flat, self.acc, self.v_peak
        if tau <= ta:
            s, sd, sdd = 0.5 * a * tau * tau, a * tau, a
        elif tau <= ta + tf:
            s, sd, sdd = 0.5 * a * ta * ta + vp * (tau - ta), vp, 0.0
        else:
            r = max(0.0, self.duration - tau)
            s, sd, sdd = 1.0 - 0.5 * a * r * r, a * r, -a
        s = min(max(s, 0.0), 1.0)
        return self.q0 + s * self.dq, sd * self.dq, sdd * self.dq


def time_parameterize(path, vel_limits, acc_limits=None, dt: float = 0.01,
                      velocity_scale: float = 1.0) -> Trajectory:
    """Rest-to-rest synchronized trapezoidal timing of a piecewise-linear joint path."""
    path = np.asarray(path, dtype=float)
    if path.ndim != 2 or path.shape[0] < 1:
        raise ValueError('path must be an (N, n) array with N >= 1')
    n = path.shape[1]
    vel = np.asarray(vel_limits, dtype=float).reshape(-1)
    if vel.shape != (n,) or np.any(~np.isfinite(vel)) or np.any(vel <= 0):
        raise ValueError(f'vel_limits must be {n} positive numbers')
    if acc_limits is None:
        acc = DEFAULT_ACC_PER_VEL * vel
    else:
        acc = np.asarray(acc_limits, dtype=float).reshape(-1)
        if acc.shape != (n,) or np.any(~np.isfinite(acc)) or np.any(acc <= 0):
            raise ValueError(f'acc_limits must be {n} positive numbers')
    if not (0.0 < velocity_scale <= 1.0):
        raise ValueError('velocity_scale must be in (0, 1]')
    if dt <= 0:
        raise ValueError('dt must be > 0')
    if not np.all(np.isfinite(path)):
        raise ValueError('path has non-finite values')
    vmax = vel * velocity_scale
    segs: list[_Segment] = []
    t = 0.0
    wp_times = [0.0]
    for i in range(1, path.shape[0]):
        dq = path[i] - path[i - 1]
        moving = np.abs(dq) > 1e-12
        if not moving.any():
            wp_times.append(t)
            continue
        v_s = float(np.min(vmax[moving] / np.abs(dq[moving])))
        a_s = float(np.min(acc[moving] / np.abs(dq[moving])))
        if v_s * v_s / a_s >= 1.0:          # triangular profile
            t_acc = math.sqrt(1.0 / a_s)
            v_peak = a_s * t_acc
            t_flat = 0.0
        else:
            t_acc = v_s / a_s
            v_peak = v_s
            t_flat = (1.0 - v_s * t_acc) / v_s
        seg = _Segment(path[i - 1].copy(), dq, t, t_acc, t_flat, v_peak, a_s)
        segs.append(seg)
        t += seg.duration
        wp_times.append(t)
    total = t
    if not segs:
        times = np.array([0.0])
        pos = path[:1].copy()
        z = np.zeros_like(pos)
        return Trajectory(times, pos, z, z.copy(), np.array(wp_times))
    times = np.arange(0.0, total, dt)
    if total - times[-1] > 1e-9:
        times = np.append(times, total)
    starts = np.array([s.t_start for s in segs])
    pos = np.empty((len(times), n))
    vels = np.empty((len(times), n))
    accs = np.empty((len(times), n))
    for k, tk in enumerate(times):
        j = int(np.searchsorted(starts, tk, side='right') - 1)
        j = min(max(j, 0), len(segs) - 1)
        pos[k], vels[k], accs[k] = segs[j].eval(tk - segs[j].t_start)
    pos[-1] = path[-1]
    vels[-1] = 0.0
    return Trajectory(times, pos, vels, accs, np.array(wp_times), segs)
