"""What the page shows about a run, built from plain dicts of the graph's messages (no rclpy).

Inputs are the ExecuteRecipe feedback, /bakebot/status and /bakebot/help_request messages of one run (already
converted with `convert.to_plain`), the answers given from the page and the result. Step indices are 0-based as in
the interfaces; the page shows them 1-based (as `bakebot-run` does).
"""
from __future__ import annotations

from dataclasses import dataclass, field

ERROR_STATES = ('error', 'failed')
END_STATES = ('done', 'done_with_deviations', 'failed', 'canceled', 'error')


@dataclass
class RunMeta:
    """One run started from the page."""

    run_id: str
    recipe_id: str
    text: str
    started_wall_s: float
    accepted: bool = False
    error: str = ''
    answers: dict = field(default_factory=dict)        # request_id -> {'answer', 'accepted', 'message'}
    cancel_requested: bool = False


def stamp_s(msg: dict) -> float:
    """The header stamp of a message dict, in seconds (0 when absent)."""
    st = (msg.get('header') or {}).get('stamp') or {}
    return float(st.get('sec', 0)) + float(st.get('nanosec', 0)) * 1e-9


def observed_recipe(statuses: list[dict], own: RunMeta | None, own_active: bool) -> str:
    """The recipe to watch when the page's own run is not active: the latest one on /bakebot/status that was
    started elsewhere (a /recipe/text message, another action client) after the page's run; '' when none."""
    if own_active:
        return ''
    for st in reversed(statuses):
        rid = st.get('recipe_id', '')
        if not rid or (own is not None and (rid == own.recipe_id or stamp_s(st) < own.started_wall_s)):
            continue
        return rid
    return ''


def plan_by_sentence(feedback: list[dict], statuses: list[dict], result: dict | None) -> list[dict]:
    """The primitive plan per sentence as far as it has run: one entry per step, grouped by sentence.

    The graph has no plan service, so the plan is the sequence of steps announced in the feedback (and status
    messages) while the recipe runs; the result's step outcomes complete it at the end.
    """
    steps: dict[int, dict] = {}
    order: list[int] = []

    def put(ix: int, src: dict, **extra) -> None:
        entry = steps.get(ix)
        if entry is None:
            entry = {'step_index': ix, 'sentence': '', 'primitive': '', 'parameters': [], 'state': '', 'detail': '',
                     'outcome': ''}
            steps[ix] = entry
            order.append(ix)
        for key in ('sentence', 'primitive'):
            if src.get(key):
                entry[key] = src[key]
        if src.get('parameters'):
            entry['parameters'] = src['parameters']
        entry.update({k: v for k, v in extra.items() if v})

    for st in statuses:
        if st.get('primitive') or st.get('sentence'):
            if st.get('state') in ('running', 'waiting_for_help', 'failed', 'error'):
                put(int(st.get('step_index', 0)), st, state=st.get('state', ''))
    for fb in feedback:
        put(int(fb.get('step_index', 0)), fb, state=fb.get('state', ''), detail=fb.get('detail', ''))
    if result:
        for so in result.get('steps', []):
            put(int(so.get('step_index', 0)), so, outcome=so.get('outcome', ''), detail=so.get('detail', ''))
    groups: list[dict] = []
    for ix in sorted(order):
        entry = steps[ix]
        if groups and groups[-1]['sentence'] == entry['sentence']:
            groups[-1]['steps'].append(entry)
        else:
            groups.append({'sentence': entry['sentence'], 'steps': [entry]})
    return groups


def snapshot(meta: RunMeta | None, feedback: list[dict], statuses: list[dict], help_requests: list[dict],
             result: dict | None, goal_done: bool) -> dict:
    """The JSON the page renders for the current run."""
    if meta is None:
        return {'run_id': '', 'active': False, 'progress': None, 'plan': [], 'statuses': [], 'errors': [],
                'help': [], 'result': None}
    last = feedback[-1] if feedback else None
    last_status = statuses[-1] if statuses else None
    progress = None
    if last is not None or last_status is not None:
        src = last or last_status
        progress = {
            'step_index': int(src.get('step_index', 0)),
            'step_total': int(src.get('step_total', 0)),
            'sentence': src.get('sentence', ''),
            'primitive': src.get('primitive', ''),
            'parameters': src.get('parameters', []),
            'state': (last_status or {}).get('state') or src.get('state', ''),
            'detail': src.get('detail', '') if last is not None else '',
            'message': (last_status or {}).get('message', ''),
        }
        if last_status is not None and last is not None:
            # the status topic runs ahead of the per-step feedback (motion-level updates)
            if int(last_status.get('step_index', 0)) >= progress['step_index'] and last_status.get('primitive'):
                progress.update(step_index=int(last_status['step_index']), primitive=last_status['primitive'],
                                parameters=last_status.get('parameters') or progress['parameters'],
                                sentence=last_status.get('sentence') or progress['sentence'])
            progress['step_total'] = max(progress['step_total'], int(last_status.get('step_total', 0)))
    errors = [{'state': s.get('state'), 'message': s.get('message', ''), 'step_index': s.get('step_index', 0)}
              for s in statuses if s.get('state') in ERROR_STATES and s.get('message')]
    if meta.error:
        errors.insert(0, {'state': 'error', 'message': meta.error, 'step_index': 0})
    if result is not None and not result.get('success') and result.get('message'):
        errors.append({'state': result.get('outcome', 'failed'), 'message': result['message'],
                       'step_index': progress['step_index'] if progress else 0})
    helps = []
    for h in help_requests:
        answer = meta.answers.get(h.get('request_id', ''))
        helps.append({
            'request_id': h.get('request_id', ''), 'step_index': int(h.get('step_index', 0)),
            'sentence': h.get('sentence', ''), 'verb': h.get('verb', ''), 'question': h.get('question', ''),
            'reason': h.get('reason', ''), 'timeout_s': h.get('timeout_s', 0.0),
            'answer': answer.get('answer') if answer and answer.get('accepted') else None,
            'answer_message': answer.get('message', '') if answer else '',
            'pending': not (answer and answer.get('accepted')) and not goal_done,
        })
    bag_path = ''
    if result is not None:
        bag_path = result.get('bag_path', '')
    if not bag_path:
        bag_path = next((s.get('bag_path') for s in reversed(statuses) if s.get('bag_path')), '')
    return {
        'run_id': meta.run_id, 'recipe_id': meta.recipe_id, 'accepted': meta.accepted,
        'active': meta.accepted and not goal_done, 'cancel_requested': meta.cancel_requested,
        'progress': progress, 'plan': plan_by_sentence(feedback, statuses, result),
        'statuses': [{'state': s.get('state'), 'message': s.get('message', ''), 'primitive': s.get('primitive', ''),
                      'step_index': s.get('step_index', 0)} for s in statuses[-40:]],
        'errors': errors, 'help': helps,
        'result': None if result is None else {
            'success': bool(result.get('success')), 'outcome': result.get('outcome', ''),
            'message': result.get('message', ''), 'steps': result.get('steps', []), 'bag_path': bag_path},
        'bag_path': bag_path,
    }
