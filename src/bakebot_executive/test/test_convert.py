"""Message -> data converters (convert.py) and the bridge outcome enum (needs the built interfaces, no graph)."""
import pytest

msg = pytest.importorskip('bakebot_interfaces.msg')


def _parsed_msg():
    from recipe_parser.convert import to_msg
    from recipe_parser.data import ArgumentData, ParsedRecipeData, SentenceData, VerbData
    text = 'Do not overmix the butter. Bake 15 minutes.'
    data = ParsedRecipeData(
        text=text, ok=True, ingredients=['100 g butter'], ingredient_names=['butter'],
        sentences=[SentenceData(0, 0, 'Do not overmix the butter.', 0, 26), SentenceData(1, 1, 'Bake 15 minutes.', 27, 43)],
        verbs=[VerbData(0, 0, 0, 'overmix', 'overmix', 'overmix', '', 7, 14,
                        [ArgumentData('object', 'the butter', 15, 25, resolved=['butter'])], negated=True),
               VerbData(1, 1, 1, 'Bake', 'bake', 'bake', '', 27, 31,
                        [ArgumentData('duration', '15 minutes', 32, 42, 900.0, 's')])],
        parse_time_s=0.01)
    return data, to_msg(data, recipe_id='r1')


def test_parsed_recipe_round_trip_keeps_negation_and_ingredient_names():
    from bakebot_executive.convert import data_from_msg, parsed_from_msg
    data, m = _parsed_msg()
    d = parsed_from_msg(m)
    assert d['recipe_id'] == 'r1' and d['ok'] and d['ingredient_names'] == ['butter']
    assert [v['negated'] for v in d['verbs']] == [True, False]
    assert [len(v['arguments']) for v in d['verbs']] == [1, 1]   # no fake "not" argument
    assert d['verbs'][1]['arguments'][0]['value'] == 900.0 and d['verbs'][0]['arguments'][0]['value'] is None
    back = data_from_msg(m)
    assert back.verbs == data.verbs and back.sentences == data.sentences
    assert back.ingredient_names == data.ingredient_names and back.ingredients == data.ingredients


def test_world_from_the_object_state_list():
    from bakebot_interfaces.msg import ObjectState
    from bakebot_interfaces.srv import WorldState
    from bakebot_executive.convert import world_from_msg
    resp = WorldState.Response(ok=True, base_location='table', oven_setpoint_c=180.0, oven_contents=['cookie_sheet'],
                               debug_json='{"not": "read"}')
    resp.objects = [ObjectState(name='butter', kind='ingredient_bowl', contents=['butter'], particle_count=40,
                                holder='table')]
    w = world_from_msg(resp)
    assert w.ok and w.objects['butter'].contents == ('butter',) and w.objects['butter'].particle_count == 40
    assert w.oven_setpoint_c == 180.0 and w.oven_contents == ('cookie_sheet',)
    assert w.objects['butter'].state == '' and not w.reports_states


def test_object_states_come_from_the_debug_json_until_object_state_carries_them():
    import json
    from bakebot_interfaces.msg import ObjectState
    from bakebot_interfaces.srv import WorldState
    from bakebot_executive.convert import world_from_msg
    resp = WorldState.Response(ok=True, debug_json=json.dumps({'objects': [{'name': 'cookie_sheet', 'state': 'baked'}]}))
    resp.objects = [ObjectState(name='cookie_sheet', kind='cookie_sheet', holder='counter')]
    w = world_from_msg(resp)
    assert w.objects['cookie_sheet'].state == 'baked' and w.reports_states
    resp.debug_json = 'not json'
    assert world_from_msg(resp).objects['cookie_sheet'].state == ''


def test_params_both_ways():
    from bakebot_executive.convert import param_from_msg, param_to_msg
    from bakebot_executive.primitives import Param
    p = Param('pouring_duration', '3.0', 3.0, 's', 'default')
    assert param_from_msg(param_to_msg(p)) == p
    q = Param('tool', 'knife', None, '', 'akg')
    assert param_from_msg(param_to_msg(q)) == q


def test_bridge_outcomes_are_the_client_statuses():
    from bakebot_interfaces.action import RunPrimitive
    from bakebot_executive.ports import PrimitiveStatus, outcome_status
    R = RunPrimitive.Result
    for const, status in ((R.SUCCEEDED, PrimitiveStatus.SUCCEEDED), (R.FAILED, PrimitiveStatus.FAILED),
                          (R.UNSUPPORTED, PrimitiveStatus.UNSUPPORTED), (R.CANCELED, PrimitiveStatus.CANCELED),
                          (R.UNAVAILABLE, PrimitiveStatus.UNAVAILABLE)):
        assert outcome_status(const) is status and const == status.value
    assert outcome_status('') is PrimitiveStatus.FAILED and outcome_status('exploded') is PrimitiveStatus.FAILED
