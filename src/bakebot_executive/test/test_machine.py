"""Plan assembly and the sequential state machine."""
from fixtures import afghan_parsed, afghan_plan, afghan_resolutions
import pytest
from statemachine.exceptions import TransitionNotAllowed

from bakebot_executive.ports import CallStatus, Resolution
from bakebot_executive.machine import AssemblyConfig, assemble, build_machine, relevant_parameters
from bakebot_executive.primitives import Param


def test_afghan_biscuits_assembles_to_fig4_sequence():
    plan = assemble(afghan_plan(), afghan_parsed(), afghan_resolutions(), recipe_id='afghan')
    assert plan.steps[0].primitive == 'mise_en_place'
    assert list(plan.ingredients) == ['butter', 'sugar', 'flour', 'cocoa', 'cornflakes']
    assert [s.primitive for s in plan.steps[1:]] == [
        'pour', 'mix', 'pour', 'mix', 'pour', 'pour', 'pour', 'mix', 'scrape', 'preheat', 'bake']
    assert all(s.kind == 'robot' for s in plan.steps)
    assert plan.sentence_total == 6


def test_akg_parameters_follow_the_primitive():
    plan = assemble(afghan_plan(), afghan_parsed(), afghan_resolutions())
    beat = plan.steps[4]  # mix from "beat"
    names = {p.name: p for p in beat.parameters}
    assert names['motion'].value == 'beating' and names['repetitions'].numeric == 20
    pour_soften = plan.steps[1]  # pour from "soften" (a Mixing verb): no mixing params on a pour
    assert not any(p.name in ('motion', 'repetitions') for p in pour_soften.parameters)
    bake = plan.steps[-1]
    got = {p.name: (p.numeric, p.unit, p.source) for p in bake.parameters}
    assert got['temperature_c'] == (180.0, 'degC', 'recipe') and got['duration'] == (900.0, 's', 'recipe')


def test_human_steps_for_missing_primitives_unknown_verbs_and_unsupported():
    plan = {'sentences': [{'index': 0, 'text': 'Chop walnuts. Peel the apple. Frobnicate it.', 'actions': [
        {'primitive': 'human', 'args': {'instruction': 'chop the walnuts'}, 'verb_index': 0},
        {'primitive': 'peel', 'args': {'ingredient': 'apple'}, 'verb_index': 1},
        {'primitive': 'mix', 'args': {}, 'verb_index': 2},
        {'primitive': 'grease', 'args': {}, 'verb_index': None}]}]}
    parsed = {'verbs': [{'index': 0, 'lemma': 'chop'}, {'index': 1, 'lemma': 'peel'},
                        {'index': 2, 'lemma': 'frobnicate'}]}
    res = {0: Resolution(CallStatus.OK, 'chop', 'Cutting', 'Chopping', 'direct'),
           1: Resolution(CallStatus.OK, 'peel', 'Preparing', 'Peeling', 'direct'),
           2: Resolution(CallStatus.OK, 'frobnicate', match_kind='none')}
    a = assemble(plan, parsed, res, AssemblyConfig(unsupported=frozenset({'grease'})))
    kinds = [(s.primitive, s.kind) for s in a.steps[1:]]
    assert kinds == [('human', 'human'), ('peel', 'human'), ('mix', 'human'), ('grease', 'human')]
    assert "no 'peel' primitive" in a.steps[2].reason
    assert 'frobnicate' in a.steps[3].reason
    assert 'bridge does not support' in a.steps[4].reason
    assert a.steps[1].instruction == 'chop the walnuts'
    assert a.ingredients == ('apple',)
    b = assemble(plan, parsed, res, AssemblyConfig(human_on_akg_none=False))
    assert b.steps[3].kind == 'robot'


def test_a_wait_on_a_waiting_verb_is_the_robots_and_on_an_unknown_verb_a_persons():
    """'Let stand 10 minutes': the AKG has no core for 'stand' but knows it as waiting (RISeC batch runs asked a
    person to wait); a wait the plan gives an unknown verb, or a waiting verb under a motion, stays a person's."""
    plan = {'sentences': [{'index': 0, 'text': 'Let stand 10 minutes. Blorp for 5 minutes. Stand the bowl.',
                           'actions': [{'primitive': 'wait', 'args': {'duration_s': 600.0}, 'verb_index': 0},
                                       {'primitive': 'wait', 'args': {'duration_s': 300.0}, 'verb_index': 1},
                                       {'primitive': 'mix', 'args': {}, 'verb_index': 2}]}]}
    parsed = {'verbs': [{'index': 0, 'lemma': 'stand'}, {'index': 1, 'lemma': 'blorp'}, {'index': 2, 'lemma': 'stand'}]}
    res = {0: Resolution(CallStatus.OK, 'stand', match_kind='none', non_action='Waiting'),
           1: Resolution(CallStatus.OK, 'blorp', match_kind='none'),
           2: Resolution(CallStatus.OK, 'stand', match_kind='none', non_action='Waiting')}
    a = assemble(plan, parsed, res)
    assert [(s.primitive, s.kind) for s in a.steps] == [('wait', 'robot'), ('wait', 'human'), ('mix', 'human')]
    assert "no action core for the verb 'blorp'" in a.steps[1].reason
    keeping = {0: Resolution(CallStatus.OK, 'keep', match_kind='none', non_action='Keeping')}
    assert assemble({'sentences': plan['sentences'][:1]}, parsed, keeping).steps[0].kind == 'human'


def test_recipe_numbers_come_from_parsed_arguments():
    plan = {'sentences': [{'index': 0, 'text': 'Bake 20 minutes at 200 C.',
                           'actions': [{'primitive': 'bake', 'args': {}, 'verb_index': 0}]}]}
    parsed = {'verbs': [{'index': 0, 'lemma': 'bake', 'arguments': [
        {'role': 'duration', 'has_value': True, 'value': 1200.0, 'unit': 's'},
        {'role': 'temperature', 'has_value': True, 'value': 200.0, 'unit': 'degC'}]}]}
    step = assemble(plan, parsed, {}).steps[0]
    assert step.args['duration_s'] == 1200.0 and step.args['temperature_c'] == 200.0


def test_relevant_parameters_filters_by_primitive():
    ps = [Param.symbol('motion', 'whisking', 'akg'), Param.number('pouring_angle_max', 0.5, 'rad', 'akg')]
    assert [p.name for p in relevant_parameters('pour', ps)] == ['pouring_angle_max']
    assert [p.name for p in relevant_parameters('mix', ps)] == ['motion']
    assert len(relevant_parameters('frobnicate', ps)) == 2


def test_machine_walks_steps_and_falls_back_to_help():
    plan = assemble(afghan_plan(), afghan_parsed(), afghan_resolutions())
    trail = []

    class L:
        def on_enter_state(self, state, event):
            trail.append(state.id)

    m = build_machine(plan, [L()])
    assert m.current_state_value == 'idle'
    m.send('start')
    assert m.current_state_value == 'step_0'
    m.send('advance')
    m.send('ask_human')
    assert m.current_state_value == 'help_1'
    m.send('advance')
    assert m.current_state_value == 'step_2'
    with pytest.raises(TransitionNotAllowed):
        m.send('start')
    m.send('cancel')
    assert m.current_state_value == 'canceled' and m.is_terminated
    assert trail[:4] == ['idle', 'step_0', 'step_1', 'help_1']


def test_machine_of_human_only_plan_and_empty_plan():
    plan = assemble({'sentences': [{'index': 0, 'text': 'Crack the eggs.',
                                    'actions': [{'primitive': 'human', 'args': {}}]}]})
    m = build_machine(plan)
    m.send('start')
    assert m.current_state_value == 'help_0'
    m.send('advance')
    assert m.current_state_value == 'done'
    assert [s.primitive for s in plan.steps] == ['human']  # no ingredients: no mise en place
    empty = build_machine(assemble({'sentences': []}))
    empty.send('start')
    assert empty.current_state_value == 'done'


def test_mix_takes_the_parameters_of_the_mixing_verb_of_its_sentence():
    # the inference attributes both actions of "Add sugar and beat to a cream" to "add"
    plan = {'sentences': [{'index': 1, 'text': 'Add sugar and beat to a cream.', 'actions': [
        {'primitive': 'pour', 'args': {'ingredient': 'sugar'}, 'verb_index': 1},
        {'primitive': 'mix', 'args': {}, 'verb_index': 1}]}]}
    a = assemble(plan, afghan_parsed(), afghan_resolutions())
    pour, mix = a.steps[1], a.steps[2]
    assert pour.verb == 'add' and {p.name for p in pour.parameters} == {'pouring_angle_max', 'pouring_duration'}
    assert mix.verb == 'beat' and mix.verb_index == 2
    assert {p.name: p.value for p in mix.parameters}['motion'] == 'beating'


def test_recipe_numbers_win_over_akg_defaults_and_empty_akg_values_are_dropped():
    plan = {'sentences': [{'index': 0, 'text': 'Bake 20 minutes at 200 C.', 'actions': [
        {'primitive': 'bake', 'args': {'duration_s': 1200.0, 'temperature_c': 200.0}, 'verb_index': 0}]}]}
    parsed = {'verbs': [{'index': 0, 'lemma': 'bake', 'sentence_index': 0}]}
    akg = Resolution(CallStatus.OK, 'bake', 'Cook and cool', 'Baking', 'direct', 1.0, (
        Param.number('duration', 900.0, 's', 'akg:Baking'), Param.number('temperature_c', 180.0, 'degC', 'akg:Baking'),
        Param.symbol('tool', 'oven', 'akg:Baking'), Param.symbol('destination', '', 'akg:Baking')))
    step = assemble(plan, parsed, {0: akg}).steps[0]
    got = {p.name: (p.value, p.source) for p in step.parameters}
    assert got == {'duration': ('1200', 'recipe'), 'temperature_c': ('200', 'recipe')}
