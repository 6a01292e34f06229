"""Beam search over kitchen state sequences (BakeBot 4.2).

`sentence_beam` finds the best action sequences for one sentence from a start state; `recipe_beam`
carries the state across sentences and keeps the best whole-recipe hypotheses, maximizing
sum_j R(d_j, S_m..S_n) (BakeBot eq. 1).  The scorer is any object with

    local(ctx, state, action, prev_actions, start_state) -> float
    stop(ctx, start_state, end_state, actions) -> float
    options(ctx) -> kitchen.ActionOptions

so a tiny hand-made scorer can drive it in tests.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol, Sequence

from . import kitchen as K


class Scorer(Protocol):
    def local(self, ctx: Any, state: K.KitchenState, action: K.Action,
              prev: tuple[K.Action, ...], start_state: K.KitchenState) -> float: ...

    def stop(self, ctx: Any, start_state: K.KitchenState, state: K.KitchenState,
             seq: tuple[K.Action, ...]) -> float: ...

    def options(self, ctx: Any) -> K.ActionOptions: ...


@dataclass(frozen=True)
class Completion:
    """A finished action sequence for one sentence."""

    score: float
    actions: tuple[K.Action, ...]
    state: K.KitchenState


def sentence_beam(scorer: Scorer, ctx: Any, state: K.KitchenState, width: int = 10,
                  max_len: int | None = None, k: int = 5) -> list[Completion]:
    """Top-`k` action sequences (best first) for sentence `ctx` starting in `state`."""
    if width < 1 or k < 1:
        raise ValueError('width and k must be >= 1')
    options = scorer.options(ctx)
    if max_len is None:
        max_len = min(14, len(state.unused) + 5)
    beam: list[tuple[float, tuple[K.Action, ...], K.KitchenState]] = [(0.0, (), state)]
    done: dict[tuple, Completion] = {}
    for depth in range(max_len + 1):
        nxt: list[tuple[float, tuple[K.Action, ...], K.KitchenState]] = []
        for score, seq, st in beam:
            total = score + scorer.stop(ctx, state, st, seq)
            key = tuple(a.signature() for a in seq)
            if key not in done or done[key].score < total:
                done[key] = Completion(total, seq, st)
            if depth == max_len:
                continue
            has_human = any(a.primitive == 'human' for a in seq)
            for action in K.available_actions(st, options):
                if action.primitive == 'human' and has_human:
                    continue
                gain = scorer.local(ctx, st, action, seq, state)
                nxt.append((score + gain, seq + (action,), K.apply(st, action)))
        if not nxt:
            break
        nxt.sort(key=lambda h: -h[0])
        beam = nxt[:width]
    return sorted(done.values(), key=lambda c: -c.score)[:k]


@dataclass(frozen=True)
class RecipeHypothesis:
    """A whole-recipe hypothesis: one action sequence per sentence so far."""

    score: float
    plans: tuple[tuple[K.Action, ...], ...]
    state: K.KitchenState


def recipe_beam(scorer: Scorer, contexts: Sequence[Any], state: K.KitchenState, width: int = 8,
                sentence_width: int = 10, per_sentence: int = 4) -> list[RecipeHypothesis]:
    """Best whole-recipe hypotheses (best first), carrying the kitchen state across sentences."""
    beam = [RecipeHypothesis(0.0, (), state)]
    for ctx in contexts:
        nxt: list[RecipeHypothesis] = []
        for hyp in beam:
            for c in sentence_beam(scorer, ctx, hyp.state, width=sentence_width, k=per_sentence):
                nxt.append(RecipeHypothesis(hyp.score + c.score, hyp.plans + (c.actions,), c.state))
        nxt.sort(key=lambda h: -h.score)
        seen, kept = set(), []
        for h in nxt:
            key = tuple(tuple(a.signature() for a in p) for p in h.plans)
            if key in seen:
                continue
            seen.add(key)
            kept.append(h)
            if len(kept) == width:
                break
        beam = kept
    return beam
