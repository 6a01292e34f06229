"""The real akg_reasoner node, default parameters (the shipped YAML): a published food-tool query and a
published-shape ASK answer through /akg/query within its default limits (0 = server default)."""
import sys
import time
from pathlib import Path

import pytest

rclpy = pytest.importorskip('rclpy')
from rclpy.executors import SingleThreadedExecutor  # noqa: E402
from rdflib.util import from_n3  # noqa: E402

from bakebot_interfaces.srv import QueryGraph, ResolveAction  # noqa: E402

from akg_reasoner.config import config_path, load_config  # noqa: E402

PUBLISHED = Path(__file__).parent / 'data' / 'published_queries'


def _call(executor, client, request, timeout=10.0):
    future = client.call_async(request)
    executor.spin_until_future_complete(future, timeout_sec=timeout)
    assert future.done(), 'service call timed out'
    return future.result()


def test_published_queries_on_the_live_service(processes, rclpy_context):
    pkg_dir = Path(__file__).resolve().parents[1]
    proc = processes.start('akg_reasoner', [sys.executable, '-m', 'akg_reasoner.node', '--ros-args',
                                            '--params-file', str(config_path())], cwd=str(pkg_dir))
    probe = rclpy.create_node('akg_published_probe', context=rclpy_context)
    executor = SingleThreadedExecutor(context=rclpy_context)
    executor.add_node(probe)
    try:
        query = probe.create_client(QueryGraph, '/akg/query')
        resolve = probe.create_client(ResolveAction, '/akg/resolve_action')
        assert query.wait_for_service(timeout_sec=20.0), 'node did not come up:\n' + processes.log('akg_reasoner')
        limit = float(load_config()['query_timeout_s'])

        text = (PUBLISHED / 'cucumber_cutting_tool.rq').read_text(encoding='utf-8')
        t0 = time.perf_counter()
        r = _call(executor, query, QueryGraph.Request(query=text, max_rows=0, timeout_s=0.0))
        took = time.perf_counter() - t0
        assert r.ok, r.error
        assert list(r.columns) == ['res'] and [[str(from_n3(c)) for c in row.values] for row in r.rows] == [['Knife']]
        assert took < limit

        for name, want in (('apple_core_avoided', True), ('avocado_flesh_avoided', False)):
            r = _call(executor, query, QueryGraph.Request(query=(PUBLISHED / f'{name}.rq').read_text(encoding='utf-8')))
            assert r.ok, r.error
            assert list(r.columns) == ['ask'] and len(r.rows) == 1
            assert from_n3(r.rows[0].values[0]).toPython() is want, name

        # still read-only: an update is refused, and the node keeps resolving
        r = _call(executor, query, QueryGraph.Request(query='ASK { ?s ?p ?o } ; DROP ALL'))
        assert not r.ok and 'read-only' in r.error
        r = _call(executor, resolve, ResolveAction.Request(verb='peel', object='an apple'))
        assert r.ok and r.action_core, r.error
        assert proc.poll() is None
    finally:
        executor.remove_node(probe)
        probe.destroy_node()
        executor.shutdown()
