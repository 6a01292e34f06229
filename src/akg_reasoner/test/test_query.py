"""/akg/query core: read-only SELECT and ASK with row and time limits; the runner's join order."""
import threading
from pathlib import Path

import pytest
from rdflib import URIRef, Variable

from akg_reasoner.query import BoundedQueryRunner, GraphStats, order_triples

PUBLISHED = Path(__file__).parent / 'data' / 'published_queries'

P = 'PREFIX akg: <http://bakebot-akg.invalid/akg#> PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#> '


def test_select(reasoner):
    q = P + 'SELECT ?label WHERE { akg:Dicing akg:requiresPriorTask ?p . ?p rdfs:label ?label }'
    r = reasoner.query(q)
    assert r.ok and r.columns == ['label'] and r.rows == [['"Julienning"']] and not r.truncated


def test_row_limit(reasoner):
    r = reasoner.query(P + 'SELECT ?g ?v WHERE { ?g akg:verb ?v }', max_rows=5)
    assert r.ok and len(r.rows) == 5 and r.truncated


@pytest.mark.parametrize('q,why', [
    ('INSERT DATA { <urn:a> <urn:b> <urn:c> }', 'read-only'),
    ('DELETE WHERE { ?s ?p ?o }', 'read-only'),
    ('LOAD <http://example.org/x.ttl>', 'read-only'),
    ('CLEAR ALL', 'read-only'),
    ('DROP ALL', 'read-only'),
    ('CONSTRUCT { ?s ?p ?o } WHERE { ?s ?p ?o }', 'only SELECT and ASK'),
    ('DESCRIBE <urn:a>', 'only SELECT and ASK'),
    ('ASK { SERVICE <http://example.org/sparql> { ?s ?p ?o } }', 'SERVICE'),
    ('ASK FROM <http://example.org/x.ttl> { ?s ?p ?o }', 'FROM'),
    ('ASK { ?s ?p ?o } ; INSERT DATA { <urn:a> <urn:b> <urn:c> }', 'read-only'),
    ('SELECT * WHERE { SERVICE <http://example.org/sparql> { ?s ?p ?o } }', 'SERVICE'),
    ('SELECT * FROM <http://example.org/x.ttl> WHERE { ?s ?p ?o }', 'FROM'),
    ('', 'empty'),
    ('SELECT * WHERE { ?s ?p ', 'read-only'),
])
def test_refused(reasoner, q, why):
    n = reasoner.graph_size()
    r = reasoner.query(q)
    assert not r.ok and why in r.error
    assert reasoner.graph_size() == n


def test_time_limit(reasoner):
    n = reasoner.graph_size()
    r = reasoner.query('SELECT (COUNT(*) AS ?n) WHERE { ?a ?p ?x . ?b ?q ?y . ?c ?r ?z }', timeout_s=0.2)
    assert not r.ok and 'time limit' in r.error
    assert r.elapsed_s < 1.0
    assert reasoner.graph_size() == n
    # the runaway query was stopped (not left running): the next query runs
    later = reasoner.query(P + 'SELECT ?v WHERE { akg:Stirring akg:verb ?v }')
    assert later.ok and ['"stir"'] in later.rows


def test_ask(reasoner):
    yes = reasoner.query(P + 'ASK { akg:Dicing akg:requiresPriorTask akg:Julienning }')
    assert yes.ok and yes.ask is True and yes.columns == ['ask']
    assert yes.rows == [['"true"^^<http://www.w3.org/2001/XMLSchema#boolean>']] and not yes.truncated
    no = reasoner.query(P + 'ASK { akg:Julienning akg:requiresPriorTask akg:Dicing }', max_rows=1)
    assert no.ok and no.ask is False and no.rows == [['"false"^^<http://www.w3.org/2001/XMLSchema#boolean>']]
    assert reasoner.query(P + 'SELECT ?v WHERE { akg:Stirring akg:verb ?v }').ask is None


def test_ask_time_limit(reasoner):
    r = reasoner.query('ASK { ?a ?p ?x . ?b ?q ?y . ?c ?r ?z . FILTER(?x = 1 && ?y = 2 && ?z = 3) }', timeout_s=0.2)
    assert not r.ok and 'time limit' in r.error and r.ask is None


def test_join_order_follows_the_bound_variables(reasoner):
    """rdflib puts the three unconnected one-variable patterns first (a cross product); the runner starts at
    one and follows the variables it binds."""
    cut, owl = 'http://www.ease-crc.org/ont/food_cutting#', 'http://www.w3.org/2002/07/owl#'
    soma, rdf = 'http://www.ease-crc.org/ont/SOMA.owl#', 'http://www.w3.org/1999/02/22-rdf-syntax-ns#'
    a, d, t, v = Variable('afford'), Variable('dis'), Variable('trig'), Variable('vals')
    triples = [(a, URIRef(rdf + 'first'), URIRef(cut + 'Peelability')),
               (d, URIRef(owl + 'onProperty'), URIRef(soma + 'hasDisposition')),
               (t, URIRef(owl + 'onProperty'), URIRef(soma + 'affordsTrigger')),
               (d, URIRef(owl + 'someValuesFrom'), v),
               (v, URIRef(owl + 'intersectionOf'), a)]
    order = order_triples(triples, GraphStats(reasoner.akg.graph))
    assert order[0] == triples[0]                          # the fewest matches (one list per peelable food)
    bound = set()
    for tr in order[:4]:                                   # each next pattern joins on a variable bound before
        assert not bound or bound & {x for x in tr if isinstance(x, Variable)}
        bound |= {x for x in tr if isinstance(x, Variable)}
    assert order[-1] == triples[2]                         # the unconnected one last


def test_join_order_changes_no_answer(reasoner):
    """The planned runner and rdflib's own order agree on the published queries (those rdflib answers in
    under a second)."""
    fast = [p for p in sorted(PUBLISHED.glob('*.rq')) if 'tool' not in p.stem]
    assert len(fast) >= 10
    lock = threading.RLock()
    planned = BoundedQueryRunner(reasoner.akg.graph, lock)
    plain = BoundedQueryRunner(reasoner.akg.graph, lock, plan=False)
    for path in fast:
        text = path.read_text(encoding='utf-8')
        a, b = planned.run(text, 1000, 30.0), plain.run(text, 1000, 30.0)
        assert a.ok and b.ok, (path.stem, a.error, b.error)
        cells = lambda r: sorted(sorted(c for c in row if not c.startswith('_:')) for row in r.rows)  # noqa: E731
        assert cells(a) == cells(b) and a.ask == b.ask, path.stem


def test_prepared_queries_are_cached(reasoner):
    q = P + 'SELECT ?v WHERE { akg:Stirring akg:verb ?v }'
    runner = reasoner._runner
    assert runner.prepare(q) is runner.prepare(q)
    with pytest.raises(ValueError):
        runner.prepare('DROP ALL')
