"""The executive's message converters: bakebot_interfaces messages <-> the executive's plain data.

One function per direction and message, no fallback copies. The message modules are imported lazily
(only ``param_to_msg`` builds a message), so this module imports without ROS and takes any object with
the message's fields:

- ``parsed_from_msg(ParsedRecipe) -> dict`` (the ``recipe-parse --json`` dict + ``recipe_id``), and
  ``data_from_msg(ParsedRecipe) -> recipe_parser.data.ParsedRecipeData`` (the same, as dataclasses)
- ``world_from_msg(WorldState.Response) -> WorldView`` (from the ObjectState list and the oven fields;
  the response's ``debug_json`` is for people and tools, read here only for each object's ``state``
  (baked, mixed, ...), which ObjectState does not carry yet: an ObjectState ``state`` field wins)
- ``param_from_msg(ActionParameter) -> Param`` and ``param_to_msg(Param) -> ActionParameter``
- what the executive publishes: ``status_msg`` (ExecutionStatus), ``feedback_msg`` / ``result_msg``
  (ExecuteRecipe), ``help_msg`` (HelpRequest), ``plan_to_msgs`` (PlannedSentence), ``diagnostics_msg``
  (diagnostic_msgs/DiagnosticArray)

A new message field is one line here.
"""
from __future__ import annotations

import json
from typing import Any

from .ports import CallStatus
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

def object_from_msg(o: Any, state: str = '') -> ObjectView:
    """ObjectState -> ObjectView (state: the object's state when the message does not carry it)."""
    return ObjectView(o.name, o.kind, tuple(o.contents), int(o.particle_count), o.holder,
                      str(getattr(o, 'state', '') or state))


def _debug_states(debug_json: str) -> dict[str, str]:
    """{object name: state} from WorldState.debug_json ({} when it has none or is not JSON)."""
    try:
        objects = json.loads(debug_json or '{}').get('objects') or []
        return {str(d['name']): str(d.get('state') or '') for d in objects if isinstance(d, dict) and 'name' in d}
    except (ValueError, AttributeError, KeyError, TypeError):
        return {}


def world_from_msg(resp: Any) -> WorldView:
    """WorldState.Response -> WorldView."""
    states = _debug_states(getattr(resp, 'debug_json', ''))
    return WorldView(status=CallStatus.OK if resp.ok else CallStatus.ERROR, error=resp.error, sim_time_s=float(resp.sim_time_s),
                     base_location=resp.base_location,
                     objects={o.name: object_from_msg(o, states.get(o.name, '')) for o in resp.objects},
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


# ------------------------------------------------------------------------------------------
# What the executive publishes
# ------------------------------------------------------------------------------------------

_ARG_UNITS = (('_c', 'degC'), ('_s', 's'), ('_rad', 'rad'), ('_m', 'm'))


def status_msg(ev: Any, recipe_id: str, bag_path: str, stamp: Any) -> Any:
    """executor.StatusEvent -> ExecutionStatus."""
    from bakebot_interfaces.msg import ExecutionStatus
    m = ExecutionStatus(recipe_id=recipe_id, state=ev.state, step_index=int(ev.step_index),
                        step_total=int(ev.step_total), sentence=ev.sentence, primitive=ev.primitive,
                        parameters=[param_to_msg(x) for x in ev.parameters], message=ev.message, bag_path=bag_path)
    m.header.stamp = stamp
    return m


def feedback_msg(ev: Any) -> Any:
    """executor.StatusEvent -> ExecuteRecipe.Feedback."""
    from bakebot_interfaces.action import ExecuteRecipe
    return ExecuteRecipe.Feedback(step_index=int(ev.step_index), step_total=int(ev.step_total),
                                  sentence=ev.sentence, primitive=ev.primitive, state=ev.state, detail=ev.message,
                                  parameters=[param_to_msg(x) for x in ev.parameters])


def result_msg(report: Any, bag_path: str) -> Any:
    """executor.RunReport -> ExecuteRecipe.Result (one StepOutcome per step)."""
    from bakebot_interfaces.action import ExecuteRecipe
    from bakebot_interfaces.msg import StepOutcome
    steps = [StepOutcome(step_index=int(s.step_index), sentence=s.sentence, primitive=s.primitive,
                         parameters=[param_to_msg(x) for x in s.parameters], outcome=s.outcome, detail=s.detail,
                         attempts=int(s.attempts)) for s in report.steps]
    return ExecuteRecipe.Result(success=report.success, outcome=report.outcome, message=report.message,
                                bag_path=bag_path, steps=steps)


def help_msg(q: Any, stamp: Any) -> Any:
    """help.HelpQuestion -> HelpRequest."""
    from bakebot_interfaces.msg import HelpRequest
    m = HelpRequest(request_id=q.request_id, recipe_id=q.recipe_id, step_index=int(q.step_index),
                    sentence=q.sentence, verb=q.verb, question=q.question, reason=q.reason,
                    timeout_s=float(q.timeout_s))
    m.header.stamp = stamp
    return m


def _plan_arg(name: str, value: Any) -> Any:
    from bakebot_interfaces.msg import ActionParameter
    numeric = isinstance(value, (int, float)) and not isinstance(value, bool)
    unit = next((u for suffix, u in _ARG_UNITS if name.endswith(suffix)), '1' if numeric else '')
    return ActionParameter(name=str(name), value=str(value), has_numeric=numeric,
                           numeric_value=float(value) if numeric else 0.0, unit=unit, source='plan')


def plan_to_msgs(plan: dict) -> list:
    """A `bakebot-plan --json` plan -> PlannedSentence messages (args as ActionParameters, unit by suffix)."""
    from bakebot_interfaces.msg import PlannedAction, PlannedSentence
    out = []
    for i, sentence in enumerate(plan.get('sentences', []) or []):
        actions = []
        for action in sentence.get('actions', []) or []:
            verb_index = action.get('verb_index')
            actions.append(PlannedAction(primitive=str(action.get('primitive', '')),
                                         args=[_plan_arg(k, v) for k, v in (action.get('args') or {}).items()],
                                         akg_core=str(action.get('akg_core') or ''),
                                         verb_index=int(verb_index) if isinstance(verb_index, int) else -1))
        start, end = sentence.get('start'), sentence.get('end')
        out.append(PlannedSentence(index=int(sentence.get('index', i)), text=str(sentence.get('text', '')),
                                   start=int(start) if start is not None else -1,
                                   end=int(end) if end is not None else -1, actions=actions))
    return out


def diagnostics_msg(name: str, values: dict, stamp: Any) -> Any:
    """service.Executive.diagnostics() -> DiagnosticArray (WARN while the last recipe ended in an error)."""
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
    err = str(values.get('last_error') or '')
    status = DiagnosticStatus(level=DiagnosticStatus.WARN if err else DiagnosticStatus.OK, name=name,
                              hardware_id='bakebot', message=f'last error: {err}' if err else 'ok',
                              values=[KeyValue(key=str(k), value=str(v)) for k, v in values.items()])
    m = DiagnosticArray(status=[status])
    m.header.stamp = stamp
    return m


__all__ = ['arg_from_msg', 'verb_from_msg', 'sentence_from_msg', 'parsed_from_msg', 'data_from_msg',
           'object_from_msg', 'world_from_msg', 'param_from_msg', 'param_to_msg', 'status_msg', 'feedback_msg',
           'result_msg', 'help_msg', 'plan_to_msgs', 'diagnostics_msg']
