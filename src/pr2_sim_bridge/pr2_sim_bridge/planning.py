"""Collision-free joint-space planning for one PR2 arm with OMPL (RRTConnect by default).

Public API (stable, used by the world half)::

    kin = PR2Kinematics(); checker = CollisionChecker(obstacles=[...])
    planner = ArmPlanner(kin, checker, planner='RRTConnect')
    res = planner.plan('right', q_start, q_goal, timeout_s=1.0)
    res.success, res.path (N, 7), res.plan_time_s, res.simplify_time_s, res.status,
    res.verified (re-checked at 1 cm / 1 degree, zero margin), res.n_checks
    planner.plan_to_pose('right', q_start, pos, quat_xyzw, torso=...) -> PlanResult (IK + plan)

The state space is the arm's 7 joints inside their URDF limits (continuous joints bounded to
[-pi, pi]; paths never wrap). How a query is answered, cheapest first:

1. the straight joint-space segment start -> goal, if it is collision free (checked at the final
   1 cm / 1 degree resolution), is the answer;
2. otherwise OMPL (``planner``: RRTConnect, RRT, RRTstar, InformedRRTstar, AORRTC ...) plans with
   the checker as validity callback and a Python motion validator that samples each edge so no
   arm point moves more than ``edge_step_m`` (2 cm) and no joint more than ``edge_step_rad``
   (3 degrees) between checks, in bisection order so collisions are found early;
3. the path is shortcut within a time budget (greedy farthest-visible vertex, then random
   shortcuts between points on the path, each kept only if collision free at the same
   resolution);
4. the final path is re-checked at 1 cm / 1 degree (``verify_step_m`` / ``verify_step_rad``);
   only a verified path is returned as success. If the re-check fails, the query is planned
   again with edges checked at the fine resolution (slower, but verified by construction);
5. with a ``second_checker`` (coal on Pinocchio's meshes, :mod:`coal_check`), the path is
   checked again by that independent library; a path it rejects is replanned, and a query
   whose paths it keeps rejecting fails (``second_check``, ``second_rejections`` tell).
``margin_m`` > 0 additionally keeps every planned configuration that far from world obstacles
(the planner asks the checker for obstacle copies grown by the margin, so this costs no more
than a zero-margin check; grown meshes are approximate), except for queries whose start or
goal is already closer (grasps), which are planned with zero margin; re-checks use zero margin.
``baseline=True`` gives the plain set-up (no straight-line shortcut, OMPL's discrete motion
validator at 1 degree of joint-space distance, OMPL's own ``simplifySolution``) for comparison;
its paths are re-checked but returned even when the re-check fails (``verified`` tells).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from . import robot_model as rm

PLANNERS = ('RRTConnect', 'RRT', 'RRTstar', 'InformedRRTstar', 'SORRTstar', 'AORRTC')
_PLANNERS = PLANNERS

if hasattr(ou, 'setLogLevel'):  # OMPL prints info lines per solve otherwise
    ou.setLogLevel(ou.LogLevel.LOG_WARN)


@dataclass
class PlanResult:
    """Outcome of one planning query."""

    success: bool
    path: np.ndarray
    plan_time_s: float
    simplify_time_s: float
    status: str
    verified: bool = False
    verify_time_s: float = 0.0
    n_checks: int = 0
    method: str = ''
    message: str = ''
    second_check: str = ''          # 'passed', 'rejected' or '' (no second checker)
    second_check_time_s: float = 0.0
    second_rejections: int = 0      # paths the second checker rejected before this one

    @property
    def total_time_s(self) -> float:
        """Planning plus simplification time."""
        return self.plan_time_s + self.simplify_time_s


class _EdgeValidator(ob.MotionValidator):
    """OMPL motion validator that checks edges with CollisionChecker.segment_is_valid."""

    def __init__(self, si, owner: 'ArmPlanner'):
        super().__init__(si)
        self._owner = owner

    def checkMotion(self, s1, s2, *args):  # noqa: N802 (OMPL name)
        o = self._owner
        return o._segment_ok(_to_np(s1), _to_np(s2))


def _to_np(state) -> np.ndarray:
    return np.array([state[0], state[1], state[2], state[3], state[4], state[5], state[6]])


@dataclass
class _Query:
    arm: str
    margin: float
    step_m: float
    step_rad: float


class ArmPlanner:
    """Joint-space planner for one PR2 arm at a time (OMPL + CollisionChecker)."""

    def __init__(self, kin, checker, planner: str = 'RRTConnect', edge_step_m: float = 0.02,
                 edge_step_rad: float = math.radians(3.0),
                 simplify_budget_s: float = 0.03, verify_step_m: float = 0.01,
                 verify_step_rad: float = math.radians(1.0), planner_range: float = 0.0,
                 margin_m: float = 0.0, seed: int | None = None, second_checker=None,
                 second_check_retries: int = 2):
        """Configure the planner; nothing is allocated until the first query.

        ``second_checker`` (e.g. :class:`coal_check.CoalChecker`) re-checks every path the
        first checker accepted, on the first checker's scene; a path it finds colliding is
        planned again (``second_check_retries`` times) and otherwise not returned."""
        if planner not in _PLANNERS:
            raise ValueError(f'unknown planner {planner!r}; choose one of {_PLANNERS}')
        if edge_step_m <= 0 or edge_step_rad <= 0 or verify_step_m <= 0 or verify_step_rad <= 0:
            raise ValueError('step sizes must be > 0')
        self.kin = kin
        self.checker = checker
        self.planner_name = planner
        if margin_m < 0:
            raise ValueError('margin_m must be >= 0')
        self.margin_m = float(margin_m)
        if self.margin_m > 0 and hasattr(checker, 'set_inflation_margin'):
            checker.set_inflation_margin(self.margin_m)  # margin checks at zero-margin cost
        self.edge_step_m = float(edge_step_m)
        self.edge_step_rad = float(edge_step_rad)
        self.simplify_budget_s = float(simplify_budget_s)
        self.verify_step_m = float(verify_step_m)
        self.verify_step_rad = float(verify_step_rad)
        self.planner_range = float(planner_range)
        self._rng = np.random.default_rng(seed)
        if seed is not None and hasattr(ou, 'RNG') and hasattr(ou.RNG, 'setSeed'):
            try:
                ou.RNG.setSeed(int(seed) + 1)  # OMPL rejects seed 0
            except Exception:  # noqa: BLE001 - seeding is best effort (only once per process)
                pass
        self._q: _Query | None = None
        self.second_checker = second_checker
        self.second_check_retries = int(second_check_retries)

    # ------------------------------------------------------------------ helpers
    def _valid(self, q: np.ndarray) -> bool:
        return self.checker.is_valid(self._q.arm, q, self._q.margin)

    def _segment_ok(self, qa: np.ndarray, qb: np.ndarray) -> bool:
        q = self._q
        return self.checker.segment_is_valid(q.arm, qa, qb, q.step_m, q.step_rad, q.margin)

    def _make_setup(self, arm: str, baseline: bool):
        lo, hi = self.kin.lower[arm], self.kin.upper[arm]
        space = ob.RealVectorStateSpace(7)
        bounds = ob.RealVectorBounds(7)
        for i in range(7):
            bounds.setLow(i, float(lo[i]))
            bounds.setHigh(i, float(hi[i]))
        space.setBounds(bounds)
        ss = og.SimpleSetup(space)
        ss.setStateValidityChecker(lambda s: self._valid(_to_np(s)))
        si = ss.getSpaceInformation()
        if baseline:
            # OMPL's discrete motion validator: resolution is a fraction of the space extent
            si.setStateValidityCheckingResolution(
                self.verify_step_rad / space.getMaximumExtent())
        else:
            self._mv = _EdgeValidator(si, self)
            si.setMotionValidator(self._mv)
        planner = getattr(og, self.planner_name)(si)
        if self.planner_range > 0 and hasattr(planner, 'setRange'):
            planner.setRange(self.planner_range)
        ss.setPlanner(planner)
        return space, ss

    @staticmethod
    def _state(space, q):
        s = space.allocState()
        for i in range(7):
            s[i] = float(q[i])
        return s

    # ------------------------------------------------------------------ main entry
    def plan(self, arm: str, q_start, q_goal, timeout_s: float = 1.0,
             baseline: bool = False) -> PlanResult:
        """Collision-free path (N, 7) from q_start to q_goal for one arm.

        Continuous joints (forearm and wrist roll) may be given with any value: the query is
        planned with them wrapped to [-pi, pi] and the path is shifted back so it starts exactly
        at q_start; it then ends at q_goal modulo 2 pi for those joints (exactly when q_goal
        and q_start are in the same turn).
        """
        arm = rm.arm_name(arm)
        qs = np.asarray(q_start, dtype=float).reshape(-1)
        qg = np.asarray(q_goal, dtype=float).reshape(-1)
        if qs.shape != (7,) or qg.shape != (7,):
            raise ValueError('q_start and q_goal must have 7 values')
        if not (np.all(np.isfinite(qs)) and np.all(np.isfinite(qg))):
            raise ValueError('q_start and q_goal must be finite')
        cont = self.kin.arm(arm).continuous
        offs = np.where(cont, qs - _wrap(qs), 0.0)
        if np.any(offs != 0.0) or np.any(cont & (np.abs(qg) > math.pi)):
            res = self._plan(arm, qs - offs, np.where(cont, _wrap(qg - offs), qg), timeout_s,
                             baseline)
            if len(res.path):
                res.path = res.path + offs
            return res
        return self._plan(arm, qs, qg, timeout_s, baseline)

    def _plan(self, arm: str, qs: np.ndarray, qg: np.ndarray, timeout_s: float,
              baseline: bool) -> PlanResult:
        res = self._plan_first(arm, qs, qg, timeout_s, baseline)
        if self.second_checker is None or baseline or not res.success:
            return res
        self.second_checker.sync(self.checker.scene())
        rejections, spent = 0, 0.0
        while True:
            t0 = time.perf_counter()
            hits = self.second_checker.path_collisions(arm, res.path)
            spent += time.perf_counter() - t0
            res.second_check_time_s = spent
            res.second_rejections = rejections
            if not hits:
                res.second_check = 'passed'
                return res
            rejections += 1
            what = ', '.join(f'{c.link}-{c.other}' for c in hits[0].contacts[:3])
            if rejections > self.second_check_retries:
                res.success = False
                res.second_check = 'rejected'
                res.second_rejections = rejections
                res.message = (f'the second collision checker found a collision ({what}) '
                               f'on {rejections} planned paths')
                return res
            fine = _Query(arm, 0.0, self.verify_step_m, self.verify_step_rad)
            again = self._plan_ompl(arm, qs, qg, timeout_s, fine, baseline=False,
                                    n0=self.checker.n_checks)
            again.plan_time_s += res.plan_time_s
            again.simplify_time_s += res.simplify_time_s
            again.method += f' (replanned: the second checker found {what})'
            if not again.success:
                again.second_check, again.second_rejections = 'rejected', rejections
                again.second_check_time_s = spent
                return again
            res = again

    def _plan_first(self, arm: str, qs: np.ndarray, qg: np.ndarray, timeout_s: float,
                    baseline: bool) -> PlanResult:
        if timeout_s <= 0:
            raise ValueError('timeout_s must be > 0')
        n0 = self.checker.n_checks
        empty = np.empty((0, 7))
        fine = _Query(arm, 0.0, self.verify_step_m, self.verify_step_rad)
        self._q = fine
        for name, q in (('start', qs), ('goal', qg)):
            if not self.kin.within_limits(arm, q):
                return PlanResult(False, empty, 0.0, 0.0, f'Invalid {name} state',
                                  message=f'{name} outside joint limits')
            if not self._valid(q):
                hits = self.checker.collisions(arm, q, 0.0)
                what = ', '.join(f'{c.link}-{c.other}' for c in hits[:3]) or 'limits'
                return PlanResult(False, empty, 0.0, 0.0, f'Invalid {name} state',
                                  message=f'{name} in collision: {what}')
        if baseline:
            return self._plan_ompl(arm, qs, qg, timeout_s, fine, baseline=True, n0=n0)
        t0 = time.perf_counter()
        margin = self.margin_m
        if margin > 0:
            self._q = _Query(arm, margin, self.edge_step_m, self.edge_step_rad)
            if not (self._valid(qs) and self._valid(qg)):
                margin = 0.0  # start or goal (e.g. a grasp) is closer than the margin
        coarse = _Query(arm, margin, self.edge_step_m, self.edge_step_rad)
        fine = _Query(arm, margin, self.verify_step_m, self.verify_step_rad)
        self._q = fine
        if self._segment_ok(qs, qg):
            dt = time.perf_counter() - t0
            return PlanResult(True, np.vstack([qs, qg]), dt, 0.0, 'Exact solution',
                              verified=True, n_checks=self.checker.n_checks - n0,
                              method='straight line')
        t_line = time.perf_counter() - t0
        res = self._plan_ompl(arm, qs, qg, timeout_s, coarse, baseline=False, n0=n0)
        res.plan_time_s += t_line
        if res.status == 'Exact solution' and not res.verified:
            again = self._plan_ompl(arm, qs, qg, timeout_s, fine, baseline=False, n0=n0)
            again.plan_time_s += res.plan_time_s
            again.simplify_time_s += res.simplify_time_s
            again.method += ' (replanned at the fine resolution after a failed re-check)'
            return again
        return res

    def _plan_ompl(self, arm, qs, qg, timeout_s, q: _Query, baseline: bool, n0: int
                   ) -> PlanResult:
        self._q = q
        space, ss = self._make_setup(arm, baseline)
        ss.setStartAndGoalStates(self._state(space, qs), self._state(space, qg))
        t0 = time.perf_counter()
        status = ss.solve(float(timeout_s))
        plan_time = time.perf_counter() - t0
        status_s = str(status)
        if status_s != 'Exact solution':
            return PlanResult(False, np.empty((0, 7)), plan_time, 0.0, status_s,
                              n_checks=self.checker.n_checks - n0,
                              method='baseline' if baseline else 'ompl',
                              message='no path found within the timeout')
        t1 = time.perf_counter()
        if baseline:
            ss.simplifySolution()
            path = self._path_array(ss.getSolutionPath())
        else:
            path = self._path_array(ss.getSolutionPath())
            path = self.shortcut(path, self.simplify_budget_s)
        simplify_time = time.perf_counter() - t1
        self._q = _Query(arm, 0.0, self.verify_step_m, self.verify_step_rad)
        t2 = time.perf_counter()
        verified = self.checker.path_is_valid(arm, path, self.verify_step_m,
                                              self.verify_step_rad, 0.0)
        return PlanResult(verified or baseline, path, plan_time, simplify_time, status_s,
                          verified=verified, verify_time_s=time.perf_counter() - t2,
                          n_checks=self.checker.n_checks - n0,
                          method='baseline' if baseline else 'ompl',
                          message='' if verified else 'path failed the fine re-check')

    @staticmethod
    def _path_array(path) -> np.ndarray:
        return np.array([_to_np(path.getState(i)) for i in range(path.getStateCount())])

    # ------------------------------------------------------------------ simplification
    def shortcut(self, path: np.ndarray, budget_s: float) -> np.ndarray:
        """Shorten a valid path within a time budget; every kept edge is collision free."""
        t_end = time.perf_counter() + budget_s
        path = np.asarray(path, dtype=float)
        # greedy: from each kept vertex jump to the farthest vertex it can see
        out = [path[0]]
        i = 0
        n = len(path)
        while i < n - 1:
            j = n - 1
            while j > i + 1:
                if time.perf_counter() > t_end:
                    j = i + 1
                    break
                if self._segment_ok(path[i], path[j]):
                    break
                j -= 1
            out.append(path[j])
            i = j
        path = np.array(out)
        # random shortcuts between points anywhere on the path
        fails = 0
        while time.perf_counter() < t_end and len(path) > 2 and fails < 12:
            seg_len = np.linalg.norm(np.diff(path, axis=0), axis=1)
            cum = np.concatenate([[0.0], np.cumsum(seg_len)])
            total = cum[-1]
            if total <= 1e-9:
                break
            a, b = np.sort(self._rng.uniform(0.0, total, 2))
            ia = int(np.searchsorted(cum, a, side='right') - 1)
            ib = int(np.searchsorted(cum, b, side='right') - 1)
            if ib <= ia:
                fails += 1
                continue
            pa = path[ia] + (path[ia + 1] - path[ia]) * ((a - cum[ia]) / max(seg_len[ia], 1e-12))
            pb_ = path[ib] + (path[ib + 1] - path[ib]) * ((b - cum[ib]) / max(seg_len[ib], 1e-12))
            old = (np.linalg.norm(pa - path[ia + 1]) + (cum[ib] - cum[ia + 1])
                   + np.linalg.norm(pb_ - path[ib]))
            if np.linalg.norm(pb_ - pa) >= old - 1e-6:
                fails += 1
                continue
            if self._segment_ok(pa, pb_):
                path = np.vstack([path[:ia + 1], pa, pb_, path[ib + 1:]])
                fails = 0
            else:
                fails += 1
        # drop vertices that became collinear-redundant
        return _dedupe(path)

    # ------------------------------------------------------------------ convenience
    def plan_to_pose(self, arm: str, q_start, target_pos, target_quat_xyzw=None,
                     torso: float = 0.0, timeout_s: float = 1.0, ik_attempts: int = 5
                     ) -> PlanResult:
        """Solve IK for a collision-free goal near q_start, then plan to it."""
        arm = rm.arm_name(arm)
        seed = np.asarray(q_start, dtype=float)
        last = 'IK failed'
        self._q = _Query(arm, 0.0, self.verify_step_m, self.verify_step_rad)
        for k in range(ik_attempts):
            ik = self.kin.solve_ik(arm, target_pos, target_quat_xyzw, q_seed=seed, torso=torso)
            if not ik.success:
                last = f'IK failed: {ik.message}'
                seed = self.kin.random_configuration(arm, self._rng)
                continue
            if self._valid(ik.q):
                return self.plan(arm, q_start, ik.q, timeout_s)
            last = 'every IK solution found is in collision'
            seed = self.kin.random_configuration(arm, self._rng)
        return PlanResult(False, np.empty((0, 7)), 0.0, 0.0, 'Invalid goal state', message=last)


def _wrap(q: np.ndarray) -> np.ndarray:
    return (np.asarray(q, dtype=float) + math.pi) % (2.0 * math.pi) - math.pi


def _dedupe(path: np.ndarray) -> np.ndarray:
    keep = [path[0]]
    for q in path[1:]:
        if np.linalg.norm(q - keep[-1]) > 1e-9:
            keep.append(q)
    if len(keep) == 1:
        keep.append(path[-1])
    return np.array(keep)
