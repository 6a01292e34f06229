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


def run(args) -> int:
    """Run the sequence; print a table (and the JSON line with --json). Returns the exit code."""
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
