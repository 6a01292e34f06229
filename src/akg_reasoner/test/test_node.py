"""The real akg_reasoner node as a subprocess: services answer, bad input is answered, node stays alive."""
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from graph_testing import free_domain_id

pytestmark = pytest.mark.integration   # starts the node process (DDS)

rclpy = pytest.importorskip('rclpy')
from bakebot_interfaces.srv import QueryGraph, ResolveAction  # noqa: E402

from akg_reasoner.config import config_path  # noqa: E402

DOMAIN_ID = str(free_domain_id())   # leased for this process (graph_testing)


def _call(node, client, request, timeout=10.0):
    future = client.call_async(request)
    rclpy.spin_until_future_complete(node, future, timeout_sec=timeout)
    assert future.done(), 'service call timed out'
    return future.result()


@pytest.fixture(scope='module')
def node_proc():
    env = dict(os.environ, ROS_DOMAIN_ID=DOMAIN_ID, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST', PYTHONUNBUFFERED='1')
    pkg_dir = Path(__file__).resolve().parents[1]
    proc = subprocess.Popen([sys.executable, '-m', 'akg_reasoner.node', '--ros-args', '--params-file',
                             str(config_path())], env=env, cwd=str(pkg_dir),
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    rclpy.init(domain_id=int(DOMAIN_ID))
    probe = rclpy.create_node('akg_reasoner_test_probe')
    try:
        yield proc, probe
    finally:
        probe.destroy_node()
        rclpy.try_shutdown()
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(timeout=5)


def test_services(node_proc):
    proc, probe = node_proc
    resolve = probe.create_client(ResolveAction, '/akg/resolve_action')
    query = probe.create_client(QueryGraph, '/akg/query')
    assert resolve.wait_for_service(timeout_sec=60.0), 'node did not come up'
    assert query.wait_for_service(timeout_sec=10.0)

    r = _call(probe, resolve, ResolveAction.Request(verb='chop', object='the onions'))
    assert r.ok and r.match_kind == 'direct' and r.action_core == 'Cutting' and r.action_group == 'Dicing'
    assert list(r.prior_tasks) == ['Slicing', 'Julienning']
    params = {p.name: p for p in r.parameters}
    assert params['object'].value == 'onion' and params['tool'].value == 'knife'
    assert params['repetitions'].has_numeric and params['repetitions'].unit == '1'

    r = _call(probe, resolve, ResolveAction.Request(verb='pour', object='milk'))
    params = {p.name: p for p in r.parameters}
    assert params['pouring_angle_max'].unit == 'rad' and abs(params['pouring_angle_max'].numeric_value - 0.7854) < 1e-3

    for bad in ('', 'x' * 10240, 'stir" } ; DROP GRAPH <a> #', '搅拌'):
        r = _call(probe, resolve, ResolveAction.Request(verb=bad, object=bad))
        assert not r.ok and r.match_kind == 'none' and r.error
    r = _call(probe, resolve, ResolveAction.Request(verb='think'))
    assert r.ok and r.match_kind == 'none' and 'Ask a human' in r.explanation
    assert r.non_action == ''
    r = _call(probe, resolve, ResolveAction.Request(verb='stand', context='Let stand 10 minutes.'))
    assert r.ok and r.match_kind == 'none' and r.non_action == 'Waiting', r.explanation   # why: a waiting verb

    count = 'SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o }'
    first = _call(probe, query, QueryGraph.Request(query=count))
    assert first.ok, first.error
    before = first.rows[0].values[0]
    q = _call(probe, query, QueryGraph.Request(query='PREFIX akg: <http://bakebot-akg.invalid/akg#> '
                                                     'SELECT ?v WHERE { ?g akg:verb ?v }', max_rows=3))
    assert q.ok and list(q.columns) == ['v'] and len(q.rows) == 3 and q.truncated
    q = _call(probe, query, QueryGraph.Request(query='INSERT DATA { <urn:a> <urn:b> <urn:c> }'))
    assert not q.ok and 'read-only' in q.error
    q = _call(probe, query, QueryGraph.Request(query='SELECT * WHERE { ?a ?b ?c . ?d ?e ?f . ?g ?h ?i } ORDER BY ?a',
                                               timeout_s=0.3))
    assert not q.ok and 'time limit' in q.error
    deadline = time.monotonic() + 30.0
    after = _call(probe, query, QueryGraph.Request(query=count))
    while not after.ok and time.monotonic() < deadline:   # the stopped query may still be unwinding
        time.sleep(0.2)
        after = _call(probe, query, QueryGraph.Request(query=count))
    assert after.ok, after.error
    assert before == after.rows[0].values[0]
    t0 = time.perf_counter()
    r = _call(probe, resolve, ResolveAction.Request(verb='stir'))
    assert r.ok and time.perf_counter() - t0 < 2.0
    assert proc.poll() is None, 'node died'


def test_diagnostics_count_requests(node_proc):
    """/diagnostics at 1 Hz: requests received, answered, refused, failed and the last error."""
    from diagnostic_msgs.msg import DiagnosticArray
    proc, probe = node_proc
    got = []
    probe.create_subscription(DiagnosticArray, '/diagnostics', lambda m: got.extend(
        (time.monotonic(), {kv.key: kv.value for kv in s.values}) for s in m.status
        if s.name == 'akg_reasoner: requests'), 10)
    resolve = probe.create_client(ResolveAction, '/akg/resolve_action')
    assert resolve.wait_for_service(timeout_sec=60.0), 'node did not come up'
    deadline = time.monotonic() + 20.0
    while not got and time.monotonic() < deadline:
        rclpy.spin_once(probe, timeout_sec=0.1)
    assert got, 'no /diagnostics from akg_reasoner'
    before = got[-1][1]
    assert _call(probe, resolve, ResolveAction.Request(verb='stir')).ok
    assert not _call(probe, resolve, ResolveAction.Request(verb='')).ok
    t = time.monotonic()
    while (got[-1][0] < t + 0.1) and time.monotonic() < t + 5.0:
        rclpy.spin_once(probe, timeout_sec=0.1)
    after = got[-1][1]
    assert {'received', 'answered', 'refused', 'failed', 'last_error', 'resolve_received', 'query_received'} <= set(after)
    assert int(after['resolve_received']) - int(before['resolve_received']) == 2
    assert int(after['answered']) - int(before['answered']) == 1
    assert int(after['refused']) - int(before['refused']) == 1
    assert after['last_error'].startswith('resolve refused:') and after['failed'] == before['failed']
    assert proc.poll() is None, 'node died'


def test_knowledge_over_the_query_service(node_proc):
    """akg-ask --ros: the fixed templates go over the real node's /akg/query; answers match the in-process graph."""
    from akg_reasoner.ask import RosQuery, ask
    from akg_reasoner.knowledge import Knowledge, filtering_runner
    proc, _probe = node_proc
    client = RosQuery(timeout_s=60.0)
    try:
        remote = Knowledge(filtering_runner(client))
        local = Knowledge.local()
        for question, expect in [('When quartering an apple, what is the input?', ['half']),
                                 ('What does dicing give?', ['cube']),
                                 ('What peels a mango?', ['peeler']),
                                 ('Which parts of an apple are eaten?', ['flesh', 'peel']),
                                 ('Which tool and motion for whisking eggs?', ['orbital', 'whisk', 'bowl'])]:
            res = ask(remote, question)
            assert res.found and res.answers[0]['symbols'][:len(expect)] == expect, res.text
            assert res.to_dict() == ask(local, question).to_dict()
        res = ask(remote, 'What peels a durian?')
        assert res.ok and not res.found and 'not a food in the graph' in res.text
    finally:
        client.close()
    assert proc.poll() is None, 'node died'
