"""Queries written for the published food cutting (and mixing) knowledge graph, in its vocabulary and
with its query patterns, run unchanged through the /akg/query core (Reasoner.query) and give the AKG's
answers. The queries and their expected answers are data: test/data/published_queries/*.rq, with a
'# expected: a b | c d' line (one row per '|', a row's values in column order, joined by a space)."""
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
def test_published_query(reasoner, path, monkeypatch):
    text = path.read_text(encoding='utf-8')
    # the published graph's disposition queries take 1-4 s in rdflib (on the published graph itself too),
    # above /akg/query's default limit of 2 s: a deployment that serves them raises query_timeout_s
    monkeypatch.setattr(reasoner.config, 'query_timeout_s', 30.0)
    r = reasoner.query(text, timeout_s=30.0)
    assert r.ok, r.error
    res = r.columns.index('res') if 'res' in r.columns else None
    got = set()
    for row in r.rows:
        vals = [_value(c) for c in row]
        if path.stem.endswith('position'):      # SELECT *: the position's name is ?res
            vals = [vals[res]]
        got.add(' '.join(v for v in vals if v))
    assert got == _expected(text)


def test_published_iris_are_classes_of_the_akg(reasoner):
    """The closure: an equivalence gives subClassOf both ways, and the published verb class reaches the group."""
    r = reasoner.query('SELECT ?g WHERE { cut:Mincing rdfs:subClassOf+ ?g . ?g akg:verb "mince" }')
    assert r.ok and [['<http://bakebot-akg.invalid/akg#Dicing>']] == r.rows
    r = reasoner.query('SELECT ?t WHERE { foodon:FOODON_03301710 cut:hasPart ?t }')
    assert r.ok and ['<http://www.ease-crc.org/ont/food_cutting#Core>'] in r.rows
