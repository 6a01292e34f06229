#!/usr/bin/env python3
"""Sentences executed without a human (issue 5 target >= 90%, BakeBot 76%) on the held-out recipes.

For each held-out annotated recipe: parse (recipe_parser), resolve every verb (akg_reasoner, in
process), infer the plan (PlanInferencer) - or take the gold plan with --gold - assemble it into the
state machine and execute it against the scripted FakeBridge (every bridge primitive succeeds; help
requests are answered 'skip' at once). A sentence counts when every one of its steps was done by
the robot. Baseline in the same run: the same plans with BakeBot's five robot primitives only.

    source env.sh && bakebot-executive-coverage [--weights W]
"""
import argparse
import sys
import time

from bakebot_executive import corpus as C
from bakebot_executive import inference as I
from bakebot_executive.ports import Resolution

from bakebot_bench.checkout import use_test_helpers

use_test_helpers()  # the executive's test fakes
from fakes import FakeBridge  # noqa: E402
from bakebot_executive.executor import ExecConfig, PlanExecutor
from bakebot_executive.help import HelpDesk
from bakebot_executive.machine import AssemblyConfig, assemble
from bakebot_executive.primitives import ROBOT_PRIMITIVES

BAKEBOT_PRIMITIVES = ('pour', 'mix', 'scrape', 'preheat', 'bake')


def akg_resolver():
    """resolve(lemma, obj, context) -> Resolution, from akg_reasoner's Python API."""
    from akg_reasoner import Reasoner
    r = Reasoner.from_default_graph()

    def resolve(lemma, obj='', context=''):
        return Resolution.of_reasoner(r.resolve(lemma, object=obj, context=context), lemma)
    return resolve


def run(plan, parsed, resolutions, primitives, human_on_akg_none=True):
    desk = HelpDesk(lambda q: None, None, 1e-3, 'skip')
    cfg = AssemblyConfig(tuple(primitives), human_on_akg_none)
    assembled = assemble(plan, parsed, resolutions, cfg, recipe_id='bench')
    rep = PlanExecutor(FakeBridge(), desk, ExecConfig()).run(assembled)
    return rep.sentences_without_human()


def gold_plan(recipe, parsed, core_of):
    ctxs = C.gold_contexts(recipe, parsed.get('verbs') or [], core_of)
    gold = C.gold_plans(recipe, ctxs)
    return {'sentences': [{'index': c.index, 'text': c.text,
                           'actions': [I.attribute(c, a).to_dict() for a in acts]} for c, acts in zip(ctxs, gold)],
            'ingredients': recipe.world_ingredients}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--weights', default='', help='plan weights (default: the packaged ones)')
    ap.add_argument('--split', default='test')
    ap.add_argument('--gold', action='store_true', help='execute the gold plans instead of the inferred ones')
    ap.add_argument('-v', '--verbose', action='store_true')
    args = ap.parse_args()
    t0 = time.monotonic()
    resolve = akg_resolver()
    inf = None if args.gold else I.PlanInferencer.load_default(args.weights or None)
    totals = {'ours': [0, 0], 'bakebot': [0, 0], 'ours_no_akg_rule': [0, 0]}
    for recipe in C.load_split(args.split):
        parsed, _ = I.parse(recipe.text, recipe.ingredients)
        sentences = {int(s.get('index', i)): s.get('text', '') for i, s in enumerate(parsed.get('sentences', []))}
        resolutions = {}
        for i, v in enumerate(parsed.get('verbs') or []):
            obj = next((a.get('text', '') for a in v.get('arguments', []) if a.get('role') == 'object'), '')
            resolutions[int(v.get('index', i))] = resolve(v.get('lemma', ''), obj,
                                                          sentences.get(int(v.get('sentence_index', -1)), ''))

        def core_of(lemma, _res=resolutions, _verbs=parsed.get('verbs') or []):
            for v in _verbs:
                if v.get('lemma') == lemma:
                    r = _res.get(int(v.get('index', -1)))
                    return r.action_core if r is not None and r.matched else None
            return None
        if args.gold:
            plan = gold_plan(recipe, parsed, core_of)
        else:
            plan = inf.infer(parsed, core_of=core_of, ingredients=recipe.ingredients).to_dict()
        for key, prims, rule in (('ours', ROBOT_PRIMITIVES, True), ('bakebot', BAKEBOT_PRIMITIVES, True),
                                 ('ours_no_akg_rule', ROBOT_PRIMITIVES, False)):
            ok, n = run(plan, parsed, resolutions, prims, rule)
            totals[key][0] += ok
            totals[key][1] += n
            if args.verbose and key == 'ours':
                print(f'  {recipe.name}: {ok}/{n}')
    src = 'gold' if args.gold else 'inferred'
    print(f'sentences executed without a human ({args.split} split, {src} plans, {time.monotonic() - t0:.0f} s)')
    for key, label in (('ours', 'ours (18 primitives, AKG-none -> human)'),
                       ('ours_no_akg_rule', 'ours without the AKG-none rule'),
                       ('bakebot', "baseline: BakeBot's 5 primitives")):
        ok, n = totals[key]
        print(f'  {label:42s} {ok:3d}/{n:3d} = {100.0 * ok / max(n, 1):5.1f}%')
    o, b = totals['ours'], totals['bakebot']
    print(f'  ratio ours / baseline: {(o[0] / max(o[1], 1)) / max(b[0] / max(b[1], 1), 1e-9):.2f}x')
    return 0


if __name__ == '__main__':
    sys.exit(main())
