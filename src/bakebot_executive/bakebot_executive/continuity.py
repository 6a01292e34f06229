"""World continuity after a resume: does the kitchen the bridge shows match the one the plan expects?

After the bridge or the executive came back, the executive reads /pr2/world_state and compares it
with the kitchen state (``kitchen.KitchenState``) that the steps done so far lead to. What the
plan expects and the world lacks is a *difference*: an ingredient stock that is gone, an ingredient
that is not in the mixing bowl or on the cookie sheet. Extras are tolerated (residue after a
scrape). The repair is to re-do the done steps from fresh stock (a new mise en place, then each
step again), or to ask a person, stating the difference. Pure Python.
"""
from __future__ import annotations

from typing import Iterable, Sequence

from . import kitchen as K
from .primitives import WorldView, norm_name


def _names(items: Iterable[str]) -> set[str]:
    return {norm_name(i) for i in items}


def world_difference(expected: K.KitchenState, world: WorldView) -> list[str]:
    """What the plan's kitchen holds and the world does not, one sentence per vessel ([] = they match)."""
    out: list[str] = []
    gone = [i for i in expected.unused if norm_name(i) not in world.objects]
    if gone:
        out.append('no stock of ' + ', '.join(gone))
    for vessel, want in ((K.MIXING_BOWL, expected.bowl), (K.COOKIE_SHEET, expected.sheet)):
        obj = world.objects.get(vessel)
        have = _names(obj.contents) if obj is not None else set()
        missing = [i for i in want if norm_name(i) not in have]
        if missing:
            found = ', '.join(sorted(have)) or 'nothing'
            out.append(f"the {vessel.replace('_', ' ')} should hold {', '.join(want)} but holds {found}")
    return out


def describe(difference: Sequence[str]) -> str:
    """One line for a status or a question."""
    return '; '.join(difference)
