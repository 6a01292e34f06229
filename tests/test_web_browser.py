"""bakebot-web in a real headless browser (Debian chromium + chromedriver via selenium).

The web server runs as its real process (`python -m bakebot_web.server` with config/bakebot_web.yaml). The graph
behind it is a small fake in this process, on real rclpy with the real interfaces: /recipe/parse, /akg/resolve_action,
/bakebot/plan_recipe, the /bakebot/execute_recipe action (feedback per step, /bakebot/status, a HelpRequest for a
step it cannot do that waits for /bakebot/help_response), /joint_states and a latched /robot_description (the PR2).
The test loads the page, analyzes and runs a short recipe, answers the help request, checks progress and outcome,
checks the coverage page, and keeps screenshots (pytest tmp dir, copied to artifacts/ at the repo root).
"""
from __future__ import annotations

import json
import math
import re
import shutil
import socket
import sys
import tempfile
import threading
import time
import urllib.request
from pathlib import Path

import pytest

from bakebot_config import find_config
from graph_testing import ROOT, wait_until

CHROMIUM = Path('/usr/bin/chromium')
CHROMEDRIVER = Path('/usr/bin/chromedriver')
ARTIFACTS = ROOT / 'artifacts'
RECIPE = 'Soften the butter.\nAdd the sugar and mix.\nBake for 10 minutes at 180\u00b0C.\n'

pytestmark = [pytest.mark.integration, pytest.mark.timeout(170)]
selenium = pytest.importorskip('selenium')
if not (CHROMIUM.exists() and CHROMEDRIVER.exists()):
    pytest.skip('chromium / chromium-driver not installed (apt-packages.txt)', allow_module_level=True)

from selenium import webdriver  # noqa: E402
from selenium.webdriver.chrome.service import Service  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.support.ui import Select  # noqa: E402


# ---- the fake graph ---------------------------------------------------------------------------
CORES = {'add': ('Pouring', 'Adding', 'direct', 1.0), 'mix': ('Mixing', 'Stirring', 'direct', 1.0),
         'bake': ('CookAndCool', 'Baking', 'synonym', 0.92)}
PRIMITIVE = {'add': 'pour', 'mix': 'mix', 'bake': 'bake'}


class FakeGraph:
    """The graph's public interfaces, answering from a few fixed rules (verbs the AKG does not know need help)."""

    def __init__(self, context, urdf: str) -> None:
        from rclpy.action import ActionServer
        from rclpy.callback_groups import ReentrantCallbackGroup
        from rclpy.executors import MultiThreadedExecutor
        from rclpy.node import Node
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        from sensor_msgs.msg import JointState
        from std_msgs.msg import String

        from bakebot_interfaces.action import ExecuteRecipe
        from bakebot_interfaces.msg import ExecutionStatus, HelpRequest
        from bakebot_interfaces.srv import HelpResponse, ParseRecipe, PlanRecipe, ResolveAction, WorldState

        self.node = Node('fake_graph', context=context)
        group = ReentrantCallbackGroup()
        self.help_answers: list[tuple[str, str]] = []
        self.parse_calls: list[str] = []
        self.resolve_calls: list[str] = []
        self.goals: list[str] = []
        self._pending: dict[str, threading.Event] = {}
        self._answer: dict[str, str] = {}
        self.node.create_service(ParseRecipe, '/recipe/parse', self._parse, callback_group=group)
        self.node.create_service(ResolveAction, '/akg/resolve_action', self._resolve, callback_group=group)
        self.node.create_service(PlanRecipe, '/bakebot/plan_recipe', self._plan, callback_group=group)
        self.node.create_service(HelpResponse, '/bakebot/help_response', self._help, callback_group=group)
        self.node.create_service(WorldState, '/pr2/world_state', self._world, callback_group=group)
        self.mixing_bowl: list[str] = []
        self._status = self.node.create_publisher(ExecutionStatus, '/bakebot/status', 50)
        self._help_pub = self.node.create_publisher(HelpRequest, '/bakebot/help_request', 10)
        latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.node.create_publisher(String, '/robot_description', latched).publish(String(data=urdf))
        self._joints = self.node.create_publisher(JointState, '/joint_states', 10)
        from rclpy.qos import qos_profile_sensor_data
        from sensor_msgs.msg import Image
        self._camera = self.node.create_publisher(Image, '/fake_head_camera/image', qos_profile_sensor_data)
        self._image = Image(height=48, width=64, encoding='rgb8', step=64 * 3,
                            data=bytes((x * 4) % 256 if c == 0 else (y * 5) % 256 if c == 1 else 128
                                       for y in range(48) for x in range(64) for c in range(3)))
        self.node.create_timer(0.5, lambda: self._camera.publish(self._image), callback_group=group)
        self._t0 = time.monotonic()
        self.node.create_timer(0.05, self._publish_joints, callback_group=group)
        from rclpy.action import CancelResponse
        self._action = ActionServer(self.node, ExecuteRecipe, '/bakebot/execute_recipe', self._execute,
                                    cancel_callback=lambda _g: CancelResponse.ACCEPT, callback_group=group)
        self._types = (ExecuteRecipe, ExecutionStatus, HelpRequest, JointState)
        self.executor = MultiThreadedExecutor(num_threads=4, context=context)
        self.executor.add_node(self.node)
        self._thread = threading.Thread(target=self.executor.spin, daemon=True)
        self._thread.start()

    @staticmethod
    def sentences(text: str) -> list[tuple[int, int, str]]:
        return [(m.start(), m.end(), m.group(0)) for m in re.finditer(r'[^.\n]+\.', text)]

    def _parse(self, req, resp):
        from bakebot_interfaces.msg import ActionArgument, ActionVerb, RecipeSentence
        self.parse_calls.append(req.text)
        r = resp.recipe
        r.recipe_id, r.text, r.ok = req.recipe_id or 'fake', req.text, True
        for i, (s0, s1, stext) in enumerate(self.sentences(req.text)):
            lead = len(stext) - len(stext.lstrip())
            r.sentences.append(RecipeSentence(index=i, step_index=i, text=stext.strip(), start=s0 + lead, end=s1))
            for m in re.finditer(r'\b(Soften|Add|mix|Bake)\b', stext):
                obj = stext[m.end():].strip(' .').split(' and ')[0]
                args = ([ActionArgument(role='object', text=obj, start=-1, end=-1)]
                        if obj and m.group(1) != 'mix' else [])
                r.verbs.append(ActionVerb(recipe_id=r.recipe_id, index=len(r.verbs), sentence_index=i, step_index=i,
                                          surface=m.group(1), lemma=m.group(1).lower(), start=s0 + m.start(),
                                          end=s0 + m.end(), arguments=args))
        if not r.sentences:
            r.ok, r.error = False, 'no instruction sentence found'
        return resp

    def _resolve(self, req, resp):
        from bakebot_interfaces.msg import ActionParameter
        self.resolve_calls.append(req.verb)
        resp.verb = req.verb
        if req.verb not in CORES:
            resp.ok, resp.match_kind, resp.error = True, 'none', f'verb {req.verb!r} is not in the AKG'
            return resp
        core, group, kind, score = CORES[req.verb]
        resp.ok, resp.action_core, resp.action_group, resp.match_kind, resp.score = True, core, group, kind, score
        if req.verb == 'mix':
            resp.parameters = [ActionParameter(name='motion', value='circular', unit='', source='akg:Stirring'),
                               ActionParameter(name='radius_fraction_max', value='0.7', has_numeric=True,
                                               numeric_value=0.7, unit='1', source='akg:Stirring')]
        elif req.verb == 'add':
            resp.parameters = [ActionParameter(name='pouring_angle_max', value='0.7854', has_numeric=True,
                                               numeric_value=0.7854, unit='rad', source='akg:Pouring')]
        return resp

    def _plan(self, req, resp):
        from bakebot_interfaces.msg import ActionParameter, PlannedAction, PlannedSentence
        resp.ok = True
        for i, (s0, s1, stext) in enumerate(self.sentences(req.recipe_text)):
            verb = stext.split()[0].lower()
            prim = PRIMITIVE.get(verb, 'human')
            args = [ActionParameter(name='instruction', value=stext.strip())] if prim == 'human' else []
            resp.sentences.append(PlannedSentence(index=i, text=stext.strip(), start=s0, end=s1, actions=[
                PlannedAction(primitive=prim, args=args, akg_core=CORES.get(verb, ('',))[0], verb_index=i)]))
        return resp

    def _help(self, req, resp):
        ev = self._pending.get(req.request_id)
        if ev is None:
            resp.accepted, resp.message = False, f'no pending help request {req.request_id!r}'
            return resp
        self.help_answers.append((req.request_id, req.answer))
        self._answer[req.request_id] = req.answer
        ev.set()
        resp.accepted, resp.message = True, f'{req.answer} recorded'
        return resp

    def _world(self, req, resp):
        from bakebot_interfaces.msg import ObjectState
        resp.ok, resp.sim_time_s, resp.base_location = True, time.monotonic() - self._t0, 'table'
        for name, kind, x, y, contents in [('butter', 'ingredient_bowl', 0.6, 0.3, ['butter']),
                                           ('sugar', 'ingredient_bowl', 0.6, 0.1, ['sugar']),
                                           ('mixing_bowl', 'mixing_bowl', 0.55, -0.15, self.mixing_bowl),
                                           ('cookie_sheet', 'cookie_sheet', 0.7, -0.4, []),
                                           ('oven', 'oven', -1.5, 0.0, [])]:
            obj = ObjectState(name=name, kind=kind, contents=list(contents), particle_count=10 * len(contents),
                              holder='table')
            obj.pose.position.x, obj.pose.position.y, obj.pose.position.z = x, y, 0.75
            resp.objects.append(obj)
        resp.oven_temperature_c = 20.0
        return resp

    def _publish_joints(self):
        JointState = self._types[3]
        t = time.monotonic() - self._t0
        msg = JointState(name=['torso_lift_joint', 'r_shoulder_pan_joint', 'r_elbow_flex_joint',
                               'l_shoulder_pan_joint'],
                         position=[0.15, -0.6 + 0.3 * math.sin(t), -1.2, 0.8])
        msg.header.stamp = self.node.get_clock().now().to_msg()
        self._joints.publish(msg)

    def _status_msg(self, recipe_id, state, ix, total, sentence='', primitive='', message='', bag=''):
        ExecutionStatus = self._types[1]
        msg = ExecutionStatus(recipe_id=recipe_id, state=state, step_index=ix, step_total=total, sentence=sentence,
                              primitive=primitive, message=message, bag_path=bag)
        msg.header.stamp = self.node.get_clock().now().to_msg()
        self._status.publish(msg)

    def _execute(self, goal_handle):
        from bakebot_interfaces.msg import ActionParameter, StepOutcome
        ExecuteRecipe, _, HelpRequest, _ = self._types
        goal = goal_handle.request
        rid = goal.recipe_id or 'fake-run'
        self.goals.append(goal.recipe_text)
        sents = self.sentences(goal.recipe_text)
        total = len(sents)
        result = ExecuteRecipe.Result(bag_path=f'bags/{rid}')
        self._status_msg(rid, 'planning', 0, total, message='planning')
        for i, (_s0, _s1, stext) in enumerate(sents):
            stext = stext.strip()
            verb = stext.split()[0].lower()
            prim = PRIMITIVE.get(verb, 'human')
            params = [ActionParameter(name='temperature_c', value='180', has_numeric=True, numeric_value=180.0,
                                      unit='degC', source='recipe')] if prim == 'bake' else []
            fb = ExecuteRecipe.Feedback(step_index=i, step_total=total, sentence=stext, primitive=prim,
                                        parameters=params, state='running', detail=f'{prim} started')
            outcome = StepOutcome.SUCCEEDED
            if prim == 'human':
                req_id = f'help{i}x{len(self.goals)}'
                ev = threading.Event()
                self._pending[req_id] = ev
                fb.state, fb.detail = 'waiting_for_help', 'asked a person'
                goal_handle.publish_feedback(fb)
                self._status_msg(rid, 'waiting_for_help', i, total, stext, prim, message='waiting for a person')
                hr = HelpRequest(request_id=req_id, recipe_id=rid, step_index=i, sentence=stext, verb=verb,
                                 question=f'Please {stext[0].lower() + stext[1:]}', timeout_s=60.0,
                                 reason=f'no robot primitive for "{verb}"')
                hr.header.stamp = self.node.get_clock().now().to_msg()
                self._help_pub.publish(hr)
                deadline = time.monotonic() + 60.0
                while not ev.wait(0.05):
                    if goal_handle.is_cancel_requested:
                        self._status_msg(rid, 'canceled', i, total, stext, prim, message='canceled by the user')
                        result.outcome, result.message = 'canceled', 'canceled while waiting for help'
                        goal_handle.canceled()
                        return result
                    if time.monotonic() > deadline:
                        result.outcome, result.message = 'aborted', 'nobody answered'
                        goal_handle.abort()
                        return result
                answer = self._answer[req_id]
                if answer == 'abort':
                    result.outcome, result.message = 'aborted', 'aborted by the person'
                    goal_handle.abort()
                    return result
                outcome = StepOutcome.HUMAN_DONE if answer == 'done' else StepOutcome.SKIPPED
            else:
                goal_handle.publish_feedback(fb)
                self._status_msg(rid, 'running', i, total, stext, prim, message=f'{prim} running')
                if prim == 'pour':
                    self.mixing_bowl.append('sugar')
                time.sleep(0.4)
            result.steps.append(StepOutcome(step_index=i, sentence=stext, primitive=prim, parameters=params,
                                            outcome=outcome, detail='ok', attempts=1))
        self._status_msg(rid, 'done', total - 1, total, message='recipe done', bag=result.bag_path)
        goal_handle.succeed()
        result.success, result.outcome, result.message = True, 'done', f'{total} steps done'
        return result

    def run_elsewhere(self, recipe_id: str, sentence: str) -> threading.Thread:
        """A recipe started outside the page (as from /recipe/text): status messages and one help request."""
        HelpRequest = self._types[2]

        def run():
            self._status_msg(recipe_id, 'running', 0, 1, sentence, 'human', message='starting')
            req_id = f'elsewhere-{recipe_id}'
            ev = threading.Event()
            self._pending[req_id] = ev
            self._status_msg(recipe_id, 'waiting_for_help', 0, 1, sentence, 'human', message='waiting for a person')
            hr = HelpRequest(request_id=req_id, recipe_id=recipe_id, step_index=0, sentence=sentence, verb='grease',
                             question=f'Please: {sentence}', reason='no robot primitive', timeout_s=60.0)
            hr.header.stamp = self.node.get_clock().now().to_msg()
            self._help_pub.publish(hr)
            ev.wait(30.0)
            self._status_msg(recipe_id, 'done', 0, 1, message=f'1 step: {self._answer.get(req_id, "none")}')
        thread = threading.Thread(target=run, daemon=True)
        thread.start()
        return thread

    def close(self):
        for req_id, ev in self._pending.items():
            self._answer.setdefault(req_id, 'abort')
            ev.set()
        time.sleep(0.2)
        self.executor.shutdown(timeout_sec=2.0)
        self.node.destroy_node()


# ---- helpers ------------------------------------------------------------------------------------
def free_port() -> int:
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


def get_json(url: str):
    with urllib.request.urlopen(url, timeout=5) as r:
        return json.loads(r.read())


def start_coverage(processes, tmp_path: Path):
    """The real `akg-coverage CORPUS --out DIR --json` on a tiny corpus of parsed verbs (runs beside the test)."""
    corpus = tmp_path / 'verbs.jsonl'
    corpus.write_text('\n'.join(json.dumps(r) for r in [
        {'id': 'a', 'verbs': [{'lemma': 'add'}, {'lemma': 'mix'}, {'lemma': 'bake'}, {'lemma': 'add'}]},
        {'id': 'b', 'verbs': [{'lemma': 'whisk'}, {'lemma': 'soften'}, {'lemma': 'slice'}]}]) + '\n')
    out = tmp_path / 'coverage'
    proc = processes.start('akg_coverage', [sys.executable, '-m', 'akg_reasoner.coverage', str(corpus),
                                            '--out', str(out), '--json'])
    return proc, out


def chrome(user_data_dir: Path):
    opts = webdriver.ChromeOptions()
    opts.binary_location = str(CHROMIUM)
    # WebGL in software (SwiftShader): the robot view draws the PR2's meshes with three.js
    for flag in ('--headless', '--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader',
                 '--disable-quic', '--no-first-run',
                 '--disable-background-networking', '--disable-component-update', '--disable-sync',
                 '--disable-dev-shm-usage', '--window-size=1280,2400', f'--user-data-dir={user_data_dir}'):
        opts.add_argument(flag)
    return webdriver.Chrome(service=Service(str(CHROMEDRIVER)), options=opts)


def screenshot(driver, path: Path) -> None:
    """A screenshot of the whole page (the window grown to the document height first)."""
    height = driver.execute_script('return document.documentElement.scrollHeight')
    driver.set_window_size(1280, min(max(int(height) + 40, 800), 8000))
    time.sleep(0.2)
    driver.save_screenshot(str(path))


def robot_pixels(path: Path) -> None:
    """The screenshot of the 3D view shows a robot: a large dark-and-light blob, not just the floor."""
    from PIL import Image
    img = Image.open(path).convert('RGB')
    px = list(img.getdata())
    background = (0xf4, 0xf1, 0xea)
    off = [p for p in px if max(abs(a - b) for a, b in zip(p, background)) > 40]
    dark = [p for p in px if max(p) < 60]            # the PR2's black arm and torso links
    light = [p for p in px if min(p) > 225 and max(abs(a - b) for a, b in zip(p, background)) > 8]
    assert len(off) > 0.05 * len(px), f'only {len(off)} of {len(px)} pixels differ from the background'
    assert len(dark) > 0.02 * len(px) and len(light) > 0.005 * len(px), (len(dark), len(light))
    keep(path)


def keep(path: Path) -> None:
    ARTIFACTS.mkdir(exist_ok=True)
    shutil.copy2(path, ARTIFACTS / path.name)


# ---- the test -----------------------------------------------------------------------------------
def test_page_runs_a_recipe_with_help_in_headless_chromium(rclpy_context, processes, tmp_path):
    from pr2_sim_bridge.robot_model import pr2_urdf_path
    graph = FakeGraph(rclpy_context, pr2_urdf_path().read_text())
    port = free_port()
    cov_proc, cov = start_coverage(processes, tmp_path)
    web = processes.start('bakebot_web', [sys.executable, '-m', 'bakebot_web.server', '--coverage-dir', str(cov),
                                          '--camera-topic', '/fake_head_camera/image',
                                          '--ros-args', '--params-file',
                                          str(find_config('bakebot_web', 'bakebot_web.yaml')),
                                          '-p', f'port:={port}'])
    base = f'http://127.0.0.1:{port}'
    driver = None
    try:
        def graph_ready():
            if web.poll() is not None:
                pytest.fail('bakebot-web exited:\n' + processes.log('bakebot_web'))
            try:
                return get_json(base + '/api/graph')['ready']
            except OSError:
                return False
        wait_until(graph_ready, 30, 'bakebot-web up and the fake graph discovered')

        driver = chrome(Path(tempfile.mkdtemp(dir=tmp_path)))
        driver.set_page_load_timeout(20)
        driver.get(base + '/')
        find = driver.find_element

        def text_of(css):
            return find(By.CSS_SELECTOR, css).text

        # bundled examples fill the text area; the graph status shows every server up
        select = Select(find(By.ID, 'recipe-select'))
        wait_until(lambda: len(select.options) > 1, 10, 'bundled recipes listed')
        select.select_by_value('short_test')
        assert 'Bake for 10 minutes' in find(By.ID, 'recipe-text').get_attribute('value')
        wait_until(lambda: '/bakebot/execute_recipe' in text_of('#graph-status'), 10, 'graph status shown')

        # bad input: the same clear error as the topics, nothing sent to the graph
        find(By.ID, 'recipe-text').clear()
        find(By.ID, 'btn-analyze').click()
        wait_until(lambda: '"text" is empty' in text_of('#error'), 10, 'empty-text error shown')
        assert graph.parse_calls == []

        # analyze: verbs highlighted, cores/groups/match/parameters, a verb the AKG does not know, the plan
        find(By.ID, 'recipe-text').send_keys(RECIPE)
        find(By.ID, 'btn-analyze').click()
        wait_until(lambda: len(driver.find_elements(By.CSS_SELECTOR, '#verbs-table tbody tr')) == 4, 20,
                   'four verb rows')
        rows = [r.text for r in driver.find_elements(By.CSS_SELECTOR, '#verbs-table tbody tr')]
        assert 'Mixing' in rows[2] and 'Stirring' in rows[2] and 'direct (1)' in rows[2]
        assert 'radius_fraction_max = 0.7' in rows[2] and 'pouring_angle_max = 0.7854 rad' in rows[1]
        assert 'synonym (0.92)' in rows[3]
        assert 'unresolved' in driver.find_elements(By.CSS_SELECTOR, '#verbs-table tbody tr')[0].get_attribute(
            'class')
        assert 'Not resolved by the AKG: soften' in text_of('#error')
        marks = [m.text for m in driver.find_elements(By.CSS_SELECTOR, '#sentences mark.verb')]
        assert marks == ['Soften', 'Add', 'mix', 'Bake']
        planned = text_of('#plan-planned')
        assert 'human(instruction = Soften the butter.)' in planned and 'bake()' in planned

        # one verb on its own; a bad verb gets the validation error, not a graph call
        find(By.ID, 'verb-input').send_keys('mix')
        find(By.ID, 'btn-resolve').click()
        wait_until(lambda: 'Mixing / Stirring' in text_of('#verb-result'), 10, 'single verb resolved')
        find(By.ID, 'verb-input').clear()
        find(By.ID, 'verb-input').send_keys('mix} ; ?s ?p ?o')
        find(By.ID, 'btn-resolve').click()
        wait_until(lambda: 'letters only' in text_of('#verb-result'), 10, 'bad verb refused')
        assert graph.resolve_calls == ['soften', 'add', 'mix', 'bake', 'mix']

        # run: progress, the help request, answer "done", the outcome
        find(By.ID, 'btn-run').click()
        wait_until(lambda: driver.find_elements(By.CSS_SELECTOR, '.help-card.pending button[data-answer="done"]'),
                   20, 'help request with done/skip/abort shown')
        wait_until(lambda: text_of('#progress-step') == 'step 1 of 3'
                   and text_of('#progress-state') == 'waiting_for_help', 10, 'progress: step 1 of 3, waiting')
        card = find(By.CSS_SELECTOR, '.help-card.pending')
        assert 'Please soften the butter.' in card.text and 'no robot primitive for "soften"' in card.text
        assert [b.text for b in card.find_elements(By.TAG_NAME, 'button')] == ['done', 'skip', 'abort']
        wait_until(lambda: int(find(By.ID, 'robot-canvas').get_attribute('data-segments') or 0) > 40, 10,
                   'PR2 drawn from /joint_states + /robot_description')
        view = find(By.ID, 'robot-3d')
        wait_until(lambda: view.get_attribute('data-state') == 'loaded', 30,
                   'PR2 meshes loaded by three.js + urdf-loader from /robot_description')
        assert int(view.get_attribute('data-meshes')) > 40 and int(view.get_attribute('data-links')) > 80
        robot_png = tmp_path / 'web_robot_3d.png'
        view.find_element(By.TAG_NAME, 'canvas').screenshot(str(robot_png))
        robot_pixels(robot_png)
        camera = find(By.ID, 'camera')
        wait_until(lambda: camera.is_displayed()
                   and driver.execute_script('return arguments[0].naturalWidth', camera) == 64, 10,
                   'camera image from the sensor_msgs/Image topic')
        screenshot(driver, tmp_path / 'web_help_request.png')
        request_id = card.get_attribute('data-request-id')
        card.find_element(By.CSS_SELECTOR, 'button[data-answer="done"]').click()

        wait_until(lambda: text_of('#outcome-summary').startswith('outcome: done'), 30, 'outcome shown')
        assert graph.help_answers == [(request_id, 'done')]
        assert graph.goals == [RECIPE]
        assert text_of('#progress-step') == 'step 3 of 3'
        outcome_rows = [r.text for r in driver.find_elements(By.CSS_SELECTOR, '#outcome-steps tbody tr')]
        assert len(outcome_rows) == 3 and 'human_done' in outcome_rows[0] and 'succeeded' in outcome_rows[2]
        assert text_of('#bag-path').startswith('bags/web-')
        plan_run = text_of('#plan')
        assert 'Add the sugar and mix.' in plan_run and 'temperature_c = 180 degC' in plan_run
        assert 'answered: done' in text_of('#help-list')
        wait_until(lambda: 'mixing_bowl mixing_bowl table sugar 10' in text_of('#kitchen-objects'), 5,
                   'kitchen view from /pr2/world_state')
        assert 'segments' not in text_of('#error')
        screenshot(driver, tmp_path / 'web_run.png')

        # a second run, canceled from the page while the robot waits for help
        find(By.ID, 'btn-run').click()
        wait_until(lambda: len(driver.find_elements(By.CSS_SELECTOR, '.help-card.pending')) == 1
                   and find(By.ID, 'btn-cancel').is_enabled(), 20, 'second run waiting for help')
        assert text_of('#outcome-summary') == 'running…'
        find(By.ID, 'btn-cancel').click()
        wait_until(lambda: text_of('#outcome-summary').startswith('outcome: canceled'), 20, 'canceled outcome')
        assert 'canceled while waiting for help' in text_of('#run-errors')
        assert not driver.find_elements(By.CSS_SELECTOR, '.help-card.pending')
        assert len(graph.goals) == 2 and graph.help_answers == [(request_id, 'done')]

        # a recipe started elsewhere (e.g. /recipe/text): watched from /bakebot/status, its help answered here
        graph.run_elsewhere('topic-recipe-1', 'Grease the sheet.')
        wait_until(lambda: find(By.ID, 'observed').is_displayed()
                   and driver.find_elements(By.CSS_SELECTOR, '.help-card.pending button[data-answer="skip"]'),
                   20, 'the other recipe watched, with its help request')
        assert 'topic-recipe-1' in text_of('#observed')
        find(By.CSS_SELECTOR, '.help-card.pending button[data-answer="skip"]').click()
        wait_until(lambda: text_of('#outcome-summary').startswith('outcome (from /bakebot/status): done'), 20,
                   'the other recipe ends')
        assert graph.help_answers[-1] == ('elsewhere-topic-recipe-1', 'skip')
        assert '1 step: skip' in text_of('#outcome-summary')

        # the coverage page: Table 1 and the plots of the real akg-coverage output
        wait_until(lambda: cov_proc.poll() is not None, 60, 'akg-coverage done')
        assert cov_proc.returncode == 0, processes.log('akg_coverage')
        summary = json.loads((cov / 'summary.json').read_text())
        driver.get(base + '/coverage')
        wait_until(lambda: driver.find_elements(By.CSS_SELECTOR, '#table1 tbody tr'), 10, 'Table 1 shown')
        t1 = [r.text for r in driver.find_elements(By.CSS_SELECTOR, '#table1 tbody tr')]
        assert len(t1) == len(summary['table1']) and t1[0].startswith('1 add ')
        assert str(summary['table1'][0]['action_core']) in t1[0]
        imgs = driver.find_elements(By.CSS_SELECTOR, '#plots img')
        assert len(imgs) == len([p for p in cov.iterdir() if p.suffix == '.png']) >= 1
        wait_until(lambda: all(driver.execute_script('return arguments[0].naturalWidth', i) > 0 for i in imgs),
                   10, 'plots loaded')
        assert 'summary: stages' in text_of('#tables')
        screenshot(driver, tmp_path / 'web_coverage.png')
    finally:
        if driver is not None:
            driver.quit()
        for name in ('web_help_request.png', 'web_run.png', 'web_coverage.png'):
            if (tmp_path / name).exists():
                keep(tmp_path / name)
        code = processes.stop(web)
        graph.close()
    assert code == 0, processes.log('bakebot_web')
