"""PR2 arm kinematics with Pinocchio: forward kinematics and fast numerical IK for both arms.

Public API (stable, used by the world half)::

    kin = PR2Kinematics()                      # urdf_path=None -> example-robot-data PR2
    pos, quat_xyzw = kin.fk('right', q7, torso=0.0)          # tool frame in base_footprint
    res = kin.solve_ik('right', target_pos, target_quat_xyzw=None, q_seed=None, torso=0.0,
                       pos_tol=1e-3, rot_tol=1e-2)
    res.success, res.q (7,), res.pos_error_m, res.rot_error_rad, res.iterations, res.time_s
    kin.lower[arm], kin.upper[arm], kin.velocity_limits[arm]   # (7,) from the URDF
    kin.frame_pose(frame_name, joint_positions: dict) -> (pos, quat_xyzw)   # any frame, whole robot
    kin.arm_points(arm, q7, torso) -> (k, 3) positions of elbow, wrist, tool (for Cartesian steps)

Arm vectors ``q7`` follow ``robot_model.ARM_JOINTS[arm]`` (shoulder_pan ... wrist_roll); all poses
are in ``base_footprint`` (the robot base on the floor), quaternions are x, y, z, w.
The forearm and wrist roll joints are continuous: IK returns them wrapped to [-pi, pi].

IK method: each arm has a reduced Pinocchio model (torso + 7 arm joints, everything else locked)
with cached data. A solve is Levenberg-Marquardt on the SE(3) log error (Jlog6-corrected
Jacobian, damping that adapts to the error, joint-limit projection). Seeds, in order: the caller's
``q_seed``, then the nearest entries of a table of precomputed FK samples (pose-space nearest
neighbours, built once per arm from a fixed RNG, expressed relative to the torso so it holds for any
torso height), then random in-limit configurations. A seed is abandoned as soon as it stalls, so
restarts are cheap. Targets beyond the arm's reach are rejected before iterating.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import eigenpy
import numpy as np
import pinocchio as pin

from . import robot_model as rm

# weight of the rotation-matrix part in the seed-table distance (1 rad ~ 0.2 m)
_ROT_FEATURE_SCALE = 0.3
# table neighbours tried after the nearest one fails, before random restarts
_N_TABLE_SEEDS = 8


@dataclass
class IKResult:
    """Outcome of one IK solve."""

    success: bool
    q: np.ndarray
    pos_error_m: float
    rot_error_rad: float
    iterations: int
    time_s: float
    restarts: int = 0
    message: str = ''


def quat_xyzw_to_matrix(q) -> np.ndarray:
    """Rotation matrix of a unit quaternion (x, y, z, w)."""
    q = np.asarray(q, dtype=float)
    if q.shape != (4,):
        raise ValueError(f'quaternion must have 4 elements (x, y, z, w), got shape {q.shape}')
    n = np.linalg.norm(q)
    if not np.isfinite(n) or n < 1e-9:
        raise ValueError('quaternion has zero or non-finite norm')
    x, y, z, w = q / n
    return pin.Quaternion(w, x, y, z).toRotationMatrix()


def matrix_to_quat_xyzw(R) -> np.ndarray:
    """Unit quaternion (x, y, z, w) of a rotation matrix."""
    c = pin.Quaternion(np.asarray(R, dtype=float)).coeffs()  # pinocchio coeffs are x, y, z, w
    return np.array(c, dtype=float)


def wrap_angle(a):
    """Wrap angle(s) to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi


@dataclass
class _Arm:
    name: str
    model: pin.Model
    data: pin.Data
    fid: int
    joint_names: tuple
    lower: np.ndarray
    upper: np.ndarray
    continuous: np.ndarray
    vel: np.ndarray
    # index in the reduced q vector of each arm joint (first of cos/sin for continuous joints)
    q_index: list
    torso_index: int
    point_fids: list
    shoulder_offset: np.ndarray   # shoulder pan origin at torso = 0, base_footprint
    reach_tool: float
    reach_wrist: float
    tool_offset: float
    qbuf: np.ndarray = field(default=None)
    lo_proj: np.ndarray = field(default=None)
    hi_proj: np.ndarray = field(default=None)
    feat_pose: np.ndarray = field(default=None)
    feat_pose_sq: np.ndarray = field(default=None)
    feat_pos_sq: np.ndarray = field(default=None)
    table_q: np.ndarray = field(default=None)
    table_p: np.ndarray = field(default=None)
    table_R: np.ndarray = field(default=None)


class PR2Kinematics:
    """Forward and inverse kinematics of the PR2 arms (Pinocchio)."""

    def __init__(self, urdf_path: str | Path | None = None, seed_table_size: int = 10000,
                 table_seed: int = 20261213):
        """Build the full model and one reduced model per arm (cheap: ~0.1 s)."""
        self.urdf_path = Path(urdf_path) if urdf_path is not None else rm.pr2_urdf_path()
        if not self.urdf_path.is_file():
            raise FileNotFoundError(f'URDF not found: {self.urdf_path}')
        self.full_model = pin.buildModelFromUrdf(str(self.urdf_path))
        self.full_data = self.full_model.createData()
        self._arms: dict[str, _Arm] = {}
        self._rng = np.random.default_rng(table_seed + 1)
        self.lower: dict[str, np.ndarray] = {}
        self.upper: dict[str, np.ndarray] = {}
        self.velocity_limits: dict[str, np.ndarray] = {}
        for arm in ('right', 'left'):
            a = self._build_arm(arm)
            self._arms[arm] = a
            self.lower[arm] = a.lower.copy()
            self.upper[arm] = a.upper.copy()
            self.velocity_limits[arm] = a.vel.copy()
            self._build_table(a, seed_table_size, np.random.default_rng(table_seed))
        self.torso_limits = rm.joint_limits([rm.TORSO_JOINT])
        self.torso_velocity_limit = float(rm.velocity_limits([rm.TORSO_JOINT])[0])

    # ------------------------------------------------------------------ model set-up
    def _build_arm(self, arm: str) -> _Arm:
        full = self.full_model
        names = rm.ARM_JOINTS[arm]
        keep = set(names) | {rm.TORSO_JOINT}
        lock = [full.getJointId(n) for n in full.names[1:] if n not in keep]
        model = pin.buildReducedModel(full, lock, pin.neutral(full))
        data = model.createData()
        fid = model.getFrameId(rm.TOOL_LINKS[arm])
        q_index = []
        cont = []
        for n in names:
            jid = model.getJointId(n)
            j = model.joints[jid]
            q_index.append(j.idx_q)
            cont.append(j.nq == 2)
        torso_index = model.joints[model.getJointId(rm.TORSO_JOINT)].idx_q
        lo, hi = rm.joint_limits(names)
        pfx = arm[0] + '_'
        point_fids = [model.getFrameId(pfx + 'elbow_flex_link'),
                      model.getFrameId(pfx + 'wrist_flex_link'),
                      fid]
        a = _Arm(name=arm, model=model, data=data, fid=fid, joint_names=names, lower=lo,
                 upper=hi, continuous=np.array(cont), vel=rm.velocity_limits(names),
                 q_index=q_index, torso_index=torso_index, point_fids=point_fids,
                 shoulder_offset=np.zeros(3), reach_tool=0.0, reach_wrist=0.0, tool_offset=0.0)
        a.qbuf = pin.neutral(model)
        a.lo_proj = np.where(a.continuous, -np.inf, a.lower)
        a.hi_proj = np.where(a.continuous, np.inf, a.upper)
        # reach bounds from the model geometry (upper bounds, small margin)
        q0 = np.zeros(7)
        self._set_q(a, q0, 0.0)
        pin.framesForwardKinematics(model, data, a.qbuf)
        sh = data.oMi[model.getJointId(names[0])].translation.copy()
        wrist = data.oMf[point_fids[1]].translation
        tool = data.oMf[fid].translation
        a.shoulder_offset = sh
        a.tool_offset = float(np.linalg.norm(tool - wrist))
        a.reach_wrist = float(np.linalg.norm(wrist - sh)) + 1e-3
        a.reach_tool = a.reach_wrist + a.tool_offset + 1e-3
        return a

    def _build_table(self, a: _Arm, n: int, rng: np.random.Generator) -> None:
        qs = rng.uniform(a.lower, a.upper, size=(n, 7))
        ps = np.empty((n, 3))
        Rs = np.empty((n, 9))
        for i in range(n):
            M = self._fk_se3(a, qs[i], 0.0)
            ps[i] = M.translation
            Rs[i] = M.rotation.reshape(-1)
        a.table_q, a.table_p, a.table_R = qs, ps, Rs
        a.feat_pose = np.hstack([ps, _ROT_FEATURE_SCALE * Rs])
        a.feat_pose_sq = np.einsum('ij,ij->i', a.feat_pose, a.feat_pose)
        a.feat_pos_sq = np.einsum('ij,ij->i', ps, ps)

    def arm(self, arm: str) -> _Arm:
        """Internal per-arm model (reduced Pinocchio model and limits)."""
        return self._arms[rm.arm_name(arm)]

    @staticmethod
    def _set_q(a: _Arm, q, torso: float) -> np.ndarray:
        qb = a.qbuf
        qb[a.torso_index] = torso
        for k, (i, c) in enumerate(zip(a.q_index, a.continuous)):
            if c:
                qb[i] = math.cos(q[k])
                qb[i + 1] = math.sin(q[k])
            else:
                qb[i] = q[k]
        return qb

    def _fk_se3(self, a: _Arm, q, torso: float) -> pin.SE3:
        qb = self._set_q(a, q, torso)
        pin.framesForwardKinematics(a.model, a.data, qb)
        return a.data.oMf[a.fid]

    # ------------------------------------------------------------------ public FK
    def _check_q(self, a: _Arm, q_arm) -> np.ndarray:
        q = np.asarray(q_arm, dtype=float).reshape(-1)
        if q.shape != (7,):
            raise ValueError(f'{a.name} arm configuration must have 7 values, got {q.shape[0]}')
        if not np.all(np.isfinite(q)):
            raise ValueError('arm configuration has non-finite values')
        return q

    def fk(self, arm: str, q_arm, torso: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """Tool-frame pose (position (3,), quaternion xyzw (4,)) in base_footprint."""
        a = self.arm(arm)
        q = self._check_q(a, q_arm)
        M = self._fk_se3(a, q, float(torso))
        return M.translation.copy(), matrix_to_quat_xyzw(M.rotation)

    def fk_matrix(self, arm: str, q_arm, torso: float = 0.0) -> np.ndarray:
        """Tool-frame pose as a 4x4 homogeneous matrix in base_footprint."""
        a = self.arm(arm)
        M = self._fk_se3(a, self._check_q(a, q_arm), float(torso))
        return M.homogeneous.copy()

    def arm_points(self, arm: str, q_arm, torso: float = 0.0) -> np.ndarray:
        """Positions (3, 3) of the elbow, wrist and tool frames in base_footprint."""
        a = self.arm(arm)
        qb = self._set_q(a, q_arm, float(torso))
        pin.framesForwardKinematics(a.model, a.data, qb)
        return np.array([a.data.oMf[f].translation for f in a.point_fids])

    def frame_pose(self, frame: str, joint_positions: dict | None = None
                   ) -> tuple[np.ndarray, np.ndarray]:
        """Pose of any URDF frame in base_footprint for the given joint values (others 0)."""
        m, d = self.full_model, self.full_data
        if not m.existFrame(frame):
            raise ValueError(f'unknown frame {frame!r}')
        q = pin.neutral(m)
        for name, val in (joint_positions or {}).items():
            if not m.existJointName(name):
                raise ValueError(f'unknown joint {name!r}')
            j = m.joints[m.getJointId(name)]
            if j.nq == 2:
                q[j.idx_q] = math.cos(val)
                q[j.idx_q + 1] = math.sin(val)
            else:
                q[j.idx_q] = val
        pin.framesForwardKinematics(m, d, q)
        M = d.oMf[m.getFrameId(frame)]
        return M.translation.copy(), matrix_to_quat_xyzw(M.rotation)

    def within_limits(self, arm: str, q_arm, tol: float = 1e-9) -> bool:
        """True when every non-continuous joint of q_arm is inside its URDF limits."""
        a = self.arm(arm)
        q = np.asarray(q_arm, dtype=float)
        ok = (q >= a.lower - tol) & (q <= a.upper + tol)
        return bool(np.all(ok | a.continuous))

    def random_configuration(self, arm: str, rng: np.random.Generator) -> np.ndarray:
        """A uniformly random in-limit arm configuration."""
        a = self.arm(arm)
        return rng.uniform(a.lower, a.upper)

    # ------------------------------------------------------------------ IK
    def _seed_distances(self, a: _Arm, p: np.ndarray, R: np.ndarray | None) -> np.ndarray:
        if R is None:
            return a.feat_pos_sq - 2.0 * (a.table_p @ p)
        x = np.concatenate([p, _ROT_FEATURE_SCALE * R.reshape(-1)])
        return a.feat_pose_sq - 2.0 * (a.feat_pose @ x)

    def _nearest_seeds(self, a: _Arm, p: np.ndarray, R: np.ndarray | None, k: int) -> np.ndarray:
        """The k table configurations whose tool pose is nearest the target (best first)."""
        d = self._seed_distances(a, p, R)
        k = min(k, d.shape[0])
        idx = np.argpartition(d, k - 1)[:k]
        idx = idx[np.argsort(d[idx])]
        return a.table_q[idx]

    def solve_ik(self, arm: str, target_pos, target_quat_xyzw=None, q_seed=None,
                 torso: float = 0.0, pos_tol: float = 1e-3, rot_tol: float = 1e-2,
                 max_restarts: int = 24, max_iter_per_seed: int = 40,
                 timeout_s: float = 0.05) -> IKResult:
        """Joint values placing the tool frame at the target (orientation optional).

        Tries ``q_seed`` first, then up to ``max_restarts`` other seeds (seed table, random)
        until ``timeout_s``; ``max_restarts=0`` with a ``q_seed`` gives a purely local solve."""
        t0 = time.perf_counter()
        a = self.arm(arm)
        p = np.asarray(target_pos, dtype=float).reshape(-1)
        if p.shape != (3,) or not np.all(np.isfinite(p)):
            raise ValueError('target_pos must be 3 finite numbers (m, base_footprint)')
        R = None if target_quat_xyzw is None else quat_xyzw_to_matrix(target_quat_xyzw)
        torso = float(torso)
        tlo, thi = self.torso_limits
        if not (tlo[0] - 1e-9 <= torso <= thi[0] + 1e-9):
            raise ValueError(f'torso {torso} m outside [{tlo[0]}, {thi[0]}]')
        seeds: list[np.ndarray] = []
        if q_seed is not None:
            qs = self._check_q(a, q_seed).copy()
            qs = np.where(a.continuous, wrap_angle(qs), np.clip(qs, a.lower, a.upper))
            seeds.append(qs)
        shoulder = a.shoulder_offset + np.array([0.0, 0.0, torso])
        # reachability pre-check (geometric upper bounds of the reach)
        if R is not None:
            wrist = p - a.tool_offset * R[:, 0]
            if np.linalg.norm(wrist - shoulder) > a.reach_wrist:
                return self._fail(a, seeds, t0, 'target beyond the arm reach (wrist centre)')
        elif np.linalg.norm(p - shoulder) > a.reach_tool:
            return self._fail(a, seeds, t0, 'target beyond the arm reach')
        p_table = p - np.array([0.0, 0.0, torso])
        target = pin.SE3(R if R is not None else np.eye(3), p)
        use_rot = R is not None
        best = None
        iters = 0
        attempt = 0
        for q0 in self._seed_sequence(a, seeds, p_table, R, max_restarts):
            attempt += 1
            q, pe, re, it, ok = self._lm(a, q0, target, use_rot, torso, pos_tol, rot_tol,
                                         max_iter_per_seed)
            iters += it
            if ok:
                return IKResult(True, q, pe, re, iters, time.perf_counter() - t0,
                                restarts=attempt - 1, message='converged')
            if best is None or pe + 0.1 * re < best[1] + 0.1 * best[2]:
                best = (q, pe, re)
            if time.perf_counter() - t0 > timeout_s:
                break
        q, pe, re = best
        return IKResult(False, q, pe, re, iters, time.perf_counter() - t0, restarts=attempt - 1,
                        message='no solution within tolerance (unreachable or joint limits)')

    def _seed_sequence(self, a: _Arm, given: list, p_table: np.ndarray, R, max_restarts: int):
        """Seeds: caller's, nearest table entry, next nearest table entries, then random.

        With a caller seed and max_restarts == 0 only the caller's seed is tried (local IK:
        the answer stays on the seed's branch, e.g. for Cartesian waypoints)."""
        yield from given
        if given and max_restarts <= 0:
            return
        d = self._seed_distances(a, p_table, R)
        first = int(np.argmin(d))
        yield a.table_q[first]
        k = min(_N_TABLE_SEEDS, d.shape[0])
        idx = np.argpartition(d, k - 1)[:k]
        idx = idx[np.argsort(d[idx])]
        n = 1
        for i in idx:
            if i != first and n < max_restarts:
                n += 1
                yield a.table_q[i]
        while n < max_restarts:
            n += 1
            yield self._rng.uniform(a.lower, a.upper)

    def _fail(self, a: _Arm, seeds, t0: float, msg: str) -> IKResult:
        q = seeds[0] if seeds else 0.5 * (a.lower + a.upper)
        return IKResult(False, np.asarray(q, dtype=float), float('inf'), float('inf'), 0,
                        time.perf_counter() - t0, 0, msg)

    def _lm(self, a: _Arm, q0: np.ndarray, target: pin.SE3, use_rot: bool, torso: float,
            pos_tol: float, rot_tol: float, max_iter: int):
        """One Levenberg-Marquardt descent from q0; returns (q, pos_err, rot_err, iters, ok).

        Error: SE(3) log of tool^-1 * target in the tool frame (rotation weighted by 0.5), with the
        Jlog6-corrected Jacobian; damping 0.5*|e|^2 + 1e-4 (large far away, ~Gauss-Newton near
        the solution); step norm capped at 0.6 rad; limits by projection; continuous joints
        wrapped; joints a step would push past a limit are frozen for that step (active set) and
        the rest re-solved. Stops when the weighted error has not dropped by 2% for 3 iterations.
        """
        model, data, fid = a.model, a.data, a.fid
        lo, hi = a.lo_proj, a.hi_proj
        i0, i1, i2, i3, i4, i5, i6 = a.q_index
        qb = a.qbuf
        qb[a.torso_index] = torso
        q = np.array(q0, dtype=float)
        tp = target.translation
        W = _W_ROT
        prev = np.inf
        stall = 0
        pe = re = np.inf
        it = 0
        for it in range(1, max_iter + 1):
            qb[i0] = q[0]
            qb[i1] = q[1]
            qb[i2] = q[2]
            qb[i3] = q[3]
            qb[i4] = math.cos(q[4])
            qb[i4 + 1] = math.sin(q[4])
            qb[i5] = q[5]
            qb[i6] = math.cos(q[6])
            qb[i6 + 1] = math.sin(q[6])
            pin.computeJointJacobians(model, data, qb)
            pin.updateFramePlacement(model, data, fid)
            M = data.oMf[fid]
            dp = tp - M.translation
            pe = math.sqrt(dp @ dp)
            if use_rot:
                iMd = M.actInv(target)
                err = pin.log6(iMd).vector
                re = math.sqrt(err[3] * err[3] + err[4] * err[4] + err[5] * err[5])
                if pe <= pos_tol and re <= rot_tol:
                    return q, pe, re, it, True
                J = pin.Jlog6(iMd.inverse()) @ pin.getFrameJacobian(model, data, fid, _LOCAL)[:, 1:]
                J *= W
                err *= W[:, 0]
                e2 = err @ err
                A = J @ J.T
                A += (0.5 * e2 + 1e-4) * _I6
            else:
                re = 0.0
                if pe <= pos_tol:
                    return q, pe, re, it, True
                J = pin.getFrameJacobian(model, data, fid, _LWA)[:3, 1:]
                err = dp
                e2 = err @ err
                A = J @ J.T
                A += (0.5 * e2 + 1e-4) * _I3
            dq = J.T @ eigenpy.LDLT(A).solve(err)
            qn = q + dq
            blocked = (qn < lo) | (qn > hi)
            if blocked.any():
                # active set: joints pushed past a limit are frozen and the others re-solve
                J[:, blocked] = 0.0
                A = J @ J.T
                A += (0.5 * e2 + 1e-4) * (_I6 if use_rot else _I3)
                dq = J.T @ eigenpy.LDLT(A).solve(err)
            n = math.sqrt(dq @ dq)
            if n > 0.6:
                dq *= 0.6 / n
            q += dq
            np.minimum(np.maximum(q, lo, out=q), hi, out=q)
            q[4] = (q[4] + math.pi) % _TWO_PI - math.pi
            q[6] = (q[6] + math.pi) % _TWO_PI - math.pi
            if e2 > 0.98 * prev:
                stall += 1
                if stall >= 3:
                    break
            else:
                stall = 0
                prev = e2
        # error of the final q (the loop updated q after its last evaluation)
        M = self._fk_se3(a, q, torso)
        pe = float(np.linalg.norm(tp - M.translation))
        re = float(np.linalg.norm(pin.log3(M.rotation.T @ target.rotation))) if use_rot else 0.0
        ok = pe <= pos_tol and (re <= rot_tol or not use_rot)
        return q, pe, re, it, ok


_LOCAL = pin.LOCAL
_LWA = pin.LOCAL_WORLD_ALIGNED
_TWO_PI = 2.0 * math.pi
_I6 = np.eye(6)
_I3 = np.eye(3)
_W_ROT = np.array([[1.0], [1.0], [1.0], [0.5], [0.5], [0.5]])
