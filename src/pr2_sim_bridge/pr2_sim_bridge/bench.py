"""``pr2-bench``: measurements of the motion stack (IK, planning) and, via sim_bench, the world.

Usage::

    pr2-bench ik   [--n 500] [--seed 0] [--arm right] [--json] [--no-baseline]
    pr2-bench plan [--n 30]  [--seed 0] [--timeout 1.0] [--planner RRTConnect] [--json]
                   [--scenes all|tabletop,toaster_oven,...] [--no-baseline] [--baseline-n N]
    pr2-bench sim  [...]     # delegated to pr2_sim_bridge.sim_bench (world half)
    pr2-bench tf   [--seconds 20] [--json]   # bridge CPU per second with and without /tf (node_bench)
    pr2-bench rtf  [--recipes ...] [--json]  # real-time factor of motion phases and waits on inferred plans
    pr2-bench mixing [--recipe recipes/afghan_biscuits.txt] [--json]   # mixing index before/after each mix

Each prints a progress bar (stderr), a table, and with ``--json`` the last line on stdout is one
JSON object:
    ik:   n, success_rate (0-1), median_ms, p95_ms, ... baseline_*, median_speedup, p95_speedup
    plan: n, solved_rate, median_total_s, p95_total_s, collisions_on_recheck (coal),
          second_checker_rejections, ... baseline_*, median_speedup, scenes: {name: same keys}

IK targets: FK of uniformly random in-limit arm configurations (full 6-D pose) at a random torso
height. Baseline: plain damped least squares (fixed damping, no Jlog6 correction, no seed table,
mid-range seed then random restarts), on the same targets in the same run.

Planning scenes and queries: :mod:`plan_scenes` (tabletop; narrow passages: into a toaster
oven, between bowls on a crowded table, under a shelf, with both arms in the workspace); start and
goal are IK solutions with >= 1 cm clearance. The planner runs with its in-planner second check
(coal, 1 cm / 1 degree, as in the bridge: a path coal rejects is replanned); every path it
returns is then re-checked by a separate coal checker at 5 mm / 0.5 degree:
``collisions_on_recheck`` counts the returned paths coal finds colliding (target 0),
``second_checker_rejections`` the paths PyBullet accepted and coal did not. Baseline: OMPL
RRTConnect with the checker as a plain Python callback on a checker with the full 81-link PR2 (no
fixed-link merging), OMPL's discrete motion validator at 1 degree, OMPL's simplifySolution, no
second check.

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

from .plan_scenes import LEFT_ARM_TUCKED, RIGHT_ARM_SIDE  # noqa: F401 (used by the tests)


def tabletop_obstacles() -> dict:
    """The planning benchmark's tabletop scene (base_footprint = world frame)."""
    from .plan_scenes import tabletop
    return tabletop().obstacles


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


def _plan_stats(rows: list) -> dict:
    """Figures of one scene: rows of (PlanResult, colliding on the coal re-check)."""
    solved = [r for r, _ in rows if r.success]
    tot = np.array([r.total_time_s for r in solved])

    def med(values):
        return float(np.median(values)) if len(values) else float('nan')
    return {
        'n': len(rows),
        'solved_rate': len(solved) / max(1, len(rows)),
        'median_total_s': med(tot),
        'p95_total_s': _pct(tot, 95),
        'collisions_on_recheck': int(sum(bad for _, bad in rows)),
        'second_checker_rejections': int(sum(r.second_rejections for r, _ in rows)),
        'rejected_by_second_checker': int(sum(r.second_check == 'rejected' for r, _ in rows)),
        'median_second_check_s': med([r.second_check_time_s for r in solved]),
        'median_total_with_second_check_s': med([r.total_time_s + r.second_check_time_s
                                                 for r in solved]),
        'straight_line_fraction': float(np.mean([r.method == 'straight line' for r in solved]))
        if solved else 0.0,
        'median_path_length_rad': med([np.sum(np.linalg.norm(np.diff(r.path, axis=0), axis=1))
                                       for r in solved]),
    }


def run_plan(args) -> dict:
    """Planning benchmark on the scenes of plan_scenes, every path re-checked by coal."""
    from . import plan_scenes
    from .coal_check import CoalChecker
    from .kinematics import PR2Kinematics
    from .planning import ArmPlanner
    kin = PR2Kinematics()
    names = plan_scenes.SCENES if args.scenes == 'all' else args.scenes.split(',')
    unknown = [n for n in names if n not in plan_scenes.SCENES]
    if unknown:
        raise SystemExit(f'pr2-bench plan: unknown scene(s) {unknown}; choose from '
                         f'{sorted(plan_scenes.SCENES)} or all')
    # the planner's own second check runs at the bridge's settings; the bench's re-check is a
    # separate coal checker at half that step
    recheck = CoalChecker(step_m=0.005, step_rad=math.radians(0.5))
    in_planner = None if args.no_second_check else CoalChecker()
    out = {'command': 'plan', 'planner': args.planner, 'seed': args.seed,
           'margin_m': args.margin, 'timeout_s': args.timeout, 'scenes': {},
           'recheck': 'coal (Pinocchio URDF meshes), 5 mm / 0.5 deg, penetration > 0.1 mm'}
    rows_all, base_rows_all, table = [], [], []
    for name in names:
        scene = plan_scenes.SCENES[name]()
        checker = plan_scenes.make_checker(scene)
        rng = np.random.default_rng(args.seed)
        queries = plan_scenes.queries(scene, kin, checker, rng, args.n)
        planner = ArmPlanner(kin, checker, planner=args.planner, seed=args.seed,
                             margin_m=args.margin, second_checker=in_planner)
        base_planner = None if args.no_baseline else ArmPlanner(
            kin, plan_scenes.make_checker(scene, merge_fixed_links=False),
            planner=args.planner, seed=args.seed)

        def bench(pl, qs, baseline, label):
            rows = []
            for q in _progress(qs, len(qs), label):
                pl.checker.set_joint_positions(q.joints)
                r = pl.plan(q.arm, q.start, q.goal, timeout_s=args.timeout, baseline=baseline)
                bad = False
                if r.success:
                    recheck.sync(pl.checker.scene())
                    bad = bool(recheck.path_collisions(q.arm, r.path))
                rows.append((r, bad))
            return rows
        rows = bench(planner, queries, False, f'plan {name}')
        stats = _plan_stats(rows)
        rows_all += rows
        table.append([name, 'ours', f"{stats['solved_rate'] * 100:.0f}%",
                      f"{stats['median_total_s']:.3f}", f"{stats['p95_total_s']:.3f}",
                      stats['collisions_on_recheck'], stats['second_checker_rejections'],
                      f"{stats['straight_line_fraction'] * 100:.0f}%"])
        if base_planner is not None:
            nb = args.baseline_n if args.baseline_n is not None else args.n
            brows = bench(base_planner, queries[:nb], True, f'baseline {name}')
            base_rows_all += brows
            bstats = _plan_stats(brows)
            stats.update({f'baseline_{k}': v for k, v in bstats.items()})
            table.append([name, 'baseline', f"{bstats['solved_rate'] * 100:.0f}%",
                          f"{bstats['median_total_s']:.3f}", f"{bstats['p95_total_s']:.3f}",
                          bstats['collisions_on_recheck'], '-', '-'])
        out['scenes'][name] = stats
    out.update(_plan_stats(rows_all))
    if base_rows_all:
        base = _plan_stats(base_rows_all)
        out.update({f'baseline_{k}': v for k, v in base.items()})
        out['baseline'] = ('OMPL RRTConnect, plain Python callback on the full 81-link PR2, '
                           '1 deg motion checks, OMPL simplifySolution, no second check')
        out['median_speedup'] = base['median_total_s'] / max(out['median_total_s'], 1e-12)
    out['load_average_1min'] = _load()
    _table(f'{args.planner}, {args.n} queries per scene (seed {args.seed}, timeout '
           f'{args.timeout} s); every returned path re-checked by coal at 5 mm / 0.5 deg',
           ['scene', 'planner', 'solved', 'median s', 'p95 s', 'coal collisions',
            'coal rejections in planner', 'straight'], table)
    print(f"all scenes: solved {out['solved_rate'] * 100:.0f}%, median "
          f"{out['median_total_s']:.3f} s, p95 {out['p95_total_s']:.3f} s, "
          f"{out['collisions_on_recheck']} collisions found by coal "
          f"(load average {out['load_average_1min']:.1f})")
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
    pl.add_argument('--n', type=int, default=30, help='queries per scene')
    pl.add_argument('--timeout', type=float, default=1.0, help='per-query planner timeout (s)')
    pl.add_argument('--planner', default='RRTConnect',
                    choices=['RRTConnect', 'RRT', 'RRTstar', 'InformedRRTstar', 'SORRTstar',
                             'AORRTC'])
    pl.add_argument('--margin', type=float, default=0.0,
                    help='world clearance kept by planned configurations (m)')
    pl.add_argument('--baseline-n', type=int, default=None,
                    help='queries for the baseline (default: all)')
    pl.add_argument('--scenes', default='all',
                    help='comma-separated scenes of plan_scenes (tabletop, toaster_oven, '
                         'crowded_table, under_shelf, both_arms) or all')
    pl.add_argument('--no-second-check', action='store_true',
                    help='plan without the in-planner coal check (the re-check still runs)')
    sm = sub.add_parser('sim', help='world simulation benchmark (pr2_sim_bridge.sim_bench)')
    tf = sub.add_parser('tf', help='bridge CPU per second with and without /tf (real node)')
    from .node_bench import add_tf_arguments
    add_tf_arguments(tf)
    rtf = sub.add_parser('rtf', help='real-time factor of motions and waits on inferred recipe plans')
    from .plan_bench import add_mixing_arguments, add_rtf_arguments
    add_rtf_arguments(rtf)
    mx = sub.add_parser('mixing', help='mixing index before and after each mix of an inferred recipe plan')
    add_mixing_arguments(mx)
    for s in (ik, pl, sm, tf, rtf, mx):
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
        elif args.cmd == 'mixing':
            from .plan_bench import run_mixing
            out = run_mixing(args)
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
