"""bakebot-web against real nodes of the graph (HTTP, no browser).

`test_analyze_with_the_real_parser_and_reasoner`: the real recipe_parser node and the real bakebot-web process; the
page's analysis is the parser's (verbs highlighted by its offsets) and the missing reasoner/executive give clear
errors; then the real akg_reasoner joins and the same page request returns its action cores and parameters.
"""
from __future__ import annotations

import json
import os
import random
import socket
import sys
import time
import urllib.error
import urllib.request

import pytest

from conftest import ROOT, wait_until

pytestmark = [pytest.mark.integration, pytest.mark.timeout(120)]


@pytest.fixture
def ros_domain(monkeypatch):
    """ROS_DOMAIN_ID 230-232 (the web view's range; Fast DDS ports overflow above 232), localhost discovery."""
    domain = random.Random(os.getpid() * 17 + time.monotonic_ns()).randint(230, 232)
    monkeypatch.setenv('ROS_DOMAIN_ID', str(domain))
    monkeypatch.setenv('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    return domain


def free_port() -> int:
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


def call(base: str, path: str, body=None):
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(base + path, data=data, headers={'Content-Type': 'application/json'})
    try:
        with urllib.request.urlopen(req, timeout=60) as r:
            return r.status, json.loads(r.read())
    except urllib.error.HTTPError as exc:
        return exc.code, json.loads(exc.read())


def start_web(processes, port: int, *extra: str):
    return processes.start('bakebot_web', [sys.executable, '-m', 'bakebot_web.server', '--ros-args',
                                           '--params-file', str(ROOT / 'config' / 'bakebot_web.yaml'),
                                           '-p', f'port:={port}', *extra])


def test_analyze_with_the_real_parser_and_reasoner(ros_domain, processes):
    parser = processes.start('recipe_parser', [sys.executable, '-m', 'recipe_parser.node', '--ros-args',
                                               '--params-file', str(ROOT / 'config' / 'recipe_parser.yaml')])
    port = free_port()
    web = start_web(processes, port, '-p', 'goal_timeout_s:=1.0')
    base = f'http://127.0.0.1:{port}'

    def parser_seen():
        for name, proc in (('recipe_parser', parser), ('bakebot_web', web)):
            if proc.poll() is not None:
                pytest.fail(f'{name} exited:\n' + processes.log(name))
        try:
            return call(base, '/api/graph')[1]['servers']['/recipe/parse']
        except OSError:
            return False
    wait_until(parser_seen, 60, 'bakebot-web up and /recipe/parse discovered')

    text = (ROOT / 'recipes' / 'afghan_biscuits.txt').read_text(encoding='utf-8')
    status, data = call(base, '/api/analyze', {'text': text})
    assert status == 200 and data['ok'], data
    lemmas = [v['lemma'] for v in data['verbs']]
    assert {'soften', 'add', 'beat', 'bake'} <= set(lemmas), lemmas
    assert len(data['recipe']['ingredients']) == 5
    # the highlighted segments are the parser's sentences, cut at its verb offsets
    by_index = {s['index']: s for s in data['recipe']['sentences']}
    for sent in data['sentences']:
        assert ''.join(seg['text'] for seg in sent['segments']) == by_index[sent['index']]['text']
    marked = [seg['text'] for sent in data['sentences'] for seg in sent['segments'] if seg['verb'] is not None]
    assert [m.lower() for m in marked][:2] == ['soften', 'add']
    # no reasoner, no executive in this graph: said clearly, per verb and for the plan and the run
    assert all(v['resolution']['error'] == '/akg/resolve_action is not available (is akg_reasoner running?)'
               for v in data['verbs'])
    assert 'is not available' in data['plan']['error']
    status, res = call(base, '/api/run', {'text': text})
    assert status == 409 and res['error'] == '/bakebot/execute_recipe is not available'
    # the parser's own refusal reaches the page as the error
    status, bad = call(base, '/api/analyze', {'text': '12345 ###'})
    assert status == 200 and not bad['ok'] and bad['error'], bad

    # the real reasoner joins: action cores, groups, match kinds and parameters with units from the AKG
    reasoner = processes.start('akg_reasoner', [sys.executable, '-m', 'akg_reasoner.node', '--ros-args',
                                                '--params-file', str(ROOT / 'config' / 'akg_reasoner.yaml')])

    def reasoner_seen():
        if reasoner.poll() is not None:
            pytest.fail('akg_reasoner exited:\n' + processes.log('akg_reasoner'))
        return call(base, '/api/graph')[1]['servers']['/akg/resolve_action']
    wait_until(reasoner_seen, 60, '/akg/resolve_action discovered')
    status, data = call(base, '/api/analyze', {'text': text})
    assert status == 200 and data['ok'], data
    res = {v['lemma']: v['resolution'] for v in data['verbs']}
    assert res['beat']['ok'] and res['beat']['action_core'] and res['beat']['match_kind'] != 'none', res['beat']
    assert res['add']['action_core'] and all('unit' in p for p in res['add']['parameters'])
    assert all(r.get('ok') for r in res.values()), res  # every verb answered (context retried when refused)
    status, one = call(base, '/api/resolve', {'verb': 'whisk', 'object': 'the eggs'})
    assert status == 200 and one['ok'] and one['action_core'], one
    assert processes.stop(web) == 0, processes.log('bakebot_web')
