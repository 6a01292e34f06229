"""bakebot-plan-annotate: make, check and freeze plan annotations of RISeC recipes.

RISeC texts are not stored in this repository: an annotation file names its source
(`risec: dev/<stem>`) and keeps each sentence's span and content hash.  While annotating, the
working copy also carries the sentence text; `freeze` drops it.

    bakebot-plan-annotate skeleton --risec DIR --split dev --out WORK/
    bakebot-plan-annotate check --risec DIR WORK/*.yaml
    bakebot-plan-annotate freeze --risec DIR WORK/ data/annotations/risec/dev/
    bakebot-plan-annotate agree --risec DIR WORK/*.yaml      # a second annotator vs the committed one

`check` replays each plan through the kitchen model (the same code that expands gold plans for
training and evaluation); it never runs plan inference, so annotators do not see model output.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Sequence

import yaml

from . import corpus as C
from . import features as F
from . import kitchen as K


def skeleton(risec: Path, split: str) -> dict[str, dict]:
    """Empty annotation documents (with sentence texts) for every recipe of a RISeC split."""
    out = {}
    for txt in sorted((risec / split).glob('*.txt')):
        raw = txt.read_text(encoding='utf-8')
        title = txt.stem.split('_', 1)[-1].replace('_', ' ')
        out[txt.stem] = {
            'risec': f'{split}/{txt.stem}', 'title': title, 'ingredients': [],
            'sentences': [{'text': t, 'span': [a, b], 'sha': C.sentence_sha(t), 'plan': ''}
                          for a, b, t in C.risec_sentences(raw)]}
    return out


def check_recipe(recipe: C.Recipe) -> list[str]:
    """Problems of one annotated recipe: bad items, kitchen rule violations, unused ingredients."""
    problems = []
    names = recipe.world_ingredients
    if len(set(names)) != len(names):
        problems.append('an ingredient is listed twice')
    st = K.KitchenState.initial(names)
    used: set[str] = set()
    for i, (s, ctx) in enumerate(zip(recipe.sentences, _contexts(recipe))):
        try:
            acts = C.expand_plan(s.plan, st, ctx.options())
        except (ValueError, IndexError, KeyError) as e:
            problems.append(f'sentence {i + 1} ({s.text!r}): {e}')
            continue
        st = K.run(st, acts)
        for a in acts:
            x = a.arg.get('ingredient') or a.arg.get('object')
            if isinstance(x, str):
                used.add(x)
        if not acts and not s.reason:
            problems.append(f'sentence {i + 1} ({s.text!r}): empty plan without a reason')
    unused = [n for n in names if n not in used]
    if unused:
        problems.append(f"listed but never used by a robot step: {', '.join(unused)} "
                        "(fine only if a human step uses it)")
    return problems


def _contexts(recipe: C.Recipe) -> list[F.SentenceContext]:
    """Sentence contexts without parser verbs: what replaying an annotation needs (its numbers)."""
    names = recipe.world_ingredients
    return [F.build_context(i, s.text, 0, len(s.text), [], names, None) for i, s in enumerate(recipe.sentences)]


def expanded(recipe: C.Recipe) -> list[tuple]:
    """Each sentence's gold plan replayed through the kitchen (implied steps added), as the
    signatures exact-match evaluation compares."""
    return [tuple(a.signature() for a in acts) for acts in C.gold_plans(recipe, _contexts(recipe))]


def _singular(name: str) -> str:
    return '_'.join(F.singular(w) for w in name.split('_'))


def align_names(theirs: Sequence[str], ours: Sequence[str]) -> dict[str, str]:
    """Map a second annotator's ingredient names onto the committed ones where they name the same
    food: equal, equal but for plurals, or one name's head noun plus a word of the other
    ("egg" ~ "eggs", "walnuts" ~ "chopped_walnuts" ~ "nuts" is not)."""
    out: dict[str, str] = {}
    free = list(ours)
    for rule in (lambda a, b: a == b, lambda a, b: _singular(a) == _singular(b),
                 lambda a, b: _singular(a).split('_')[-1] == _singular(b).split('_')[-1]
                 and (set(a.split('_')) <= set(b.split('_')) or set(b.split('_')) <= set(a.split('_')))):
        for t in theirs:
            if t in out:
                continue
            hit = next((o for o in free if rule(t, o)), None)
            if hit is not None:
                out[t] = hit
                free.remove(hit)
    return out


def _rename(sig: tuple, names: dict[str, str]) -> tuple:
    return tuple((p[0], tuple((k, names.get(v, v) if isinstance(v, str) else v) for k, v in p[1]))
                 if len(p) > 1 else p for p in sig)


def agreement(pairs: Sequence[tuple[C.Recipe, C.Recipe]]) -> dict:
    """Sentence and recipe agreement of two annotations of the same texts (first: the second
    annotator; second: the committed gold), strict, with ingredient names aligned, and on the
    primitive sequence alone; plus the disagreeing sentences."""
    n = strict = aligned = prims = rec_strict = rec_aligned = lists_equal = 0
    diffs = []
    for theirs, ours in pairs:
        if [s.span for s in theirs.sentences] != [s.span for s in ours.sentences]:
            raise ValueError(f'{theirs.source}: the two annotations split the text differently')
        names = align_names(theirs.world_ingredients, ours.world_ingredients)
        lists_equal += sorted(names.get(x, x) for x in theirs.world_ingredients) == sorted(ours.world_ingredients)
        ok_s = ok_a = True
        for s, a, b in zip(ours.sentences, expanded(theirs), expanded(ours)):
            n += 1
            a2 = _rename(a, names)
            strict += a == b
            aligned += a2 == b
            prims += [x[0] for x in a] == [x[0] for x in b]
            ok_s &= a == b
            ok_a &= a2 == b
            if a2 != b:
                diffs.append({'recipe': ours.source, 'text': s.text,
                              'second': [_short(x) for x in a2], 'committed': [_short(x) for x in b]})
        rec_strict += ok_s
        rec_aligned += ok_a
    r = max(len(pairs), 1)
    return {'recipes': len(pairs), 'sentences': n,
            'sentence_strict': strict / max(n, 1), 'sentence_aligned': aligned / max(n, 1),
            'sentence_primitives': prims / max(n, 1),
            'recipe_strict': rec_strict / r, 'recipe_aligned': rec_aligned / r,
            'ingredient_lists_equal': lists_equal / r, 'disagreements': diffs}


def _short(sig: tuple) -> str:
    if len(sig) < 2 or not sig[1]:
        return sig[0]
    return f"{sig[0]}({', '.join(str(v) for _, v in sig[1])})"


def freeze_doc(doc: dict) -> dict:
    """The committed form: no sentence texts."""
    out = {k: v for k, v in doc.items() if k != 'sentences'}
    sents = []
    for s in doc['sentences']:
        item = {'span': list(s['span']), 'sha': s['sha'], 'plan': s.get('plan') or ''}
        if s.get('reason'):
            item['reason'] = s['reason']
        sents.append(item)
    out['sentences'] = sents
    return out


class _Flow(list):
    pass


def _dump(doc: dict) -> str:
    yaml.add_representer(_Flow, lambda d, v: d.represent_sequence('tag:yaml.org,2002:seq', v,
                                                                  flow_style=True))
    doc = dict(doc)
    doc['sentences'] = [dict(s, span=_Flow(s['span'])) for s in doc['sentences']]
    return yaml.dump(doc, sort_keys=False, allow_unicode=True, width=110)


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog='bakebot-plan-annotate', description=__doc__.split('\n')[0])
    sub = ap.add_subparsers(dest='cmd', required=True)
    a = sub.add_parser('skeleton', help='write empty annotation files for a RISeC split')
    a.add_argument('--risec', required=True)
    a.add_argument('--split', required=True)
    a.add_argument('--out', required=True)
    b = sub.add_parser('check', help='check annotation files against the kitchen model')
    b.add_argument('--risec')
    b.add_argument('files', nargs='+')
    c = sub.add_parser('freeze', help='write the committed form (no texts) of checked files')
    c.add_argument('--risec', required=True)
    c.add_argument('src')
    c.add_argument('dst')
    d = sub.add_parser('agree', help="a second annotator's files against the committed annotations "
                                     'of the same texts')
    d.add_argument('--risec')
    d.add_argument('--json', action='store_true')
    d.add_argument('-v', '--verbose', action='store_true', help='list every disagreeing sentence')
    d.add_argument('files', nargs='+')
    args = ap.parse_args(argv)
    if args.cmd == 'agree':
        return _agree_main(args)
    if args.cmd == 'skeleton':
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        for stem, doc in skeleton(Path(args.risec), args.split).items():
            (out / f'{stem}.yaml').write_text(_dump(doc))
        print(f'wrote {len(list(out.glob("*.yaml")))} files to {out}')
        return 0
    if args.cmd == 'check':
        bad = 0
        for f in args.files:
            try:
                problems = check_recipe(C.load_recipe(Path(f), 'work', args.risec))
            except (OSError, ValueError, KeyError, TypeError) as e:
                problems = [f'cannot load: {e}']
            hard = [p for p in problems if not p.startswith('listed but never used')]
            bad += bool(hard)
            status = 'ok' if not problems else ('warn' if not hard else 'ERROR')
            print(f'{status:5} {f}')
            for p in problems:
                print(f'      {p}')
        print(f'{len(args.files) - bad}/{len(args.files)} files without errors')
        return 1 if bad else 0
    src, dst = Path(args.src), Path(args.dst)
    dst.mkdir(parents=True, exist_ok=True)
    n = 0
    for f in sorted(src.glob('*.yaml')):
        recipe = C.load_recipe(f, 'work', args.risec)
        hard = [p for p in check_recipe(recipe) if not p.startswith('listed but never used')]
        if hard:
            print(f'not frozen, fix first: {f}: {hard[0]}', file=sys.stderr)
            continue
        (dst / f.name).write_text(_dump(freeze_doc(yaml.safe_load(f.read_text()))))
        n += 1
    print(f'froze {n} files into {dst}')
    return 0


def _agree_main(args) -> int:
    import json
    pairs = []
    for f in args.files:
        try:
            theirs = C.load_recipe(Path(f), 'work', args.risec)
            split, stem = theirs.source.split('/', 1)
            ours = C.load_recipe(C.ANNOTATIONS / 'risec' / split / f'{stem}.yaml', split, args.risec)
        except (OSError, ValueError, KeyError, TypeError) as e:
            print(f'bakebot-plan-annotate agree: {f}: {e}', file=sys.stderr)
            return 2
        pairs.append((theirs, ours))
    try:
        res = agreement(pairs)
    except ValueError as e:
        print(f'bakebot-plan-annotate agree: {e}', file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(res, indent=2, ensure_ascii=False))
        return 0
    print(f"{res['recipes']} recipes, {res['sentences']} sentences, second annotator vs committed:")
    print(f"  sentences agreeing: {res['sentence_strict']:.1%} strict, {res['sentence_aligned']:.1%} with "
          f"ingredient names aligned, {res['sentence_primitives']:.1%} on the primitives alone")
    print(f"  recipes agreeing:   {res['recipe_strict']:.1%} strict, {res['recipe_aligned']:.1%} aligned; "
          f"same ingredient list {res['ingredient_lists_equal']:.1%}")
    if args.verbose:
        for d in res['disagreements']:
            print(f"\n  {d['recipe']}: {d['text']}\n    second:    {'; '.join(d['second']) or '-'}"
                  f"\n    committed: {'; '.join(d['committed']) or '-'}")
    return 0


if __name__ == '__main__':  # pragma: no cover
    sys.exit(main())
