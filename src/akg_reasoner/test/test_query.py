"""/akg/query core: read-only SELECT with row and time limits."""
import pytest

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
    ('ASK { ?s ?p ?o }', 'only SELECT'),
    ('CONSTRUCT { ?s ?p ?o } WHERE { ?s ?p ?o }', 'only SELECT'),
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
