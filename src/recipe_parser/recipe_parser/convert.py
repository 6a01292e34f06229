"""Conversion of :class:`ParsedRecipeData` into bakebot_interfaces messages.

rclpy message classes are imported lazily, so this module imports without ROS::

    from recipe_parser.convert import to_msg, verb_msgs
    msg = to_msg(data, recipe_id='r1', stamp=node.get_clock().now().to_msg())

The other direction (message -> data) lives with the consumer, ``bakebot_executive.convert``.
"""
from __future__ import annotations

import math
import re
import time
import uuid
from typing import Any, List

from .data import ArgumentData, ParsedRecipeData, VerbData


RECIPE_ID_FORM = re.compile(r'recipe-\d{8}-\d{6}-[0-9a-f]{8}')


def new_recipe_id(now: float | None = None) -> str:
    """Return a fresh recipe id, ``recipe-<UTC yyyymmdd-hhmmss>-<8 hex>``: the one form of every route.

    The executive uses it too (topic and action goals), so bag directories sort by time and look alike.
    """
    stamp = time.strftime('%Y%m%d-%H%M%S', time.gmtime(time.time() if now is None else now))
    return f'recipe-{stamp}-{uuid.uuid4().hex[:8]}'


def _msgs():
    from bakebot_interfaces.msg import (ActionArgument, ActionVerb, ParsedRecipe,
                                        RecipeSentence)
    return ActionArgument, ActionVerb, ParsedRecipe, RecipeSentence


def _i32(x: int) -> int:
    return max(-2 ** 31, min(2 ** 31 - 1, int(x)))


def arg_to_msg(a: ArgumentData):
    """Return an ActionArgument message."""
    ActionArgument = _msgs()[0]
    m = ActionArgument()
    m.role = a.role
    m.text = a.text
    m.start = _i32(a.start)
    m.end = _i32(a.end)
    m.has_value = a.value is not None and math.isfinite(a.value)
    m.value = float(a.value) if m.has_value else 0.0
    m.unit = a.unit or ''
    m.resolved = list(a.resolved)
    return m


def verb_to_msg(v: VerbData, recipe_id: str = ''):
    """Return an ActionVerb message."""
    ActionVerb = _msgs()[1]
    m = ActionVerb()
    m.recipe_id = recipe_id
    m.index = int(v.index)
    m.sentence_index = int(v.sentence_index)
    m.step_index = int(v.step_index)
    m.surface = v.surface
    m.lemma = v.lemma
    m.lemma_untrimmed = v.lemma_untrimmed
    m.particle = v.particle
    m.start = _i32(v.start)
    m.end = _i32(v.end)
    m.negated = bool(v.negated)
    m.arguments = [arg_to_msg(a) for a in v.arguments]
    return m


def verb_msgs(data: ParsedRecipeData, recipe_id: str = '') -> List[Any]:
    """Return one ActionVerb message per verb, in order."""
    return [verb_to_msg(v, recipe_id) for v in data.verbs]


def to_msg(data: ParsedRecipeData, recipe_id: str = '', stamp=None, frame_id: str = ''):
    """Return a ParsedRecipe message (``recipe_id`` generated when empty)."""
    _, _, ParsedRecipe, RecipeSentence = _msgs()
    m = ParsedRecipe()
    if stamp is not None:
        m.header.stamp = stamp
    m.header.frame_id = frame_id
    m.recipe_id = recipe_id or new_recipe_id()
    m.text = data.text
    m.ok = bool(data.ok)
    m.error = data.error
    m.ingredients = list(data.ingredients)
    m.ingredient_names = list(data.ingredient_names)
    sents = []
    for s in data.sentences:
        sm = RecipeSentence()
        sm.index = int(s.index)
        sm.step_index = int(s.step_index)
        sm.text = s.text
        sm.start = _i32(s.start)
        sm.end = _i32(s.end)
        sents.append(sm)
    m.sentences = sents
    m.verbs = verb_msgs(data, m.recipe_id)
    m.parse_time_s = float(data.parse_time_s)
    return m


def failure_msg(text: str, error: str, recipe_id: str = '', stamp=None):
    """Return a ParsedRecipe with ``ok=False`` and ``error``."""
    return to_msg(ParsedRecipeData.failure(text, error), recipe_id, stamp)


__all__ = ['RECIPE_ID_FORM', 'new_recipe_id', 'to_msg', 'verb_msgs', 'verb_to_msg', 'arg_to_msg', 'failure_msg']
