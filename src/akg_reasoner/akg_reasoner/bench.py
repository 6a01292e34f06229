"""akg-bench: resolve latency (in-process after warm-up, ROS service round trip) vs a naive per-call SPARQL query.

The baseline answers the same verbs with one parameterized SPARQL query per call over the same
rdflib graph (initBindings, so no text is spliced into the query), in the same run.
``akg-bench --published [DIR]``: instead, the published-vocabulary queries (test/data/published_queries)
through /akg/query's core, in the runner's join order (first call: parse and plan; median of the cached
ones) and in rdflib's own order, with the default time limit.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Dict, List, Sequence

from rdflib import Literal

NAIVE_QUERY = """
PREFIX akg: <http://bakebot-akg.invalid/akg#>
PREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#>
SELECT ?group ?groupLabel ?coreLabel ?p ?o WHERE {
  ?group akg:verb ?v ; akg:partOfCore ?core ; rdfs:label ?groupLabel ; ?p ?o .
  ?core rdfs:label ?coreLabel .
}"""


def percentiles(samples_s: Sequence[float]) -> Dict[str, float]:
    """Return p50/p99/mean in ms."""
    xs = sorted(samples_s)
    n = len(xs)

    def q(f):
        return xs[min(n - 1, int(round(f * (n - 1))))] * 1e3
    return {'n': n, 'p50_ms': q(0.50), 'p99_ms': q(0.99), 'mean_ms': statistics.fmean(xs) * 1e3}


def workload(reasoner, n: int) -> List[tuple]:
    """Verbs of the lexicon with Table-4-like objects and contexts, repeated to n calls."""
    objs = ['the onions', 'milk', '2 cups flour', 'the apple', '', 'butter and sugar']
    verbs = sorted(reasoner.index.lexicon)
    base = [(v, objs[i % len(objs)], 'Bake for 15 minutes at 180 C.' if i % 7 == 0 else '')
            for i, v in enumerate(verbs)]
    return [base[i % len(base)] for i in range(n)]


def bench_inprocess(reasoner, calls: List[tuple]) -> Dict[str, float]:
    """Time resolve() per call after one warm-up pass."""
    for v, o, c in calls[:len(set(calls))]:
        reasoner.resolve(v, o, c)
    out = []
    for v, o, c in calls:
        t0 = time.perf_counter()
        reasoner.resolve(v, o, c)
        out.append(time.perf_counter() - t0)
    return percentiles(out)


def bench_cold(reasoner, verbs: Sequence[str]) -> Dict[str, float]:
    """Time the full cascade for verbs outside the lexicon with the memo cleared before each call."""
    out = []
    for v in verbs:
        reasoner._cache.clear()
        t0 = time.perf_counter()
        reasoner.resolve(v)
        out.append(time.perf_counter() - t0)
    return percentiles(out)


def bench_naive(reasoner, calls: List[tuple]) -> Dict[str, float]:
    """One parameterized SPARQL query per call (the naive design), same verbs."""
    from rdflib.plugins.sparql import prepareQuery
    q = prepareQuery(NAIVE_QUERY)
    g = reasoner.akg.graph
    for v, _o, _c in calls[:50]:
        list(g.query(q, initBindings={'v': Literal(v)}))
    out = []
    for v, _o, _c in calls:
        t0 = time.perf_counter()
        rows = list(g.query(q, initBindings={'v': Literal(v)}))
        out.append(time.perf_counter() - t0)
        assert rows, v
    return percentiles(out)


# The floor of a ROS round trip here: an rclpy server on the same service type that answers at once.
ECHO_SERVER = """
import rclpy
from rclpy.executors import ExternalShutdownException
from bakebot_interfaces.srv import ResolveAction
rclpy.init()
node = rclpy.create_node('akg_bench_echo')
node.create_service(ResolveAction, '/akg/resolve_action', lambda req, resp: resp)
try:
    rclpy.spin(node)
except (KeyboardInterrupt, ExternalShutdownException):
    pass
"""


def bench_ros(calls: List[tuple], domain_id: int, params_file: Path, echo: bool = False) -> Dict[str, float]:
    """Start the real node (or the echo server), time ResolveAction round trips from a client node."""
    import rclpy
    from bakebot_interfaces.srv import ResolveAction
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_id), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    cmd = ([sys.executable, '-c', ECHO_SERVER] if echo else
           [sys.executable, '-m', 'akg_reasoner.node', '--ros-args', '--params-file', str(params_file)])
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.environ['ROS_DOMAIN_ID'] = str(domain_id)
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    rclpy.init()
    node = rclpy.create_node('akg_bench_client')
    from rclpy.executors import SingleThreadedExecutor
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    try:
        client = node.create_client(ResolveAction, '/akg/resolve_action')
        if not client.wait_for_service(timeout_sec=90.0):
            raise RuntimeError('akg_reasoner node did not come up within 90 s')

        def call(v, o, c):
            # spin_once with a short timeout until the answer is in: spin_until_future_complete adds a few
            # ms of executor overhead per call in rclpy Jazzy (measured here: 3.3 ms vs 0.37 ms on an echo server)
            fut = client.call_async(ResolveAction.Request(verb=v, object=o, context=c))
            deadline = time.perf_counter() + 5.0
            while not fut.done() and time.perf_counter() < deadline:
                executor.spin_once(timeout_sec=0.001)
            if not fut.done():
                raise RuntimeError('service call timed out')
            return fut.result()
        for v, o, c in calls[:100]:
            call(v, o, c)
        out = []
        for v, o, c in calls:
            t0 = time.perf_counter()
            call(v, o, c)
            out.append(time.perf_counter() - t0)
        return percentiles(out)
    finally:
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()


PUBLISHED_DIR = Path(__file__).resolve().parents[1] / 'test' / 'data' / 'published_queries'


def bench_published(reasoner, directory: Path, repeats: int = 20) -> List[dict]:
    """Per query: ms of the first and the median cached call in the runner's join order, ms in rdflib's
    order (once, up to 30 s), whether each answered within the default time limit."""
    import threading
    from .query import BoundedQueryRunner
    limit = reasoner.config.query_timeout_s
    plain = BoundedQueryRunner(reasoner.akg.graph, threading.RLock(), plan=False)
    out = []
    for path in sorted(Path(directory).glob('*.rq')):
        text = path.read_text(encoding='utf-8')
        first = reasoner.query(text)
        cached = [reasoner.query(text).elapsed_s for _ in range(repeats)]
        rd = plain.run(text, reasoner.config.query_max_rows, 30.0)
        out.append({'query': path.stem, 'rows': len(first.rows), 'first_ms': first.elapsed_s * 1e3,
                    'cached_p50_ms': statistics.median(cached) * 1e3, 'rdflib_order_ms': rd.elapsed_s * 1e3,
                    'ok_at_default_limit': first.ok, 'rdflib_order_within_limit': rd.ok and rd.elapsed_s < limit})
    return out


def main(argv=None) -> int:
    """Entry point of akg-bench."""
    from .config import config_path, load_config
    from .evaluate import load_labelled
    from .reasoner import Reasoner
    ap = argparse.ArgumentParser(prog='akg-bench', description=__doc__.splitlines()[0])
    ap.add_argument('--calls', type=int, default=5000, help='timed in-process calls')
    ap.add_argument('--ros-calls', type=int, default=500, help='timed service calls (0 = skip the ROS part)')
    ap.add_argument('--domain-id', type=int, default=125, help='ROS_DOMAIN_ID of the benchmark node')
    ap.add_argument('--published', nargs='?', const=str(PUBLISHED_DIR), metavar='DIR',
                    help='time the published-vocabulary queries (*.rq in DIR) instead')
    ap.add_argument('--json', action='store_true')
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    reasoner = Reasoner.from_default_graph(**load_config())
    warm = time.perf_counter() - t0
    if args.published:
        rows = bench_published(reasoner, Path(args.published))
        if not rows:
            print(f'akg-bench: no *.rq queries in {args.published}', file=sys.stderr)
            return 2
        if args.json:
            print(json.dumps(rows, indent=1))
            return 0
        print(f"{'query':24s} {'rows':>4} {'first ms':>9} {'cached ms':>9} {'rdflib order ms':>15}  "
              f"within {reasoner.config.query_timeout_s:g} s (planned / rdflib order)")
        for r in rows:
            print(f"{r['query']:24s} {r['rows']:>4} {r['first_ms']:9.1f} {r['cached_p50_ms']:9.1f} "
                  f"{r['rdflib_order_ms']:15.1f}  {r['ok_at_default_limit']} / {r['rdflib_order_within_limit']}")
        print(f"load average during the run: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
        return 0
    calls = workload(reasoner, args.calls)
    res = {'warmup_s': warm, 'graph_triples': reasoner.graph_size(), 'lexicon_verbs': len(reasoner.index.lexicon)}
    res['inprocess'] = bench_inprocess(reasoner, calls)
    res['naive_sparql'] = bench_naive(reasoner, calls)
    res['ratio_naive_over_inprocess_p50'] = res['naive_sparql']['p50_ms'] / res['inprocess']['p50_ms']
    res['cold_cascade_outside_lexicon'] = bench_cold(reasoner, [v for v, _c, _n in load_labelled()])
    if args.ros_calls > 0:
        res['ros_round_trip'] = bench_ros(calls[:args.ros_calls], args.domain_id, config_path())
        res['ros_echo_floor'] = bench_ros(calls[:args.ros_calls], args.domain_id + 1, config_path(), echo=True)
        res['ratio_ros_over_echo_p50'] = res['ros_round_trip']['p50_ms'] / res['ros_echo_floor']['p50_ms']
    if args.json:
        print(json.dumps(res, indent=1))
        return 0
    print(f"warm-up (graph, indexes, WordNet, vectors): {warm:.2f} s; {res['graph_triples']} triples, "
          f"{res['lexicon_verbs']} lexicon verbs")
    rows = [('resolve in-process (after warm-up)', res['inprocess']),
            ('naive per-call SPARQL (same graph, same verbs)', res['naive_sparql']),
            ('full cascade, uncached, labelled verbs', res['cold_cascade_outside_lexicon'])]
    if 'ros_round_trip' in res:
        rows.append(('ROS /akg/resolve_action round trip', res['ros_round_trip']))
        rows.append(('ROS round trip to an empty echo server (floor)', res['ros_echo_floor']))
    print(f"{'':48s} {'n':>6} {'p50 ms':>9} {'p99 ms':>9} {'mean ms':>9}")
    for name, r in rows:
        print(f"{name:48s} {r['n']:>6} {r['p50_ms']:9.4f} {r['p99_ms']:9.4f} {r['mean_ms']:9.4f}")
    print(f"ratio naive SPARQL p50 / in-process p50: {res['ratio_naive_over_inprocess_p50']:.1f}x")
    if 'ros_round_trip' in res:
        print(f"ratio ROS round trip p50 / echo floor p50: {res['ratio_ros_over_echo_p50']:.2f}x")
    print(f"load average during the run: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
