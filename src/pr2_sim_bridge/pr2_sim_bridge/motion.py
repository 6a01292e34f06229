"""Arm, gripper, head, torso and base motion of the simulated PR2, executed in the PyBullet world.

Every arm motion of the primitives goes through :class:`Motion`:

* :meth:`Motion.move_arm_to_pose` - IK (Pinocchio, ``kinematics.PR2Kinematics``) for a world-frame tool
  pose (re-seeded until the goal configuration is collision free), then a collision-free joint-space
  path (OMPL, ``planning.ArmPlanner`` over ``collision.CollisionChecker`` mirroring the world),
  time-parameterised within the URDF velocity limits (``trajectory.time_parameterize``) and executed
  with PyBullet position control, stepping the physics;
* :meth:`Motion.move_cartesian` - a straight tool path (orientation held or interpolated) as IK
  waypoints seeded one from the other (lifting, carrying upright, mixing circles, cutting strokes);
* :meth:`Motion.move_joints` - a joint-space goal (pour tilt = wrist roll, shake);
* grippers, head pointing, torso, base driving (kinematic, in small increments with physics steps).

Results are :class:`MotionResult` (ok + reason); nothing here decides whether a task succeeded.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np
import pybullet as p

from .world import ARM_JOINTS, World

ARM_LONG = {'r': 'right', 'l': 'left'}


@dataclass
class MotionResult:
    """Outcome of one motion."""

    ok: bool
    reason: str = ''
    steps: int = 0


def quat_from_axes(x_axis, y_axis) -> np.ndarray:
    """Quaternion (xyzw) of the frame with the given x and (orthogonalised) y axes."""
    x = np.asarray(x_axis, float)
    x = x / np.linalg.norm(x)
    y = np.asarray(y_axis, float)
    y = y - x * (x @ y)
    y = y / np.linalg.norm(y)
    z = np.cross(x, y)
    m = np.column_stack([x, y, z])
    return matrix_to_quat(m)


def matrix_to_quat(m: np.ndarray) -> np.ndarray:
    """Rotation matrix -> quaternion xyzw."""
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        q = [(m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, 0.25 * s]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2]) * 2
        q = [0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s, (m[2, 1] - m[1, 2]) / s]
    elif m[1, 1] > m[2, 2]:
        s = math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2]) * 2
        q = [(m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s, (m[0, 2] - m[2, 0]) / s]
    else:
        s = math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1]) * 2
        q = [(m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s, (m[1, 0] - m[0, 1]) / s]
    q = np.array(q)
    return q / np.linalg.norm(q)


def quat_matrix(q) -> np.ndarray:
    """Quaternion xyzw -> rotation matrix."""
    return np.array(p.getMatrixFromQuaternion(list(q))).reshape(3, 3)


def slerp(q0, q1, t: float) -> np.ndarray:
    """Spherical interpolation between quaternions (xyzw)."""
    q0 = np.asarray(q0, float)
    q1 = np.asarray(q1, float)
    d = float(q0 @ q1)
    if d < 0:
        q1, d = -q1, -d
    if d > 0.9995:
        q = q0 + t * (q1 - q0)
        return q / np.linalg.norm(q)
    th = math.acos(d)
    return (math.sin((1 - t) * th) * q0 + math.sin(t * th) * q1) / math.sin(th)


class Motion:
    """Motion execution for one :class:`World`."""

    def __init__(self, world: World, kinematics=None, use_planner: bool = True,
                 planner_name: str = 'RRTConnect', planning_time_s: float = 0.5,
                 second_check: str = 'coal', second_check_step_m: float = 0.01,
                 second_check_step_rad: float = math.radians(1.0)):
        if second_check not in ('coal', 'none'):
            raise ValueError(f"second_check must be 'coal' or 'none', got {second_check!r}")
        self.second_check = second_check
        self.second_check_steps = (float(second_check_step_m), float(second_check_step_rad))
        self.world = world
        self.kin = kinematics if kinematics is not None else self._load_kinematics()
        self.use_planner = use_planner
        self.planner_name = planner_name
        self.planning_time_s = planning_time_s
        self.planner = None
        self.ik_backend = 'pinocchio'
        self.speed = float(world.cfg['robot']['arm_speed_rad_s'])
        self.step_cb: Callable[[], None] | None = None    # called every physics step (cancel checks)
        self.canceled: Callable[[], bool] = lambda: False
        self.tool_speed = 0.25              # m/s cap along Cartesian paths
        self._min_times = None
        self.stats = {'ik_calls': 0, 'ik_failures': 0, 'plans': 0, 'plan_failures': 0,
                      'second_checks': 0, 'second_check_rejections': 0}

    @staticmethod
    def _load_kinematics():
        from .kinematics import PR2Kinematics
        return PR2Kinematics(seed_table_size=3000)

    # ------------------------------------------------------------------ frames
    def world_to_base(self, pos, quat) -> tuple[np.ndarray, np.ndarray]:
        """World pose -> base_footprint pose."""
        bpos, born = self.world.base_pose()
        ip, io = p.invertTransform(bpos.tolist(), born.tolist())
        rp, ro = p.multiplyTransforms(ip, io, list(pos), list(quat))
        return np.array(rp), np.array(ro)

    def torso(self) -> float:
        """Current torso lift (m)."""
        return self.world.joint_positions(['torso_lift_joint'])[0]

    def arm_q(self, arm: str) -> np.ndarray:
        """Current 7 joint values of ``arm``."""
        return np.array(self.world.joint_positions(self.world.arm_joint_names(arm)))

    # ------------------------------------------------------------------ IK
    def ik(self, arm: str, pos, quat, seed=None) -> np.ndarray | None:
        """Joint values putting ``arm``'s tool frame at the world pose (pos, quat), or None."""
        self.stats['ik_calls'] += 1
        bp, bq = self.world_to_base(pos, quat)
        seed = self.arm_q(arm) if seed is None else np.asarray(seed, float)
        if self.kin is not None:
            res = self.kin.solve_ik(ARM_LONG[arm], bp, bq, q_seed=seed, torso=self.torso(),
                                    pos_tol=2e-3, rot_tol=2e-2)
            if not res.success:
                self.stats['ik_failures'] += 1
                return None
            q = np.array(res.q, float)
            # continuous joints: stay close to the seed (no needless full turns)
            for i in (4, 6):
                q[i] = seed[i] + (q[i] - seed[i] + math.pi) % (2 * math.pi) - math.pi
            return q
        raise RuntimeError('no IK: pr2_sim_bridge.kinematics (Pinocchio) is required')

    # ------------------------------------------------------------------ execution
    def _segment_time(self, arm: str, qa, qb) -> float:
        vmax = np.full(7, self.speed)
        if self.kin is not None:
            vmax = np.minimum(vmax, self.kin.velocity_limits[ARM_LONG[arm]])
        return float(np.max(np.abs(np.asarray(qb) - np.asarray(qa)) / vmax))

    def _dense_samples(self, arm: str, path: list, min_times=None) -> list:
        """Constant-speed samples (one per physics step) through dense joint waypoints."""
        path = [np.asarray(q, float) for q in path]
        times = [0.0]
        for i, (a, b) in enumerate(zip(path[:-1], path[1:])):
            tmin = min_times[i] if min_times is not None else 0.0
            times.append(times[-1] + max(self._segment_time(arm, a, b), tmin, 1e-4))
        total = times[-1]
        n = max(1, int(math.ceil(total / self.world.dt)))
        out = []
        j = 0
        for k in range(n + 1):
            t = total * k / n
            while j < len(path) - 2 and times[j + 1] < t:
                j += 1
            s = (t - times[j]) / max(times[j + 1] - times[j], 1e-9)
            out.append(path[j] + (path[j + 1] - path[j]) * min(1.0, max(0.0, s)))
        return out

    def _time_parameterize(self, arm: str, path: list):
        """Positions sampled every physics step (``trajectory.time_parameterize``), or None."""
        if self.kin is None:
            return None
        try:
            from .trajectory import time_parameterize
        except Exception:  # noqa: BLE001 - trajectory half missing: linear segments below
            return None
        vel = np.minimum(self.kin.velocity_limits[ARM_LONG[arm]], self.speed)
        traj = time_parameterize(np.asarray(path, float), vel, dt=self.world.dt)
        return traj.positions

    def execute_path(self, arm: str, path: list, settle_tol: float = 0.02,
                     max_settle_s: float = 0.4, dense: bool = False) -> MotionResult:
        """Follow joint waypoints ``path`` with position control.

        Sparse (planned) paths are timed by ``trajectory.time_parameterize`` (rest to rest per segment);
        ``dense`` paths (Cartesian IK waypoints) are followed at constant joint speed without stopping.
        """
        w = self.world
        names = w.arm_joint_names(arm)
        steps = 0
        samples = None if dense else self._time_parameterize(arm, path)
        if dense and len(path) > 2:
            samples = self._dense_samples(arm, path, self._min_times)
        # nothing but the robot can move: follow the path kinematically (no physics, same timing); what
        # the grippers hold follows them, until it touches something (then the physics takes over)
        kinematic = self.step_cb is None and w.quiet(carrying=True)
        carrying = kinematic and bool(w.constraints)
        riding = self._dormant_held()

        def to(q) -> None:
            nonlocal kinematic
            if kinematic:
                w.set_joints_kinematic({nm: float(v) for nm, v in zip(names, q)})
                if carrying:
                    w.follow_grasps()
                    if riding and steps % 4 == 3:
                        w.move_dormant(riding)
                    kinematic = not w.held_in_contact()
                w.tick_kinematic()
                return
            with w.lock:
                for nm, v in zip(names, q):
                    w.targets[nm] = float(v)
                w.apply_targets(names)
            w.step()
            if riding and steps % 4 == 3:
                w.move_dormant(riding)
            if self.step_cb:
                self.step_cb()
        if samples is not None:
            for q in samples[1:]:
                if self.canceled():
                    return MotionResult(False, 'canceled', steps)
                to(q)
                steps += 1
            path = [path[-1]]
        q_prev = np.asarray(path[0], float)
        for q_next in path[1:]:
            q_next = np.asarray(q_next, float)
            t_seg = max(self._segment_time(arm, q_prev, q_next), w.dt)
            n = max(1, int(math.ceil(t_seg / w.dt)))
            for k in range(1, n + 1):
                if self.canceled():
                    return MotionResult(False, 'canceled', steps)
                s = k / n
                s = s * s * (3 - 2 * s) if n > 3 else s   # smooth start/stop per segment
                to(q_prev + (q_next - q_prev) * s)
                steps += 1
            q_prev = q_next
        # settle: wait until the arm is at the goal (or give up after max_settle_s)
        goal = q_prev
        for _ in range(0 if kinematic else int(max_settle_s / w.dt)):
            err = np.max(np.abs(self.arm_q(arm) - goal))
            if err < settle_tol:
                break
            w.step()
            steps += 1
        w.move_dormant(riding)
        err = np.max(np.abs(self.arm_q(arm) - goal))
        if err > 0.1:
            return MotionResult(False, f'arm did not reach its goal (joint error {err:.2f} rad: blocked?)', steps)
        return MotionResult(True, '', steps)

    def move_joints(self, arm: str, q_goal, plan: bool = False) -> MotionResult:
        """Move ``arm`` to joint values ``q_goal``."""
        q0 = self.arm_q(arm)
        path = self.plan(arm, q0, q_goal) if plan else [q0, np.asarray(q_goal, float)]
        if path is None:
            why = getattr(getattr(self, 'last_plan', None), 'message', '') or 'planner failed'
            return MotionResult(False, f'no collision-free path found ({why})')
        return self.execute_path(arm, path)

    # ------------------------------------------------------------------ planning (OMPL, collision.py)
    def reset_planner(self) -> None:
        """Forget the planning scene (after the world was rebuilt); closes the checker's client."""
        checker = getattr(self, 'checker', None)
        if checker is not None:
            try:
                checker.close()
            except Exception:  # noqa: BLE001 - already closed
                pass
        self.checker = None
        self.planner = None

    def _ensure_planner(self) -> bool:
        if self.planner is not None:
            return True
        if not self.use_planner or self.kin is None:
            return False
        try:
            from .collision import CollisionChecker
            from .planning import ArmPlanner
        except Exception:  # noqa: BLE001 - planning half missing: straight joint segments
            return False
        self.checker = CollisionChecker()
        second = None
        if self.second_check == 'coal':   # every path re-checked by coal on the URDF meshes
            from .coal_check import CoalChecker
            step_m, step_rad = self.second_check_steps
            second = CoalChecker(step_m=step_m, step_rad=step_rad)
        self.planner = ArmPlanner(self.kin, self.checker, planner=self.planner_name,
                                  second_checker=second)
        self._mirror_key = None
        return True

    def _sync_checker(self, arm: str) -> None:
        """Mirror the world (static scene, unheld objects, robot state, held objects) into the checker."""
        w = self.world
        held = {w.held(a) for a in ('r', 'l')}
        key = (tuple(sorted(w.objects)), tuple(sorted(h for h in held if h)))
        if key != self._mirror_key:
            self.checker.clear_obstacles()
            bodies, names = [], []
            for name, obj in w.objects.items():
                if name in held or obj.kind in ('solid_ingredient',):
                    continue
                bodies.append(obj.body)
                names.append(name)
            bodies.append(w.floor)
            names.append('floor')
            self.checker.mirror_bodies(w.client, bodies, names)
            self._mirror_key = key
        else:
            self.checker.update_mirrored_poses(w.client)
        bpos, born = w.base_pose()
        self.checker.set_base_pose(bpos.tolist(), born.tolist())
        others = {n: v for n, v in zip(w.joint_names, w.joint_positions(w.joint_names))
                  if not n.startswith(f'{arm}_') or 'gripper' in n}
        self.checker.set_joint_positions(others)
        from .collision import Cylinder, Box
        for a in ('r', 'l'):
            name = w.held(a)
            if not name:
                self.checker.detach(ARM_LONG[a])
                continue
            obj = w.objects[name]
            tpos, tq = w.tool_pose(a)
            opos, oq = w.pose(name)
            ip, io = p.invertTransform(tpos.tolist(), tq.tolist())
            if obj.kind in ('ingredient_bowl', 'mixing_bowl'):
                g = obj.geometry
                centre, _ = p.multiplyTransforms(opos.tolist(), oq.tolist(), [0, 0, g['height'] / 2], [0, 0, 0, 1])
                rel, relq = p.multiplyTransforms(ip, io, centre, oq.tolist())
                spec = Cylinder(radius=g['outer_radius'] - 0.01, height=g['height'])
            else:
                lo, hi = p.getAABB(obj.body, physicsClientId=w.client)
                half = [max(0.005, (b - a_) / 2 - 0.005) for a_, b in zip(lo, hi)]
                centre = [(a_ + b) / 2 for a_, b in zip(lo, hi)]
                rel, relq = p.multiplyTransforms(ip, io, centre, [0, 0, 0, 1])
                spec = Box(half_extents=tuple(half))
            self.checker.attach(ARM_LONG[a], spec, rel, relq)

    def plan(self, arm: str, q_start, q_goal, timeout_s: float | None = None) -> list | None:
        """Collision-free joint path from q_start to q_goal (OMPL ``planning.ArmPlanner``).

        Continuous joints are planned in [-pi, pi] and shifted back to the actual joint values.
        Returns None when no path is found.
        """
        self.stats['plans'] += 1
        qs = np.asarray(q_start, float)
        qg = np.asarray(q_goal, float)
        if not self._ensure_planner():
            return [qs, qg]
        self._sync_checker(arm)
        offs = np.zeros(7)
        for i in (4, 6):
            wrapped = (qs[i] + math.pi) % (2 * math.pi) - math.pi
            offs[i] = qs[i] - wrapped
        gs = qg - offs
        for i in (4, 6):   # goal: nearest equivalent to the wrapped start, inside [-pi, pi]
            gs[i] = (gs[i] + math.pi) % (2 * math.pi) - math.pi
        res = self.planner.plan(ARM_LONG[arm], qs - offs, gs, timeout_s=timeout_s or self.planning_time_s)
        self.last_plan = res
        self.stats['second_checks'] += bool(res.second_check)
        self.stats['second_check_rejections'] += res.second_rejections
        if not res.success:
            self.stats['plan_failures'] += 1
            return None
        path = [np.asarray(q) + offs for q in res.path]
        return path

    def move_arm_to_pose(self, arm: str, pos, quat, plan: bool = True) -> MotionResult:
        """IK + path + execution: put ``arm``'s tool frame at the world pose (pos, quat)."""
        q = self.ik(arm, pos, quat)
        if q is None:
            return MotionResult(False, f'IK found no solution for the {ARM_LONG[arm]} arm at '
                                       f'({pos[0]:.2f}, {pos[1]:.2f}, {pos[2]:.2f})')
        if plan and self._ensure_planner():
            # the arm is redundant: look for an IK solution whose configuration is collision free
            self._sync_checker(arm)
            rng = np.random.default_rng(len(self.stats) + self.stats['ik_calls'])
            tries = 0
            while not self.checker.is_valid(ARM_LONG[arm], self._wrapped(q)) and tries < 8:
                tries += 1
                seed = self.kin.random_configuration(ARM_LONG[arm], rng)
                q2 = self.ik(arm, pos, quat, seed=seed)
                if q2 is not None:
                    q = q2
        return self.move_joints(arm, q, plan=plan)

    def _ik_near(self, arm: str, pos, quat, q_ref, tries: int = 12, max_jump: float = 0.6):
        """An IK solution within ``max_jump`` rad of ``q_ref`` (seeds perturbed around it), or None."""
        rng = np.random.default_rng(self.stats['ik_calls'])
        for _ in range(tries):
            seed = np.asarray(q_ref) + rng.normal(0, 0.15, 7)
            qn = self.ik(arm, pos, quat, seed=seed)
            if qn is not None and np.max(np.abs(qn - q_ref)) <= max_jump:
                return qn
        return None

    @staticmethod
    def _wrapped(q) -> np.ndarray:
        q = np.array(q, float)
        for i in (4, 6):
            q[i] = (q[i] + math.pi) % (2 * math.pi) - math.pi
        return q

    def move_cartesian(self, arm: str, pos, quat=None, step_m: float = 0.02,
                       step_rad: float = 0.1) -> MotionResult:
        """Straight tool-frame line to (pos, quat) as IK waypoints (orientation slerped or held)."""
        p0, q0 = self.world.tool_pose(arm)
        quat = q0 if quat is None else np.asarray(quat, float)
        dist = float(np.linalg.norm(np.asarray(pos) - p0))
        ang = 2 * math.acos(min(1.0, abs(float(np.asarray(q0) @ quat))))
        n = max(1, int(math.ceil(max(dist / step_m, ang / step_rad))))
        waypoints = [(p0 + (np.asarray(pos) - p0) * k / n, slerp(q0, quat, k / n)) for k in range(1, n + 1)]
        r = self.follow_poses(arm, waypoints)
        if not r.ok and 'configuration jump' in r.reason and dist < 0.2:
            # short move through a wrist singularity: a planned joint-space move to the end pose
            r2 = self.move_arm_to_pose(arm, pos, quat, plan=True)
            if r2.ok:
                return r2
            # the planner refuses starts in contact (a bowl standing on the table): a short straight
            # joint-space move to a nearby IK solution, checked by the physics as it runs
            q_end = self._ik_near(arm, pos, quat, self.arm_q(arm), tries=16, max_jump=1.2)
            if q_end is not None:
                return self.execute_path(arm, [self.arm_q(arm), q_end])
        return r

    def follow_poses(self, arm: str, waypoints: list, tool_speed: float | None = None) -> MotionResult:
        """Track a list of world tool poses (IK per waypoint, each seeded by the previous)."""
        q = self.arm_q(arm)
        path = [q]
        prev, prev_q = self.world.tool_pose(arm)
        dense = []   # subdivide long segments so consecutive IK solutions stay close
        for pos, quat in waypoints:
            pos = np.asarray(pos, float)
            n = max(1, int(math.ceil(float(np.linalg.norm(pos - prev)) / 0.02)))
            for k in range(1, n + 1):
                dense.append((prev + (pos - prev) * k / n, slerp(prev_q, quat, k / n)))
            prev, prev_q = pos, np.asarray(quat, float)
        waypoints = dense
        prev = self.world.tool_pose(arm)[0]
        v = tool_speed or self.tool_speed
        mins = []
        for pos, _ in waypoints:
            mins.append(float(np.linalg.norm(np.asarray(pos) - prev)) / v)
            prev = np.asarray(pos)
        for pos, quat in waypoints:
            qn = self.ik(arm, pos, quat, seed=q)
            if qn is None:
                return MotionResult(False, f'IK failed along the Cartesian path at '
                                           f'({pos[0]:.2f}, {pos[1]:.2f}, {pos[2]:.2f})')
            if np.max(np.abs(qn - q)) > 0.6:   # a jump in configuration: not a continuous path
                qn = self._ik_near(arm, pos, quat, q)
                if qn is None:
                    return MotionResult(False, 'Cartesian path needs a configuration jump')
            path.append(qn)
            q = qn
        self._min_times = mins
        try:
            return self.execute_path(arm, path, dense=True)
        finally:
            self._min_times = None

    # ------------------------------------------------------------------ grippers, head, torso, base
    def set_gripper(self, arm: str, opening: float, duration_s: float = 0.3) -> MotionResult:
        """Open (0.45) / close (0.02) the fingers of ``arm`` (finger joint angle, rad)."""
        w = self.world
        names = w.gripper_joints(arm)
        n = int(duration_s / w.dt)
        if w.quiet(carrying=True):    # the fingers touch nothing (no collision shapes): no physics needed
            w.set_joints_kinematic({nm: opening for nm in names})
            w.tick_kinematic(n)
            return MotionResult(True, '', n)
        with w.lock:
            for nm in names:
                w.targets[nm] = opening
            w.apply_targets(names)
        w.step(n)
        return MotionResult(True, '', n)

    def point_head(self, target) -> None:
        """Pan/tilt the head so the camera looks at world point ``target``."""
        w = self.world
        bpos, born = w.base_pose()
        local, _ = self.world_to_base(target, [0, 0, 0, 1])
        pan = math.atan2(local[1], local[0])
        head_z = 0.74 + self.torso() + 0.38   # head tilt axis height above the floor (approx.)
        tilt = math.atan2(head_z - local[2], math.hypot(local[0], local[1]))
        vals = {'head_pan_joint': pan, 'head_tilt_joint': float(np.clip(tilt, -0.47, 1.39))}
        with w.lock:
            w.reset_joints(vals)

    def set_torso(self, height_m: float, speed_m_s: float = 0.1) -> None:
        """Move the torso smoothly, stepping the physics (held things follow).

        The real PR2 torso moves at 0.013 m/s; the simulation moves it at ``speed_m_s`` to save time.
        """
        w = self.world
        h1 = float(np.clip(height_m, 0.0, 0.31))
        h0 = self.torso()

        def ticks(h0: float) -> int:
            return max(1, int(abs(h1 - h0) / speed_m_s / w.dt))
        n = ticks(h0)
        if w.quiet(carrying=True):
            riding = self._dormant_held()
            for k in range(1, n + 1):
                s = k / n
                w.set_joints_kinematic({'torso_lift_joint': h0 + (h1 - h0) * s * s * (3 - 2 * s)})
                w.follow_grasps()
                w.tick_kinematic()
                if w.constraints and w.held_in_contact():   # what it holds touches something: physics on
                    break
            else:
                w.move_dormant(riding)
                return
            w.move_dormant(riding)
            h0 = self.torso()
            n = ticks(h0)
        riding, awake = self._ride_along()
        for k in range(1, n + 1):
            s = k / n
            s = s * s * (3 - 2 * s)
            with w.lock:
                w.targets['torso_lift_joint'] = h0 + (h1 - h0) * s
                w.apply_targets(['torso_lift_joint'])
            w.step()
            if k % 4 == 0 or k == n:
                w.move_dormant(riding)
        w.step(int(0.3 / w.dt))
        w.move_dormant(riding)
        for c in awake:
            w.wake(c)

    def _ride_along(self) -> tuple[list, list]:
        """Containers held by the grippers: their contents ride along (dormant) during base/torso moves.

        Returns (held containers, those whose contents were awake: to wake again after the move)."""
        w = self.world
        out, awake = [], []
        for a in ('r', 'l'):
            name = w.held(a)
            if name and w.objects[name].kind in ('ingredient_bowl', 'mixing_bowl', 'cookie_sheet'):
                if w.sleep(name):
                    awake.append(name)
                out.append(name)
        return out, awake

    def _dormant_held(self) -> list:
        """Held containers whose contents are dormant: they are moved along with the container."""
        w = self.world
        held = {w.held(a) for a in ('r', 'l')} - {None}
        return sorted({pt.container for pt in w.particles if not pt.active and pt.container in held})

    def drive_base(self, x: float, y: float, yaw: float | None = None, speed: float | None = None) -> MotionResult:
        """Drive the base in a straight line to (x, y, yaw), stepping the physics (held objects follow)."""
        w = self.world
        speed = speed or float(w.cfg['robot']['base_speed_m_s'])
        x0, y0 = w.base_xy
        yaw0 = w.base_yaw
        yaw = yaw0 if yaw is None else yaw

        def ticks(x0: float, y0: float, yaw0: float) -> int:
            # smooth start and stop (carried bowls must not slosh): 1.5x the constant-speed time
            return max(1, int(math.ceil(1.5 * max(math.hypot(x - x0, y - y0) / speed, abs(yaw - yaw0) / 0.8) / w.dt)))
        n = ticks(x0, y0, yaw0)
        steps = 0
        if w.quiet(carrying=True):    # nothing moving, nothing held touches anything: kinematic, time passes
            riding = self._dormant_held()
            for k in range(1, n + 1):
                if self.canceled():
                    return MotionResult(False, 'canceled', steps)
                s = k / n
                s = s * s * (3 - 2 * s)
                w.set_base_pose(x0 + (x - x0) * s, y0 + (y - y0) * s, yaw0 + (yaw - yaw0) * s)
                w.follow_grasps()
                if riding and k % 5 == 0:
                    w.move_dormant(riding)
                w.tick_kinematic()
                steps += 1
                if w.constraints and w.held_in_contact():   # what it holds touches something: physics on
                    break
            else:
                w.move_dormant(riding)
                return MotionResult(True, '', steps)
            w.move_dormant(riding)
            (x0, y0), yaw0 = w.base_xy, w.base_yaw
            n = ticks(x0, y0, yaw0)
        # what is in a carried bowl or on a carried tray rides along without sloshing (the base is moved
        # kinematically, which would jolt loose grains): dormant, moved with its container, woken after
        riding, awake = self._ride_along()
        try:
            for k in range(1, n + 1):
                if self.canceled():
                    return MotionResult(False, 'canceled', steps)
                s = k / n
                s = s * s * (3 - 2 * s)
                w.set_base_pose(x0 + (x - x0) * s, y0 + (y - y0) * s, yaw0 + (yaw - yaw0) * s)
                w.step()
                steps += 1
                if riding and (k % 5 == 0 or k == n):
                    w.move_dormant(riding)
                if self.step_cb:
                    self.step_cb()
            w.step(int(0.2 / w.dt))   # let carried things settle
            w.move_dormant(riding)
        finally:
            for c in awake:
                w.wake(c)
        return MotionResult(True, '', steps)

    def go_home(self, arm: str) -> MotionResult:
        """Move ``arm`` to its configured home configuration."""
        return self.move_joints(arm, np.array(self.world.cfg['robot'][f'{arm}_arm_home'], float), plan=True)


__all__ = ['ARM_JOINTS', 'Motion', 'MotionResult', 'quat_from_axes', 'quat_matrix', 'slerp']
