"""Dataclass -> message conversion (needs the built bakebot_interfaces, not a running graph).

The way back (message -> data) is tested with its module, bakebot_executive.convert.
"""
import pytest

from recipe_parser import recipes

msg = pytest.importorskip('bakebot_interfaces.msg')


def test_to_msg(parser):
    from recipe_parser.convert import RECIPE_ID_FORM, to_msg
    d = parser.parse(recipes.load('afghan_biscuits'))
    m = to_msg(d)
    assert RECIPE_ID_FORM.fullmatch(m.recipe_id) and m.ok
    assert [v.recipe_id for v in m.verbs] == [m.recipe_id] * len(d.verbs)
    assert [v.lemma for v in m.verbs] == [v.lemma for v in d.verbs]
    assert list(m.ingredient_names) == d.ingredient_names and d.ingredient_names
    assert list(m.ingredients) == d.ingredients
    bake = m.verbs[-1]
    temp = [a for a in bake.arguments if a.role == 'temperature'][0]
    assert temp.has_value and temp.unit == 'degC' and temp.value == pytest.approx(180.0)
    assert [len(v.arguments) for v in m.verbs] == [len(v.arguments) for v in d.verbs]


def test_failure_message(parser):
    from recipe_parser.convert import to_msg
    m = to_msg(parser.parse(''), recipe_id='x')
    assert (m.recipe_id, m.ok, len(m.verbs)) == ('x', False, 0)
    assert 'empty' in m.error


def test_negation_is_a_field_not_an_argument(parser):
    from recipe_parser.convert import to_msg
    d = parser.parse('Do not stir the sauce. Bake it.')
    m = to_msg(d)
    assert [v.negated for v in m.verbs] == [v.negated for v in d.verbs] == [True, False]
    assert all(a.start >= 0 for v in m.verbs for a in v.arguments)
    assert len(m.verbs[0].arguments) == len(d.verbs[0].arguments)


def test_recipe_ids_have_one_form_sorted_by_time():
    from recipe_parser.convert import RECIPE_ID_FORM, new_recipe_id
    first, second = new_recipe_id(now=1_700_000_000.0), new_recipe_id(now=1_700_000_001.0)
    assert first.startswith('recipe-20231114-221320-') and RECIPE_ID_FORM.fullmatch(first)
    assert sorted([second, first]) == [first, second]
    assert len({new_recipe_id(now=0.0) for _ in range(1000)}) == 1000
