"""Log-linear reward over (sentence, state sequence) pairs, learned from annotated recipes.

R(d_j, S_m..S_n) = w . phi(d_j, S_m..S_n), with phi the conjunctions C(d_j) x D(actions) of
`features`.  Training maximizes the conditional log-likelihood of the annotated action sequence
of each sentence against a candidate set (the beam's n-best under the current weights plus local
perturbations of the gold sequence: BakeBot's "action trajectories which result in an incorrect
final state") by SGD with averaged weights and L2 decay.
"""
from __future__ import annotations

import json
import random
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

from . import beam as B
from . import features as F
from . import kitchen as K

FORMAT = 'bakebot-plan-loglinear/1'
PRUNE = 1e-3  # weights smaller than this are not written


class LogLinearModel:
    """Weights over (context feature, action descriptor) pairs, stored sparsely."""

    def __init__(self, weights: dict[str, dict[str, float]] | None = None, meta: dict | None = None):
        self.w: dict[str, dict[str, float]] = weights or {}
        self.meta: dict = dict(meta or {})
        self._cache: dict[int, tuple[object, dict[str, float]]] = {}

    # --- scoring (the beam.Scorer protocol) ------------------------------------------------------
    def descriptor_score(self, ctx: F.SentenceContext, d: str) -> float:
        """sum_c w[c, d] over the sentence's context features (memoized per sentence)."""
        entry = self._cache.get(id(ctx))
        if entry is None or entry[0] is not ctx:
            entry = (ctx, {})
            self._cache[id(ctx)] = entry
        memo = entry[1]
        s = memo.get(d)
        if s is None:
            row = self.w.get(d)
            s = sum(row.get(c, 0.0) for c in ctx.context) if row else 0.0
            memo[d] = s
        return s

    def local(self, ctx, state, action, prev, start_state) -> float:
        return sum(self.descriptor_score(ctx, d)
                   for d in F.action_descriptors(ctx, state, action, prev, start_state))

    def stop(self, ctx, start_state, state, seq) -> float:
        return sum(self.descriptor_score(ctx, d) for d in F.stop_descriptors(ctx, start_state, state, seq))

    def options(self, ctx) -> K.ActionOptions:
        return ctx.options()

    def clear_cache(self) -> None:
        self._cache.clear()

    def score_sequence(self, ctx, state: K.KitchenState, seq: Sequence[K.Action],
                       decisions: Sequence[str] = ()) -> float:
        """R(d_j, S..) of one full sentence sequence (and the grounding decisions behind it)."""
        return sum(self.descriptor_score(ctx, d) * n
                   for d, n in descriptor_counts(ctx, state, seq, decisions).items())

    # --- persistence -----------------------------------------------------------------------------
    def to_json(self) -> dict:
        return {'format': FORMAT, 'meta': self.meta,
                'weights': {d: {c: round(v, 4) for c, v in sorted(row.items()) if abs(v) >= PRUNE}
                            for d, row in sorted(self.w.items())}}

    @staticmethod
    def from_json(data: dict) -> 'LogLinearModel':
        if data.get('format') != FORMAT:
            raise ValueError(f"not a {FORMAT} weights object (format={data.get('format')!r})")
        return LogLinearModel({d: dict(row) for d, row in data['weights'].items()}, data.get('meta'))

    def n_weights(self) -> int:
        return sum(len(r) for r in self.w.values())


def descriptor_counts(ctx, state: K.KitchenState, seq: Sequence[K.Action],
                      decisions: Sequence[str] = ()) -> Counter:
    """D-multiset of a full sentence sequence (local descriptors of each step plus stop ones, plus
    the grounding decisions that produced it)."""
    counts: Counter = Counter('dec=' + d for d in decisions)
    st = state
    prev: tuple[K.Action, ...] = ()
    for action in seq:
        counts.update(F.action_descriptors(ctx, st, action, prev, state))
        st = K.apply(st, action)
        prev = prev + (action,)
    counts.update(F.stop_descriptors(ctx, state, st, tuple(seq)))
    return counts


def perturbations(ctx, state: K.KitchenState, gold: tuple[K.Action, ...]) -> list[tuple[K.Action, ...]]:
    """Valid sequences one edit away from gold (drop, insert, swap, substitute)."""
    out: list[tuple[K.Action, ...]] = []
    n = len(gold)
    for i in range(n):
        out.append(gold[:i] + gold[i + 1:])
    for i in range(n - 1):
        out.append(gold[:i] + (gold[i + 1], gold[i]) + gold[i + 2:])
    opts = ctx.options()
    for i in range(n + 1):
        st = K.run(state, gold[:i]) if _valid(state, gold[:i]) else None
        if st is None:
            continue
        for a in K.available_actions(st, opts):
            out.append(gold[:i] + (a,) + gold[i:])
            if i < n:
                out.append(gold[:i] + (a,) + gold[i + 1:])
    return [s for s in out if s != gold and _valid(state, s)]


def _valid(state: K.KitchenState, seq: Sequence[K.Action]) -> bool:
    try:
        K.run(state, seq)
    except ValueError:
        return False
    return sum(a.primitive == 'human' for a in seq) <= 1


@dataclass
class TrainingSentence:
    ctx: F.SentenceContext
    state: K.KitchenState
    gold: tuple[K.Action, ...]
    #: the grounded readings of the sentence, (actions, decisions); None: beam n-best + perturbations
    candidates: list | None = None


def candidate_set(model: 'LogLinearModel', ex: TrainingSentence, beam_width: int, nbest: int
                  ) -> tuple[list[tuple], list[tuple[str, ...]]]:
    """(sequences, decisions) to normalize over, the gold first.

    With grounded candidates, the gold takes the decisions of the candidate that equals it (none
    when no reading produces it: the model then learns from its action descriptors alone).
    """
    gold_key = tuple(a.signature() for a in ex.gold)
    if ex.candidates is not None:
        seqs, decs = [ex.gold], [()]
        for acts, dec in ex.candidates:
            key = tuple(a.signature() for a in acts)
            if key == gold_key:
                decs[0] = tuple(dec)
                continue
            seqs.append(tuple(acts))
            decs.append(tuple(dec))
        return seqs, decs
    cands = {gold_key: ex.gold}
    for c in B.sentence_beam(model, ex.ctx, ex.state, width=beam_width, k=nbest):
        cands.setdefault(tuple(a.signature() for a in c.actions), c.actions)
    for p in perturbations(ex.ctx, ex.state, ex.gold):
        cands.setdefault(tuple(a.signature() for a in p), p)
    seqs = list(cands.values())
    return seqs, [()] * len(seqs)


def train(data: Sequence[Sequence[TrainingSentence]], epochs: int = 12, lr: float = 0.3,
          l2: float = 1e-4, seed: int = 0, beam_width: int = 8, nbest: int = 8,
          meta: dict | None = None, log=None, optimizer: str = 'sgd') -> LogLinearModel:
    """SGD (or AdaGrad) on the beam-approximated conditional log-likelihood; averaged model.

    AdaGrad scales each weight's step by its accumulated squared gradient, so features seen in
    few sentences (a verb lemma) learn as fast as ubiquitous ones (bias, <ing>).
    """
    if optimizer not in ('sgd', 'adagrad'):
        raise ValueError(f'unknown optimizer {optimizer!r}')
    rng = random.Random(seed)
    model = LogLinearModel(meta=meta)
    w = model.w
    acc: dict[str, dict[str, float]] = {}   # sum of t*delta for lazy averaging
    sq: dict[str, dict[str, float]] = {}    # AdaGrad accumulators
    t = 1
    order = [s for recipe in data for s in recipe]
    for epoch in range(epochs):
        rng.shuffle(order)
        step = lr / (1.0 + 0.5 * epoch) if optimizer == 'sgd' else lr
        nll = 0.0
        for ex in order:
            model.clear_cache()
            seqs, decs = candidate_set(model, ex, beam_width, nbest)
            if len(seqs) < 2:
                continue
            counts = [descriptor_counts(ex.ctx, ex.state, s, d) for s, d in zip(seqs, decs)]
            scores = np.array([sum(model.descriptor_score(ex.ctx, d) * n for d, n in c.items())
                               for c in counts])
            scores -= scores.max()
            prob = np.exp(scores)
            prob /= prob.sum()
            nll -= float(np.log(max(prob[0], 1e-12)))
            grad: Counter = Counter(counts[0])
            for pi, c in zip(prob, counts):
                if pi < 1e-6:
                    continue
                for d, n in c.items():
                    grad[d] -= pi * n
            for d, g in grad.items():
                if abs(g) < 1e-9:
                    continue
                row = w.setdefault(d, {})
                arow = acc.setdefault(d, {})
                srow = sq.setdefault(d, {}) if optimizer == 'adagrad' else None
                for c in ex.ctx.context:
                    old = row.get(c, 0.0)
                    grad_c = g - l2 * old
                    if srow is not None:
                        g2 = srow.get(c, 0.0) + grad_c * grad_c
                        srow[c] = g2
                        delta = step * grad_c / (g2 ** 0.5 + 1e-8)
                    else:
                        delta = step * grad_c
                    row[c] = old + delta
                    arow[c] = arow.get(c, 0.0) + t * delta
            t += 1
        if log:
            log(f'epoch {epoch + 1}/{epochs}: train nll/sentence {nll / max(len(order), 1):.3f}')
    avg = {d: {c: v - acc.get(d, {}).get(c, 0.0) / t for c, v in row.items()} for d, row in w.items()}
    model.w = avg
    model.clear_cache()
    return model


def save(models: dict[str, LogLinearModel], path: Path, meta: dict | None = None) -> None:
    """Write several named models (e.g. with_akg / without_akg) into one JSON file."""
    payload = {'format': 'bakebot-plan-weights/1', 'meta': meta or {},
               'models': {k: m.to_json() for k, m in models.items()}}
    Path(path).write_text(json.dumps(payload, separators=(',', ':'), sort_keys=True) + '\n')


def load(path: Path) -> tuple[dict[str, LogLinearModel], dict]:
    """Read the named models of a weights file."""
    data = json.loads(Path(path).read_text())
    if data.get('format') != 'bakebot-plan-weights/1':
        raise ValueError(f'{path}: not a bakebot-plan weights file')
    return {k: LogLinearModel.from_json(v) for k, v in data['models'].items()}, data.get('meta', {})


def iter_contexts(recipes: Iterable) -> Iterable:
    for r in recipes:
        yield from r
