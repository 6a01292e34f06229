"""bakebot-web against the real nodes of the graph.

`test_web_on_the_real_parser_reasoner_and_executive`, in steps as the graph comes up:
1. the real recipe_parser and the real bakebot-web process (HTTP): the analysis is the parser's (verbs highlighted by
   its offsets); the missing reasoner and executive give clear errors;
2. the real akg_reasoner joins: action cores, groups, match kinds, parameters with units;
3. the real bakebot_executive joins, with a small fake bridge in this process (RunPrimitive, WorldState over the
   executive's own FakeBridge world model, /joint_states, the PR2 /robot_description; its bake always fails), and
   headless chromium runs Afghan Biscuits (BakeBot Fig. 4) from the page: after its retries the executive asks a
   person to bake, the page's "done" answers it, and the page shows the executive's outcome per step and the bag;
   then a text the parser refuses. Screenshots: artifacts/web_real_graph.png, web_real_graph_refused.png.

`test_web_on_bakebot_up` (opt-in, BAKEBOT_WEB_FULL_GRAPH=1): the same from the page on the whole `bakebot-up` graph
with the PyBullet bridge (robot, kitchen and head camera views). Screenshot: artifacts/web_bakebot_up.png.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import socket
import sys
import threading
import time
import urllib.error
import urllib.request

import pytest

from bakebot_config import find_config
from graph_testing import ROOT, wait_until

ARTIFACTS = ROOT / 'artifacts'
STUCK = 'scripted: the oven door is stuck'

# 80 s on an idle machine; a 2-core CI runner took over 170 s (the page's software WebGL competes with the graph)
pytestmark = [pytest.mark.integration, pytest.mark.timeout(400)]


class FakeBridgeNode:
    """/pr2/run_primitive and /pr2/world_state over the executive's FakeBridge world model; the PR2 topics."""

    def __init__(self, context, urdf: str) -> None:
        from rclpy.action import ActionServer
        from rclpy.callback_groups import ReentrantCallbackGroup
        from rclpy.executors import MultiThreadedExecutor
        from rclpy.node import Node
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        from sensor_msgs.msg import JointState
        from std_msgs.msg import String

        sys.path.insert(0, str(ROOT / 'src' / 'bakebot_executive' / 'test'))  # the executive's test fakes
        from fakes import FakeBridge
        from bakebot_interfaces.action import RunPrimitive
        from bakebot_interfaces.srv import WorldState

        self.node = Node('fake_pr2_sim_bridge', context=context)
        self.world = FakeBridge()
        self.lock = threading.Lock()
        self.primitives: list[str] = []
        group = ReentrantCallbackGroup()
        self._types = (RunPrimitive, JointState)
        ActionServer(self.node, RunPrimitive, '/pr2/run_primitive', self._run, callback_group=group)
        self.node.create_service(WorldState, '/pr2/world_state', self._world, callback_group=group)
        latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.node.create_publisher(String, '/robot_description', latched).publish(String(data=urdf))
        self._js = self.node.create_publisher(JointState, '/joint_states', 10)
        self.node.create_timer(0.02, self._beat, callback_group=group)
        self.executor = MultiThreadedExecutor(num_threads=3, context=context)
        self.executor.add_node(self.node)
        threading.Thread(target=self.executor.spin, daemon=True).start()

    def _beat(self) -> None:
        msg = self._types[1](name=['torso_lift_joint', 'r_elbow_flex_joint'], position=[0.1, -1.0])
        msg.header.stamp = self.node.get_clock().now().to_msg()
        self._js.publish(msg)

    def _world(self, _req, resp):
        from bakebot_interfaces.msg import ObjectState
        with self.lock:
            w = self.world.world_state()
        resp.ok, resp.base_location = True, 'table'
        resp.oven_setpoint_c, resp.oven_temperature_c = w.oven_setpoint_c, w.oven_temperature_c
        for o in w.objects.values():
            resp.objects.append(ObjectState(name=o.name, kind=o.kind, contents=list(o.contents),
                                            particle_count=o.particle_count, holder=o.holder))
        return resp

    def _run(self, gh):
        from bakebot_executive.convert import param_from_msg
        from bakebot_executive.primitives import MotionPrimitive
        g = gh.request
        self.primitives.append(g.primitive)
        time.sleep(0.05)
        if g.primitive == 'bake':  # the robot cannot bake here: after its retries the executive asks a person
            gh.succeed()
            return self._types[0].Result(outcome=self._types[0].Result.FAILED, failure_reason=STUCK)
        with self.lock:
            r = self.world.run_primitive(MotionPrimitive(g.primitive, g.target, g.destination,
                                                         tuple(param_from_msg(p) for p in g.parameters)))
        gh.succeed()
        return self._types[0].Result(outcome=r.status.value, failure_reason=r.reason, motion_steps_done=1)

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=2.0)
        self.node.destroy_node()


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
                                           '--params-file', str(find_config('bakebot_web', 'bakebot_web.yaml')),
                                           '-p', f'port:={port}', *extra])


def test_web_on_the_real_parser_reasoner_and_executive(rclpy_context, processes, tmp_path):
    parser = processes.start('recipe_parser', [sys.executable, '-m', 'recipe_parser.node', '--ros-args',
                                               '--params-file',
                                               str(find_config('recipe_parser', 'recipe_parser.yaml'))])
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
                                                '--params-file', str(find_config('akg_reasoner', 'akg_reasoner.yaml'))])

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

    # the real executive joins, on a fake bridge; the page runs a recipe in the browser
    from pr2_sim_bridge.robot_model import pr2_urdf_path
    bridge = FakeBridgeNode(rclpy_context, pr2_urdf_path().read_text())
    executive = processes.start('bakebot_executive', [
        sys.executable, '-m', 'bakebot_executive.node', '--ros-args',
        '--params-file', str(find_config('bakebot_executive', 'bakebot_executive.yaml')), '-p', "speech_mode:='off'"])
    driver = None
    try:
        def graph_ready():
            if executive.poll() is not None:
                pytest.fail('bakebot_executive exited:\n' + processes.log('bakebot_executive'))
            return call(base, '/api/graph')[1]['ready']
        wait_until(graph_ready, 60, 'the whole graph discovered by bakebot-web')
        from test_web_browser import By, Select, chrome, screenshot
        driver = chrome(tmp_path / 'chrome-profile')
        driver.set_page_load_timeout(20)
        driver.get(base + '/')

        def text_of(css):
            return driver.find_element(By.CSS_SELECTOR, css).text
        select = Select(driver.find_element(By.ID, 'recipe-select'))
        wait_until(lambda: len(select.options) > 1, 10, 'bundled recipes listed')
        select.select_by_value('afghan_biscuits')
        driver.find_element(By.ID, 'btn-run').click()
        wait_until(lambda: driver.find_elements(By.CSS_SELECTOR, '.help-card.pending button[data-answer="done"]'),
                   40, 'the executive asks for help after the bake primitive failed')
        card = driver.find_element(By.CSS_SELECTOR, '.help-card.pending')
        assert STUCK in card.text and 'please bake' in card.text.lower(), card.text
        card.find_element(By.CSS_SELECTOR, 'button[data-answer="done"]').click()
        wait_until(lambda: text_of('#outcome-summary').startswith('outcome: '), 60, 'the outcome')
        summary = text_of('#outcome-summary')
        rows = [r.text for r in driver.find_elements(By.CSS_SELECTOR, '#outcome-steps tbody tr')]
        screenshot(driver, tmp_path / 'web_real_graph.png')
        assert summary.startswith('outcome: done'), (summary, rows, text_of('#error'))
        assert any(r.startswith(str(len(rows))) and 'Bake' in r and 'human_done' in r for r in rows), rows
        assert sum('succeeded' in r for r in rows) == len(rows) - 1, rows
        assert {'pour', 'mix'} <= set(bridge.primitives) and bridge.primitives.count('bake') >= 1
        m = re.search(r'step (\d+) of (\d+)', text_of('#progress-step'))
        assert m and m.group(1) == m.group(2) == str(len(rows)), text_of('#progress-step')
        assert 'web-' in text_of('#bag-path')
        assert text_of('#plan').count('Add') >= 3  # the plan as run, grouped by sentence
        # verbs of the real parse, resolved by the real reasoner, highlighted
        marks = [m.text for m in driver.find_elements(By.CSS_SELECTOR, '#sentences mark.verb')]
        assert {'Soften', 'Add', 'beat', 'Bake'} <= set(marks), marks

        # a text the parser refuses: the executive's refusal (result and /bakebot/status) is shown on the page
        driver.find_element(By.ID, 'recipe-text').clear()
        driver.find_element(By.ID, 'recipe-text').send_keys('12345 ###')
        driver.find_element(By.ID, 'btn-run').click()
        wait_until(lambda: text_of('#outcome-summary').startswith('outcome: ')
                   and not text_of('#outcome-summary').startswith('outcome: done'), 90, 'the refusal')
        assert 'no words' in text_of('#error'), text_of('#error')  # the page's own parse of the text
        assert 'no words' in text_of('#run-errors'), (text_of('#outcome-summary'), text_of('#run-errors'))
        screenshot(driver, tmp_path / 'web_real_graph_refused.png')
    finally:
        if driver is not None:
            driver.quit()
        for name in ('web_real_graph.png', 'web_real_graph_refused.png'):
            if (tmp_path / name).exists():
                ARTIFACTS.mkdir(exist_ok=True)
                shutil.copy2(tmp_path / name, ARTIFACTS / name)
        processes.stop(executive)
        bridge.close()
    assert processes.stop(web) == 0, processes.log('bakebot_web')


@pytest.mark.timeout(420)
def test_web_on_bakebot_up(ros_domain, processes, tmp_path):
    """The whole real graph (`bakebot-up`: parser, reasoner, PyBullet bridge, executive, recorder) from the page.

    Opt-in (BAKEBOT_WEB_FULL_GRAPH=1): with every primitive simulated it takes 1-3 minutes on 2 busy cores (graph
    start 15-25 s, short_test on the simulated PR2 about 130 s at load 7.7), more than the default suite allows.
    """
    if os.environ.get('BAKEBOT_WEB_FULL_GRAPH') != '1':
        pytest.skip('set BAKEBOT_WEB_FULL_GRAPH=1 to run the web view on the whole bakebot-up graph (~1 min)')
    pytest.importorskip('pr2_sim_bridge.node')
    from test_web_browser import By, Select, chrome, screenshot
    bags = tmp_path / 'bags'
    up = processes.start('bakebot_up', [sys.executable, '-m', 'bakebot_bringup.up', '--bag-dir', str(bags),
                                        '--log-dir', str(tmp_path / 'logs'), '--no-respawn', '--quiet'])
    port = free_port()
    web = start_web(processes, port)
    base = f'http://127.0.0.1:{port}'

    def graph_ready():
        for name, proc in (('bakebot_up', up), ('bakebot_web', web)):
            if proc.poll() is not None:
                pytest.fail(f'{name} exited:\n' + processes.log(name))
        try:
            g = call(base, '/api/graph')[1]
        except OSError:
            return False
        return g['ready'] and g['robot_description'] and g['joint_states_age_s'] is not None
    wait_until(graph_ready, 90, 'bakebot-up graph ready and seen by bakebot-web')
    driver = chrome(tmp_path / 'chrome-profile')
    try:
        driver.set_page_load_timeout(20)
        driver.get(base + '/')

        def text_of(css):
            return driver.find_element(By.CSS_SELECTOR, css).text
        select = Select(driver.find_element(By.ID, 'recipe-select'))
        wait_until(lambda: len(select.options) > 1, 10, 'bundled recipes listed')
        select.select_by_value('short_test')
        driver.find_element(By.ID, 'btn-analyze').click()
        wait_until(lambda: len(driver.find_elements(By.CSS_SELECTOR, '#verbs-table tbody tr')) >= 3, 30,
                   'verbs of the real parse with the real reasoner')
        assert 'Mixing' in text_of('#verbs-table') and 'Cook and cool' in text_of('#verbs-table')
        driver.find_element(By.ID, 'btn-run').click()
        answered = set()

        def finished():
            for card in driver.find_elements(By.CSS_SELECTOR, '.help-card.pending'):
                rid = card.get_attribute('data-request-id')
                if rid not in answered:
                    answered.add(rid)
                    card.find_element(By.CSS_SELECTOR, 'button[data-answer="done"]').click()
            return text_of('#outcome-summary').startswith('outcome: ')
        wait_until(finished, 330, 'the outcome of short_test on the simulated PR2', interval_s=0.5)
        rows = driver.find_elements(By.CSS_SELECTOR, '#outcome-steps tbody tr')
        # the robot drawn from the bridge's /joint_states + /robot_description, the kitchen, the head camera
        assert int(driver.find_element(By.ID, 'robot-canvas').get_attribute('data-segments')) > 40
        assert 'mixing_bowl' in text_of('#kitchen-objects')
        camera = driver.find_element(By.ID, 'camera')
        wait_until(lambda: driver.execute_script('return arguments[0].naturalWidth', camera) > 0, 15,
                   'a head camera frame')
        screenshot(driver, tmp_path / 'web_bakebot_up.png')
        summary = text_of('#outcome-summary')
        assert rows and any('bake' in r.text for r in rows), summary
        bag = text_of('#bag-path')
        assert bag.startswith(str(bags)) and '/web-' in bag, bag
        assert summary.split()[1] in ('done', 'done_with_deviations', 'failed', 'aborted'), summary
    finally:
        driver.quit()
        if (tmp_path / 'web_bakebot_up.png').exists():
            ARTIFACTS.mkdir(exist_ok=True)
            shutil.copy2(tmp_path / 'web_bakebot_up.png', ARTIFACTS / 'web_bakebot_up.png')
    assert processes.stop(web) == 0, processes.log('bakebot_web')
    assert processes.stop(up, timeout=30) == 0, processes.log('bakebot_up')
