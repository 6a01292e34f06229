"""Command line: bakebot-plan, bakebot-plan-train, bakebot-plan-eval."""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Sequence

from . import corpus as C
from . import inference as I
from . import kitchen as K
from . import model as M


# --- bakebot-plan ------------------------------------------------------------------------------

def plan_main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog='bakebot-plan',
                                 description='Infer the robot plan (BakeBot primitives) of a recipe text.')
    ap.add_argument('text', nargs='?', help='recipe text (or use -f)')
    ap.add_argument('-f', '--file', help="read the recipe from FILE ('-' = stdin)")
    ap.add_argument('--json', action='store_true', help='print the plan as JSON (the plan contract)')
    ap.add_argument('--ingredients', help="comma-separated ingredient list (else taken from the text)")
    ap.add_argument('--no-akg', action='store_true', help='do not use AKG action cores')
    ap.add_argument('--weights', help='weights file (default: the committed one)')
    args = ap.parse_args(argv)
    try:
        if args.file:
            text = sys.stdin.read() if args.file == '-' else Path(args.file).read_text()
        elif args.text is not None:
            text = args.text
        else:
            ap.error('give a recipe TEXT or -f FILE')
        if not text.strip():
            raise ValueError('empty recipe text')
        ingredients = [x.strip() for x in args.ingredients.split(',')] if args.ingredients else None
        plan = plan_text(text, ingredients, use_akg=not args.no_akg, weights=args.weights)
    except (OSError, ValueError) as e:
        print(f'bakebot-plan: error: {e}', file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(plan.to_dict(), indent=2, ensure_ascii=False))
    else:
        print(format_plan(plan))
    return 0


def plan_text(text: str, ingredients: Sequence[str] | None = None, use_akg: bool = True,
              weights: str | None = None) -> I.RecipePlan:
    """Split off title/ingredient lines, parse, and infer (the whole bakebot-plan pipeline)."""
    _title, lines, instructions = I.split_recipe_text(text)
    ingredients = list(ingredients) if ingredients else (lines or None)
    if not instructions.strip():
        raise ValueError('the text has no instructions')
    parsed, _ = I.parse(instructions, ingredients)
    core_of = I.default_core_of()[0] if use_akg else None
    return I.PlanInferencer.load_default(weights).infer(parsed, core_of=core_of, ingredients=ingredients)


def format_plan(plan: I.RecipePlan) -> str:
    """Readable per-sentence table."""
    rows = [('#', 'sentence', 'actions')]
    for s in plan.sentences:
        acts = '; '.join(short(a) for a in s.actions) or '-'
        rows.append((str(s.index), s.text, acts))
    w0 = max(len(r[0]) for r in rows)
    w1 = min(60, max(len(r[1]) for r in rows))
    out = [f'ingredients: {", ".join(plan.ingredients) or "(none found)"}   model: {plan.model}']
    for r in rows:
        text = r[1] if len(r[1]) <= w1 else r[1][:w1 - 3] + '...'
        out.append(f'{r[0]:>{w0}}  {text:<{w1}}  {r[2]}')
    return '\n'.join(out)


def short(a: I.PlannedAction) -> str:
    """Fig. 4 style: pour(butter, bowl); preheat(180 C); bake(sheet, 15 min)."""
    g = a.args
    p = a.primitive
    if p == 'pour':
        return f"pour({g['ingredient']}, bowl)"
    if p in ('mix',):
        return 'mix(bowl)'
    if p == 'scrape':
        return 'scrape()'
    if p == 'preheat':
        return f"preheat({g['temperature_c']} °C)"
    if p == 'bake':
        dur = f", {_mins(g['duration_s'])}" if 'duration_s' in g else ''
        return f'bake(sheet{dur})'
    if p == 'human':
        return f"human('{g.get('verb', '')}')"
    inner = ', '.join(f"{_mins(v) if k == 'duration_s' else v}" for k, v in g.items()
                      if k not in ('container', 'destination') or p in ('place', 'sprinkle'))
    return f'{p}({inner})'


def _mins(seconds) -> str:
    s = float(seconds)
    return f'{s / 60:g} min' if s >= 60 else f'{s:g} s'


# --- shared corpus plumbing ------------------------------------------------------------------------

def recipe_contexts(recipe: C.Recipe, core_of) -> list:
    """Parse the recipe's instruction text and build gold-aligned sentence contexts."""
    parsed, _ = I.parse(recipe.text, recipe.ingredients)
    return C.gold_contexts(recipe, parsed.get('verbs') or [], core_of)


def training_data(recipes: Sequence[C.Recipe], core_of) -> list[list[M.TrainingSentence]]:
    data = []
    for r in recipes:
        ctxs = recipe_contexts(r, core_of)
        golds = C.gold_plans(r, ctxs)
        st = K.KitchenState.initial(r.world_ingredients)
        sents = []
        for ctx, gold in zip(ctxs, golds):
            sents.append(M.TrainingSentence(ctx, st, gold))
            st = K.run(st, gold)
        data.append(sents)
    return data


# --- bakebot-plan-train ------------------------------------------------------------------------------

def train_main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog='bakebot-plan-train',
                                 description='Learn the log-linear plan model from data/annotations/train.')
    ap.add_argument('--out', default=str(I.WEIGHTS_FILE), help='weights file to write')
    ap.add_argument('--epochs', type=int, default=12)
    ap.add_argument('--lr', type=float, default=0.3)
    ap.add_argument('--l2', type=float, default=1e-4)
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument('--limit', type=int, default=0, help='train on the first N recipes only')
    ap.add_argument('-q', '--quiet', action='store_true')
    args = ap.parse_args(argv)
    log = (lambda m: None) if args.quiet else (lambda m: print(m, file=sys.stderr))
    recipes = C.load_split('train')
    if args.limit:
        recipes = recipes[:args.limit]
    problems = C.check(recipes)
    if problems:
        print('annotation problems:\n  ' + '\n  '.join(problems), file=sys.stderr)
        return 1
    _, parser_name = I.parse('Mix well.')
    core_of, core_name = I.default_core_of()
    variants = {'without_akg': None}
    if core_of is not None:
        variants['with_akg'] = core_of
    models = {}
    t0 = time.time()
    for name, fn in variants.items():
        log(f'training {name} on {len(recipes)} recipes (parser: {parser_name}, cores: '
            f'{core_name if fn else "off"})')
        data = training_data(recipes, fn)
        models[name] = M.train(data, epochs=args.epochs, lr=args.lr, l2=args.l2, seed=args.seed,
                               meta={'variant': name}, log=log)
        log(f'  {models[name].n_weights()} weights')
    meta = {'train_recipes': len(recipes), 'train_sentences': sum(len(r.sentences) for r in recipes),
            'parser': parser_name, 'core_source': core_name if core_of else 'none', 'epochs': args.epochs,
            'lr': args.lr, 'l2': args.l2, 'seed': args.seed,
            'command': 'bakebot-plan-train' + (f' --epochs {args.epochs}' if args.epochs != 12 else '')}
    M.save(models, Path(args.out), meta)
    print(f'wrote {args.out}: {", ".join(models)} ({time.time() - t0:.1f} s)')
    return 0


# --- bakebot-plan-eval ---------------------------------------------------------------------------------

def evaluate(inferencer: I.PlanInferencer, recipes: Sequence[C.Recipe], variant: str, core_of) -> dict:
    """Sentence- and recipe-level exact match (BakeBot 5.2) and the no-human share."""
    n_sent = n_sent_ok = n_rec_ok = n_nohuman = n_gold_nohuman = 0
    per_recipe = []
    for r in recipes:
        ctxs = recipe_contexts(r, core_of if variant == 'with_akg' else None)
        golds = C.gold_plans(r, ctxs)
        plan = inferencer.decode(ctxs, r.world_ingredients, variant)
        ok_all = True
        sents = []
        for sp, gold in zip(plan.sentences, golds):
            pred_sig = [a.action.signature() for a in sp.actions]
            gold_sig = [a.signature() for a in gold]
            ok = pred_sig == gold_sig
            n_sent += 1
            n_sent_ok += ok
            n_nohuman += not sp.needs_human
            n_gold_nohuman += not any(a.primitive == 'human' for a in gold)
            ok_all &= ok
            sents.append({'text': sp.text, 'ok': ok, 'pred': [short(a) for a in sp.actions],
                          'gold': [short(I.PlannedAction(a.primitive, a.arg)) for a in gold]})
        n_rec_ok += ok_all
        per_recipe.append({'recipe': r.name, 'title': r.title, 'ok': ok_all, 'sentences': sents})
    return {'variant': variant, 'recipes': len(recipes), 'sentences': n_sent,
            'sentence_exact': n_sent_ok / max(n_sent, 1), 'sentence_exact_n': n_sent_ok,
            'recipe_exact': n_rec_ok / max(len(recipes), 1), 'recipe_exact_n': n_rec_ok,
            'no_human_share': n_nohuman / max(n_sent, 1),
            'gold_no_human_share': n_gold_nohuman / max(n_sent, 1), 'per_recipe': per_recipe}


def eval_main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog='bakebot-plan-eval',
                                 description='Exact-match accuracy of plan inference on the held-out test set.')
    ap.add_argument('--json', action='store_true')
    ap.add_argument('--weights', help='weights file (default: the committed one)')
    ap.add_argument('--split', default='test', help="annotation split to evaluate (default: test)")
    ap.add_argument('-v', '--verbose', action='store_true', help='show every wrong sentence')
    args = ap.parse_args(argv)
    try:
        inferencer = I.PlanInferencer.load_default(args.weights)
        recipes = C.load_split(args.split)
    except (OSError, ValueError) as e:
        print(f'bakebot-plan-eval: error: {e}', file=sys.stderr)
        return 2
    core_of, core_name = I.default_core_of()
    _, parser_name = I.parse('Mix well.')
    results = {'without_akg': evaluate(inferencer, recipes, 'without_akg', None)}
    if core_of is not None and 'with_akg' in inferencer.models:
        results['with_akg'] = evaluate(inferencer, recipes, 'with_akg', core_of)
    report = {'split': args.split, 'parser': parser_name, 'core_source': core_name,
              'weights_meta': inferencer.meta, 'results': results,
              'baseline_bakebot': {'sentence_exact': 0.49, 'recipe_exact': 0.2667, 'no_human_share': 0.76}}
    if args.json:
        print(json.dumps(report, indent=2, ensure_ascii=False))
        return 0
    print(f'split: {args.split} ({len(recipes)} recipes)   parser: {parser_name}   cores: {core_name}')
    print(f"{'variant':<12} {'sentence exact':>18} {'recipe exact':>15} {'no-human':>9} {'gold no-human':>14}")
    for name, r in results.items():
        print(f"{name:<12} {r['sentence_exact']:>7.1%} ({r['sentence_exact_n']:>3}/{r['sentences']:<3}) "
              f"{r['recipe_exact']:>7.1%} ({r['recipe_exact_n']:>2}/{r['recipes']:<2}) "
              f"{r['no_human_share']:>8.1%} {r['gold_no_human_share']:>13.1%}")
    print(f"{'BakeBot':<12} {'49.0%':>7} ({'':>7}) {'26.7%':>7} ({'4/15':>5}) {'76.0%':>8}")
    best = results.get('with_akg') or results['without_akg']
    for rec in best['per_recipe']:
        if 'afghan' in rec['recipe'] or args.verbose and not rec['ok']:
            print(f"\n{rec['title']} ({best['variant']}): {'EXACT' if rec['ok'] else 'wrong'}")
            for s in rec['sentences']:
                mark = 'ok ' if s['ok'] else 'ERR'
                print(f"  {mark} {s['text']}\n      pred: {'; '.join(s['pred']) or '-'}")
                if not s['ok']:
                    print(f"      gold: {'; '.join(s['gold']) or '-'}")
    return 0


if __name__ == '__main__':  # pragma: no cover
    sys.exit(plan_main())
