"""``pr2-bench rtf``: the real-time factor of motion phases and of waits, on inferred plans of real recipes.

Each recipe text is parsed and planned by the executive's public inference API
(``bakebot_executive.inference``, read-only, default weights, the AKG senses of the in-process reasoner);
the plan's robot actions go to the bridge core in this process as the executive sends them, with the
executive's default parameters (pour 3 s, mix 10 circles at 0.7 of the radius: the bridge's defaults are the
same, checked by bringup's config test). Human steps are skipped.

A *wait* is sim time that passes without physics (``World.advance_clock``: preheat, the bake's wait,
cool, wait); everything else is a *motion phase* (physics-stepped or kinematic). For each the bench reports
sim seconds, wall seconds and their ratio, per recipe, plus pour transfer and mixing containment.

Recipes: ``recipes/*.txt`` and the own annotated recipes of the plan corpus (``--recipes`` names them).
"""
from __future__ import annotations

import json
import os
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[3]
DEFAULT_RECIPES = ('recipes/afghan_biscuits.txt', 'recipes/quick_butter_cookies.txt', 'recipes/short_test.txt',
                   'own/ginger_biscuits', 'own/cocoa_brownies', 'own/coconut_cookies')
_OWN = Path('src/bakebot_executive/bakebot_executive/data/annotations/own')


def recipe_text(ref: str) -> str:
    """A recipe file, or ``own/<name>``: an annotated recipe's ingredient lines and sentences."""
    if ref.startswith('own/'):
        name = ref[4:]
        hits = sorted((ROOT / _OWN).glob(f'*/{name}.yaml'))
        if not hits:
            raise FileNotFoundError(f'no annotated recipe {name!r} under {_OWN}')
        d = yaml.safe_load(hits[0].read_text())
        return d['title'] + '\n\nIngredients:\n' + '\n'.join(d['ingredients']) + '\n\nMethod:\n' + \
            ' '.join(s['text'] for s in d['sentences']) + '\n'
    return (ROOT / ref).read_text()


def bridge_goals(plan) -> list[tuple[str, str, str, dict]]:
    """(primitive, target, destination, params) of the plan's robot actions, mise en place first."""
    goals = [('mise_en_place', '', '', {'ingredients': list(plan.ingredients)})]
    for _, a in plan.steps():
        args = a.args
        if a.primitive == 'human':
            continue
        params = {k: args[k] for k in ('temperature_c',) if k in args}
        dur = args.get('duration_s', args.get('duration'))
        if dur is not None:
            params['duration'] = float(dur)
        target = args.get('ingredient') or args.get('source') or args.get('container') or args.get('target', '')
        goals.append((a.primitive, str(target or ''), str(args.get('destination', '') or ''), params))
    return goals


def run_recipe(ref: str, inferencer, senses, log=print) -> dict:
    """Plan one recipe and run it in a fresh world; the split real-time factors."""
    from bakebot_executive import inference

    from .primitives import Primitives
    from .world import World

    parsed, _ = inference.parse(recipe_text(ref))
    plan = inferencer.infer(parsed, senses=senses)
    goals = bridge_goals(plan)
    world = World()
    prims = Primitives(world)
    waits = {'sim': 0.0, 'wall': 0.0, 'cpu': 0.0}
    original = world.advance_clock

    def timed_advance(seconds):
        t, c = time.perf_counter(), time.process_time()
        original(seconds)
        waits['sim'] += seconds
        waits['wall'] += time.perf_counter() - t
        waits['cpu'] += time.process_time() - c
    world.advance_clock = timed_advance
    steps = []
    try:
        t_all, c_all = time.perf_counter(), time.process_time()
        sim0 = world.sim_time
        for prim, target, dest, params in goals:
            t = time.perf_counter()
            s = world.sim_time
            r = prims.run(prim, target, dest, params)
            steps.append({'primitive': prim, 'target': target, 'outcome': r.outcome, 'sim_s': world.sim_time - s,
                          'wall_s': time.perf_counter() - t, 'detail': r.detail or r.failure_reason,
                          'data': {k: v for k, v in r.data.items() if k.startswith('mixing_')
                                   or k in ('extra_rounds', 'containment', 'placed_on')}})
            log(f'  {prim:14s} {target:14s} {"ok" if r.success else r.outcome:10s} sim {world.sim_time - s:7.1f} s '
                f'wall {time.perf_counter() - t:6.2f} s')
        wall = time.perf_counter() - t_all
        cpu = time.process_time() - c_all
        sim = world.sim_time - sim0
    finally:
        world.close()
    motion_sim, motion_wall = sim - waits['sim'], wall - waits['wall']
    return {'recipe': ref, 'steps': steps, 'ok': sum(1 for s in steps if s['outcome'] == 'succeeded'),
            'n': len(steps), 'sim_s': sim, 'wall_s': wall,
            'motion_sim_s': motion_sim, 'motion_wall_s': motion_wall,
            'motion_rtf': motion_sim / max(motion_wall, 1e-9),
            'motion_cpu_s': cpu - waits['cpu'], 'motion_rtf_cpu': motion_sim / max(cpu - waits['cpu'], 1e-9),
            'wait_sim_s': waits['sim'], 'wait_wall_s': waits['wall'],
            'wait_rtf': waits['sim'] / max(waits['wall'], 1e-9),
            'pour_transfer': prims.metrics['pour_transfer'], 'mix_containment': prims.metrics['mix_containment']}


def run_rtf(args) -> dict:
    """All recipes; a table and the JSON summary."""
    from bakebot_executive import inference
    inferencer = inference.PlanInferencer.load_default()
    senses, _ = inference.default_core_of()
    rows = []
    for ref in args.recipes:
        print(f'{ref}:', flush=True)
        rows.append(run_recipe(ref, inferencer, senses))
    print(f"{'recipe':34s} {'steps ok':>9s} {'motion sim/wall':>17s} {'motion RTF':>10s} {'(CPU)':>6s} "
          f"{'waits RTF':>10s} {'pour min':>8s} {'mix min':>8s}")
    for r in rows:
        print(f"{r['recipe']:34s} {r['ok']:>4d}/{r['n']:<4d} {r['motion_sim_s']:7.1f}/{r['motion_wall_s']:6.1f} s "
              f"{r['motion_rtf']:10.1f} {r['motion_rtf_cpu']:6.1f} {r['wait_rtf']:10.0f} "
              f"{min(r['pour_transfer'], default=float('nan')):8.2f} "
              f"{min(r['mix_containment'], default=float('nan')):8.2f}")
    motion_sim = sum(r['motion_sim_s'] for r in rows)
    motion_wall = sum(r['motion_wall_s'] for r in rows)
    motion_cpu = sum(r['motion_cpu_s'] for r in rows)
    out = {'recipes': rows, 'motion_rtf_all': motion_sim / max(motion_wall, 1e-9),
           'motion_rtf_cpu_all': motion_sim / max(motion_cpu, 1e-9),
           'motion_rtf_min': min(r['motion_rtf'] for r in rows), 'load_1min': os.getloadavg()[0]}
    print(f"all recipes: motion phases {out['motion_rtf_all']:.1f}x real time, {out['motion_rtf_cpu_all']:.1f}x "
          f"per CPU second (slowest recipe {out['motion_rtf_min']:.1f}x; load {out['load_1min']:.1f})")
    if args.out:
        Path(args.out).write_text(json.dumps(out, indent=1))
    return out


def run_mixing(args) -> dict:
    """``pr2-bench mixing``: the mixing index before and after each mix of a recipe's inferred plan."""
    from bakebot_executive import inference
    inferencer = inference.PlanInferencer.load_default()
    senses, _ = inference.default_core_of()
    r = run_recipe(args.recipe, inferencer, senses)
    mixes = [dict(step['data'], outcome=step['outcome'], target=step['target'], n=k + 1)
             for k, step in enumerate(s for s in r['steps'] if s['primitive'] == 'mix')]
    threshold = next((m['mixing_threshold'] for m in mixes if 'mixing_threshold' in m), float('nan'))
    print(f"{args.recipe}: {len(mixes)} mixes (mixed at index >= {threshold:.2f}, "
          f"kitchen.yaml mixing.index / threshold)")
    print(f"{'mix':>4s} {'before':>7s} {'after':>7s} {'extra rounds':>13s} {'outcome':>10s}  per ingredient after")

    def fmt(v):
        return '   -' if v is None else f'{v:7.3f}'
    for m in mixes:
        per = ', '.join(f'{k} {v:.2f}' for k, v in sorted((m.get('mixing_index_per_ingredient') or {}).items())
                        if v is not None)
        print(f"{m['n']:4d} {fmt(m.get('mixing_index_before'))} {fmt(m.get('mixing_index_after'))} "
              f"{m.get('extra_rounds', 0):13d} {m['outcome']:>10s}  {per}")
    out = {'recipe': args.recipe, 'mixes': mixes, 'threshold': threshold,
           'steps_ok': r['ok'], 'steps': r['n'], 'load_1min': os.getloadavg()[0]}
    print(f"steps ok {r['ok']}/{r['n']} (load {out['load_1min']:.1f})")
    return out


def add_mixing_arguments(parser) -> None:
    """Options of ``pr2-bench mixing``."""
    parser.add_argument('--recipe', default='recipes/afghan_biscuits.txt',
                        help='recipe file (relative to the repository) or own/<annotated recipe>')


def add_rtf_arguments(parser) -> None:
    """Options of ``pr2-bench rtf``."""
    parser.add_argument('--recipes', nargs='+', default=list(DEFAULT_RECIPES),
                        help='recipe files (relative to the repository) or own/<annotated recipe>')
    parser.add_argument('--out', default='', help='write the full JSON here')
