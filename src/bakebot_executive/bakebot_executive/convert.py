"""The executive's message converters: bakebot_interfaces messages <-> the executive's plain data.

One function per direction and message, no fallback copies. The message modules are imported lazily
(only ``param_to_msg`` builds a message), so this module imports without ROS and takes any object with
the message's fields:

- ``parsed_from_msg(ParsedRecipe) -> dict`` (the ``recipe-parse --json`` dict + ``recipe_id``), and
  ``data_from_msg(ParsedRecipe) -> recipe_parser.data.ParsedRecipeData`` (the same, as dataclasses)
- ``world_from_msg(WorldState.Response) -> WorldView`` (from the ObjectState list and the oven fields;
  the response's ``debug_json`` is for people and tools, never read here)
- ``param_from_msg(ActionParameter) -> Param`` and ``param_to_msg(Param) -> ActionParameter``

A new message field is one line here.
"""
from __future__ import annotations

from typing import Any

from .primitives import ObjectView, Param, WorldView


# ------------------------------------------------------------------------------------------
# /recipe/parsed, /recipe/parse (ParsedRecipe, ActionVerb, ActionArgument, RecipeSentence)
# ------------------------------------------------------------------------------------------

def arg_from_msg(m: Any) -> dict:
    """ActionArgument -> dict (``value`` None when the message has no normalized quantity)."""
    return {'role': m.role, 'text': m.text, 'start': int(m.start), 'end': int(m.end),
            'value': float(m.value) if m.has_value else None, 'unit': m.unit,
            'resolved': list(m.resolved)}


def verb_from_msg(m: Any) -> dict:
    """ActionVerb -> dict."""
    return {'recipe_id': m.recipe_id, 'index': int(m.index), 'sentence_index': int(m.sentence_index),
            'step_index': int(m.step_index), 'surface': m.surface, 'lemma': m.lemma,
            'lemma_untrimmed': m.lemma_untrimmed, 'particle': m.particle,
            'start': int(m.start), 'end': int(m.end), 'negated': bool(m.negated),
            'arguments': [arg_from_msg(a) for a in m.arguments]}


def sentence_from_msg(m: Any) -> dict:
    """RecipeSentence -> dict."""
    return {'index': int(m.index), 'step_index': int(m.step_index), 'text': m.text,
            'start': int(m.start), 'end': int(m.end)}


def parsed_from_msg(m: Any) -> dict:
    """ParsedRecipe -> the ``recipe-parse --json`` dict, plus ``recipe_id`` (top level and per verb)."""
    return {
        'recipe_id': m.recipe_id, 'text': m.text, 'ok': bool(m.ok), 'error': m.error,
        'ingredients': list(m.ingredients), 'ingredient_names': list(m.ingredient_names),
        'sentences': [sentence_from_msg(s) for s in m.sentences],
        'verbs': [verb_from_msg(v) for v in m.verbs],
        'parse_time_s': float(m.parse_time_s),
    }


def data_from_msg(m: Any):
    """ParsedRecipe -> recipe_parser's ParsedRecipeData."""
    from recipe_parser.data import ParsedRecipeData
    return ParsedRecipeData.from_dict(parsed_from_msg(m))


# ------------------------------------------------------------------------------------------
# /pr2/world_state (WorldState, ObjectState)
# ------------------------------------------------------------------------------------------

def object_from_msg(o: Any) -> ObjectView:
    """ObjectState -> ObjectView."""
    return ObjectView(o.name, o.kind, tuple(o.contents), int(o.particle_count), o.holder)


def world_from_msg(resp: Any) -> WorldView:
    """WorldState.Response -> WorldView."""
    return WorldView(ok=bool(resp.ok), error=resp.error, sim_time_s=float(resp.sim_time_s),
                     base_location=resp.base_location,
                     objects={o.name: object_from_msg(o) for o in resp.objects},
                     oven_temperature_c=float(resp.oven_temperature_c), oven_setpoint_c=float(resp.oven_setpoint_c),
                     oven_door_angle_rad=float(resp.oven_door_angle_rad), oven_contents=tuple(resp.oven_contents))


# ------------------------------------------------------------------------------------------
# ActionParameter (ResolveAction, RunPrimitive, ExecutionStatus, StepOutcome)
# ------------------------------------------------------------------------------------------

def param_from_msg(msg: Any) -> Param:
    """ActionParameter -> Param."""
    return Param(msg.name, msg.value, float(msg.numeric_value) if msg.has_numeric else None, msg.unit, msg.source)


def param_to_msg(p: Param) -> Any:
    """Param -> ActionParameter."""
    from bakebot_interfaces.msg import ActionParameter
    m = ActionParameter()
    m.name, m.value, m.unit, m.source = p.name, str(p.value), p.unit, p.source
    m.has_numeric = p.numeric is not None
    m.numeric_value = float(p.numeric) if p.numeric is not None else 0.0
    return m


__all__ = ['arg_from_msg', 'verb_from_msg', 'sentence_from_msg', 'parsed_from_msg', 'data_from_msg',
           'object_from_msg', 'world_from_msg', 'param_from_msg', 'param_to_msg']
