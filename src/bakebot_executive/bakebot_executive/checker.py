"""Plan invariants, checked on every plan (bakebot-plan --check, and the executive before it runs).

* every instruction sentence yields an action, a `human` step, or "no action" with its reason;
* with an ingredient list, every listed ingredient is used (unless the text reserves it or calls
  it optional), and no action uses an ingredient that is neither listed nor named in the text;
* a bake, cook or chill instruction yields that step, or a `human` step.

`repair` turns what can be repaired into `human` steps with the reason (a person is asked rather
than the instruction being dropped); what cannot be repaired (an unused ingredient) stays a flagged
violation, and the executive reports it as a deviation of the outcome.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Iterable, Sequence

from . import grounding as G
from . import kitchen as K
from .inference import PlannedAction

#: Families of verbs that must show up in the plan as their step (or a human step).
MUST_APPEAR = {'bake': ('bake', 'human'), 'refrigerate': ('refrigerate', 'human'),
               'cool': ('cool', 'refrigerate', 'human')}
SAYS_OTHERWISE = re.compile(r'\b(reserve[ds]?|reserving|optional|for serving|to serve|garnish|'
                            r'if desired|divided|for dusting|for greasing)\b', re.I)


@dataclass(frozen=True)
class Violation:
    """One broken invariant."""

    kind: str          # no_action | unused_ingredient | unknown_ingredient | dropped_step
    sentence_index: int
    message: str
    repaired: bool = False
    ingredient: str = ''

    def to_dict(self) -> dict:
        return {'kind': self.kind, 'sentence_index': self.sentence_index, 'message': self.message,
                'repaired': self.repaired, 'ingredient': self.ingredient}


def ingredients_of(action: K.Action) -> list[str]:
    x = action.arg.get('ingredient') or action.arg.get('object')
    return [x] if isinstance(x, str) and x not in (K.MIXING_BOWL, K.COOKIE_SHEET) else []


def check(plan, listed: bool = True, texts: Iterable[str] = ()) -> list[Violation]:
    """Violations of `plan` (an inference.RecipePlan).  `listed`: the recipe has an ingredient list."""
    out: list[Violation] = []
    known = set(plan.ingredients)
    used: set[str] = set()
    for s in plan.sentences:
        if not s.actions and not s.no_action_reason:
            out.append(Violation('no_action', s.index, f'sentence {s.index + 1} yields no action and no '
                                 f'reason: {s.text!r}'))
        for a in s.actions:
            for x in ingredients_of(K.Action.make(a.primitive, **a.args)):
                if x not in known:
                    out.append(Violation('unknown_ingredient', s.index,
                                         f"'{x}' is neither listed nor named in the text"))
                used.add(x)
            if a.primitive == 'human':
                used.update(s.ingredients)   # the person works with what the sentence names
        for fam, accepted in MUST_APPEAR.items():
            frames = getattr(s, 'families', ()) or ()
            if fam in frames and not any(a.primitive in accepted for a in s.actions):
                out.append(Violation('dropped_step', s.index,
                                     f"sentence {s.index + 1} asks to {fam} but its plan has no "
                                     f"{fam} step: {s.text!r}"))
    if listed:
        all_text = ' '.join(s.text for s in plan.sentences) + ' ' + ' '.join(texts)
        for x in plan.ingredients:
            if x not in used and not _reserved(x, all_text):
                where = next((s.index for s in plan.sentences if x in s.ingredients), None)
                if where is None:          # named in a form the mention matcher missed: a word of its name
                    words = [w for w in x.split('_') if len(w) >= 3]
                    where = next((s.index for s in plan.sentences
                                  if any(re.search(rf'\b{re.escape(w)}', s.text, re.I) for w in words)), None)
                if where is None:          # not named at all: the sentence that refers to a group of ingredients
                    where = next((s.index for s in plan.sentences if any(
                        rx.search(s.text) for rx in (G.REF_ALL, G.REF_DRY, G.REF_WET, G.REF_FIRST))), -1)
                out.append(Violation('unused_ingredient', where,
                                     f"listed ingredient '{x}' is never used by the plan", ingredient=x))
    return out


def _reserved(name: str, text: str) -> bool:
    words = name.replace('_', ' ')
    for m in re.finditer(re.escape(words.split()[-1]), text, re.I):
        if SAYS_OTHERWISE.search(text[max(0, m.start() - 60):m.end() + 60]):
            return True
    return False


def repair(plan, violations: Sequence[Violation]) -> list[Violation]:
    """Repair in place what a person can do: a sentence with no action, a dropped bake/chill step, or
    an ingredient that a sentence names but no robot step uses, becomes a `human` step with the reason
    (the person adds the ingredient as the sentence says).  An ingredient no sentence names stays
    flagged.  Returns the violations, marked repaired or not."""
    out = []
    by_index = {s.index: s for s in plan.sentences}
    for v in violations:
        s = by_index.get(v.sentence_index)
        if v.kind in ('no_action', 'dropped_step', 'unused_ingredient') and s is not None:
            verb = next((f for f in getattr(s, 'families', ()) if f in MUST_APPEAR), '') \
                if v.kind == 'dropped_step' else ''
            why = v.message if v.kind != 'unused_ingredient' else \
                f"the sentence names '{v.ingredient}' but no robot step uses it: a person adds it as it says"
            s.actions.append(PlannedAction('human', dict(K.human(s.text, verb, why).arg)))
            if v.ingredient and v.ingredient not in s.ingredients:
                s.ingredients.append(v.ingredient)     # the person's step works with it
            s.no_action_reason = ''
            out.append(Violation(v.kind, v.sentence_index, v.message, True, v.ingredient))
        else:
            out.append(v)
    return out


def format_violations(violations: Sequence[Violation]) -> str:
    if not violations:
        return 'plan check: all invariants hold'
    return 'plan check: ' + '; '.join(('[repaired] ' if v.repaired else '') + v.message for v in violations)
