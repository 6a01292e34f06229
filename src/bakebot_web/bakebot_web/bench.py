"""`bakebot-web-bench`: what the web view costs per update, against baselines run in the same command.

1. Robot drawing: `RobotModel.frame()` (URDF forward kinematics of every PR2 link, numpy) per /joint_states
   sample, against Pinocchio's `framesForwardKinematics` on the same configurations (the C++ baseline).
2. Run view: `run_state.snapshot()` of a long run (statuses, feedback, help requests), against `json.dumps` of
   the same input (the floor: the page gets JSON anyway).

No ROS is started. Prints one line per measurement, or JSON with --json.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

from bakebot_web import run_state
from bakebot_web.robot_view import RobotModel


def _timeit(fn, repeat: int) -> float:
    """Mean seconds per call over `repeat` calls (after one warm-up call)."""
    fn()
    t0 = time.perf_counter()
    for _ in range(repeat):
        fn()
    return (time.perf_counter() - t0) / repeat


def bench_fk(urdf_text: str, samples: int, seed: int) -> dict:
    """ms per frame of the page's FK vs Pinocchio's on `samples` random PR2 configurations."""
    model = RobotModel.from_urdf(urdf_text)
    rng = np.random.default_rng(seed)
    names = model.moving_joints
    configs = [{n: float(rng.uniform(-1.0, 1.0)) for n in names} for _ in range(samples)]
    it = iter(range(10 ** 9))
    ours = _timeit(lambda: model.frame(configs[next(it) % samples]), samples)
    out = {'links': len(model.links), 'moving_joints': len(names), 'frame_ms': ours * 1e3}
    try:
        import pinocchio as pin
    except ImportError:
        out['pinocchio'] = 'not installed'
        return out
    try:
        pmodel = pin.buildModelFromXML(urdf_text)
    except ValueError as exc:
        out['pinocchio'] = f'cannot build the model: {exc}'
        return out
    pdata = pmodel.createData()
    qs = []
    for cfg in configs:
        q = pin.neutral(pmodel)
        for jid in range(1, pmodel.njoints):
            j = pmodel.joints[jid]
            v = cfg.get(pmodel.names[jid], 0.0)
            if j.nq == 1:
                q[j.idx_q] = v
            elif j.nq == 2:
                q[j.idx_q], q[j.idx_q + 1] = math.cos(v), math.sin(v)
        qs.append(q)
    it2 = iter(range(10 ** 9))

    def pin_frame():
        pin.framesForwardKinematics(pmodel, pdata, qs[next(it2) % samples])
        return [pdata.oMf[i].translation.tolist() for i in range(len(pmodel.frames))]
    base = _timeit(pin_frame, samples)
    out.update(pinocchio_frame_ms=base * 1e3, ratio_vs_pinocchio=ours / base)
    return out


def bench_snapshot(steps: int, statuses_per_step: int, repeat: int) -> dict:
    """ms per run snapshot of a long run vs json.dumps of its inputs."""
    param = {'name': 'temperature_c', 'value': '180', 'has_numeric': True, 'numeric_value': 180.0, 'unit': 'degC',
             'source': 'recipe'}
    feedback = [{'step_index': i, 'step_total': steps, 'sentence': f'Sentence {i // 2}.', 'primitive': 'pour',
                 'parameters': [param] * 3, 'state': 'running', 'detail': 'pour(x -> mixing_bowl)'}
                for i in range(steps)]
    statuses = [{'header': {'stamp': {'sec': i, 'nanosec': 0}}, 'recipe_id': 'web-1', 'state': 'running',
                 'step_index': i // statuses_per_step, 'step_total': steps, 'sentence': 'Sentence.',
                 'primitive': 'pour', 'parameters': [param], 'message': f'attempt 1: motion {i}', 'bag_path': ''}
                for i in range(steps * statuses_per_step)]
    helps = [{'request_id': f'h{i}', 'step_index': i, 'sentence': 'Soften butter.', 'verb': 'soften',
              'question': 'Please soften the butter.', 'reason': 'no primitive', 'timeout_s': 60.0}
             for i in range(0, steps, 5)]
    meta = run_state.RunMeta('r', 'web-1', 'text', 0.0, accepted=True)
    ours = _timeit(lambda: json.dumps(run_state.snapshot(meta, feedback, statuses, helps, None, False)), repeat)
    base = _timeit(lambda: json.dumps({'f': feedback, 's': statuses, 'h': helps}), repeat)
    return {'steps': steps, 'statuses': len(statuses), 'snapshot_ms': ours * 1e3, 'json_only_ms': base * 1e3,
            'ratio_vs_json': ours / base}


def main(argv: list[str] | None = None) -> int:
    """Entry point of `bakebot-web-bench`."""
    ap = argparse.ArgumentParser(prog='bakebot-web-bench', description=__doc__.splitlines()[0])
    ap.add_argument('--urdf', type=Path, help='URDF to draw (default: the PR2 of example-robot-data)')
    ap.add_argument('--samples', type=int, default=300, help='FK configurations')
    ap.add_argument('--steps', type=int, default=40, help='steps of the simulated run')
    ap.add_argument('--repeat', type=int, default=50, help='snapshots timed')
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--json', action='store_true', help='print JSON')
    args = ap.parse_args(argv)
    if args.urdf:
        urdf = args.urdf.read_text(encoding='utf-8')
    else:
        try:
            from pr2_sim_bridge.robot_model import pr2_urdf_path
            urdf = pr2_urdf_path().read_text(encoding='utf-8')
        except (ImportError, FileNotFoundError) as exc:
            print(f'bakebot-web-bench: no URDF ({exc}); pass --urdf', file=sys.stderr)
            return 2
    fk = bench_fk(urdf, args.samples, args.seed)
    snap = bench_snapshot(args.steps, 8, args.repeat)
    if args.json:
        print(json.dumps({'fk': fk, 'snapshot': snap}, indent=1))
        return 0
    print(f"robot drawing: {fk['frame_ms']:.3f} ms per frame ({fk['links']} links, {fk['moving_joints']} moving joints)"
          + (f"; Pinocchio FK + frame read {fk['pinocchio_frame_ms']:.3f} ms; ratio {fk['ratio_vs_pinocchio']:.2f}"
             if 'ratio_vs_pinocchio' in fk else ''))
    print(f"run view: {snap['snapshot_ms']:.3f} ms per snapshot ({snap['steps']} steps, {snap['statuses']} statuses); "
          f"json.dumps of the inputs {snap['json_only_ms']:.3f} ms; ratio {snap['ratio_vs_json']:.2f}")
    return 0


if __name__ == '__main__':
    sys.exit(main())
