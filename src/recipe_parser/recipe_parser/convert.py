"""Conversion between :class:`ParsedRecipeData` and bakebot_interfaces messages.

rclpy message classes are imported lazily, so this module imports without ROS::

    from recipe_parser.convert import to_msg, parsed_from_msg, verb_msgs
    msg = to_msg(data, recipe_id='r1', stamp=node.get_clock().now().to_msg())
    d = parsed_from_msg(msg)        # the same dict as data.to_dict() (+ recipe_id)
"""
from __future__ import annotations

import math
import uuid
from typing import Any, Dict, List

from .data import ArgumentData, ParsedRecipeData, VerbData
from .ingredients import ingredient_names


def new_recipe_id() -> str:
    """Return a fresh recipe id (``recipe-<12 hex>``)."""
    return f'recipe-{uuid.uuid4().hex[:12]}'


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
    m.arguments = [arg_to_msg(a) for a in v.arguments]
    if v.negated:
        # ActionVerb has no negation field: carried as a manner argument "not" (start -1)
        neg = _msgs()[0]()
        neg.role, neg.text, neg.start, neg.end, neg.has_value = 'manner', 'not', -1, -1, False
        m.arguments.append(neg)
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


def arg_from_msg(m) -> Dict[str, Any]:
    """Return the dict form of an ActionArgument message."""
    return {'role': m.role, 'text': m.text, 'start': int(m.start), 'end': int(m.end),
            'value': float(m.value) if m.has_value else None, 'unit': m.unit,
            'resolved': list(m.resolved)}


def verb_from_msg(m) -> Dict[str, Any]:
    """Return the dict form of an ActionVerb message."""
    d = _verb_dict(m)
    d['arguments'] = [a for a in d['arguments'] if not (a['start'] < 0 and a['text'] == 'not')]
    return d


def _verb_dict(m) -> Dict[str, Any]:
    return {'recipe_id': m.recipe_id, 'index': int(m.index), 'sentence_index': int(m.sentence_index),
            'step_index': int(m.step_index), 'surface': m.surface, 'lemma': m.lemma,
            'lemma_untrimmed': m.lemma_untrimmed, 'particle': m.particle,
            'start': int(m.start), 'end': int(m.end),
            'arguments': [arg_from_msg(a) for a in m.arguments],
            'negated': any(a.role == 'manner' and a.text.lower() in ('not', 'do not', "don't", 'never')
                           and a.start < 0 for a in m.arguments)}


def parsed_from_msg(m) -> Dict[str, Any]:
    """Return the ``recipe-parse --json`` dict of a ParsedRecipe message.

    Plus ``recipe_id`` (top level and per verb); ``ingredient_names`` are recomputed from the
    ingredient lines (the message does not carry them).
    """
    return {
        'recipe_id': m.recipe_id, 'text': m.text, 'ok': bool(m.ok), 'error': m.error,
        'ingredients': list(m.ingredients),
        'ingredient_names': ingredient_names(m.ingredients),
        'sentences': [{'index': int(s.index), 'step_index': int(s.step_index), 'text': s.text,
                       'start': int(s.start), 'end': int(s.end)} for s in m.sentences],
        'verbs': [verb_from_msg(v) for v in m.verbs],
        'parse_time_s': float(m.parse_time_s),
    }


def data_from_msg(m) -> ParsedRecipeData:
    """Return a ParsedRecipeData from a ParsedRecipe message."""
    return ParsedRecipeData.from_dict(parsed_from_msg(m))


def failure_msg(text: str, error: str, recipe_id: str = '', stamp=None):
    """Return a ParsedRecipe with ``ok=False`` and ``error``."""
    return to_msg(ParsedRecipeData.failure(text, error), recipe_id, stamp)


__all__ = ['new_recipe_id', 'to_msg', 'verb_msgs', 'verb_to_msg', 'arg_to_msg',
           'parsed_from_msg', 'verb_from_msg', 'arg_from_msg', 'data_from_msg', 'failure_msg']
