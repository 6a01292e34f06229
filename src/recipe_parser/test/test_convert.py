"""Dataclass -> message conversion (needs the built bakebot_interfaces, not a running graph).

The way back (message -> data) is tested with its module, bakebot_executive.convert.
"""
import pytest

from recipe_parser import recipes

msg = pytest.importorskip('bakebot_interfaces.msg')


def test_to_msg(parser):
    from recipe_parser.convert import to_msg
    d = parser.parse(recipes.load('afghan_biscuits'))
    m = to_msg(d)
    assert m.recipe_id.startswith('recipe-') and m.ok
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
