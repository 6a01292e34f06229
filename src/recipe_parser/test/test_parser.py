"""The parser on the papers' recipes, mis-tagged imperatives, exclusions and bad input."""
import json

import pytest

from recipe_parser import ParsedRecipeData, parse_recipe, recipes

TABLE4 = ['put', 'add', 'cover', 'set', 'drain', 'put', 'peel', 'core', 'chop', 'mix', 'add',
          'blend', 'refrigerate']
TABLE4_PARTICLES = ['', 'in', '', 'aside', '', '', '', '', '', '', 'in', '', '']


def _args(v, role):
    return [a.text for a in v.args(role)]


def test_akg_table4_verbs_in_order(parser):
    d = parser.parse(recipes.load('apple_almond_chutney'))
    assert d.ok, d.error
    assert [v.lemma for v in d.verbs] == TABLE4
    assert [v.particle for v in d.verbs] == TABLE4_PARTICLES
    v = d.verbs
    assert _args(v[0], 'object') == ['the almonds'] and _args(v[0], 'destination') == ['a small bowl']
    assert _args(v[1], 'object') == ['sufficient boiling water']
    assert _args(v[2], 'object') == ['them']
    assert v[3].args('duration')[0].value == pytest.approx(900.0)
    assert _args(v[5], 'destination') == ['a blender']
    assert _args(v[6], 'object') == ['the apple'] == _args(v[7], 'object')
    assert _args(v[8], 'object') == ['it'] and _args(v[8], 'manner') == ['roughly']
    assert _args(v[9], 'object') == ['the lemon juice']
    assert _args(v[10], 'destination') == ['the blender']
    assert _args(v[10], 'object') == ['the remaining ingredients']
    assert _args(v[11], 'condition') == ['till smooth']
    dur = v[12].args('duration')[0]
    assert (dur.text, dur.value, dur.unit) == ('an hour', 3600.0, 's')
    text = d.text
    for verb in v:  # offsets point into the input
        assert text[verb.start:verb.end] == verb.surface
        for a in verb.arguments:
            assert text[a.start:a.end] == a.text


def test_bakebot_fig4_afghan_biscuits(parser):
    d = parser.parse(recipes.load('afghan_biscuits'))
    assert d.ok, d.error
    assert d.ingredient_names == ['butter', 'sugar', 'flour', 'cocoa powder', 'cornflakes']
    assert [v.lemma for v in d.verbs] == ['soften', 'add', 'beat', 'add', 'add', 'put', 'bake']
    v = d.verbs
    assert v[0].args('object')[0].resolved == ['butter']
    assert v[1].args('object')[0].resolved == ['sugar']
    assert [a.resolved for a in v[3].args('object')] == [['flour'], ['cocoa powder']]
    assert v[4].args('object')[0].resolved == ['cornflakes']
    assert _args(v[5], 'destination') == ['a greased oven tray']
    dur = v[6].args('duration')[0]
    assert dur.value == pytest.approx(900.0) and dur.unit == 's'
    temps = v[6].args('temperature')
    assert temps[0].text == '180°C' and temps[0].value == pytest.approx(180.0)
    assert temps[0].unit == 'degC'
    assert temps[1].value == pytest.approx(176.7, abs=0.1)  # 350 °F converted
    assert [s.step_index for s in d.sentences] == [0, 1, 2, 3, 4, 5]


@pytest.mark.parametrize('text,lemmas', [
    ('Peel and core the apple.', ['peel', 'core']),
    ('Blend till smooth.', ['blend']),
    ('Soften butter.', ['soften']),
    ('Core the apples.', ['core']),
    ('Drain the beans.', ['drain']),
    ('Season chicken with pepper.', ['season']),
    ('Cream butter and sugar.', ['cream']),
    ('Preheat oven to 350 degrees.', ['heat']),
    ('In a mixing bowl, cream butter and brown sugar.', ['cream']),
    ('Remove from oven, and cool.', ['remove', 'cool']),
    ('Bring the water to a boil.', ['boil']),
])
def test_mistagged_imperatives(parser, text, lemmas):
    d = parser.parse(text)
    assert [v.lemma for v in d.verbs] == lemmas


def test_preheat_keeps_untrimmed_lemma(parser):
    v = parser.parse('Preheat the oven to 180°C.').verbs[0]
    assert (v.surface, v.lemma, v.lemma_untrimmed) == ('Preheat', 'heat', 'preheat')
    assert v.args('temperature')[0].value == pytest.approx(180.0)


@pytest.mark.parametrize('text,lemmas', [
    ('To make the filling, mix the sugar and the butter.', ['mix']),
    ('Add the remaining ingredients.', ['add']),
    ('Put the dough on a greased tray.', ['put']),
    ('Pour in the boiling water.', ['pour']),
    ('Step 1\nBeat the eggs.', ['beat']),
    ('Note:\nBake the cake.', ['bake']),
    ('Add salt and pepper to taste.', ['add']),
    ('Bake until the cake springs back when touched.', ['bake']),
    ('Place in a baking dish with the brown sugar.', ['place']),
])
def test_non_actions_are_left_out(parser, text, lemmas):
    assert [v.lemma for v in parser.parse(text).verbs] == lemmas


def test_coordinated_objects_tools_and_sources(parser):
    d = parser.parse('Mix in sugar, salt, vanilla, and syrup with a fork. Remove the pan from the oven.')
    mix, remove = d.verbs
    assert mix.particle == 'in'
    assert _args(mix, 'object') == ['sugar', 'salt', 'vanilla', 'syrup']
    assert _args(mix, 'tool') == ['a fork']
    assert _args(remove, 'source') == ['the oven']


def test_dry_ingredients_resolved_against_ingredient_list(parser):
    d = parser.parse('Whisk the dry ingredients in a bowl.',
                     ingredients=['2 cups flour', '1 tsp baking soda', '1 cup milk'])
    obj = d.verbs[0].args('object')[0]
    assert obj.text == 'the dry ingredients'
    assert obj.resolved == ['flour', 'baking soda']
    assert d.ingredients == ['2 cups flour', '1 tsp baking soda', '1 cup milk']


@pytest.mark.parametrize('bad', ['', '   ', b'\x00\xff\x10binary', '<div><b>Mix</b></div>',
                                 '🍪🍪🍪', 'Смешайте муку с сахаром и маслом.', 'x ' * 80_000,
                                 None, 3.5])
def test_bad_input_gives_clear_error(parser, bad):
    d = parser.parse(bad)
    assert isinstance(d, ParsedRecipeData)
    assert d.ok is False and d.error
    assert d.verbs == []


def test_sentence_limit(parser):
    from recipe_parser import RecipeParser
    small = RecipeParser(nlp=parser.nlp, max_sentences=2)
    d = small.parse('Mix it. Bake it. Cool it.')
    assert not d.ok and 'sentences' in d.error


def test_far_too_many_sentences_refused_before_parsing(parser):
    d = parser.parse('Stir well. ' * 3000)
    assert not d.ok and 'sentences' in d.error


def test_text_without_verbs_is_an_empty_result(parser):
    d = parser.parse('Delicious and easy!')
    assert d.ok and d.verbs == []


def test_json_contract(parser):
    d = parser.parse('Bake about 15 minutes at 180°C (350°F).')
    obj = json.loads(json.dumps(d.to_dict()))
    assert set(obj) >= {'text', 'ok', 'error', 'ingredients', 'sentences', 'verbs'}
    v = obj['verbs'][0]
    assert set(v) >= {'index', 'sentence_index', 'step_index', 'surface', 'lemma',
                      'lemma_untrimmed', 'particle', 'start', 'end', 'arguments'}
    assert set(v['arguments'][0]) >= {'role', 'text', 'start', 'end', 'value', 'unit', 'resolved'}
    assert ParsedRecipeData.from_dict(obj) == d


def test_pipe_keeps_order_and_refuses_bad_items(parser):
    items = ['Soften butter.', '', {'text': 'Add sugar.', 'ingredients': ['75g sugar']},
             ('Bake it.', None), b'\x00\x01']
    out = list(parser.pipe(items, batch_size=2))
    assert [d.ok for d in out] == [True, False, True, True, False]
    assert [v.lemma for v in out[0].verbs] == ['soften']
    assert out[2].verbs[0].args('object')[0].resolved == ['sugar']
    assert [v.lemma for v in out[3].verbs] == ['bake']


def test_module_level_parse_recipe():
    d = parse_recipe('Chop the onions.')
    assert [v.lemma for v in d.verbs] == ['chop']


@pytest.mark.parametrize('text,lemmas', [
    ('Let stand 5 minutes.', ['stand']),
    ('Allow to cool completely.', ['cool']),
    ('Reduce heat; simmer, uncovered, for 10 minutes.', ['reduce', 'simmer']),
    ('Do not overbake.', ['overbake']),
])
def test_let_allow_and_lists(parser, text, lemmas):
    assert [v.lemma_untrimmed for v in parser.parse(text).verbs] == lemmas


def test_negated_instructions_are_marked(parser):
    d = parser.parse('Note: do not overmix.\nBake the cake.')
    assert [(v.lemma, v.negated) for v in d.verbs] == [('overmix', True), ('bake', False)]


def test_random_text_never_crashes(parser):
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    words = st.sampled_from(['Peel', 'and', 'core', 'the', 'apple', ',', '.', '1)', '\n', 'bake',
                             '180°C', 'for', '15', 'min', 'until', 'smooth', '🍪', '<b>', 'of',
                             'Step', 'to', 'make', 'Ingredients:', '2 cups', 'flour', '(', ')'])
    texts = st.one_of(st.text(max_size=200), st.lists(words, max_size=40).map(' '.join))

    @settings(max_examples=80, deadline=None, suppress_health_check=list(HealthCheck))
    @given(texts)
    def check(text):
        d = parser.parse(text)
        assert isinstance(d, ParsedRecipeData)
        if d.ok:
            for v in d.verbs:
                assert d.text[v.start:v.end] == v.surface
                for a in v.arguments:
                    assert 0 <= a.start <= a.end <= len(d.text)
                    assert d.text[a.start:a.end] == a.text
        else:
            assert d.error

    check()
