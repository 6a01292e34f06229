"""Dataclass <-> message conversion (needs the built bakebot_interfaces, not a running graph)."""
import pytest

from recipe_parser import recipes

msg = pytest.importorskip('bakebot_interfaces.msg')


def test_roundtrip(parser):
    from recipe_parser.convert import data_from_msg, parsed_from_msg, to_msg
    d = parser.parse(recipes.load('afghan_biscuits'))
    m = to_msg(d)
    assert m.recipe_id.startswith('recipe-') and m.ok
    assert [v.recipe_id for v in m.verbs] == [m.recipe_id] * len(d.verbs)
    bake = m.verbs[-1]
    temp = [a for a in bake.arguments if a.role == 'temperature'][0]
    assert temp.has_value and temp.unit == 'degC' and temp.value == pytest.approx(180.0)
    back = parsed_from_msg(m)
    assert back['recipe_id'] == m.recipe_id
    assert [v['lemma'] for v in back['verbs']] == [v.lemma for v in d.verbs]
    assert back['ingredient_names'] == d.ingredient_names
    assert back['verbs'][0]['recipe_id'] == m.recipe_id
    d2 = data_from_msg(m)
    assert d2.verbs == d.verbs and d2.sentences == d.sentences


def test_failure_message(parser):
    from recipe_parser.convert import to_msg
    m = to_msg(parser.parse(''), recipe_id='x')
    assert (m.recipe_id, m.ok, len(m.verbs)) == ('x', False, 0)
    assert 'empty' in m.error


def test_negation_survives_messages(parser):
    from recipe_parser.convert import data_from_msg, to_msg
    d = parser.parse('Do not stir the sauce.')
    m = to_msg(d)
    assert any(a.text == 'not' and a.start == -1 for a in m.verbs[0].arguments)
    back = data_from_msg(m)
    assert back.verbs[0].negated and back.verbs == d.verbs
