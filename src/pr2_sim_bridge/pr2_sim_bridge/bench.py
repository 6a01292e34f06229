"""``pr2-bench``: measurements of the motion stack (IK, planning) and, via sim_bench, the world.

Usage::

    pr2-bench ik   [--n 500] [--seed 0] [--arm right] [--json] [--no-baseline]
    pr2-bench plan [--n 50]  [--seed 0] [--timeout 1.0] [--planner RRTConnect] [--json]
                   [--no-baseline] [--baseline-n N]
    pr2-bench sim  [...]     # delegated to pr2_sim_bridge.sim_bench (world half)
    pr2-bench tf   [--seconds 20] [--json]   # bridge CPU per second with and without /tf (node_bench)
    pr2-bench rtf  [--recipes ...] [--json]  # real-time factor of motion phases and waits on inferred plans

Each prints a progress bar (stderr), a table, and with ``--json`` the last line on stdout is one
JSON object:
    ik:   n, success_rate (0-1), median_ms, p95_ms, ... baseline_*, median_speedup, p95_speedup
    plan: n, solved_rate, median_total_s, p95_total_s, collisions_on_recheck, ... baseline_*,
          median_speedup

IK targets: FK of uniformly random in-limit arm configurations (full 6-D pose) at a random torso
height. Baseline: plain damped least squares (fixed damping, no Jlog6 correction, no seed table,
mid-range seed then random restarts), on the same targets in the same run.

Planning queries ("tabletop"): a 1.4 m table in front of the robot with five bowls, a bottle and a
tall box (``tabletop_obstacles``); the left arm tucked; torso 0.2 m; start and goal are IK
solutions (random seeds) of pre-grasp poses 8-20 cm above random bowls, gripper pointing down,
random yaw, each with >= 1 cm clearance; every third query starts or ends at the arm-at-the-side
pose instead (``tabletop_queries``). Every final path is re-checked by an independent checker
at 1 cm / 1 degree with zero margin. Baseline: OMPL RRTConnect with the checker as a plain Python
callback on a checker with the full 81-link PR2 (no fixed-link merging), OMPL's discrete motion
validator at 1 degree, OMPL's simplifySolution.

``pr2-bench sim`` imports ``pr2_sim_bridge.sim_bench`` only when asked; if the module has
``add_arguments(parser)`` it defines the options, and ``run(args)`` does the work.
"""
from __future__ import annotations

import argparse
import importlib
import json
import math
import os
import sys
import time

import numpy as np

TABLETOP_TORSO_M = 0.2
LEFT_ARM_TUCKED = {'l_shoulder_pan_joint': 1.5, 'l_shoulder_lift_joint': 1.2,
                   'l_upper_arm_roll_joint': 1.5, 'l_elbow_flex_joint': -2.0,
                   'l_forearm_roll_joint': 0.0, 'l_wrist_flex_joint': -0.5}
TABLE_TOP_Z = 0.75
BOWLS_XY = ((0.62, -0.42), (0.62, -0.12), (0.84, -0.30), (0.80, 0.12), (0.60, 0.28))


def tabletop_obstacles() -> dict:
    """The planning benchmark's tabletop scene (base_footprint = world frame)."""
    from .collision import Box, Cylinder
    obs = {'table': Box((0.35, 0.7, 0.025), (0.85, 0.0, TABLE_TOP_Z - 0.025))}
    for i, (x, y) in enumerate(BOWLS_XY):
        obs[f'bowl{i}'] = Cylinder(0.07, 0.08, (x, y, TABLE_TOP_Z + 0.04))
    obs['bottle'] = Cylinder(0.04, 0.30, (0.72, -0.27, TABLE_TOP_Z + 0.15))
    obs['tall_box'] = Box((0.05, 0.12, 0.16), (0.74, -0.0, TABLE_TOP_Z + 0.16))
    return obs


def make_tabletop_checker(margin_m: float = 0.0, merge_fixed_links: bool = True):
    """A CollisionChecker holding the tabletop scene, torso up and left arm tucked."""
    from .collision import CollisionChecker
    js = dict(LEFT_ARM_TUCKED)
    js['torso_lift_joint'] = TABLETOP_TORSO_M
    cc = CollisionChecker(margin_m=margin_m, joint_positions=js,
                          merge_fixed_links=merge_fixed_links)
    for name, spec in tabletop_obstacles().items():
        cc.add_obstacle(spec, name)
    return cc


def pregrasp_configuration(kin, checker, rng, arm: str = 'right', clearance_m: float = 0.01,
                           max_tries: int = 200) -> np.ndarray:
    """A collision-free arm configuration with the gripper pointing down above a random bowl."""
    import pinocchio as pin
    for _ in range(max_tries):
        x, y = BOWLS_XY[int(rng.integers(len(BOWLS_XY)))]
        yaw = rng.uniform(-math.pi, math.pi)
        R = pin.utils.rotate('z', yaw) @ pin.utils.rotate('y', math.pi / 2)
        quat = pin.Quaternion(R).coeffs()
        p = [x + rng.uniform(-0.03, 0.03), y + rng.uniform(-0.03, 0.03),
             TABLE_TOP_Z + 0.08 + rng.uniform(0.08, 0.20)]
        res = kin.solve_ik(arm, p, quat, q_seed=kin.random_configuration(arm, rng),
                           torso=TABLETOP_TORSO_M)
        if res.success and checker.is_valid(arm, res.q, clearance_m):
            return res.q
    raise RuntimeError('no collision-free pre-grasp configuration found')


# a PR2 "arm at the side" pose (elbow bent, gripper beside the base), right arm
RIGHT_ARM_SIDE = (-1.4, 0.9, -1.2, -2.1, 0.0, -1.0, 0.0)


def tabletop_queries(kin, checker, rng, n: int, arm: str = 'right') -> list:
    """n (start, goal) pairs: every third query goes between the arm-at-the-side pose and a
    pre-grasp (either direction), the others between two pre-grasps over different bowls."""
    out = []
    side = np.array(RIGHT_ARM_SIDE)
    if not checker.is_valid(arm, side):
        raise RuntimeError('the arm-at-the-side pose collides in the tabletop scene')
    for i in range(n):
        a = pregrasp_configuration(kin, checker, rng, arm)
        if i % 3 == 2:
            out.append((side.copy(), a) if i % 2 else (a, side.copy()))
        else:
            out.append((a, pregrasp_configuration(kin, checker, rng, arm)))
    return out


# ---------------------------------------------------------------------- IK baseline
def dls_baseline_ik(kin, arm: str, pos, quat, torso: float, pos_tol: float = 1e-3,
                    rot_tol: float = 1e-2, damping: float = 1e-2, max_iter: int = 200,
                    max_restarts: int = 20, rng=None, timeout_s: float = 0.5):
    """Plain damped least squares IK with random restarts (the comparison baseline)."""
    import pinocchio as pin
    from .kinematics import quat_xyzw_to_matrix, wrap_angle
    t0 = time.perf_counter()
    rng = rng or np.random.default_rng(0)
    a = kin.arm(arm)
    target = pin.SE3(quat_xyzw_to_matrix(quat), np.asarray(pos, dtype=float))
    q = 0.5 * (a.lower + a.upper)
    for attempt in range(max_restarts + 1):
        for _ in range(max_iter):
            M = kin._fk_se3(a, q, torso)
            err = pin.log6(M.actInv(target)).vector
            pe = float(np.linalg.norm(target.translation - M.translation))
            if pe <= pos_tol and float(np.linalg.norm(err[3:])) <= rot_tol:
                return True, time.perf_counter() - t0
            J = pin.computeFrameJacobian(a.model, a.data, a.qbuf, a.fid, pin.LOCAL)[:, 1:]
            dq = J.T @ np.linalg.solve(J @ J.T + damping ** 2 * np.eye(6), err)
            q = q + dq
            q = np.where(a.continuous, wrap_angle(q), np.clip(q, a.lower, a.upper))
        if time.perf_counter() - t0 > timeout_s:
            break
        q = rng.uniform(a.lower, a.upper)
    return False, time.perf_counter() - t0


def _progress(iterable, total, desc):
    try:
        from tqdm import tqdm
        return tqdm(iterable, total=total, desc=desc, file=sys.stderr, leave=False,
                    disable=None)
    except ImportError:  # pragma: no cover - tqdm is in the venv
        return iterable


def _table(title: str, header: list, rows: list) -> None:
    try:
        from rich.console import Console
        from rich.table import Table
        t = Table(title=title)
        for h in header:
            t.add_column(h)
        for r in rows:
            t.add_row(*[str(x) for x in r])
        Console(file=sys.stdout, width=120).print(t)
    except ImportError:  # pragma: no cover
        print(title)
        for r in [header] + rows:
            print('  '.join(str(x) for x in r))


def _load() -> float:
    """1-minute load average (the machine is shared: wall times suffer when it is high)."""
    try:
        return float(os.getloadavg()[0])
    except OSError:  # pragma: no cover
        return float('nan')


def _pct(x, q):
    return float(np.percentile(x, q)) if len(x) else float('nan')


# ---------------------------------------------------------------------- commands
def run_ik(args) -> dict:
    """IK benchmark: our solver vs plain DLS on the same reachable random targets."""
    from .kinematics import PR2Kinematics
    t0 = time.perf_counter()
    kin = PR2Kinematics()
    init_s = time.perf_counter() - t0
    rng = np.random.default_rng(args.seed)
    arm = args.arm
    targets = []
    for _ in range(args.n):
        q = kin.random_configuration(arm, rng)
        torso = float(rng.uniform(kin.torso_limits[0][0], kin.torso_limits[1][0]))
        pos, quat = kin.fk(arm, q, torso)
        targets.append((pos, quat, torso))
    times, cpu, ok, pe, re, iters = [], [], [], [], [], []
    for pos, quat, torso in _progress(targets, len(targets), 'ik'):
        c0 = time.thread_time()
        r = kin.solve_ik(arm, pos, quat, torso=torso)
        cpu.append(time.thread_time() - c0)
        # independent verification of the returned configuration
        p2, q2 = kin.fk(arm, r.q, torso)
        dp = float(np.linalg.norm(p2 - pos))
        dr = 2.0 * math.acos(min(1.0, abs(float(np.dot(q2, quat)))))
        good = r.success and dp <= 1e-3 + 1e-12 and dr <= 1e-2 + 1e-9 and \
            kin.within_limits(arm, r.q)
        ok.append(good)
        times.append(r.time_s)
        pe.append(dp)
        re.append(dr)
        iters.append(r.iterations)
    times_ms = np.array(times) * 1e3
    out = {'command': 'ik', 'arm': arm, 'n': args.n, 'seed': args.seed,
           'success_rate': float(np.mean(ok)), 'median_ms': float(np.median(times_ms)),
           'p95_ms': _pct(times_ms, 95), 'max_ms': float(np.max(times_ms)),
           'mean_ms': float(np.mean(times_ms)), 'median_iterations': float(np.median(iters)),
           'median_cpu_ms': float(np.median(cpu) * 1e3),
           'p95_cpu_ms': _pct(np.array(cpu) * 1e3, 95),
           'init_s': init_s, 'load_average_1min': _load()}
    rows = [['ours (LM + seed table)', f"{out['success_rate'] * 100:.1f}%",
             f"{out['median_ms']:.3f}", f"{out['p95_ms']:.3f}", f"{out['max_ms']:.2f}"]]
    if not args.no_baseline:
        brng = np.random.default_rng(args.seed + 1)
        bt, bok = [], []
        for pos, quat, torso in _progress(targets, len(targets), 'ik baseline'):
            s, t = dls_baseline_ik(kin, arm, pos, quat, torso, rng=brng)
            bt.append(t)
            bok.append(s)
        bt_ms = np.array(bt) * 1e3
        out.update({'baseline': 'damped least squares + random restarts',
                    'baseline_success_rate': float(np.mean(bok)),
                    'baseline_median_ms': float(np.median(bt_ms)),
                    'baseline_p95_ms': _pct(bt_ms, 95),
                    'median_speedup': float(np.median(bt_ms) / max(out['median_ms'], 1e-12)),
                    'p95_speedup': float(_pct(bt_ms, 95) / max(out['p95_ms'], 1e-12))})
        rows.append(['baseline (plain DLS)', f"{out['baseline_success_rate'] * 100:.1f}%",
                     f"{out['baseline_median_ms']:.3f}", f"{out['baseline_p95_ms']:.3f}",
                     f'{np.max(bt_ms):.2f}'])
    _table(f'IK, {args.n} reachable random {arm}-arm 6-D targets (seed {args.seed})',
           ['solver', 'success', 'median ms', 'p95 ms', 'max ms'], rows)
    if 'median_speedup' in out:
        print(f"speed-up vs baseline: median x{out['median_speedup']:.1f}, "
              f"p95 x{out['p95_speedup']:.1f}")
    print(f"CPU time per solve: median {out['median_cpu_ms']:.3f} ms, p95 "
          f"{out['p95_cpu_ms']:.3f} ms (load average {out['load_average_1min']:.1f})")
    return out


def run_plan(args) -> dict:
    """Planning benchmark on tabletop queries, re-checked by an independent checker."""
    from .kinematics import PR2Kinematics
    from .planning import ArmPlanner
    kin = PR2Kinematics()
    checker = make_tabletop_checker()
    rechecker = make_tabletop_checker()
    rng = np.random.default_rng(args.seed)
    arm = 'right'
    queries = tabletop_queries(kin, checker, rng, args.n, arm)
    planner = ArmPlanner(kin, checker, planner=args.planner, seed=args.seed,
                         margin_m=args.margin)

    # the baseline gets the plain checker too (all 81 PR2 links, no merging)
    base_planner = None if args.no_baseline else ArmPlanner(
        kin, make_tabletop_checker(merge_fixed_links=False), planner=args.planner,
        seed=args.seed)

    def bench(baseline: bool, qs, label):
        rows = []
        pl = base_planner if baseline else planner
        cpu = []
        for a, b in _progress(qs, len(qs), label):
            c0 = time.thread_time()
            r = pl.plan(arm, a, b, timeout_s=args.timeout, baseline=baseline)
            cpu.append(time.thread_time() - c0)
            bad = False
            if r.success:
                bad = not rechecker.path_is_valid(arm, r.path, 0.01, math.radians(1.0), 0.0)
            rows.append((r, bad))
        solved = [r for r, _ in rows if r.success]
        tot = np.array([r.total_time_s for r in solved])
        return {
            'n': len(rows),
            'solved_rate': len(solved) / max(1, len(rows)),
            'median_total_s': float(np.median(tot)) if len(tot) else float('nan'),
            'p95_total_s': _pct(tot, 95),
            'median_plan_s': float(np.median([r.plan_time_s for r in solved])) if solved
            else float('nan'),
            'median_simplify_s': float(np.median([r.simplify_time_s for r in solved]))
            if solved else float('nan'),
            'collisions_on_recheck': int(sum(bad for _, bad in rows)),
            'median_total_s_not_straight': float(np.median(
                [r.total_time_s for r in solved if r.method != 'straight line'] or [np.nan])),
            'median_verify_s': float(np.median([r.verify_time_s for r in solved]))
            if solved else float('nan'),
            'straight_line_fraction': float(np.mean([r.method == 'straight line'
                                                      for r in solved])) if solved else 0.0,
            'median_waypoints': float(np.median([len(r.path) for r in solved])) if solved
            else float('nan'),
            'median_path_length_rad': float(np.median([
                np.sum(np.linalg.norm(np.diff(r.path, axis=0), axis=1)) for r in solved]))
            if solved else float('nan'),
            'median_checks': float(np.median([r.n_checks for r in solved])) if solved
            else float('nan'),
            'median_call_cpu_s': float(np.median(cpu)),
        }
    ours = bench(False, queries, 'plan')
    out = {'command': 'plan', 'planner': args.planner, 'seed': args.seed,
           'margin_m': args.margin, 'load_average_1min': _load(),
           'timeout_s': args.timeout, **ours}
    rows = [['ours', f"{ours['solved_rate'] * 100:.0f}%", f"{ours['median_total_s']:.3f}",
             f"{ours['p95_total_s']:.3f}", f"{ours['median_plan_s']:.3f}",
             f"{ours['median_simplify_s']:.3f}", ours['collisions_on_recheck'],
             f"{ours['straight_line_fraction'] * 100:.0f}%",
             f"{ours['median_path_length_rad']:.2f}"]]
    if not args.no_baseline:
        nb = args.baseline_n if args.baseline_n is not None else args.n
        base = bench(True, queries[:nb], 'plan baseline')
        out.update({f'baseline_{k}': v for k, v in base.items()})
        out['baseline'] = ('OMPL RRTConnect, plain Python callback on the full 81-link PR2, '
                           '1 deg motion checks, OMPL simplifySolution')
        out['median_speedup'] = base['median_total_s'] / max(ours['median_total_s'], 1e-12)
        rows.append(['baseline', f"{base['solved_rate'] * 100:.0f}%",
                     f"{base['median_total_s']:.3f}", f"{base['p95_total_s']:.3f}",
                     f"{base['median_plan_s']:.3f}", f"{base['median_simplify_s']:.3f}",
                     base['collisions_on_recheck'], '-',
                     f"{base['median_path_length_rad']:.2f}"])
    _table(f'{args.planner}, {args.n} tabletop queries (seed {args.seed}, timeout '
           f'{args.timeout} s); re-check at 1 cm / 1 deg',
           ['planner', 'solved', 'median s', 'p95 s', 'plan s', 'simplify s', 'collisions',
            'straight', 'path rad'], rows)
    if 'median_speedup' in out:
        print(f"speed-up vs baseline (median plan + simplify): x{out['median_speedup']:.1f}")
    print(f"median CPU time of a whole plan() call (with its own re-check): "
          f"{ours['median_call_cpu_s']:.3f} s (load average {out['load_average_1min']:.1f})")
    return out


_MISSING = object()


def run_sim(args, rest: list):
    """Delegate to pr2_sim_bridge.sim_bench (written by the world half)."""
    try:
        mod = importlib.import_module('pr2_sim_bridge.sim_bench')
    except ModuleNotFoundError as exc:
        if exc.name not in ('pr2_sim_bridge.sim_bench',):
            raise
        print('pr2-bench sim: pr2_sim_bridge.sim_bench is not available (the world '
              'simulation benchmark is not installed yet)', file=sys.stderr)
        return _MISSING
    parser = argparse.ArgumentParser(prog='pr2-bench sim')
    if hasattr(mod, 'add_arguments'):
        mod.add_arguments(parser)
    for flag, kw in (('--json', {'action': 'store_true'}), ('--seed', {'type': int, 'default': 0})):
        try:
            parser.add_argument(flag, **kw)
        except argparse.ArgumentError:
            pass  # sim_bench defines it itself
    if hasattr(mod, 'add_arguments'):
        sim_args = parser.parse_args(rest)
    else:
        sim_args, extra = parser.parse_known_args(rest)
        sim_args.rest = extra
    return mod.run(sim_args)


def build_parser() -> argparse.ArgumentParser:
    """Command-line interface of pr2-bench."""
    p = argparse.ArgumentParser(prog='pr2-bench', description=__doc__.split('\n')[0])
    sub = p.add_subparsers(dest='cmd', required=True)
    ik = sub.add_parser('ik', help='IK success rate and time on random reachable targets')
    ik.add_argument('--n', type=int, default=500)
    ik.add_argument('--arm', default='right', choices=['right', 'left'])
    pl = sub.add_parser('plan', help='tabletop planning time and re-checked collisions')
    pl.add_argument('--n', type=int, default=50)
    pl.add_argument('--timeout', type=float, default=1.0, help='per-query planner timeout (s)')
    pl.add_argument('--planner', default='RRTConnect',
                    choices=['RRTConnect', 'RRT', 'RRTstar', 'InformedRRTstar', 'SORRTstar',
                             'AORRTC'])
    pl.add_argument('--margin', type=float, default=0.0,
                    help='world clearance kept by planned configurations (m)')
    pl.add_argument('--baseline-n', type=int, default=None,
                    help='queries for the baseline (default: all)')
    sm = sub.add_parser('sim', help='world simulation benchmark (pr2_sim_bridge.sim_bench)')
    tf = sub.add_parser('tf', help='bridge CPU per second with and without /tf (real node)')
    from .node_bench import add_tf_arguments
    add_tf_arguments(tf)
    rtf = sub.add_parser('rtf', help='real-time factor of motions and waits on inferred recipe plans')
    from .plan_bench import add_rtf_arguments
    add_rtf_arguments(rtf)
    for s in (ik, pl, sm, tf, rtf):
        s.add_argument('--seed', type=int, default=0)
        s.add_argument('--json', action='store_true', help='last stdout line is one JSON object')
    for s in (ik, pl):
        s.add_argument('--no-baseline', action='store_true')
    return p


def main(argv=None) -> int:
    """Entry point of ``pr2-bench``."""
    from_cli = argv is None
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    if argv and argv[0] == 'sim':
        args, rest = argparse.Namespace(cmd='sim', json='--json' in argv), argv[1:]
    else:
        args, rest = parser.parse_args(argv), []
    if getattr(args, 'n', 1) is not None and getattr(args, 'n', 1) <= 0:
        parser.error('--n must be > 0')
    rc = 0
    try:
        if args.cmd == 'ik':
            out = run_ik(args)
        elif args.cmd == 'plan':
            out = run_plan(args)
        elif args.cmd == 'rtf':
            from .plan_bench import run_rtf
            out = run_rtf(args)
        elif args.cmd == 'tf':
            from .node_bench import run_tf
            out = run_tf(args)
        else:
            res = run_sim(args, rest)
            # sim_bench prints its own table/JSON; run() may return an exit code
            rc = 2 if res is _MISSING else (res if isinstance(res, int) else 0)
            out = None
        if out is not None and args.json:
            print(json.dumps(out, sort_keys=True))
    except KeyboardInterrupt:
        rc = 130
    sys.stdout.flush()
    sys.stderr.flush()
    if from_cli and args.cmd == 'plan':
        # OMPL's nanobind bindings report leaked objects at interpreter exit; skip that noise
        os._exit(rc)
    return rc


if __name__ == '__main__':
    sys.exit(main())
