"""Bad input never raises, never changes the graph, and says why."""
import pytest
from hypothesis import given, settings, strategies as st

from akg_reasoner import MATCH_KINDS

INJECTIONS = [
    'stir" } ; DROP GRAPH <http://x> ; #',
    "stir' . } INSERT DATA { <a:b> <a:c> <a:d> } #",
    'chop }} UNION { ?s ?p ?o',
    '?s ?p ?o',
    'stir\\u0022',
    '<http://bakebot-akg.invalid/akg#Dicing>',
]


@pytest.mark.parametrize('verb,why', [
    ('', 'empty'), ('   ', 'empty'), ('x' * 10240, 'too long'), ('搅拌', 'non-ASCII'),
    ('stir\x00', 'control'), ('stir\x1b[31m', 'control'), ('12345', 'characters'),
])
def test_bad_verbs(reasoner, verb, why):
    n = reasoner.graph_size()
    res = reasoner.resolve(verb)
    assert not res.ok and res.match_kind == 'none'
    assert why in res.error and res.explanation.startswith('bad input')
    assert reasoner.graph_size() == n


@pytest.mark.parametrize('text', INJECTIONS)
def test_injection_in_verb_and_object(reasoner, text):
    n = reasoner.graph_size()
    res = reasoner.resolve(text)
    assert res.match_kind == 'none' and not res.ok
    res = reasoner.resolve('chop', object=text, context=text)
    assert res.match_kind == 'direct'    # the object is data, never query text
    assert reasoner.graph_size() == n


@pytest.mark.parametrize('value', [None, 5, b'stir', ['stir'], {'v': 1}])
def test_wrong_types(reasoner, value):
    res = reasoner.resolve(value)
    assert not res.ok and 'must be a string' in res.error
    assert not reasoner.resolve('stir', object=value).ok or value is None


def test_ten_kb_object(reasoner):
    res = reasoner.resolve('stir', object='flour ' * 2000)
    assert not res.ok and 'object is too long' in res.error


@settings(max_examples=150, deadline=None)
@given(st.text(max_size=80), st.text(max_size=40))
def test_fuzz_never_raises(reasoner, verb, obj):
    n = reasoner.graph_size()
    res = reasoner.resolve(verb, object=obj)
    assert res.match_kind in MATCH_KINDS
    assert res.explanation
    assert reasoner.graph_size() == n
