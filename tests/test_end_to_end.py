"""The whole graph, started by bakebot-up: recipe text in, PR2 motion out, everything in the bag."""
import signal
import time
from pathlib import Path

import numpy as np
import pytest
from graph_testing import ROOT, start_graph, wait_until

pytestmark = pytest.mark.integration

SHORT_RECIPE = (ROOT / 'recipes' / 'short_test.txt').read_text()
NODES = {'recipe_parser', 'akg_reasoner', 'pr2_sim_bridge', 'bakebot_executive', 'bakebot_recorder'}


@pytest.fixture
def graph(tmp_path, processes, ros_domain):
    """bakebot-up with bags and logs in the test's tmp dir, and a commander connected to it."""
    up, commander = start_graph(tmp_path, processes, 'e2e_test')
    yield {'commander': commander, 'up': up, 'processes': processes, 'tmp': tmp_path}
    commander.close()


def _running_nodes(commander):
    return {name for name, _ns in commander.node.get_node_names_and_namespaces()}


def _read_bag(path: Path):
    from rosbags.rosbag2 import Reader
    from bakebot_bringup import paths
    from bakebot_bringup.bagging import build_typestore
    store = build_typestore(paths.interface_dirs())
    out = {}
    with Reader(path) as reader:
        for conn, _t, raw in reader.messages():
            out.setdefault(conn.topic, []).append(store.deserialize_cdr(raw, conn.msgtype))
    return out


def test_recipe_end_to_end_with_bad_input_first(graph):
    commander = graph['commander']
    # -- bad input on /recipe/text: an error on /bakebot/status for each, every node keeps running
    bad_inputs = ['', '   \n\t ', 'x' * 1_000_000, b'\x00\xff\xfe binary \x01'.decode('latin-1')]
    before = len(commander.statuses)
    for text in bad_inputs:
        commander.publish_text(text)
        time.sleep(0.3)

    def errors():
        return [s for s in commander.statuses[before:] if s.state == 'error']
    wait_until(lambda: len(errors()) >= len(bad_inputs), 60, 'an error status per bad input')
    assert all(s.message for s in errors()), 'error statuses must say what was wrong'
    assert NODES <= _running_nodes(commander), _running_nodes(commander)

    # -- the plan without execution (/bakebot/plan_recipe): BakeBot Fig. 4, sentence by sentence
    plan = commander.plan((ROOT / 'recipes' / 'afghan_biscuits.txt').read_text())
    assert plan is not None and plan.ok, getattr(plan, 'error', 'no answer')
    by_sentence = [[a.primitive for a in s.actions] for s in plan.sentences if s.actions]
    assert by_sentence == [['pour', 'mix'], ['pour', 'mix'], ['pour', 'pour'], ['pour', 'mix'], ['scrape'],
                           ['preheat', 'bake']], by_sentence
    bake = plan.sentences[-1].actions[-1]
    assert {a.name: a.numeric_value for a in bake.args if a.has_numeric}.get('duration_s') == 900

    # -- a short recipe through the ExecuteRecipe action
    assert commander.execute(SHORT_RECIPE)
    t0 = time.monotonic()
    while not commander.is_task_complete() and time.monotonic() - t0 < 300:
        for request in list(commander.help_requests):
            commander.answer_help('done', request_id=request.request_id)
            commander.help_requests.remove(request)
        time.sleep(0.1)
    result = commander.get_result()
    assert result is not None, 'no result within 300 s'
    assert result.success, (result.outcome, result.message, [(s.primitive, s.outcome, s.detail)
                                                             for s in result.steps])
    primitives = [s.primitive for s in result.steps]
    assert 'pour' in primitives and 'bake' in primitives, primitives
    feedback = commander.all_feedback()
    assert feedback and max(f.step_total for f in feedback) >= 3
    assert result.bag_path

    # -- stop the graph cleanly, then the bag holds it all
    time.sleep(1.5)
    assert graph['processes'].stop(graph['up'], signal.SIGINT, timeout=40) == 0
    bag = Path(result.bag_path)
    if not bag.is_absolute():
        bag = graph['tmp'] / bag
    topics = _read_bag(bag)
    states = [s.state for s in topics['/bakebot/status']]
    assert states[-1] == 'done', states
    joint_msgs = topics['/joint_states']
    assert len(joint_msgs) > 50
    names = joint_msgs[0].name
    positions = np.array([m.position for m in joint_msgs if list(m.name) == list(names)])
    moved = np.ptp(positions, axis=0)
    arm = [i for i, n in enumerate(names) if n.startswith(('r_shoulder', 'r_elbow', 'l_shoulder', 'l_elbow'))]
    assert arm and moved[arm].max() > 0.1, 'the arms did not move during the recipe'
