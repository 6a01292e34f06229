"""``pr2-bench sim``: the Afghan Biscuits primitive sequence, headless, timed.

BakeBot's Fig. 4 plan for "Afghan Biscuits": mise_en_place(butter, sugar, flour, cocoa, cornflakes);
pour butter; mix; pour sugar; mix; pour flour; pour cocoa; pour cornflakes; mix; scrape; preheat 180 degC;
bake 15 min. Every step really runs (arm motions, particle transfers, oven door); preheat and the bake
wait advance the sim clock through the oven model without stepping the physics.

Reported: sim_s, wall_s, real_time_factor (= sim_s / wall_s), cpu_s (this process), and
real_time_factor_cpu (sim_s / cpu_s: what the sim achieves on one dedicated core, the wall figure is
shared with whatever else runs on the machine), the same split for the manipulation part alone
(physics-stepped time only), pouring transfer % (mean, min), mixing containment %, scrape transfer %,
perception errors (bowls, handle), primitive outcomes. ``--json``: the last line printed is one JSON object.
"""
from __future__ import annotations

import argparse
import json
import sys
import time

AFGHAN_BISCUITS = [
    ('mise_en_place', '', '', {'ingredient': 'butter', 'ingredient_2': 'sugar', 'ingredient_3': 'flour',
                               'ingredient_4': 'cocoa', 'ingredient_5': 'cornflakes',
                               'consistency_butter': 'semi_liquid'}),
    ('pour', 'butter', 'mixing_bowl', {}),
    ('mix', 'mixing_bowl', '', {'motion': 'circular', 'radius_fraction_max': 0.7, 'repetitions': 2}),
    ('pour', 'sugar', 'mixing_bowl', {}),
    ('mix', 'mixing_bowl', '', {'motion': 'circular', 'radius_fraction_max': 0.7, 'repetitions': 2}),
    ('pour', 'flour', 'mixing_bowl', {}),
    ('pour', 'cocoa', 'mixing_bowl', {}),
    ('pour', 'cornflakes', 'mixing_bowl', {}),
    ('mix', 'mixing_bowl', '', {'motion': 'orbital', 'radius_fraction_max': 0.7, 'repetitions': 2}),
    ('scrape', 'mixing_bowl', 'cookie_sheet', {}),
    ('preheat', 'oven', '', {'temperature_c': 180.0}),
    ('bake', 'cookie_sheet', 'oven', {'duration': 900.0, 'temperature_c': 180.0}),
]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``pr2-bench sim``."""
    parser.add_argument('--json', action='store_true', help='last line: one JSON object')
    parser.add_argument('--gui', action='store_true', help='show the PyBullet GUI')
    parser.add_argument('--joint-states', action='store_true',
                        help='instead: start the pr2_sim_bridge node and measure /joint_states while it pours')
    parser.add_argument('--domain-id', type=int, default=149, help='ROS_DOMAIN_ID for --joint-states')


def measure_joint_states(args) -> int:
    """Start the real node, run mise_en_place + pour through the action, measure /joint_states."""
    import os
    import subprocess
    import threading
    from pathlib import Path

    from .world import find_config_file
    env = dict(os.environ, ROS_DOMAIN_ID=str(args.domain_id), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    os.environ.update(ROS_DOMAIN_ID=str(args.domain_id), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    params = Path(find_config_file('pr2_sim_bridge.yaml'))
    proc = subprocess.Popen([sys.executable, '-m', 'pr2_sim_bridge.node', '--ros-args', '--params-file',
                             str(params)], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    import rclpy
    from bakebot_interfaces.action import RunPrimitive
    from bakebot_interfaces.msg import ActionParameter
    from rclpy.action import ActionClient
    from rclpy.node import Node
    from sensor_msgs.msg import JointState
    rclpy.init()
    node = Node('joint_state_probe')
    stamps, recv = [], []
    node.create_subscription(JointState, '/joint_states', lambda m: (
        stamps.append(m.header.stamp.sec + m.header.stamp.nanosec * 1e-9), recv.append(time.monotonic()),
        setattr(node, 'n_joints', len(m.name))), 100)
    stop = threading.Event()
    spin = threading.Thread(target=lambda: [rclpy.spin_once(node, timeout_sec=0.05) for _ in iter(stop.is_set, True)],
                            daemon=True)
    spin.start()
    out = {}
    try:
        client = ActionClient(node, RunPrimitive, '/pr2/run_primitive')
        if not client.wait_for_server(timeout_sec=60.0):
            raise RuntimeError('no /pr2/run_primitive')

        def run_goal(primitive, target='', destination='', ingredients=()):
            g = RunPrimitive.Goal()
            g.primitive, g.target, g.destination = primitive, target, destination
            g.parameters = [ActionParameter(name='ingredient', value=i) for i in ingredients]
            fut = client.send_goal_async(g)
            t_end = time.monotonic() + 60
            while not fut.done() and time.monotonic() < t_end:
                time.sleep(0.02)
            res = fut.result().get_result_async()
            t_end = time.monotonic() + 600
            while not res.done() and time.monotonic() < t_end:
                time.sleep(0.05)
            return res.result().result
        run_goal('mise_en_place', ingredients=['butter', 'sugar'])
        i0 = len(stamps)
        t0 = time.monotonic()
        r = run_goal('pour', 'butter', 'mixing_bowl')
        busy = stamps[i0:]
        rx = recv[i0:]
        out = {'n': len(busy), 'during': 'pour', 'pour_success': r.outcome == RunPrimitive.Result.SUCCEEDED,
               'pour_sim_s': round(r.sim_duration_s, 2), 'pour_wall_s': round(time.monotonic() - t0, 2),
               'rate_hz_stamps': round((len(busy) - 1) / (busy[-1] - busy[0]), 2) if len(busy) > 1 else 0.0,
               'rate_hz_received': round((len(rx) - 1) / (rx[-1] - rx[0]), 2) if len(rx) > 1 else 0.0,
               'max_gap_s': round(max(b - a for a, b in zip(busy[:-1], busy[1:])), 3) if len(busy) > 1 else None,
               'joints': getattr(node, 'n_joints', 0)}
    finally:
        stop.set()
        spin.join(timeout=2)
        node.destroy_node()
        rclpy.try_shutdown()
        proc.terminate()
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
    if not args.json:
        for k, v in out.items():
            print(f'{k:20s} {v}')
    print(json.dumps(out))
    return 0 if out.get('rate_hz_stamps', 0) >= 50 * 0.95 else 1


def run(args) -> int:
    """Run the sequence; print a table (and the JSON line with --json). Returns the exit code."""
    if getattr(args, 'joint_states', False):
        return measure_joint_states(args)
    from .primitives import Primitives
    from .world import World

    t_wall0 = time.perf_counter()
    t_cpu0 = time.process_time()
    world = World(gui=bool(getattr(args, 'gui', False)))
    prims = Primitives(world)
    setup_wall = time.perf_counter() - t_wall0
    rows = []
    wall_t0 = time.perf_counter()
    cpu_t0 = time.process_time()
    stepped0 = world.physics_steps
    for name, target, dest, params in AFGHAN_BISCUITS:
        w0, c0 = time.perf_counter(), time.process_time()
        res = prims.run(name, target, dest, params)
        rows.append({'primitive': name, 'target': target, 'success': res.success,
                     'failure_reason': res.failure_reason, 'detail': res.detail,
                     'sim_s': round(res.sim_duration_s, 2), 'wall_s': round(time.perf_counter() - w0, 2),
                     'cpu_s': round(time.process_time() - c0, 2)})
        if not args.json:
            print(f"{name:14s} {target:12s} {'ok ' if res.success else 'FAIL'} sim {res.sim_duration_s:7.1f} s "
                  f"wall {rows[-1]['wall_s']:6.2f} s  {res.detail if res.success else res.failure_reason}",
                  flush=True)
    wall = time.perf_counter() - wall_t0
    cpu = time.process_time() - cpu_t0
    sim = world.sim_time
    stepped_s = (world.physics_steps - stepped0) * world.dt
    m = prims.metrics
    errs = prims.perception_errors
    bowl_errs = [v for k, v in errs.items() if k != 'oven_handle']
    out = {
        'sim_s': round(sim, 2), 'wall_s': round(wall, 2),
        'real_time_factor': round(sim / wall, 2) if wall > 0 else None,
        'cpu_s': round(cpu, 2), 'real_time_factor_cpu': round(sim / cpu, 2) if cpu > 0 else None,
        'stepped_sim_s': round(stepped_s, 2),
        'stepped_real_time_factor': round(stepped_s / wall, 2) if wall > 0 else None,
        'setup_wall_s': round(setup_wall, 2),
        'primitives': len(rows), 'succeeded': sum(r['success'] for r in rows),
        'pour_transfer_mean_pct': round(100 * sum(m['pour_transfer']) / len(m['pour_transfer']), 1)
        if m['pour_transfer'] else None,
        'pour_transfer_min_pct': round(100 * min(m['pour_transfer']), 1) if m['pour_transfer'] else None,
        'mix_containment_min_pct': round(100 * min(m['mix_containment']), 1) if m['mix_containment'] else None,
        'scrape_transfer_pct': round(100 * m['scrape_transfer'][-1], 1) if m['scrape_transfer'] else None,
        'perception_bowl_error_max_cm': round(100 * max(bowl_errs), 2) if bowl_errs else None,
        'perception_bowl_error_mean_cm': round(100 * sum(bowl_errs) / len(bowl_errs), 2) if bowl_errs else None,
        'perception_handle_error_cm': round(100 * errs['oven_handle'], 2) if 'oven_handle' in errs else None,
        'perception_errors_cm': {k: round(100 * v, 2) for k, v in errs.items()},   # last look at each object
        'failures': [f"{r['primitive']}({r['target']}): {r['failure_reason']}" for r in rows if not r['success']],
    }
    world.close()
    if args.json:
        print(json.dumps({'steps': rows}))
        print(json.dumps(out))
    else:
        for k, v in out.items():
            print(f'{k:32s} {v}')
    return 0 if out['succeeded'] == out['primitives'] else 1


def main(argv=None) -> int:
    """Stand-alone entry (``python -m pr2_sim_bridge.sim_bench``)."""
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    add_arguments(ap)
    return run(ap.parse_args(argv))


if __name__ == '__main__':
    sys.exit(main())
