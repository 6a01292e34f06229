"""LLM stage against a local fake OpenAI-compatible server; answers cached in the graph with provenance."""
import json
import threading
from http.server import BaseHTTPRequestHandler, HTTPServer

import pytest
from rdflib.namespace import RDF

from akg_reasoner import Reasoner
from akg_reasoner.graph import AKG, PROV


class FakeLLM:
    """Answers chat completions from a verb -> content table; counts requests."""

    def __init__(self, answers):
        self.answers = answers
        self.requests = []
        outer = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self):  # noqa: N802
                body = json.loads(self.rfile.read(int(self.headers['Content-Length'])))
                outer.requests.append((self.path, body, self.headers.get('Authorization')))
                verb = body['messages'][-1]['content'].split(':', 1)[1].strip()
                content = outer.answers.get(verb, '{"action_core": "none", "action_group": "none"}')
                data = json.dumps({'choices': [{'message': {'role': 'assistant', 'content': content}}]}).encode()
                self.send_response(200)
                self.send_header('Content-Type', 'application/json')
                self.send_header('Content-Length', str(len(data)))
                self.end_headers()
                self.wfile.write(data)

            def log_message(self, *args):
                pass

        self.server = HTTPServer(('127.0.0.1', 0), Handler)
        self.url = f'http://127.0.0.1:{self.server.server_port}/v1'
        self.thread = threading.Thread(target=self.server.serve_forever, daemon=True)

    def __enter__(self):
        self.thread.start()
        return self

    def __exit__(self, *exc):
        self.server.shutdown()
        self.server.server_close()


def make(url, **kw):
    cfg = dict(wordnet_enabled=False, embedding_enabled=False, llm_enabled=True, llm_base_url=url,
               llm_model='fake-model', llm_timeout_s=2.0)
    cfg.update(kw)
    return Reasoner.from_default_graph(**cfg)


def test_llm_places_and_caches(tmp_path, monkeypatch):
    monkeypatch.setenv('AKG_LLM_API_KEY', 'sk-test')
    cache = tmp_path / 'learned.ttl'
    answers = {'frobnicate': 'Sure: {"action_core": "Mixing", "action_group": "Whisking", "confidence": 0.8}',
               'gizmo': '{"action_core": "Cutting", "action_group": "Teleporting"}'}
    with FakeLLM(answers) as fake:
        r = make(fake.url, llm_cache_path=str(cache))
        res = r.resolve('frobnicate')
        assert res.match_kind == 'llm' and res.action_group == 'Whisking' and res.action_core == 'Mixing'
        assert res.score == pytest.approx(0.8)
        assert res.parameter('tool').value == 'whisk'
        path, body, auth = fake.requests[0]
        assert path == '/v1/chat/completions' and body['model'] == 'fake-model' and body['temperature'] == 0
        assert 'Whisking' in body['messages'][0]['content'] and auth == 'Bearer sk-test'
        # provenance in the graph
        g = r.akg.graph
        nodes = list(g.subjects(AKG.verb, None))
        learned = [n for n in g.subjects(RDF.type, AKG.LearnedVerb)]
        assert len(learned) == 1 and learned[0] in nodes
        assert g.value(learned[0], AKG.assignedGroup) == AKG.Whisking
        assert 'fake-model' in str(g.value(learned[0], PROV.wasAttributedTo))
        assert g.value(learned[0], PROV.generatedAtTime) is not None
        # cached: a second call does not ask the server
        r._cache.clear()
        assert r.resolve('frobnicate').match_kind == 'llm'
        assert len(fake.requests) == 1
        # an unknown group is refused, an answer of none is cached as none
        bad = r.resolve('gizmo')
        assert bad.match_kind == 'none' and 'Teleporting' in bad.explanation
        none = r.resolve('blorp')
        assert none.match_kind == 'none' and 'fits no group' in none.explanation
        # the SPARQL endpoint sees the learned verb
        q = r.query('PREFIX akg: <http://bakebot-akg.invalid/akg#> SELECT ?v WHERE { ?n a akg:LearnedVerb ; akg:verb ?v }')
        assert sorted(x[0] for x in q.rows) == ['"blorp"', '"frobnicate"']
    # persisted: a new reasoner with the endpoint off still knows it
    again = Reasoner.from_default_graph(wordnet_enabled=False, embedding_enabled=False, llm_cache_path=str(cache))
    res = again.resolve('frobnicate')
    assert res.match_kind == 'llm' and res.action_group == 'Whisking' and 'cached' in res.explanation


def test_llm_down_is_not_fatal():
    r = make('http://127.0.0.1:9/v1', llm_timeout_s=0.5)
    res = r.resolve('frobnicate')
    assert res.match_kind == 'none' and 'failed' in res.explanation
    n = r.graph_size()
    r.resolve('frobnicate')
    assert r.graph_size() == n


def test_llm_off_by_default(reasoner):
    assert reasoner.llm is None
    assert 'LLM stage disabled' in reasoner.resolve('think').explanation
