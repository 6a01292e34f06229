"""bakebot_executive node: the ROS shell around the recipe pipeline (executor.RecipeRunner).

- action server /bakebot/execute_recipe (ExecuteRecipe): recipe text -> feedback per step -> StepOutcomes
- subscription /recipe/parsed (ParsedRecipe): recipes run one at a time, queued up to queue_limit
- /bakebot/status (ExecutionStatus) on every state change; /bakebot/help_request (HelpRequest) and the
  /bakebot/help_response (HelpResponse) service for the user-interaction states
- clients of /recipe/parse, /akg/resolve_action, /pr2/world_state, /pr2/run_primitive (clients.py facades;
  messages <-> data in convert.py)

All recipe work runs on one worker thread; ROS callbacks only convert messages and queue jobs. The
node is spun by a MultiThreadedExecutor so client responses arrive while a recipe waits on them.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field
import importlib
from pathlib import Path
import json
import re
import signal
import threading
import time
import uuid
from typing import Any

import rclpy
import rclpy.logging
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor

from bakebot_interfaces.action import ExecuteRecipe
from bakebot_interfaces.msg import ExecutionStatus, HelpRequest, ParsedRecipe, PlannedAction, PlannedSentence, \
    StepOutcome
from bakebot_interfaces.srv import HelpResponse, PlanRecipe

from .clients import ClientTimeouts, RosBridgeClient, RosParserClient, RosReasonerClient
from .convert import param_to_msg, parsed_from_msg
from .executor import ERROR, ExecConfig, PlanExecutor, RecipeJob, RecipeRunner, RunReport, \
    StatusEvent
from .help import HelpDesk, HelpQuestion
from .machine import AssemblyConfig
from .primitives import ROBOT_PRIMITIVES, Defaults
from .speech import DEFAULT_WAV_DIR, Speaker

_SAFE_ID = re.compile(r'[^A-Za-z0-9_.-]+')
_ARG_UNITS = (('_c', 'degC'), ('_s', 's'), ('_rad', 'rad'), ('_m', 'm'))


def plan_to_msgs(plan: dict) -> list:
    """A `bakebot-plan --json` plan -> PlannedSentence messages (args as ActionParameters, unit by suffix)."""
    from bakebot_interfaces.msg import ActionParameter
    out = []
    for i, sentence in enumerate(plan.get('sentences', []) or []):
        actions = []
        for action in sentence.get('actions', []) or []:
            args = []
            for name, value in (action.get('args') or {}).items():
                numeric = isinstance(value, (int, float)) and not isinstance(value, bool)
                unit = next((u for suffix, u in _ARG_UNITS if name.endswith(suffix)), '1' if numeric else '')
                args.append(ActionParameter(name=str(name), value=str(value), has_numeric=numeric,
                                            numeric_value=float(value) if numeric else 0.0, unit=unit,
                                            source='plan'))
            verb_index = action.get('verb_index')
            actions.append(PlannedAction(primitive=str(action.get('primitive', '')), args=args,
                                         akg_core=str(action.get('akg_core') or ''),
                                         verb_index=int(verb_index) if isinstance(verb_index, int) else -1))
        out.append(PlannedSentence(index=int(sentence.get('index', i)), text=str(sentence.get('text', '')),
                                   start=int(sentence.get('start', -1) if sentence.get('start') is not None else -1),
                                   end=int(sentence.get('end', -1) if sentence.get('end') is not None else -1),
                                   actions=actions))
    return out

# the config dataclasses hold the defaults (one place each); config/bakebot_executive.yaml repeats them
_E, _T, _D, _A = ExecConfig(), ClientTimeouts(), Defaults(), AssemblyConfig()

# name: (default, description, range) - units in the names (REP-103: s, rad, degC as *_c)
PARAMETERS: dict[str, tuple[Any, str, tuple | None]] = {
    'bag_dir': ('bags', 'folder of the recorder bags; result bag_path = <bag_dir>/<recipe_id>', None),
    'queue_limit': (3, 'recipes waiting behind the running one; more are refused (action goals go before '
                       'queued /recipe/parsed recipes and may displace the newest of them)', (0, 100)),
    'max_attempts': (_E.max_attempts,
                     'bridge tries per baking primitive (replanning in between) before asking a person', (1, 20)),
    'precondition_policy': (_E.precondition_policy,
                            'unmet STRIPS precondition of a baking primitive: help | run | fail', None),
    'unavailable_wait_s': (_E.unavailable_wait_s,
                           's a recipe pauses for a missing bridge/reasoner/parser before failing', (0.0, 3600.0)),
    'availability_poll_s': (_E.availability_poll_s, 's between availability checks while paused', (0.01, 10.0)),
    'help_timeout_s': (120.0, 's to wait for /bakebot/help_response (0 = forever)', (0.0, 86400.0)),
    'help_default': ('skip', 'answer applied when help_timeout_s passes: done | skip | abort', None),
    'speech_mode': ('auto', 'espeak-ng: auto (play if an audio device exists, else write a WAV) | play | wav | off',
                    None),
    'speech_wav_dir': (DEFAULT_WAV_DIR, 'folder of the WAV files in wav mode', None),
    'speech_voice': ('en', 'espeak-ng voice', None),
    'speech_speed_wpm': (160, 'espeak-ng speed, words per minute', (80, 450)),
    'human_on_akg_none': (_A.human_on_akg_none,
                          'ask a person for actions whose verb the AKG does not know (match_kind none)', None),
    'robot_primitives': (list(ROBOT_PRIMITIVES), 'plan primitives the robot has motion primitives for', None),
    'server_wait_s': (_T.server_wait_s, 's to wait for a service/action server before calling it unavailable',
                      (0.0, 60.0)),
    'service_timeout_s': (_T.service_call_s, 's for a service answer (resolve, world state)', (0.1, 600.0)),
    'parse_timeout_s': (_T.parse_call_s, 's for a /recipe/parse answer', (0.1, 600.0)),
    'primitive_timeout_s': (_T.primitive_timeout_s, 's for one /pr2/run_primitive result', (1.0, 86400.0)),
    'bridge_liveness_timeout_s': (_T.liveness_timeout_s,
                                  's of heartbeat silence after which the bridge counts as lost', (0.1, 60.0)),
    'bridge_heartbeat_topic': ('/joint_states', 'bridge heartbeat topic (empty: discovery only)', None),
    'cancel_timeout_s': (_T.cancel_wait_s, 's to wait for the bridge to confirm a canceled goal', (0.1, 60.0)),
    'inferencer': ('bakebot_executive.inference:PlanInferencer.load_default',
                   'module:callable returning the plan inferencer (infer(parsed, core_of=...))', None),
    'plan_weights': ('', 'plan model weights file passed to the inferencer factory ("" = its packaged default)',
                     None),
    'grasp_orientations': (list(_D.grasp_orientations), 'bowl grasp orientations, tried in order on failure', None),
    'default_pouring_angle_max_rad': (_D.pouring_angle_max_rad,
                                      'rad, pour tilt when the AKG gives none (bridge: (0, pi/2])', (0.01, 1.5707)),
    'mise_en_place_consistency': (_A.consistency, 'send consistency_<ingredient> (AKG) with mise_en_place', None),
    'default_pouring_duration_s': (_D.pouring_duration_s, 's, pour duration when the AKG gives none', (0.0, 600.0)),
    'default_mix_motion': (_D.mix_motion, 'mix motion when the AKG gives none', None),
    'default_mix_radius_fraction_max': (_D.mix_radius_fraction_max,
                                        '1, mixing radius / bowl radius when the AKG gives none', (0.0, 1.0)),
    'default_mix_repetitions': (_D.mix_repetitions, 'mixing repetitions when the AKG gives none', (1, 1000)),
    'retry_radius_scale': (_D.retry_radius_scale, '1, mixing radius factor per retry (another approach)', (0.1, 1.0)),
    'default_cut_repetitions': (_D.cut_repetitions, 'cuts when the AKG gives none', (1, 1000)),
    'default_cut_position': (_D.cut_position, 'cut position when the AKG gives none', None),
    'default_cut_tool': (_D.cut_tool, 'cutting tool when the AKG gives none', None),
    'default_bake_temperature_c': (_D.bake_temperature_c, 'degC when neither recipe nor oven give one', (0.0, 300.0)),
    'default_bake_duration_s': (_D.bake_duration_s, 's when the recipe gives none', (0.0, 86400.0)),
    'default_cool_duration_s': (_D.cool_duration_s, 's for cool/refrigerate without a duration', (0.0, 86400.0)),
    'default_wait_duration_s': (_D.wait_duration_s, 's for wait without a duration', (0.0, 86400.0)),
}


def safe_bag_name(recipe_id: str) -> str:
    """The recorder's directory name for a recipe id."""
    return _SAFE_ID.sub('_', recipe_id).strip('._')[:120] or 'recipe'


@dataclass
class _Job:
    """A queued recipe and how to report back."""

    job: RecipeJob
    goal_handle: Any = None
    done: threading.Event = field(default_factory=threading.Event)
    report: RunReport | None = None


class ExecutiveNode(Node):
    """The executive: wires parameters, topics, services and actions to RecipeRunner."""

    def __init__(self) -> None:
        """Declare parameters, create interfaces, start the worker thread."""
        super().__init__('bakebot_executive')
        for name, (default, desc, rng) in PARAMETERS.items():
            # speech_mode: YAML and -p read a bare `off` as false, so accept a bool too
            d = ParameterDescriptor(description=desc, read_only=True, dynamic_typing=name == 'speech_mode')
            if rng is not None and isinstance(default, float):
                d.floating_point_range = [FloatingPointRange(from_value=float(rng[0]), to_value=float(rng[1]))]
            elif rng is not None and isinstance(default, int) and not isinstance(default, bool):
                d.integer_range = [IntegerRange(from_value=int(rng[0]), to_value=int(rng[1]), step=1)]
            self.declare_parameter(name, default, d)
        p = {n: self.get_parameter(n).value for n in PARAMETERS}
        if isinstance(p['speech_mode'], bool):
            p['speech_mode'] = 'auto' if p['speech_mode'] else 'off'
        self._p = p
        self._bag_dir = str(p['bag_dir'])
        self._queue_limit = int(p['queue_limit'])
        defaults = Defaults(
            pouring_angle_max_rad=p['default_pouring_angle_max_rad'],
            pouring_duration_s=p['default_pouring_duration_s'], mix_motion=p['default_mix_motion'],
            mix_radius_fraction_max=p['default_mix_radius_fraction_max'],
            mix_repetitions=p['default_mix_repetitions'], cut_repetitions=p['default_cut_repetitions'],
            cut_position=p['default_cut_position'], cut_tool=p['default_cut_tool'],
            bake_temperature_c=p['default_bake_temperature_c'], bake_duration_s=p['default_bake_duration_s'],
            cool_duration_s=p['default_cool_duration_s'], wait_duration_s=p['default_wait_duration_s'],
            grasp_orientations=tuple(str(o) for o in p['grasp_orientations']),
            retry_radius_scale=p['retry_radius_scale'])
        exec_cfg = ExecConfig(max_attempts=int(p['max_attempts']), precondition_policy=p['precondition_policy'],
                              unavailable_wait_s=float(p['unavailable_wait_s']),
                              availability_poll_s=float(p['availability_poll_s']), defaults=defaults)
        timeouts = ClientTimeouts(server_wait_s=p['server_wait_s'], service_call_s=p['service_timeout_s'],
                                  parse_call_s=p['parse_timeout_s'], primitive_timeout_s=p['primitive_timeout_s'],
                                  liveness_timeout_s=p['bridge_liveness_timeout_s'],
                                  cancel_wait_s=p['cancel_timeout_s'])
        self._clients_group = ReentrantCallbackGroup()
        self._action_group = ReentrantCallbackGroup()
        self._help_group = MutuallyExclusiveCallbackGroup()
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
        self._status_pub = self.create_publisher(ExecutionStatus, '/bakebot/status', qos)
        self._help_pub = self.create_publisher(HelpRequest, '/bakebot/help_request', qos)
        speaker = Speaker(p['speech_mode'], p['speech_wav_dir'], p['speech_voice'], int(p['speech_speed_wpm']))
        self.help_desk = HelpDesk(self._publish_help, speaker, float(p['help_timeout_s']), p['help_default'],
                                  warn=self.get_logger().warning)
        self.bridge = RosBridgeClient(self, timeouts, self._clients_group,
                                      heartbeat_topic=str(p['bridge_heartbeat_topic']))
        self.parser = RosParserClient(self, timeouts, self._clients_group)
        self.reasoner = RosReasonerClient(self, timeouts, self._clients_group)
        self.executor_core = PlanExecutor(self.bridge, self.help_desk, exec_cfg, self._on_event, self._log)
        self.runner = RecipeRunner(self.parser, self.reasoner, self._inferencer_factory(p['inferencer'], str(p['plan_weights'])),
                                   self.executor_core,
                                   AssemblyConfig(tuple(p['robot_primitives']), bool(p['human_on_akg_none']),
                                                  consistency=bool(p['mise_en_place_consistency'])),
                                   self._on_event, self._log)
        self.create_service(HelpResponse, '/bakebot/help_response', self._on_help_response,
                            callback_group=self._help_group)
        self.create_subscription(ParsedRecipe, '/recipe/parsed', self._on_parsed, qos,
                                 callback_group=self._help_group)
        self.create_service(PlanRecipe, '/bakebot/plan_recipe', self._on_plan_recipe,
                            callback_group=self._clients_group)
        self._action = ActionServer(self, ExecuteRecipe, '/bakebot/execute_recipe', self._execute,
                                    goal_callback=self._on_goal, cancel_callback=self._on_cancel,
                                    callback_group=self._action_group)
        self._cv = threading.Condition()
        self._queue: deque[_Job] = deque()
        self._current: _Job | None = None
        self._running = True
        self._worker = threading.Thread(target=self._work, name='bakebot_recipes', daemon=True)
        self._worker.start()
        self._publish_status(StatusEvent('idle', message='ready'), recipe_id='')
        self.get_logger().info('bakebot_executive ready: /bakebot/execute_recipe, /recipe/parsed')

    # -- helpers ------------------------------------------------------------------------------
    def _inferencer_factory(self, spec: str, weights: str = ''):
        def load() -> Any:
            module, _, attr = spec.partition(':')
            obj: Any = importlib.import_module(module)
            for part in attr.split('.') if attr else []:
                obj = getattr(obj, part)
            return obj(weights) if weights else obj()
        return load

    def _log(self, level: str, text: str) -> None:
        # one call site per severity: rclpy refuses one site logging at several severities
        log = self.get_logger()
        if level == 'error':
            log.error(text)
        elif level == 'warn':
            log.warning(text)
        elif level == 'debug':
            log.debug(text)
        else:
            log.info(text)

    def bag_path(self, recipe_id: str) -> str:
        """<bag_dir>/<recipe_id>, where the recorder writes the recipe's bag."""
        return str(Path(self._bag_dir) / safe_bag_name(recipe_id)) if recipe_id else ''

    def _publish_status(self, ev: StatusEvent, recipe_id: str) -> None:
        msg = ExecutionStatus()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.recipe_id = recipe_id
        msg.state = ev.state
        msg.step_index = int(ev.step_index)
        msg.step_total = int(ev.step_total)
        msg.sentence = ev.sentence
        msg.primitive = ev.primitive
        msg.parameters = [param_to_msg(x) for x in ev.parameters]
        msg.message = ev.message
        msg.bag_path = self.bag_path(recipe_id)
        self._status_pub.publish(msg)

    def _refuse(self, recipe_id: str, reason: str) -> None:
        """Status for a recipe that does not run; no recipe id while another one records its bag."""
        busy = self._current is not None
        rid = '' if busy else recipe_id
        self.get_logger().warning(f'recipe {recipe_id or "?"} refused: {reason}')
        self._publish_status(StatusEvent(ERROR, message=f'refused {recipe_id}: {reason}'), rid)

    def _on_event(self, ev: StatusEvent) -> None:
        cur = self._current
        rid = cur.job.recipe_id if cur else ''
        self._publish_status(ev, rid)
        if cur is not None and cur.goal_handle is not None and ev.level == 'step':
            fb = ExecuteRecipe.Feedback()
            fb.step_index, fb.step_total = int(ev.step_index), int(ev.step_total)
            fb.sentence, fb.primitive, fb.state, fb.detail = ev.sentence, ev.primitive, ev.state, ev.message
            fb.parameters = [param_to_msg(x) for x in ev.parameters]
            try:
                cur.goal_handle.publish_feedback(fb)
            except Exception as exc:  # noqa: BLE001 - the goal may be gone
                self.get_logger().debug(f'feedback not sent: {exc}')

    def _publish_help(self, q: HelpQuestion) -> None:
        msg = HelpRequest()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.request_id, msg.recipe_id, msg.step_index = q.request_id, q.recipe_id, int(q.step_index)
        msg.sentence, msg.verb, msg.question, msg.reason = q.sentence, q.verb, q.question, q.reason
        msg.timeout_s = float(q.timeout_s)
        self._help_pub.publish(msg)
        self.get_logger().warning(f'HELP [{q.request_id}] step {q.step_index}: {q.question}')

    # -- queue --------------------------------------------------------------------------------
    def _queue_full(self) -> bool:
        """True when queue_limit recipes already wait behind the running (or about to run) one."""
        pending = len(self._queue)
        busy = self._current is not None or pending > 0
        waiting = pending if self._current is not None else max(pending - 1, 0)
        return busy and waiting >= self._queue_limit

    def _evictable(self) -> _Job | None:
        """The newest queued /recipe/parsed job (an action goal may take its place)."""
        topic = [j for j in self._queue if j.goal_handle is None]
        return topic[-1] if topic else None

    def _enqueue(self, job: _Job) -> str:
        """'' when queued, else why not. Action goals go before queued topic recipes and, when the
        queue is full, take the place of the newest topic recipe (which is refused)."""
        evicted = None
        with self._cv:
            if not self._running:
                return 'the executive is shutting down'
            is_goal = job.goal_handle is not None
            if self._queue_full():
                evicted = self._evictable() if is_goal else None
                if evicted is None:
                    running = self._current.job.recipe_id if self._current else self._queue[0].job.recipe_id
                    return f'queue full ({self._queue_limit} waiting behind {running})'
                self._queue.remove(evicted)
            if is_goal:
                pos = next((i for i, j in enumerate(self._queue) if j.goal_handle is None), len(self._queue))
                self._queue.insert(pos, job)
            else:
                self._queue.append(job)
            self._cv.notify_all()
        if evicted is not None:
            self._refuse(evicted.job.recipe_id, f'displaced by the action goal {job.job.recipe_id}')
        return ''

    def _work(self) -> None:
        if self.runner.inferencer() is None:  # load the plan model before the first recipe arrives
            self.get_logger().error(self.runner.inferencer_error)
        while True:
            with self._cv:
                while self._running and not self._queue:
                    self._cv.wait(0.5)
                if not self._running:
                    return
                job = self._queue.popleft()
                self._current = job
            try:
                job.report = self.runner.run(job.job)
            except Exception as exc:  # noqa: BLE001 - never lose the worker
                self.get_logger().error(f'recipe {job.job.recipe_id} crashed: {exc}')
                job.report = RunReport('failed', f'internal error: {exc}', [])
            finally:
                with self._cv:
                    self._current = None
                job.done.set()
                self.get_logger().info(f'recipe {job.job.recipe_id}: {job.report.outcome}: {job.report.message}')

    # -- /recipe/parsed ----------------------------------------------------------------------
    def _on_parsed(self, msg: ParsedRecipe) -> None:
        rid = msg.recipe_id or f'recipe-{uuid.uuid4().hex[:8]}'
        if not msg.ok:
            # a parse error is a status "error" with the parser's message (the recipe never runs)
            busy = self._current is not None
            self._publish_status(StatusEvent(ERROR, message=f'parse error: {msg.error or "parser refused"}'),
                                 '' if busy else rid)
            return
        why = self._enqueue(_Job(RecipeJob(rid, msg.text, parsed_from_msg(msg), source='topic')))
        if why:
            self._refuse(rid, why)

    # -- /bakebot/plan_recipe ----------------------------------------------------------------
    def _on_plan_recipe(self, req: PlanRecipe.Request, resp: PlanRecipe.Response) -> PlanRecipe.Response:
        plan, _parsed, error = self.runner.preview(req.recipe_text)
        resp.ok, resp.error = plan is not None, error
        if plan is not None:
            resp.sentences = plan_to_msgs(plan)
            resp.plan_json = json.dumps(plan)
        return resp

    # -- /bakebot/help_response --------------------------------------------------------------
    def _on_help_response(self, req: HelpResponse.Request, resp: HelpResponse.Response) -> HelpResponse.Response:
        resp.accepted, resp.message = self.help_desk.respond(req.request_id, req.answer, req.note)
        return resp

    # -- /bakebot/execute_recipe -------------------------------------------------------------
    def _on_goal(self, goal: ExecuteRecipe.Goal) -> GoalResponse:
        with self._cv:
            full = self._queue_full() and self._evictable() is None
        if full or not self._running:
            self._refuse(goal.recipe_id, 'queue full' if full else 'shutting down')
            return GoalResponse.REJECT
        return GoalResponse.ACCEPT

    def _on_cancel(self, _goal_handle: Any) -> CancelResponse:
        return CancelResponse.ACCEPT

    def _execute(self, goal_handle: Any) -> ExecuteRecipe.Result:
        req = goal_handle.request
        rid = req.recipe_id or f'recipe-{time.strftime("%Y%m%d-%H%M%S")}-{uuid.uuid4().hex[:6]}'
        job = _Job(RecipeJob(rid, req.recipe_text, source='action'), goal_handle)
        why = self._enqueue(job)
        if why:
            job.report = RunReport('refused', why, [])
            job.done.set()
            self._refuse(rid, why)
        while not job.done.wait(0.1):
            if goal_handle.is_cancel_requested and not job.job.cancel.is_set():
                job.job.cancel.set()
                with self._cv:
                    if job in self._queue:  # never started
                        self._queue.remove(job)
                        job.report = RunReport('canceled', 'canceled while queued', [])
                        job.done.set()
        rep = job.report or RunReport('failed', 'no report', [])
        result = ExecuteRecipe.Result()
        result.success, result.outcome, result.message = rep.success, rep.outcome, rep.message
        result.bag_path = self.bag_path(rid)
        for s in rep.steps:
            o = StepOutcome()
            o.step_index, o.sentence, o.primitive = int(s.step_index), s.sentence, s.primitive
            o.parameters = [param_to_msg(x) for x in s.parameters]
            o.outcome, o.detail, o.attempts = s.outcome, s.detail, int(s.attempts)
            result.steps.append(o)
        if rep.outcome == 'canceled' and goal_handle.is_cancel_requested:
            goal_handle.canceled()
        elif rep.success:
            goal_handle.succeed()
        else:
            goal_handle.abort()
        return result

    # -- shutdown -----------------------------------------------------------------------------
    def stop(self, timeout_s: float = 10.0) -> None:
        """Cancel queued and running recipes (the bridge goal is canceled), stop the worker."""
        with self._cv:
            self._running = False
            for j in self._queue:
                j.job.cancel.set()
                j.report = RunReport('canceled', 'executive shut down', [])
                j.done.set()
            self._queue.clear()
            cur = self._current
            self._cv.notify_all()
        if cur is not None:
            self.get_logger().warning(f'shutting down: canceling recipe {cur.job.recipe_id}')
            cur.job.cancel.set()
            cur.done.wait(timeout_s)
        self._worker.join(timeout=1.0)

    @property
    def busy(self) -> bool:
        """True while a recipe runs."""
        return self._current is not None


def main(args: list[str] | None = None) -> None:
    """Entry point `bakebot_executive`."""
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_a: stop.set())
    node = None
    code = 0
    executor = MultiThreadedExecutor(num_threads=8)
    try:
        node = ExecutiveNode()
        executor.add_node(node)
        spin = threading.Thread(target=executor.spin, daemon=True)
        spin.start()
        while not stop.wait(0.2) and spin.is_alive():
            pass
        # stop safely while the executor still spins: the bridge goal is canceled, the status published
        node.stop(timeout_s=float(node._p['cancel_timeout_s']) + 2.0)
        node._publish_status(StatusEvent('idle', message='executive stopped'), '')
    except ValueError as exc:  # a bad parameter value: say which and exit non-zero, no traceback
        rclpy.logging.get_logger('bakebot_executive').fatal(f'bad parameters: {exc}')
        code = 2
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        executor.shutdown(timeout_sec=2.0)
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    if code:
        raise SystemExit(code)


if __name__ == '__main__':
    main()
