"""The real node as a subprocess: topic in, ParsedRecipe + ActionVerbs out, the service, bad input."""
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from graph_testing import free_domain_id
from bakebot_config import find_config

pytestmark = pytest.mark.integration   # starts the node process (DDS)

rclpy = pytest.importorskip('rclpy')
msgs = pytest.importorskip('bakebot_interfaces.msg')

from bakebot_interfaces.msg import ActionVerb, ParsedRecipe  # noqa: E402
from bakebot_interfaces.srv import ParseRecipe  # noqa: E402
from rclpy.qos import QoSProfile, ReliabilityPolicy  # noqa: E402
from std_msgs.msg import String  # noqa: E402

from recipe_parser import recipes  # noqa: E402

DOMAIN = str(free_domain_id())   # leased for this process (graph_testing)
CONFIG = find_config('recipe_parser', 'recipe_parser.yaml')


@pytest.fixture(scope='module')
def node_proc():
    env = dict(os.environ, ROS_DOMAIN_ID=DOMAIN, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
               PYTHONUNBUFFERED='1')
    cmd = [sys.executable, '-m', 'recipe_parser.node', '--ros-args']
    if CONFIG.is_file():
        cmd += ['--params-file', str(CONFIG)]
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        yield proc
    finally:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(timeout=5)


@pytest.fixture(scope='module')
def client(node_proc):
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=int(DOMAIN))
    n = rclpy.create_node('recipe_parser_test_client', context=ctx)
    ex = rclpy.executors.SingleThreadedExecutor(context=ctx)
    ex.add_node(n)
    try:
        yield n, ex
    finally:
        n.destroy_node()
        rclpy.try_shutdown(context=ctx)


def _spin_until(ex, cond, timeout):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        ex.spin_once(timeout_sec=0.1)
        if cond():
            return True
    return False


def test_topic_service_and_bad_input(client, node_proc):
    n, ex = client
    qos = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)
    parsed, verbs = [], []
    n.create_subscription(ParsedRecipe, '/recipe/parsed', parsed.append, qos)
    n.create_subscription(ActionVerb, '/recipe/verbs', verbs.append, qos)
    pub = n.create_publisher(String, '/recipe/text', qos)
    cli = n.create_client(ParseRecipe, '/recipe/parse')
    assert _spin_until(ex, lambda: cli.service_is_ready(), 60), 'service /recipe/parse not up'
    assert _spin_until(ex, lambda: pub.get_subscription_count() > 0, 20)

    pub.publish(String(data=recipes.load('afghan_biscuits')))
    assert _spin_until(ex, lambda: len(parsed) >= 1 and len(verbs) >= 7, 30)
    p = parsed[0]
    assert p.ok and p.recipe_id
    assert [v.lemma for v in p.verbs] == ['soften', 'add', 'beat', 'add', 'add', 'put', 'bake']
    assert [v.lemma for v in verbs[:7]] == [v.lemma for v in p.verbs]
    assert all(v.recipe_id == p.recipe_id for v in verbs[:7])

    # bad input: an error message, and the node keeps serving
    pub.publish(String(data='<html><body><p>Mix it</p></body></html>'))
    assert _spin_until(ex, lambda: len(parsed) >= 2, 20)
    assert parsed[1].ok is False and 'HTML' in parsed[1].error

    req = ParseRecipe.Request(text='Peel and core the apple.', recipe_id='t1')
    fut = cli.call_async(req)
    assert _spin_until(ex, fut.done, 20)
    r = fut.result().recipe
    assert r.recipe_id == 't1' and r.ok
    assert [v.lemma for v in r.verbs] == ['peel', 'core']
    fut = cli.call_async(ParseRecipe.Request(text=''))
    assert _spin_until(ex, fut.done, 20)
    assert fut.result().recipe.ok is False and fut.result().recipe.recipe_id
    assert node_proc.poll() is None


@pytest.mark.integration
def test_a_flood_is_answered_text_by_text_and_the_drops_are_counted(tmp_path):
    """300 hostile texts at 400 per s into a queue of 5: drops happen, and every text is answered and counted."""
    from recipe_parser.flood import hostile_texts, run_flood
    texts = [t for _, t in hostile_texts(300, seed=1)]
    log = tmp_path / 'recipe_parser.log'
    report = run_flood(texts, rate_hz=400.0, domain=114, max_queued=5, log_path=log, config=CONFIG,
                       settle_timeout_s=60.0)
    assert report['adds_up'], report
    assert report['sent'] == report['received'] == report['answers'] == 300
    assert report['dropped'] > 0 and report['parsed'] > 0 and report['refused'] > 0, report
    assert report['node_exit_code'] == 0
    text = log.read_text(errors='replace')
    assert 'dropped so far' in text and 'Traceback' not in text
