"""Queries written for the published food cutting (and mixing) knowledge graph, in its vocabulary and
with its query patterns, run unchanged through the /akg/query core (Reasoner.query) with its default row and
time limits and give the AKG's answers. The queries and their expected answers are data:
test/data/published_queries/*.rq, with a '# expected: a b | c d' line (one row per '|', a row's values in
column order, joined by a space; an ASK's row is 'true' or 'false')."""
from pathlib import Path

import pytest
from rdflib.util import from_n3

QUERIES = sorted((Path(__file__).parent / 'data' / 'published_queries').glob('*.rq'))


def _expected(text: str):
    for line in text.splitlines():
        if line.startswith('# expected:'):
            return {row.strip() for row in line.split(':', 1)[1].split('|')}
    raise AssertionError('no "# expected:" line')


def _value(cell: str) -> str:
    return str(from_n3(cell)) if cell else ''


def test_there_are_enough_queries():
    assert len(QUERIES) >= 5


@pytest.mark.parametrize('path', QUERIES, ids=[p.stem for p in QUERIES])
def test_published_query(reasoner, path):
    """With /akg/query's default limits (the food-tool and peeling-tool queries took 2-6 s in rdflib's own
    join order, over the 2 s limit; in the runner's join order they take milliseconds)."""
    text = path.read_text(encoding='utf-8')
    r = reasoner.query(text)
    assert r.ok, r.error
    res = r.columns.index('res') if 'res' in r.columns else None
    got = set()
    for row in r.rows:
        vals = [_value(c) for c in row]
        if path.stem.endswith('position'):      # SELECT *: the position's name is ?res
            vals = [vals[res]]
        got.add(' '.join(v for v in vals if v))
    assert got == _expected(text)
    if r.ask is not None:                       # an ASK: one row in column 'ask', the xsd:boolean
        assert r.columns == ['ask'] and got == {str(r.ask).lower()}


def test_published_iris_are_classes_of_the_akg(reasoner):
    """The closure: an equivalence gives subClassOf both ways, and the published verb class reaches the group."""
    r = reasoner.query('SELECT ?g WHERE { cut:Mincing rdfs:subClassOf+ ?g . ?g akg:verb "mince" }')
    assert r.ok and [['<http://bakebot-akg.invalid/akg#Dicing>']] == r.rows
    r = reasoner.query('SELECT ?t WHERE { foodon:FOODON_03301710 cut:hasPart ?t }')
    assert r.ok and ['<http://www.ease-crc.org/ont/food_cutting#Core>'] in r.rows
