"""The run view and the message conversion (plain dicts, no ROS)."""
from bakebot_web import convert, run_state
from bakebot_web.run_state import RunMeta

P = {'name': 'temperature_c', 'value': '180', 'has_numeric': True, 'numeric_value': 180.0, 'unit': 'degC',
     'source': 'recipe'}


def test_parameter_text_and_to_plain():
    assert convert.parameter_text(P) == 'temperature_c = 180 degC'
    assert convert.parameter_text({'name': 'repetitions', 'has_numeric': True, 'numeric_value': 3.0,
                                   'unit': '1'}) == 'repetitions = 3'

    class Msg:
        def get_fields_and_field_types(self):
            return {'a': 'float', 'b': 'sequence'}
        a = float('nan')
        b = (1, 2)
    assert convert.to_plain(Msg()) == {'a': None, 'b': [1, 2]}


def test_highlight_spans_trusts_only_consistent_offsets():
    text = 'Soften butter. Add sugar and beat.'
    parsed = {'text': text, 'sentences': [{'index': 0, 'step_index': 0, 'text': 'Soften butter.', 'start': 0,
                                           'end': 14},
                                          {'index': 1, 'step_index': 1, 'text': 'Add sugar and beat.', 'start': 15,
                                           'end': 34}],
              'verbs': [{'index': 0, 'start': 0, 'end': 6}, {'index': 1, 'start': 15, 'end': 18},
                        {'index': 2, 'start': 29, 'end': 33}, {'index': 3, 'start': 500, 'end': 504}]}
    spans = convert.highlight_spans(parsed)
    assert [(s['text'], s['verb']) for s in spans[1]['segments']] == [('Add', 1), (' sugar and ', None),
                                                                    ('beat', 2), ('.', None)]
    assert ''.join(s['text'] for s in spans[0]['segments']) == 'Soften butter.'
    bad = dict(parsed, sentences=[dict(parsed['sentences'][0], start=3)])
    assert convert.highlight_spans(bad)[0]['segments'] == [{'text': 'Soften butter.', 'verb': None}]


def test_snapshot_progress_plan_help_and_outcome():
    meta = RunMeta('r', 'web-1', 'text', 0.0, accepted=True)
    fb = [{'step_index': 0, 'step_total': 3, 'sentence': 'Soften butter.', 'primitive': 'human', 'parameters': [],
           'state': 'waiting_for_help', 'detail': 'asked'},
          {'step_index': 1, 'step_total': 3, 'sentence': 'Add sugar and mix.', 'primitive': 'pour',
           'parameters': [P], 'state': 'running', 'detail': ''}]
    statuses = [{'state': 'running', 'step_index': 2, 'step_total': 3, 'sentence': 'Add sugar and mix.',
                 'primitive': 'mix', 'parameters': [], 'message': 'mixing'}]
    helps = [{'request_id': 'h1', 'step_index': 0, 'sentence': 'Soften butter.', 'verb': 'soften',
              'question': 'Please soften the butter.', 'reason': 'no primitive', 'timeout_s': 60.0}]
    snap = run_state.snapshot(meta, fb, statuses, helps, None, goal_done=False)
    assert snap['active'] and snap['progress']['step_index'] == 2 and snap['progress']['primitive'] == 'mix'
    assert [h['pending'] for h in snap['help']] == [True]
    assert [[s['primitive'] for s in g['steps']] for g in snap['plan']] == [['human'], ['pour', 'mix']]
    meta.answers['h1'] = {'answer': 'done', 'accepted': True, 'message': 'ok'}
    result = {'success': False, 'outcome': 'failed', 'message': 'mix failed: spilled', 'bag_path': '/b/x.mcap',
              'steps': [{'step_index': 0, 'sentence': 'Soften butter.', 'primitive': 'human',
                         'outcome': 'human_done', 'detail': '', 'attempts': 1}]}
    snap = run_state.snapshot(meta, fb, statuses, helps, result, goal_done=True)
    assert not snap['active'] and snap['help'][0]['answer'] == 'done' and not snap['help'][0]['pending']
    assert snap['bag_path'] == '/b/x.mcap' and snap['result']['outcome'] == 'failed'
    assert snap['errors'][-1]['message'] == 'mix failed: spilled'
    assert snap['plan'][0]['steps'][0]['outcome'] == 'human_done'


def test_snapshot_without_run_and_refused_goal():
    assert run_state.snapshot(None, [], [], [], None, True)['active'] is False
    meta = RunMeta('r', 'web-2', 'x', 0.0, accepted=False, error='/bakebot/execute_recipe is not available')
    snap = run_state.snapshot(meta, [], [], [], None, True)
    assert snap['errors'][0]['message'] == '/bakebot/execute_recipe is not available' and not snap['active']


def test_observed_recipe_is_the_latest_started_elsewhere():
    def st(rid, sec):
        return {'recipe_id': rid, 'state': 'running', 'header': {'stamp': {'sec': sec, 'nanosec': 0}}}
    statuses = [st('old', 5), st('', 11), st('web-1', 12), st('topic-9', 13), st('web-1', 14)]
    assert run_state.observed_recipe(statuses, None, False) == 'web-1'
    own = RunMeta('r', 'web-1', 'x', 10.0, accepted=True)
    assert run_state.observed_recipe(statuses, own, own_active=False) == 'topic-9'
    assert run_state.observed_recipe(statuses, own, own_active=True) == ''
    assert run_state.observed_recipe(statuses[:3], own, own_active=False) == ''
