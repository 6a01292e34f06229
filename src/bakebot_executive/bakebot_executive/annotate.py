"""bakebot-plan-annotate: make, check and freeze plan annotations of RISeC recipes.

RISeC texts are not stored in this repository: an annotation file names its source
(`risec: dev/<stem>`) and keeps each sentence's span and content hash.  While annotating, the
working copy also carries the sentence text; `freeze` drops it.

    bakebot-plan-annotate skeleton --risec DIR --split dev --out WORK/
    bakebot-plan-annotate check --risec DIR WORK/*.yaml
    bakebot-plan-annotate freeze --risec DIR WORK/ data/annotations/risec/dev/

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
    for i, s in enumerate(recipe.sentences):
        ctx = F.build_context(i, s.text, 0, len(s.text), [], names, None)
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


def _load_work(path: Path, risec: Path) -> C.Recipe:
    return C.load_recipe(path, 'work', risec)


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
    args = ap.parse_args(argv)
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


if __name__ == '__main__':  # pragma: no cover
    sys.exit(main())
