"""akg-eval: precision and recall of each cascade stage on the labelled verbs; threshold calibration."""
from __future__ import annotations

from pathlib import Path
from typing import List, Tuple

from .graph import DATA_DIR

LABELLED_PATH = DATA_DIR / 'labelled_verbs.tsv'


def load_labelled(path: Path = LABELLED_PATH) -> List[Tuple[str, str, str]]:
    """Return (verb, expected core label or 'none', note) rows of the labelled set."""
    rows = []
    for line in path.read_text(encoding='utf-8').splitlines():
        if not line.strip() or line.startswith('#'):
            continue
        parts = line.split('\t')
        if parts[0] == 'verb':
            continue
        rows.append((parts[0].strip(), parts[1].strip(), parts[2].strip() if len(parts) > 2 else ''))
    return rows


STAGE_ORDER = ('direct', 'prefix_trimmed', 'synonym', 'similarity', 'llm')


def _prf(pred, gold):
    """Return placed, correct, precision, recall, f1 for predictions (None = not placed)."""
    positives = sum(1 for g in gold if g != 'none')
    placed = sum(1 for p in pred if p is not None)
    correct = sum(1 for p, g in zip(pred, gold) if p is not None and p == g)
    prec = correct / placed if placed else 0.0
    rec = correct / positives if positives else 0.0
    f1 = 2 * prec * rec / (prec + rec) if prec + rec else 0.0
    return {'placed': placed, 'correct': correct, 'precision': round(prec, 4), 'recall': round(rec, 4),
            'f1': round(f1, 4)}


def _core_of(reasoner, match):
    return None if match is None else reasoner.index.groups[match.group_iri].core_label


def sweep(before, sims, gold, thresholds):
    """Cascade F1 for each threshold, given the earlier stages' predictions and (score, core) pairs."""
    rows = []
    for t in thresholds:
        pred = [b if b is not None else (c if s is not None and s >= t else None)
                for b, (s, c) in zip(before, sims)]
        rows.append((round(float(t), 3), _prf(pred, gold)))
    return rows


def pick_threshold(rows):
    """Return the threshold of best F1 (ties: the higher threshold, i.e. more precise)."""
    best = max(rows, key=lambda r: (r[1]['f1'], r[0]))
    return best[0]


def evaluate(reasoner, labelled=None, folds: int = 5) -> dict:
    """Score every stage alone and the cascade up to each stage; calibrate the similarity threshold."""
    import numpy as np
    from .normalize import InputError
    labelled = labelled or load_labelled()
    gold = [c for _v, c, _n in labelled]
    nvs = []
    for v, _c, _n in labelled:
        try:
            nvs.append(reasoner.normalize(v))
        except InputError:
            nvs.append(None)
    stages = [s for s in STAGE_ORDER if s != 'llm' or reasoner.llm is not None]
    alone, cascade = {}, {}
    for k, s in enumerate(stages):
        alone[s] = _prf([_core_of(reasoner, reasoner.place(nv, (s,))[0]) if nv else None for nv in nvs], gold)
        cascade[s] = _prf([_core_of(reasoner, reasoner.place(nv, stages[:k + 1])[0]) if nv else None
                           for nv in nvs], gold)
    out = {'n': len(labelled), 'positives': sum(1 for g in gold if g != 'none'),
           'threshold_configured': reasoner.config.similarity_threshold,
           'stage_alone': alone, 'cascade': cascade}
    if reasoner.similarity is not None:
        before = [_core_of(reasoner, reasoner.place(nv, ('direct', 'prefix_trimmed', 'synonym'))[0]) if nv else None
                  for nv in nvs]
        sims = []
        for nv in nvs:
            m = reasoner.similarity.nearest(nv.head) if nv else None
            sims.append((m.score, reasoner.index.groups[m.group_iri].core_label) if m else (None, None))
        ths = np.round(np.arange(0.30, 0.96, 0.01), 2)
        rows = sweep(before, sims, gold, ths)
        best = pick_threshold(rows)
        # k-fold cross-validation: calibrate on k-1 folds, score the held-out fold
        idx = np.arange(len(gold))
        rng = np.random.default_rng(0)
        rng.shuffle(idx)
        held_pred = [None] * len(gold)
        chosen = []
        for f in range(folds):
            test = set(idx[f::folds].tolist())
            train = [i for i in range(len(gold)) if i not in test]
            t = pick_threshold(sweep([before[i] for i in train], [sims[i] for i in train],
                                     [gold[i] for i in train], ths))
            chosen.append(t)
            for i in test:
                s, c = sims[i]
                held_pred[i] = before[i] if before[i] is not None else (c if s is not None and s >= t else None)
        out['calibration'] = {
            'threshold_best_f1': best, 'sweep': [{'threshold': t, **m} for t, m in rows],
            'cv_folds': folds, 'cv_thresholds': chosen, 'cv_cascade': _prf(held_pred, gold),
            'no_vector': sum(1 for s, _c in sims if s is None),
        }
    return out


def _print_table(res: dict) -> None:
    print(f"labelled verbs: {res['n']} ({res['positives']} with a core, {res['n'] - res['positives']} 'none')")
    print(f"similarity threshold configured: {res['threshold_configured']}")
    print(f"{'stage':16s} {'alone: placed  P      R':>26s}   {'cascade: placed  P      R      F1':>36s}")
    for s in res['stage_alone']:
        a, c = res['stage_alone'][s], res['cascade'][s]
        print(f"{s:16s} {a['placed']:12d} {a['precision']:6.3f} {a['recall']:6.3f}   "
              f"{c['placed']:14d} {c['precision']:6.3f} {c['recall']:6.3f} {c['f1']:6.3f}")
    cal = res.get('calibration')
    if cal:
        print(f"calibrated threshold (best cascade F1): {cal['threshold_best_f1']}; "
              f"{cal['cv_folds']}-fold CV thresholds {cal['cv_thresholds']} -> held-out cascade "
              f"P={cal['cv_cascade']['precision']:.3f} R={cal['cv_cascade']['recall']:.3f} "
              f"F1={cal['cv_cascade']['f1']:.3f}; verbs without a vector: {cal['no_vector']}")


def main(argv=None) -> int:
    """Entry point of akg-eval."""
    import argparse
    import json
    from .reasoner import Reasoner
    ap = argparse.ArgumentParser(prog='akg-eval', description='Per-stage precision/recall on the labelled verbs.')
    ap.add_argument('--labelled', type=Path, default=LABELLED_PATH)
    ap.add_argument('--threshold', type=float, default=None, help='similarity threshold to score (default: config)')
    ap.add_argument('--json', action='store_true')
    args = ap.parse_args(argv)
    kw = {} if args.threshold is None else {'similarity_threshold': args.threshold}
    reasoner = Reasoner.from_default_graph(**kw)
    res = evaluate(reasoner, load_labelled(args.labelled))
    if args.json:
        print(json.dumps(res, indent=1))
    else:
        _print_table(res)
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
