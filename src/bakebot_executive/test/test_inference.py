"""The facade with the committed weights: BakeBot Fig. 4's Afghan Biscuits plan, contract, errors."""
import pytest

from bakebot_executive import inference as I
from bakebot_executive.cli import plan_text

AFGHAN = """Afghan Biscuits
200g (7 oz) butter
75g (3 oz) sugar
175g (6 oz) flour
25g (1 oz) cocoa powder
50g cornflakes (or crushed weetbix)

Soften butter. Add sugar and beat to a cream. Add flour and cocoa. Add cornflakes last.
Put spoonfuls on a greased oven tray. Bake about 15 minutes at 180°C (350°F).
"""

FIG4 = [
    [('pour', {'ingredient': 'butter', 'destination': 'mixing_bowl'}), ('mix', {'container': 'mixing_bowl'})],
    [('pour', {'ingredient': 'sugar', 'destination': 'mixing_bowl'}), ('mix', {'container': 'mixing_bowl'})],
    [('pour', {'ingredient': 'flour', 'destination': 'mixing_bowl'}),
     ('pour', {'ingredient': 'cocoa', 'destination': 'mixing_bowl'})],
    [('pour', {'ingredient': 'cornflakes', 'destination': 'mixing_bowl'}), ('mix', {'container': 'mixing_bowl'})],
    [('scrape', {'source': 'mixing_bowl', 'destination': 'cookie_sheet'})],
    [('preheat', {'temperature_c': 180}),
     ('bake', {'container': 'cookie_sheet', 'duration_s': 900, 'temperature_c': 180})],
]


@pytest.fixture(scope='module')
def inferencer():
    return I.PlanInferencer.load_default()


def actions(plan):
    return [[(a.primitive, a.args) for a in s.actions] for s in plan.sentences]


def test_afghan_biscuits_fig4_from_plain_text():
    plan = plan_text(AFGHAN, use_akg=False)
    assert plan.ingredients == ['butter', 'sugar', 'flour', 'cocoa', 'cornflakes']
    assert [s.text for s in plan.sentences][0] == 'Soften butter.'
    assert actions(plan) == FIG4


def test_afghan_biscuits_with_a_core_lookup(inferencer):
    cores = {'soften': 'Preparing', 'add': 'Mixing', 'beat': 'Mixing', 'put': 'Pick and Place',
             'bake': 'Cook and Cool'}
    parsed, _ = I.parse(AFGHAN)
    plan = inferencer.infer(parsed, core_of=cores.get)
    assert actions(plan) == FIG4
    if parsed.get('verbs'):
        lemma = {v['index']: v['lemma'] for v in parsed['verbs']}
        assert lemma[plan.sentences[-1].actions[-1].verb_index] == 'bake'
        pour, mix = plan.sentences[1].actions
        assert (lemma[pour.verb_index], lemma[mix.verb_index]) == ('add', 'beat')
        assert mix.akg_core == 'Mixing'


def test_ingredients_from_text_when_no_list(inferencer):
    parsed = I.simple_parse('Cream the butter and sugar. Add the flour and mix well.')
    plan = inferencer.infer(parsed)
    assert set(plan.ingredients) == {'butter', 'sugar', 'flour'}
    assert [a.primitive for a in plan.sentences[0].actions] == ['pour', 'pour', 'mix']
    assert len(plan.states) == 2 and plan.states[-1].unused == ()


def test_explicit_ingredient_list_wins(inferencer):
    parsed = I.simple_parse('Add the sugar.')
    plan = inferencer.infer(parsed, ingredients=['1 cup white sugar', '2 cups all-purpose flour'])
    assert plan.ingredients == ['sugar', 'flour']
    assert [(a.primitive, a.args.get('ingredient')) for a in plan.sentences[0].actions] == [('pour', 'sugar')]


def test_unsupported_step_asks_a_human(inferencer):
    parsed = I.simple_parse('Knead the dough on a floured surface for 10 minutes.')
    plan = inferencer.infer(parsed, ingredients=['500g bread flour'])
    prims = [a.primitive for a in plan.sentences[0].actions]
    assert prims == ['human']
    args = plan.sentences[0].actions[0].args
    assert args['instruction'].startswith('Knead') and args['reason']


def test_plan_dict_contract(inferencer):
    d = inferencer.infer(I.simple_parse('Preheat the oven to 180°C. Bake for 20 minutes.'),
                         ingredients=['1 cup flour']).to_dict()
    assert set(d) >= {'sentences', 'ingredients'}
    for s in d['sentences']:
        assert set(s) >= {'index', 'text', 'start', 'end', 'actions'}
        for a in s['actions']:
            assert set(a) == {'primitive', 'args', 'verb_index', 'akg_core'}
    assert d['sentences'][0]['actions'][0] == {'primitive': 'preheat', 'args': {'temperature_c': 180},
                                               'verb_index': None, 'akg_core': None}


def test_bad_input_is_a_clear_error(inferencer):
    with pytest.raises(ValueError):
        inferencer.infer({'text': 'x'})
    with pytest.raises(ValueError):
        inferencer.infer('Soften butter.')
    empty = inferencer.infer({'sentences': []})
    assert empty.sentences == []
    with pytest.raises(ValueError):
        inferencer.infer({'sentences': ['Soften butter.']})
    with pytest.raises(ValueError):
        inferencer.infer({'sentences': [], 'verbs': 'add'})
    with pytest.raises(FileNotFoundError):
        I.PlanInferencer.load_default('/nonexistent/weights.json')


def test_parser_sentences_holding_two_are_split(inferencer):
    text = 'Preheat the oven to 350°F. Cream the butter and sugar.'
    parsed = {'text': text, 'sentences': [{'index': 0, 'text': text, 'start': 0, 'end': len(text)}],
              'verbs': [{'index': 0, 'sentence_index': 0, 'lemma': 'preheat', 'start': 0, 'end': 7},
                        {'index': 1, 'sentence_index': 0, 'lemma': 'cream', 'start': 27, 'end': 32}]}
    plan = inferencer.infer(parsed)
    assert [s.text for s in plan.sentences] == ['Preheat the oven to 350°F.', 'Cream the butter and sugar.']
    assert [s.start for s in plan.sentences] == [0, 27]
    assert [s.parser_sentence_index for s in plan.sentences] == [0, 0]
    assert plan.sentences[0].actions[0].verb_index == 0
    assert [a.verb_index for a in plan.sentences[1].actions] == [1, 1, 1]


def test_split_recipe_text():
    title, ings, rest = I.split_recipe_text(AFGHAN)
    assert title == 'Afghan Biscuits' and len(ings) == 5 and rest.startswith('Soften butter.')
    assert I.split_recipe_text('Mix well.') == ('', [], 'Mix well.')
