"""``pr2-bench rtf``: the real-time factor of motion phases and of waits, on inferred plans of real recipes.

Each recipe text is parsed and planned by the executive's public inference API
(``bakebot_executive.inference``, read-only, default weights, the AKG senses of the in-process reasoner);
the plan's robot actions go to the bridge core in this process as the executive sends them, with the
executive's default parameters (pour 3 s, mix 10 circles at 0.7 of the radius: the bridge's defaults are the
same, checked by bringup's config test). Human steps are skipped.

A *wait* is sim time that passes without physics (``World.advance_clock``: preheat, the bake's wait,
cool, wait); everything else is a *motion phase* (physics-stepped or kinematic). For each the bench reports
sim seconds, wall seconds and their ratio, per recipe, plus pour transfer and mixing containment, and where the
motion wall time goes: each primitive's motion steps (its feedback), with their physics steps.

Recipes: ``recipes/*.txt`` and the own annotated recipes of the plan corpus (``--recipes`` names them).
"""
from __future__ import annotations

import json
import os
import time
from pathlib import Path

import numpy as np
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


class PhaseClock:
    """Wall time and physics steps per motion phase, the waits inside a phase left out.

    ``switch(name)`` closes the running phase and opens ``name`` (None: no phase runs); ``now``, ``steps``
    and ``wait_wall`` read the wall clock, the world's physics step count and the wall time spent in waits so
    far (injectable, so the accounting is tested with a fake clock).
    """

    def __init__(self, steps, wait_wall, now=time.perf_counter) -> None:
        self._steps, self._wait_wall, self._now = steps, wait_wall, now
        self.phases: dict[str, dict] = {}    # '<primitive>/<motion>' -> {'wall_s', 'physics_steps'}
        self._name: str | None = None
        self._t = self._n = self._w = 0.0

    def switch(self, name: str | None = None) -> None:
        if self._name is not None:
            ph = self.phases.setdefault(self._name, {'wall_s': 0.0, 'physics_steps': 0})
            ph['wall_s'] += self._now() - self._t - (self._wait_wall() - self._w)
            ph['physics_steps'] += self._steps() - self._n
        self._name, self._t, self._n, self._w = name, self._now(), self._steps(), self._wait_wall()


def run_recipe(ref: str, inferencer, senses, log=print, mixing: dict | None = None,
               until_last_mix: bool = False, physics_everywhere: bool = False) -> dict:
    """Plan one recipe and run it in a fresh world; the split real-time factors. ``mixing`` overrides
    kitchen.yaml's ``mixing`` keys; ``until_last_mix`` stops after the plan's last mix;
    ``physics_everywhere`` steps the physics through every motion (the baseline of the kinematic moves)."""
    from bakebot_executive import inference

    from .primitives import Primitives
    from .world import World

    parsed, _ = inference.parse(recipe_text(ref))
    plan = inferencer.infer(parsed, senses=senses)
    goals = bridge_goals(plan)
    if until_last_mix:
        last = max((i for i, g in enumerate(goals) if g[0] == 'mix'), default=len(goals) - 1)
        goals = goals[:last + 1]
    world = World()
    world.physics_everywhere = physics_everywhere
    if mixing:
        world.cfg.setdefault('mixing', {}).update(mixing)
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
    clock = PhaseClock(lambda: world.physics_steps, lambda: waits['wall'])
    try:
        t_all, c_all = time.perf_counter(), time.process_time()
        sim0 = world.sim_time
        for prim, target, dest, params in goals:
            t = time.perf_counter()
            s = world.sim_time
            clock.switch(prim)
            r = prims.run(prim, target, dest, params,
                          feedback=lambda i, n, motion, detail, prim=prim: clock.switch(f'{prim}/{motion}'))
            clock.switch()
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
            'pour_transfer': prims.metrics['pour_transfer'], 'mix_containment': prims.metrics['mix_containment'],
            'phases': clock.phases}


def run_rtf(args) -> dict:
    """All recipes; a table and the JSON summary."""
    from bakebot_executive import inference
    inferencer = inference.PlanInferencer.load_default()
    senses, _ = inference.default_core_of()
    rows, base = [], {}
    for ref in args.recipes:
        print(f'{ref}:', flush=True)
        rows.append(run_recipe(ref, inferencer, senses))
        if getattr(args, 'baseline', False):
            print(f'{ref} (baseline: physics-stepped through every motion):', flush=True)
            base[ref] = run_recipe(ref, inferencer, senses, physics_everywhere=True)
    print(f"{'recipe':34s} {'steps ok':>9s} {'motion sim/wall':>17s} {'motion RTF':>10s} {'(CPU)':>6s} "
          f"{'waits RTF':>10s} {'pour min':>8s} {'mix min':>8s}")
    for r in rows:
        print(f"{r['recipe']:34s} {r['ok']:>4d}/{r['n']:<4d} {r['motion_sim_s']:7.1f}/{r['motion_wall_s']:6.1f} s "
              f"{r['motion_rtf']:10.1f} {r['motion_rtf_cpu']:6.1f} {r['wait_rtf']:10.0f} "
              f"{min(r['pour_transfer'], default=float('nan')):8.2f} "
              f"{min(r['mix_containment'], default=float('nan')):8.2f}")
    phases: dict[str, dict] = {}
    for r in rows:
        for name, ph in r['phases'].items():
            tot = phases.setdefault(name, {'wall_s': 0.0, 'physics_steps': 0})
            tot['wall_s'] += ph['wall_s']
            tot['physics_steps'] += ph['physics_steps']
    motion_all = sum(r['motion_wall_s'] for r in rows)
    print(f"where the motion wall time goes (all recipes; a phase is a primitive's motion step): "
          f"{'wall s':>7s} {'share':>6s} {'physics steps':>14s} {'ms/step':>8s}")
    for name, ph in sorted(phases.items(), key=lambda kv: -kv[1]['wall_s'])[:12]:
        print(f"  {name:34s} {ph['wall_s']:7.1f} {ph['wall_s'] / max(motion_all, 1e-9):6.1%} "
              f"{ph['physics_steps']:14d} " +
              (f"{1e3 * ph['wall_s'] / ph['physics_steps']:8.2f}" if ph['physics_steps'] else f"{'-':>8s}"))
    motion_sim = sum(r['motion_sim_s'] for r in rows)
    motion_wall = sum(r['motion_wall_s'] for r in rows)
    motion_cpu = sum(r['motion_cpu_s'] for r in rows)
    out = {'recipes': rows, 'phases': phases, 'motion_rtf_all': motion_sim / max(motion_wall, 1e-9),
           'motion_rtf_cpu_all': motion_sim / max(motion_cpu, 1e-9),
           'motion_rtf_min': min(r['motion_rtf'] for r in rows), 'load_1min': os.getloadavg()[0]}
    print(f"all recipes: motion phases {out['motion_rtf_all']:.1f}x real time, {out['motion_rtf_cpu_all']:.1f}x "
          f"per CPU second (slowest recipe {out['motion_rtf_min']:.1f}x; load {out['load_1min']:.1f})")
    if base:
        out['baseline'] = baseline_ratios(rows, base)
        b = out['baseline']
        print('against the baseline in this run (every motion physics-stepped, the same plans and world):')
        for ref, r in b['per_recipe'].items():
            print(f"  {ref:34s} motion RTF {r['motion_rtf']:5.1f} vs {r['baseline_motion_rtf']:5.1f}: "
                  f"{r['ratio']:.2f}x ({r['steps_ok']}/{r['n']} vs {r['baseline_steps_ok']}/{r['n']} steps ok)")
        print(f"  all recipes: {b['ratio_wall']:.2f}x the baseline's motion RTF (wall), {b['ratio_cpu']:.2f}x per CPU second")
    if args.out:
        Path(args.out).write_text(json.dumps(out, indent=1))
    return out


def baseline_ratios(rows: list, base: dict) -> dict:
    """Motion real-time factor over the baseline's, per recipe and over all (sim over wall, and over CPU)."""
    per = {}
    for r in rows:
        b = base[r['recipe']]
        per[r['recipe']] = {'motion_rtf': r['motion_rtf'], 'baseline_motion_rtf': b['motion_rtf'],
                            'ratio': r['motion_rtf'] / max(b['motion_rtf'], 1e-9), 'steps_ok': r['ok'],
                            'baseline_steps_ok': b['ok'], 'n': r['n']}

    def total(rs, key):
        return sum(x['motion_sim_s'] for x in rs) / max(sum(x[key] for x in rs), 1e-9)
    bs = [base[r['recipe']] for r in rows]
    return {'per_recipe': per,
            'ratio_wall': total(rows, 'motion_wall_s') / max(total(bs, 'motion_wall_s'), 1e-9),
            'ratio_cpu': total(rows, 'motion_cpu_s') / max(total(bs, 'motion_cpu_s'), 1e-9)}


def _blade_variant(name: str) -> dict:
    """``fixed-oneway`` / ``tangent-alternate-inout`` / ... -> kitchen.yaml mixing overrides."""
    parts = name.split('-')
    blade, way, extra = parts[0], parts[1] if len(parts) > 1 else '', parts[2:]
    if blade not in ('fixed', 'tangent') or way not in ('oneway', 'alternate') or extra not in ([], ['inout']):
        raise ValueError(f'variant {name!r}: <fixed|tangent>-<oneway|alternate>[-inout]')
    return {'blade_yaw': blade, 'alternate': way == 'alternate', 'radii': [1.0, 0.5] if extra else [1.0]}


def run_mixing(args) -> dict:
    """``pr2-bench mixing``: the mixing index before and after each mix of a recipe's inferred plan, for each
    stirring variant (``--variants``) in the same run."""
    from bakebot_executive import inference
    inferencer = inference.PlanInferencer.load_default()
    senses, _ = inference.default_core_of()
    variants = [v for v in (getattr(args, 'variants', '') or '').split(',') if v] or ['']

    def fmt(v):
        return '   -' if v is None else f'{v:7.3f}'
    runs = []
    for variant in variants:
        over = _blade_variant(variant) if variant else {}
        r = run_recipe(args.recipe, inferencer, senses, mixing=over,
                       until_last_mix=bool(getattr(args, 'until_last_mix', False)))
        mixes = [dict(step['data'], outcome=step['outcome'], target=step['target'], n=k + 1)
                 for k, step in enumerate(s for s in r['steps'] if s['primitive'] == 'mix')]
        threshold = next((m['mixing_threshold'] for m in mixes if 'mixing_threshold' in m), float('nan'))
        print(f"{args.recipe} [{variant or 'kitchen.yaml'}]: {len(mixes)} mixes (mixed at index >= {threshold:.2f}, "
              f"kitchen.yaml mixing.index / threshold)")
        print(f"{'mix':>4s} {'before':>7s} {'after':>7s} {'extra rounds':>13s} {'outcome':>10s} {'kept':>6s}"
              f"  per ingredient after")
        for m in mixes:
            per = ', '.join(f'{k} {v:.2f}' for k, v in sorted((m.get('mixing_index_per_ingredient') or {}).items())
                            if v is not None)
            print(f"{m['n']:4d} {fmt(m.get('mixing_index_before'))} {fmt(m.get('mixing_index_after'))} "
                  f"{m.get('extra_rounds', 0):13d} {m['outcome']:>10s} {m.get('containment', float('nan')):6.3f}  {per}")
        print(f"steps ok {r['ok']}/{r['n']}; pour transfer min "
              f"{min(r['pour_transfer'], default=float('nan')):.3f}, mix containment min "
              f"{min(r['mix_containment'], default=float('nan')):.3f}; motion CPU {r['motion_cpu_s']:.1f} s")
        runs.append({'variant': variant, 'mixing': over, 'mixes': mixes, 'threshold': threshold,
                     'steps_ok': r['ok'], 'steps': r['n'], 'pour_transfer': r['pour_transfer'],
                     'mix_containment': r['mix_containment'], 'motion_cpu_s': r['motion_cpu_s']})
    out = dict(runs[0], recipe=args.recipe, runs=runs, load_1min=os.getloadavg()[0])
    if len(runs) > 1:
        print(f"{'variant':20s} {'first-try passes':>17s} {'min after':>10s} {'mean after':>11s} {'extra rounds':>13s}")
        for run in runs:
            after = [m['mixing_index_after'] for m in run['mixes'] if m.get('mixing_index_after') is not None]
            first = sum(1 for m in run['mixes'] if m['outcome'] == 'succeeded' and not m.get('extra_rounds'))
            print(f"{run['variant']:20s} {first:>10d}/{len(run['mixes']):<6d} "
                  f"{min(after, default=float('nan')):10.3f} {float(np.mean(after)) if after else float('nan'):11.3f} "
                  f"{sum(m.get('extra_rounds', 0) for m in run['mixes']):13d}")
    print(f"load {out['load_1min']:.1f}")
    return out


def add_mixing_arguments(parser) -> None:
    """Options of ``pr2-bench mixing``."""
    parser.add_argument('--recipe', default='recipes/afghan_biscuits.txt',
                        help='recipe file (relative to the repository) or own/<annotated recipe>')
    parser.add_argument('--variants', default='',
                        help='comma-separated stirring variants run one after the other on the same plan: '
                             '<fixed|tangent>-<oneway|alternate>[-inout] (blade yaw, circle direction, every other circle '
                             'at half the radius); default: kitchen.yaml')
    parser.add_argument('--until-last-mix', action='store_true', help="stop after the plan's last mix (no bake)")


def add_rtf_arguments(parser) -> None:
    """Options of ``pr2-bench rtf``."""
    parser.add_argument('--recipes', nargs='+', default=list(DEFAULT_RECIPES),
                        help='recipe files (relative to the repository) or own/<annotated recipe>')
    parser.add_argument('--out', default='', help='write the full JSON here')
    parser.add_argument('--baseline', action='store_true',
                        help='also run every recipe with every motion physics-stepped, and print the ratio')
