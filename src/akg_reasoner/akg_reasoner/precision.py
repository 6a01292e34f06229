"""akg-eval-precision: precision per stage and coverage on judged RISeC verb tokens, before vs after, in one run.

The judged samples (data/precision/heldout.tsv, dev.tsv) hold token ids, lemmas, judged cores and sentence
hashes, never RISeC text: the tokens are re-read from $BAKEBOT_RISEC_DIR (or --risec) with recipe_parser,
checked against the hashes, and resolved the way the executive resolves them (lemma, object, sentence).
"Before" is the reasoner at BASELINE_REV, run from `git archive` in a subprocess; "after" is this tree.
Figures are stratified estimates: a sampled token stands for the corpus tokens of its sampling stratum
(the stage at BASELINE_REV), so per-stage and placed precision are weighted by the real counts.
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
import tarfile
import tempfile
from collections import Counter, defaultdict
from dataclasses import dataclass
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

from .graph import DATA_DIR

SAMPLE_DIR = DATA_DIR / 'precision'
BASELINE_REV = 'faf180fedbbd7219e93feb13cf17d7b203515789'   # git HEAD when the samples were judged
PLACED_STAGES = ('direct', 'prefix_trimmed', 'synonym', 'similarity', 'llm')


@dataclass(frozen=True)
class Judged:
    """One judged token of a sample file."""

    id: str
    lemma: str
    particle: str
    core: str          # judged core label or 'none'
    sentence_sha1: str
    stratum: str       # stage at BASELINE_REV when sampled


def load_sample(path: Path) -> List[Judged]:
    """Read a judged sample TSV (comment lines start with '#')."""
    out = []
    for line in path.read_text(encoding='utf-8').splitlines():
        if not line.strip() or line.startswith('#') or line.startswith('id\t'):
            continue
        p = line.split('\t')
        out.append(Judged(p[0], p[1], p[2], p[3], p[4], p[5]))
    return out


def fold_of(recipe_id: str, folds: int = 3) -> int:
    """The recipe's fold: SHA-1 of its id mod 3 (0 is the dev sample, 1 and 2 the held-out sample)."""
    return int(hashlib.sha1(recipe_id.encode('utf-8')).hexdigest(), 16) % folds


def last_change(path: Path) -> str:
    """Return 'commit date' of the last commit that changed path ('uncommitted' outside git)."""
    try:
        out = subprocess.run(['git', 'log', '-1', '--format=%h %cs', '--', str(path)], cwd=path.parent,
                             capture_output=True, text=True, timeout=20)
        return out.stdout.strip() or 'uncommitted'
    except (OSError, subprocess.SubprocessError):
        return 'unknown (no git)'


def resolve_all(reasoner, toks: Sequence[dict]) -> List[Tuple[str, str]]:
    """(match_kind, core) of each token {lemma, object, sentence}, resolved as the executive does."""
    out = []
    for t in toks:
        r = reasoner.resolve(t['lemma'], t['object'], t['sentence'])
        out.append((r.match_kind if r.ok else 'none', r.action_core if r.ok else ''))
    return out


def resolve_at_rev(rev: str, toks: Sequence[dict], repo: Path) -> List[Tuple[str, str]]:
    """Resolve the tokens with the reasoner package of git revision rev (git archive + a subprocess)."""
    with tempfile.TemporaryDirectory(prefix='akg-baseline-') as tmp:
        tar = Path(tmp) / 'src.tar'
        subprocess.run(['git', 'archive', '-o', str(tar), rev, 'src/akg_reasoner/akg_reasoner'], cwd=repo,
                       check=True, timeout=60)
        with tarfile.open(tar) as tf:
            tf.extractall(tmp, filter='data')
        inp = Path(tmp) / 'tokens.json'
        inp.write_text(json.dumps(list(toks)), encoding='utf-8')
        code = ('import json,sys\nfrom akg_reasoner import Reasoner\nr=Reasoner.from_default_graph()\n'
                'toks=json.load(open(sys.argv[1]))\nout=[]\nfor t in toks:\n'
                '    x=r.resolve(t["lemma"],t["object"],t["sentence"])\n'
                '    out.append((x.match_kind if x.ok else "none", x.action_core if x.ok else ""))\n'
                'print(json.dumps(out))\n')
        env = dict(os.environ, PYTHONPATH=str(Path(tmp) / 'src' / 'akg_reasoner'))
        res = subprocess.run([sys.executable, '-c', code, str(inp)], env=env, capture_output=True, text=True,
                             timeout=1200, cwd=tmp)
        if res.returncode != 0:
            raise RuntimeError(f'baseline reasoner at {rev[:10]} failed: {res.stderr[-600:]}')
        return [tuple(x) for x in json.loads(res.stdout.strip().splitlines()[-1])]


def score(judged: Sequence[Judged], answers: Sequence[Tuple[str, str]], strata_counts: Dict[str, int]) -> dict:
    """Per-stage share/precision, placed precision, recall and abstention, weighted by the strata's real counts."""
    n_in = Counter(j.stratum for j in judged)
    w = [strata_counts.get(j.stratum, 0) / n_in[j.stratum] for j in judged]
    total = sum(w) or 1.0
    stages: Dict[str, Dict[str, float]] = defaultdict(lambda: {'n': 0, 'correct': 0, 'w': 0.0, 'w_correct': 0.0})
    for j, (kind, core), wi in zip(judged, answers, w):
        ok = core == j.core if kind != 'none' else j.core == 'none'
        s = stages[kind]
        s['n'] += 1
        s['correct'] += ok
        s['w'] += wi
        s['w_correct'] += wi * ok
    placed = [(j, a, wi) for j, a, wi in zip(judged, answers, w) if a[0] != 'none']
    w_placed = sum(wi for _j, _a, wi in placed)
    w_right = sum(wi for j, a, wi in placed if a[1] == j.core)
    w_actions = sum(wi for j, wi in zip(judged, w) if j.core != 'none')
    w_none = total - w_actions
    w_none_kept = sum(wi for j, a, wi in zip(judged, answers, w) if j.core == 'none' and a[0] == 'none')
    out = {'stages': {}, 'tokens': len(judged)}
    for k in PLACED_STAGES + ('none',):
        if k in stages:
            s = stages[k]
            out['stages'][k] = {'sample': s['n'], 'sample_correct': s['correct'], 'share': s['w'] / total,
                                'precision': s['w_correct'] / s['w'] if s['w'] else 0.0}
    out['placed_share'] = w_placed / total
    out['placed_precision'] = w_right / w_placed if w_placed else 0.0
    out['sample_placed_precision'] = (sum(1 for j, a, _w in placed if a[1] == j.core) / len(placed)) if placed else 0.0
    out['recall_of_actions'] = w_right / w_actions if w_actions else 0.0
    out['non_actions_kept_none'] = w_none_kept / w_none if w_none else 0.0
    return out


def coverage(answers: Sequence[Tuple[str, str]], recipe_of: Sequence[str]) -> dict:
    """Share of corpus tokens per stage and recipes whose verbs are all placed."""
    kinds = Counter(k for k, _c in answers)
    n = len(answers) or 1
    by_recipe: Dict[str, List[bool]] = defaultdict(list)
    for (k, _c), rid in zip(answers, recipe_of):
        by_recipe[rid].append(k != 'none')
    full = sum(1 for v in by_recipe.values() if all(v))
    return {'tokens': len(answers), 'share': {k: kinds[k] / n for k in PLACED_STAGES + ('none',) if kinds[k]},
            'placed_share': 1 - kinds['none'] / n, 'recipes': len(by_recipe),
            'recipes_fully_covered': full / len(by_recipe) if by_recipe else 0.0}


def _fmt(name: str, s: dict) -> List[str]:
    lines = [f'  {name}: placed precision {100 * s["placed_precision"]:.1f}% '
             f'(sample {100 * s["sample_placed_precision"]:.1f}%), placed share {100 * s["placed_share"]:.1f}%, '
             f'recall of real actions {100 * s["recall_of_actions"]:.1f}%, '
             f'non-actions left unplaced {100 * s["non_actions_kept_none"]:.1f}%']
    for k, v in s['stages'].items():
        what = 'right to abstain' if k == 'none' else 'precision'
        lines.append(f'    {k:15s} share {100 * v["share"]:5.1f}%  {what} {100 * v["precision"]:5.1f}%  '
                     f'(sample {v["sample_correct"]}/{v["sample"]})')
    return lines


def main(argv=None) -> int:
    """Entry point of akg-eval-precision."""
    from .reasoner import Reasoner
    from .risec_tokens import risec_dir, tokens_of
    ap = argparse.ArgumentParser(prog='akg-eval-precision', description=__doc__.splitlines()[0])
    ap.add_argument('--risec', type=Path, default=None, help='RISeC folder (default: $BAKEBOT_RISEC_DIR)')
    ap.add_argument('--sample', choices=('heldout', 'dev'), default='heldout')
    ap.add_argument('--baseline-rev', default=BASELINE_REV, help="git revision of 'before' ('' = skip)")
    ap.add_argument('--folds', action='store_true',
                    help='score both samples per recipe fold (SHA-1 of the recipe id mod 3; 0 = dev) instead')
    ap.add_argument('--json', action='store_true')
    ap.add_argument('--errors', action='store_true', help='list the wrong placements (use on dev only)')
    args = ap.parse_args(argv)
    try:
        root = risec_dir(args.risec)
    except FileNotFoundError as exc:
        print(f'akg-eval-precision: {exc}', file=sys.stderr)
        return 2
    path = SAMPLE_DIR / f'{args.sample}.tsv'
    judged_all = load_sample(path)
    if args.folds:
        judged_all = load_sample(SAMPLE_DIR / 'dev.tsv') + load_sample(SAMPLE_DIR / 'heldout.tsv')
    corpus = list(tokens_of(root))
    by_id = {t.id: t for t in corpus}
    judged = [j for j in judged_all if j.id in by_id and by_id[j.id].sentence_hash == j.sentence_sha1]
    missing = len(judged_all) - len(judged)
    toks = [{'lemma': t.lemma, 'object': t.object, 'sentence': t.sentence} for t in corpus]
    recipe_of = [t.id.split(':')[0] for t in corpus]
    pos = {t.id: i for i, t in enumerate(corpus)}
    sample_recipes = {j.id.split(':')[0] for j in judged_all}
    after = resolve_all(Reasoner.from_default_graph(), toks)
    before = resolve_at_rev(args.baseline_rev, toks, Path(__file__).resolve().parents[3]) if args.baseline_rev else None
    strata_src = before if before is not None else after
    # strata counts: the tokens of the sample's recipes by their stage at the baseline (what was sampled from);
    # direct tokens were drawn from all recipes, so their count is the corpus count scaled to the sample's split
    strata = Counter(strata_src[i][0] for i, r in enumerate(recipe_of) if r in sample_recipes)
    report = {'sample': path.name, 'sample_last_change': last_change(path), 'judged': len(judged_all),
              'missing_or_changed': missing, 'baseline_rev': args.baseline_rev[:12], 'strata_counts': dict(strata)}
    for name, ans in (('before', before), ('after', after)):
        if ans is None:
            continue
        report[name] = {'sample': score(judged, [ans[pos[j.id]] for j in judged], strata),
                        'corpus': coverage(ans, recipe_of)}
    if args.folds:
        report['folds'] = {}
        for k in range(3):
            fj = [j for j in judged if fold_of(j.id.split(':')[0]) == k]
            recipes = {j.id.split(':')[0] for j in fj}
            fs = Counter(strata_src[i][0] for i, r in enumerate(recipe_of) if r in recipes)
            report['folds'][k] = score(fj, [after[pos[j.id]] for j in fj], fs)
    if args.errors:
        report['errors'] = [
            {'id': j.id, 'lemma': j.lemma, 'judged': j.core, 'answer': after[pos[j.id]],
             'sentence': by_id[j.id].sentence}
            for j in judged if (after[pos[j.id]][1] or 'none') != j.core]
    if args.json:
        print(json.dumps(report, indent=1))
        return 0
    print(f"judged sample {report['sample']} (last changed {report['sample_last_change']}): {len(judged)} tokens "
          f"found in {root.name} ({missing} missing or with a changed sentence); baseline {report['baseline_rev']}")
    for name in ('before', 'after'):
        if name in report:
            c = report[name]['corpus']
            print(f"{name}: RISeC coverage {100 * c['placed_share']:.1f}% of {c['tokens']} verb tokens, recipes fully "
                  f"covered {100 * c['recipes_fully_covered']:.1f}% of {c['recipes']}")
            print('\n'.join(_fmt('judged sample', report[name]['sample'])))
    for k, f in report.get('folds', {}).items():
        print('\n'.join(_fmt(f"fold {k}{' (dev: the rules were tuned on it)' if k == 0 else ' (held-out)'}, "
                              f"{f['tokens']} tokens", f)))
    for e in report.get('errors', []):
        print(f"  WRONG {e['id']} {e['lemma']}: judged {e['judged']}, got {e['answer']} | {e['sentence']}")
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
