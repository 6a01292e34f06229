"""End-of-recipe verification: is the dish in the world the one the plan makes?

When the plan has run to the end, the executive reads /pr2/world_state once more and compares the
dish it finds (what the mixing bowl and the cookie sheet hold, whether the sheet was baked, where the
vessels stand) with the plan's goal state (kitchen.py's model over the plan's steps). A recipe is
``done`` only when they match; every difference is a deviation (``done_with_deviations``).

Which goal: every step of the plan counts, skipped ones included (a skipped pour is an ingredient
missing from the dish), except the steps a person reported done. The simulator cannot show a
person's work, so those are taken on the person's word and their effects are not looked for in the
world. Residue is tolerated: what the goal put on the sheet may also be left in the bowl after the
scrape. Pure Python.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence

from . import kitchen as K
from .machine import AssembledPlan, Step, effects
from .primitives import WorldView, norm_name

# StepResult.outcome values (executor.py imports this module, so they are spelled here)
SKIPPED, HUMAN_DONE = 'skipped', 'human_done'

#: Where a vessel may be at the end of a recipe: not in the oven, a gripper, the air, the floor or the bin.
_NOT_PUT_DOWN = ('oven', 'air', 'floor', 'discard_bin')
_DISH_VESSELS = (K.MIXING_BOWL, K.COOKIE_SHEET)


@dataclass(frozen=True)
class Dish:
    """The dish, comparable between runs: what each vessel holds, baked, where the vessels are."""

    bowl: tuple[str, ...] = ()
    sheet: tuple[str, ...] = ()
    baked: bool | None = None          # None: the world reports no object states
    bowl_at: str = ''
    sheet_at: str = ''

    def to_dict(self) -> dict:
        """JSON-friendly view (bench reports)."""
        return {'bowl': list(self.bowl), 'sheet': list(self.sheet), 'baked': self.baked,
                'bowl_at': self.bowl_at, 'sheet_at': self.sheet_at}

    def same_food(self, other: 'Dish') -> bool:
        """The same ingredients in the bowl and on the sheet, and baked alike (where they stand aside)."""
        return (self.bowl, self.sheet, self.baked) == (other.bowl, other.sheet, other.baked)


def _sorted_names(items: Iterable[str]) -> tuple[str, ...]:
    return tuple(sorted({norm_name(i) for i in items if i}))


def dish_in_world(world: WorldView) -> Dish:
    """The dish the world shows."""
    bowl, sheet = world.objects.get(K.MIXING_BOWL), world.objects.get(K.COOKIE_SHEET)
    baked = None
    if world.reports_states:
        baked = sheet is not None and sheet.state == 'baked'
    return Dish(_sorted_names(bowl.contents if bowl else ()), _sorted_names(sheet.contents if sheet else ()),
                baked, bowl.holder if bowl else '', sheet.holder if sheet else '')


def goal_state(plan: AssembledPlan, by_person: Iterable[int] = ()) -> K.KitchenState:
    """The kitchen the plan's steps lead to, leaving out the steps in by_person (indices)."""
    skip = set(by_person)
    state = plan.initial_state
    for step in plan.steps:
        if step.index not in skip:
            state = effects(step, state)
    return state


def dish_of(state: K.KitchenState) -> Dish:
    """The dish of a kitchen state (where: '' = anywhere put down)."""
    placed = {obj: dest for obj, dest in state.aside}
    return Dish(_sorted_names(state.bowl), _sorted_names(state.sheet), state.sheet_baked,
                placed.get(K.MIXING_BOWL, ''), placed.get(K.COOKIE_SHEET, ''))


def _where_wrong(vessel: str, want: str, have: str) -> str:
    label = vessel.replace('_', ' ')
    if want:
        return '' if norm_name(have) == norm_name(want) else f'the {label} should be on the {want} but is at {have or "?"}'
    if have in _NOT_PUT_DOWN or have.endswith('gripper'):
        return f'the {label} is not put down (it is at {have})'
    return ''


def differences(goal: K.KitchenState, world: WorldView) -> list[str]:
    """What the world's dish lacks or has beyond the goal's, one sentence each ([] = they match)."""
    want, have = dish_of(goal), dish_in_world(world)
    out: list[str] = []
    on_sheet = set(want.sheet)
    for vessel, w, h, residue in ((K.MIXING_BOWL, want.bowl, have.bowl, on_sheet), (K.COOKIE_SHEET, want.sheet,
                                                                                    have.sheet, set())):
        label = vessel.replace('_', ' ')
        if vessel not in world.objects:
            if w:
                out.append(f'there is no {label} in the world')
            continue
        missing = [i for i in w if i not in h]
        extra = [i for i in h if i not in w and i not in residue]
        if missing:
            out.append(f"the {label} should hold {', '.join(w)} but holds {', '.join(h) or 'nothing'}")
        if extra:
            out.append(f"the {label} holds {', '.join(extra)}, which the plan does not put there")
    if have.baked is not None and have.baked != want.baked:
        out.append('the cookie sheet was not baked' if want.baked else 'the cookie sheet was baked, which the plan '
                                                                       'does not do')
    for vessel, w_at, h_at, used in ((K.MIXING_BOWL, want.bowl_at, have.bowl_at, bool(want.bowl or have.bowl)),
                                     (K.COOKIE_SHEET, want.sheet_at, have.sheet_at, bool(want.sheet))):
        why = _where_wrong(vessel, w_at, h_at) if used and vessel in world.objects else ''
        if why:
            out.append(why)
    return out


def verify(plan: AssembledPlan, outcomes: Sequence[tuple[int, str]], world: WorldView) -> list[str]:
    """Deviations at the end of plan: each skipped step, then each difference of the dish in the world
    from the plan's goal. outcomes: (step index, StepResult.outcome) per step."""
    step_of = {s.index: s for s in plan.steps}
    out = [f"step {i} {step_of[i].baking.describe()} was skipped ('{step_of[i].sentence}')"
           for i, outcome in outcomes if outcome == SKIPPED and i in step_of]
    if not world.ok:
        return out + [f'the dish could not be checked: the world state is unavailable ({world.error})']
    by_person = [i for i, outcome in outcomes if outcome == HUMAN_DONE]
    return out + [f'the dish differs from the plan: {d}' for d in differences(goal_state(plan, by_person), world)]


def step_effect_seen(step: Step, before: K.KitchenState, world: WorldView, ran_on: bool = False) -> bool:
    """True when the world already shows step's effect on before (a step the bridge finished while the
    executive was down; ask only for a step that was in flight). For the steps that cannot simply run again:
    pour, sprinkle, scrape, bake; and a mix that left the bowl mixed (mixing a mixed bowl again may unmix it
    below the bridge's threshold): the bridge says 'mixed' only since the last addition, like the kitchen's
    bowl_mixed. ran_on (the bridge still ran a goal at the resume) is kept for callers; the executor asks
    only about a step whose goals had been sent (journaled 'started') or that ran on."""
    after = effects(step, before)
    if after == before or not world.ok:
        return False
    want, have = dish_of(after), dish_in_world(world)
    if step.primitive == 'mix':
        bowl = world.objects.get(K.MIXING_BOWL)
        return bowl is not None and bowl.state == 'mixed' and not before.bowl_mixed and bool(before.bowl)
    if step.primitive in ('pour', 'sprinkle'):
        ing = norm_name(step.args.get('ingredient') or '')
        return bool(ing) and (ing in have.bowl or ing in have.sheet)
    if step.primitive == 'scrape':
        return bool(want.sheet) and set(want.sheet) <= set(have.sheet)
    if step.primitive == 'bake':
        return bool(have.baked) and not before.sheet_baked
    return False


__all__ = ['Dish', 'differences', 'dish_in_world', 'dish_of', 'goal_state', 'step_effect_seen', 'verify']
