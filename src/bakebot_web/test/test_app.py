"""The HTTP app over a real socket with a scripted backend (no ROS): routes, validation, SSE, coverage files."""
import http.client
import json
import threading

import pytest

from bakebot_web import coverage
from bakebot_web.app import WebApp, WebConfig, WebServer
from bakebot_web.validation import Limits


class ScriptedBackend:
    """Records what reaches the graph side; answers like the ROS backend does."""

    def __init__(self):
        self.calls = []
        self.version = 0
        self.lock = threading.Lock()

    def graph_status(self):
        return {'servers': {'/recipe/parse': True}, 'ready': True}

    def analyze(self, text):
        self.calls.append(('analyze', text))
        return {'ok': True, 'error': '', 'verbs': [], 'sentences': []}

    def resolve(self, verb, obj, context):
        self.calls.append(('resolve', verb, obj, context))
        return {'ok': True, 'match_kind': 'none' if verb == 'juggle' else 'direct'}

    def start_run(self, text):
        self.calls.append(('run', text))
        return {'ok': True, 'run_id': 'r1'}

    def cancel(self):
        return {'ok': False, 'error': 'nothing is running'}

    def answer_help(self, answer, request_id, note):
        self.calls.append(('help', answer, request_id, note))
        return {'accepted': request_id == 'abc', 'message': 'ok' if request_id == 'abc' else 'unknown request'}

    def run_snapshot(self):
        with self.lock:
            return {'run_id': 'r1', 'version': self.version}

    def robot_frame(self):
        return {'segments': [], 'links': {}}

    def camera_png(self):
        return None


@pytest.fixture
def server(tmp_path):
    (tmp_path / 'recipes').mkdir()
    (tmp_path / 'recipes' / 'tiny.txt').write_text('Tiny\nMix the flour.\n')
    cov = tmp_path / 'cov'
    cov.mkdir()
    (cov / 'coverage.json').write_text(json.dumps({
        'corpus': 'x', 'verb_tokens': 10,
        'table1': [{'stage': 'direct', 'tokens': 5, 'share': 0.5}, {'stage': 'similarity', 'tokens': 8, 'share': 0.8}],
        'verbs': [{'verb': 'mix', 'count': 3}], 'per_core': {'Mixing': {'direct': 3}, 'Cutting': {'synonym': 1}}}))
    (cov / 'coverage_by_stage.png').write_bytes(b'\x89PNG\r\n\x1a\nfake')
    (cov / 'notes.txt').write_text('secret')
    backend = ScriptedBackend()
    cfg = WebConfig(host='127.0.0.1', port=0, coverage_dir=str(cov), recipes_dir=str(tmp_path / 'recipes'),
                    sse_period_s=0.02, limits=Limits(max_body_bytes=4096, max_text_chars=1000))
    srv = WebServer(WebApp(backend, cfg))
    srv.start()
    yield srv, backend
    srv.stop()


def request(srv, method, path, body=None, headers=None, raw=None):
    conn = http.client.HTTPConnection('127.0.0.1', srv.port, timeout=5)
    hdrs = {'Host': f'127.0.0.1:{srv.port}'}
    if body is not None or raw is not None:
        hdrs['Content-Type'] = 'application/json'
    hdrs.update(headers or {})
    payload = raw if raw is not None else (json.dumps(body).encode() if body is not None else None)
    conn.request(method, path, body=payload, headers=hdrs)
    resp = conn.getresponse()
    data = resp.read()
    conn.close()
    return resp.status, resp.getheader('Content-Type'), data


def test_pages_and_static(server):
    srv, _ = server
    status, ctype, body = request(srv, 'GET', '/')
    assert status == 200 and ctype.startswith('text/html') and b'id="btn-run"' in body
    assert request(srv, 'GET', '/coverage')[0] == 200
    assert request(srv, 'GET', '/static/app.js')[0] == 200
    for bad in ['/static/../app.py', '/static/%2e%2e/app.py', '/static/nope.js', '/etc/passwd']:
        assert request(srv, 'GET', bad)[0] == 404, bad


def test_recipes_and_run_by_name(server):
    srv, backend = server
    status, _, body = request(srv, 'GET', '/api/recipes')
    assert status == 200 and json.loads(body)['recipes'][0]['name'] == 'tiny'
    status, _, _ = request(srv, 'POST', '/api/run', {'recipe': 'tiny'})
    assert status == 200 and backend.calls[-1] == ('run', 'Tiny\nMix the flour.\n')
    status, _, body = request(srv, 'POST', '/api/run', {'recipe': '../../etc/passwd'})
    assert status == 404 and 'unknown recipe' in json.loads(body)['error']


def test_bad_input_gets_clear_errors_and_never_reaches_the_graph(server):
    srv, backend = server
    cases = [
        ({'raw': b'{"text": "\xff"}'}, 400, 'UTF-8'),
        ({'raw': b'not json'}, 400, 'JSON'),
        ({'body': {'text': ''}}, 400, 'empty'),
        ({'body': {'text': 'x' * 1001}}, 413, 'too long'),
        ({'raw': b'{"text": "' + b'a' * 5000 + b'"}'}, 413, 'too large'),
    ]
    for kwargs, status, msg in cases:
        code, _, body = request(srv, 'POST', '/api/analyze', **kwargs)
        assert code == status and msg in json.loads(body)['error'], (kwargs, body)
    code, _, body = request(srv, 'POST', '/api/help', {'answer': 'maybe', 'request_id': 'abc'})
    assert code == 400 and 'done, skip, abort' in json.loads(body)['error']
    code, _, body = request(srv, 'POST', '/api/resolve', {'verb': 'x . } ; DROP'})
    assert code == 400
    code, _, _ = request(srv, 'POST', '/api/analyze', raw=b'{"text": "Mix."}', headers={'Content-Type': 'text/plain'})
    assert code == 415
    code, _, _ = request(srv, 'POST', '/api/analyze', {'text': 'Mix.'}, headers={'Origin': 'http://evil.example'})
    assert code == 403
    code, _, _ = request(srv, 'GET', '/api/run', headers={'Host': 'evil.example:80'})
    assert code == 403
    assert backend.calls == []


def test_valid_requests_pass_data_through(server):
    srv, backend = server
    assert request(srv, 'POST', '/api/analyze', {'text': 'Mix the flour.'})[0] == 200
    code, _, body = request(srv, 'POST', '/api/resolve', {'verb': 'juggle'})
    assert code == 200 and json.loads(body)['match_kind'] == 'none'
    code, _, body = request(srv, 'POST', '/api/help', {'answer': 'skip', 'request_id': 'zzz'})
    assert code == 409 and json.loads(body)['message'] == 'unknown request'
    assert request(srv, 'POST', '/api/help', {'answer': 'done', 'request_id': 'abc'})[0] == 200
    assert backend.calls == [('analyze', 'Mix the flour.'), ('resolve', 'juggle', '', ''),
                             ('help', 'skip', 'zzz', ''), ('help', 'done', 'abc', '')]
    code, _, body = request(srv, 'POST', '/api/cancel', {})
    assert code == 200 and json.loads(body)['ok'] is False
    assert request(srv, 'GET', '/api/camera.png')[0] == 404


def test_events_stream_pushes_changes(server):
    srv, backend = server
    conn = http.client.HTTPConnection('127.0.0.1', srv.port, timeout=5)
    conn.request('GET', '/api/events', headers={'Host': f'127.0.0.1:{srv.port}'})
    resp = conn.getresponse()
    assert resp.getheader('Content-Type').startswith('text/event-stream')
    seen = []
    with backend.lock:
        backend.version = 0
    while len([e for e in seen if e.startswith('data: {"run_id"')]) < 2:
        line = resp.fp.readline().decode().strip()
        seen.append(line)
        if line.startswith('data: {"run_id"'):
            with backend.lock:
                backend.version += 1
    assert 'event: run' in seen and 'event: robot' in seen and 'event: graph' in seen
    conn.close()


def test_coverage_table1_and_plots(server, tmp_path):
    srv, _ = server
    code, _, body = request(srv, 'GET', '/api/coverage')
    data = json.loads(body)
    assert code == 200 and data['ok']
    assert data['table1']['columns'] == ['stage', 'tokens', 'share']
    assert data['table1']['rows'][1] == ['similarity', 8, 0.8]
    assert data['plots'] == ['coverage_by_stage.png']
    titles = {t['title']: t for t in data['tables']}
    assert titles['coverage: totals']['rows'] == [['corpus', 'x'], ['verb_tokens', 10]]
    assert titles['coverage: verbs']['rows'] == [['mix', 3]]
    assert titles['coverage: per_core']['columns'] == ['', 'direct', 'synonym']
    assert titles['coverage: per_core']['rows'] == [['Mixing', 3, None], ['Cutting', None, 1]]
    code, ctype, body = request(srv, 'GET', '/coverage/plots/coverage_by_stage.png')
    assert code == 200 and ctype == 'image/png' and body.startswith(b'\x89PNG')
    for bad in ['notes.txt', '..%2Fcov%2Fnotes.txt', '%2Fetc%2Fpasswd']:
        assert request(srv, 'GET', '/coverage/plots/' + bad)[0] == 404
    missing = coverage.load(tmp_path / 'nope')
    assert not missing['ok'] and 'does not exist' in missing['error']
    assert 'akg-coverage' in coverage.load('')['error']
