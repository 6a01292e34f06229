"""Hostile input against the running graph: every node stays alive, every input gets an answer that says what was
wrong, memory stays bounded, and afterwards the graph still resolves and executes a normal recipe."""
import os
import time

import pytest
from graph_testing import ROOT, node_pids, start_graph, wait_until
from hostile_inputs import HOSTILE_QUERIES, hostile_texts, hostile_verbs

pytestmark = pytest.mark.integration

NODES = {'recipe_parser', 'akg_reasoner', 'pr2_sim_bridge', 'bakebot_executive', 'bakebot_recorder'}
# through /recipe/parse (one response each): every fixed category plus random ones; BAKEBOT_FUZZ_TEXTS=5000 for a
# longer soak outside make test
N_SERVICE_TEXTS = int(os.environ.get('BAKEBOT_FUZZ_TEXTS', '600'))
N_TOPIC_TEXTS = 300        # through /recipe/text (one ParsedRecipe each, none silently dropped)


def _rss_kb(pid: int) -> int:
    with open(f'/proc/{pid}/status') as fh:
        for line in fh:
            if line.startswith('VmRSS:'):
                return int(line.split()[1])
    return 0


@pytest.fixture
def graph(tmp_path, processes, ros_domain):
    up, commander = start_graph(tmp_path, processes, 'fuzz_test')
    yield commander, up, ros_domain
    commander.close()


def test_hostile_input_everywhere_then_a_normal_recipe(graph):
    from bakebot_interfaces.srv import ParseRecipe, QueryGraph, ResolveAction
    commander, _up, domain = graph
    node = commander.node
    pids = node_pids(domain, NODES)
    assert NODES <= set(pids), pids
    rss_before = {n: _rss_kb(p) for n, p in pids.items()}
    parse = node.create_client(ParseRecipe, '/recipe/parse')
    resolve = node.create_client(ResolveAction, '/akg/resolve_action')
    query = node.create_client(QueryGraph, '/akg/query')
    for client in (parse, resolve, query):
        assert client.wait_for_service(timeout_sec=30)

    def call(client, request, timeout=30.0):
        future = client.call_async(request)
        deadline = time.monotonic() + timeout
        while not future.done() and time.monotonic() < deadline:
            time.sleep(0.002)
        assert future.done(), f'no answer from {client.srv_name} within {timeout} s'
        return future.result()

    # -- /recipe/parse: a response for every text; refused ones say why
    tried = 0
    for category, text in hostile_texts(N_SERVICE_TEXTS, seed=1):
        recipe = call(parse, ParseRecipe.Request(text=text)).recipe
        tried += 1
        assert recipe.ok or recipe.error, f'{category}: refused without a reason'
        if category in ('empty', 'whitespace', '1MB', '1MB-words'):
            assert not recipe.ok, f'{category} should be refused'

    # -- /akg/resolve_action and /akg/query with hostile arguments
    triples_before = call(query, QueryGraph.Request(query='SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o }')).rows
    for verb in hostile_verbs(seed=2):
        for obj in ('', verb, '"; DROP ALL; #'):
            res = call(resolve, ResolveAction.Request(verb=verb, object=obj, context=verb))
            tried += 1
            assert res.match_kind in ('none', 'direct', 'prefix_trimmed', 'synonym', 'similarity', 'llm')
            if res.match_kind == 'none':
                assert res.explanation or res.error
    for q in HOSTILE_QUERIES:
        res = call(query, QueryGraph.Request(query=q, max_rows=10, timeout_s=2.0))
        tried += 1
        if not q.lstrip().upper().startswith('SELECT') or 'DROP' in q or 'SERVICE' in q:
            assert not res.ok and res.error, f'query should be refused: {q[:60]!r}'
    triples_after = call(query, QueryGraph.Request(query='SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o }')).rows
    assert [r.values for r in triples_after] == [r.values for r in triples_before], 'the graph changed'

    # -- /recipe/text: one ParsedRecipe per text, none silently dropped; errors reach /bakebot/status
    parsed_before = len(commander.parsed)
    errors_before = sum(1 for s in commander.statuses if s.state == 'error')
    topic_inputs = [t for c, t in hostile_texts(N_TOPIC_TEXTS, seed=3, big=False)
                    if c in ('empty', 'whitespace', 'control', 'only-punctuation', 'random-bytes', 'injection',
                             'random-unicode', 'emoji', 'html', 'script', 'nul', 'long-word')]
    for text in topic_inputs:
        commander.publish_text(text)
        tried += 1
        time.sleep(0.01)
    wait_until(lambda: len(commander.parsed) - parsed_before >= len(topic_inputs), 120,
               f'{len(topic_inputs)} ParsedRecipe messages')
    refused = [p for p in commander.parsed[parsed_before:] if not p.ok]
    assert all(p.error for p in refused)
    wait_until(lambda: sum(1 for s in commander.statuses if s.state == 'error') - errors_before >= len(refused),
               60, 'an error status per refused text')

    # -- every node alive, memory bounded
    pids_after = node_pids(domain, NODES)
    assert {n: pids_after.get(n) for n in NODES} == {n: pids[n] for n in NODES}, 'a node died or was respawned'
    growth = {n: _rss_kb(p) - rss_before[n] for n, p in pids.items()}
    assert all(g < 400_000 for g in growth.values()), f'memory grew (kB): {growth}'

    # -- and the graph still works
    res = call(resolve, ResolveAction.Request(verb='stir', object='the batter'))
    assert res.action_core == 'Mixing'
    assert commander.execute((ROOT / 'recipes' / 'short_test.txt').read_text())
    # a person answers what the robot asks, as in the end-to-end test: the hostile texts queued through
    # /recipe/text run first and ask for a person, and a mix that stays under its index asks too; what this
    # checks is that the graph still runs a recipe to its end after the fuzzing, not the mixing physics
    deadline = time.monotonic() + 300
    while not commander.is_task_complete() and time.monotonic() < deadline:
        for request in list(commander.help_requests):
            commander.answer_help('done', request_id=request.request_id)
            commander.help_requests.remove(request)
        time.sleep(0.1)
    assert commander.is_task_complete(), 'normal recipe not finished after the fuzzing'
    assert commander.get_result().success, commander.get_result().message
    print(f'hostile inputs tried and survived: {tried}; memory growth kB: {growth}')
