"""bakebot_executive node: the ROS shell around the executive core (service.Executive).

- action /bakebot/execute_recipe (ExecuteRecipe) and topic /recipe/parsed (ParsedRecipe) -> queued recipes
- srv /bakebot/plan_recipe (PlanRecipe): the plan a run would execute, without executing it
- /bakebot/status, /bakebot/help_request + srv /bakebot/help_response, /diagnostics at 1 Hz
- clients of /recipe/parse, /akg/resolve_action, /pr2/world_state, /pr2/run_primitive (clients.py)

Parameters come from the config dataclasses (settings.py); messages are built in convert.py.
"""
from __future__ import annotations

import json
import threading
import time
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
from bakebot_interfaces.msg import ExecutionStatus, HelpRequest, ParsedRecipe
from bakebot_interfaces.srv import HelpResponse, PlanRecipe
from diagnostic_msgs.msg import DiagnosticArray
from recipe_parser.convert import new_recipe_id
from recipe_parser.shutdown import stop_on_signals

from . import convert as C
from .clients import RosBridgeClient, RosParserClient, RosReasonerClient
from .executor import PlanExecutor, StatusEvent
from .help import HelpDesk
from .journal import Journal
from .pipeline import RecipeJob, RecipeRunner, load_inferencer
from .service import Executive
from .settings import bag_path, build, journal_file, parameter_table
from .speech import Speaker

PARAMETERS = parameter_table()   # name: (default, description, range)


class ExecutiveNode(Node):
    """Wires parameters, topics, services and actions to service.Executive."""

    def __init__(self) -> None:
        """Declare parameters, create interfaces, resume the journal, start the worker."""
        super().__init__('bakebot_executive')
        values = {}
        for name, (default, desc, rng) in PARAMETERS.items():
            # speech_mode: YAML and -p read a bare `off` as false, so accept a bool too
            d = ParameterDescriptor(description=desc, read_only=True, dynamic_typing=name == 'speech_mode')
            if rng is not None and isinstance(default, float):
                d.floating_point_range = [FloatingPointRange(from_value=float(rng[0]), to_value=float(rng[1]))]
            elif rng is not None and isinstance(default, int) and not isinstance(default, bool):
                d.integer_range = [IntegerRange(from_value=int(rng[0]), to_value=int(rng[1]), step=1)]
            values[name] = self.declare_parameter(name, default, d).value
        if isinstance(values['speech_mode'], bool):
            values['speech_mode'] = 'auto' if values['speech_mode'] else 'off'
        self.settings = s = build(values)
        n = s.node
        clients, self._help_group = ReentrantCallbackGroup(), MutuallyExclusiveCallbackGroup()
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
        self._status_pub = self.create_publisher(ExecutionStatus, '/bakebot/status', qos)
        self._help_pub = self.create_publisher(HelpRequest, '/bakebot/help_request', qos)
        self._diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        speaker = Speaker(n.speech_mode, n.speech_wav_dir, n.speech_voice, int(n.speech_speed_wpm))
        self.help_desk = HelpDesk(self._publish_help, speaker, float(n.help_timeout_s), n.help_default,
                                  warn=self.get_logger().warning)
        bridge = RosBridgeClient(self, s.timeouts, clients, heartbeat_topic=n.bridge_heartbeat_topic)
        core = PlanExecutor(bridge, self.help_desk, s.execution, self._on_event, self._log)
        self.runner = RecipeRunner(RosParserClient(self, s.timeouts, clients), RosReasonerClient(self, s.timeouts, clients),
                                   lambda: load_inferencer(n.inferencer, n.plan_weights), core, s.assembly,
                                   self._on_event, self._log)
        journal = Journal(journal_file(n)) if journal_file(n) else None
        self.executive = Executive(self.runner, n.queue_limit, journal, self._publish_status,
                                   lambda goal, ev: goal.publish_feedback(C.feedback_msg(ev)), self._log,
                                   settle=self._await_status_subscribers)
        self.create_service(HelpResponse, '/bakebot/help_response', self._on_help_response,
                            callback_group=self._help_group)
        self.create_subscription(ParsedRecipe, '/recipe/parsed', self._on_parsed, qos, callback_group=self._help_group)
        self.create_service(PlanRecipe, '/bakebot/plan_recipe', self._on_plan_recipe, callback_group=clients)
        self._action = ActionServer(self, ExecuteRecipe, '/bakebot/execute_recipe', self._execute,
                                    goal_callback=self._on_goal, cancel_callback=lambda _g: CancelResponse.ACCEPT,
                                    callback_group=ReentrantCallbackGroup())
        if n.diagnostics_period_s > 0:
            self.create_timer(n.diagnostics_period_s, self._publish_diagnostics)
        self.executive.start()
        self._publish_status(StatusEvent('idle', message='ready'), '')
        self.get_logger().info('bakebot_executive ready: /bakebot/execute_recipe, /recipe/parsed')

    def _await_status_subscribers(self, timeout_s: float = 3.0, steady_s: float = 0.5) -> None:
        """Before a resumed recipe speaks: wait (at most timeout_s) until /bakebot/status has subscribers and
        their number held for steady_s, so the recorder and the clients of a respawned executive hear the resume."""
        deadline, last, since = time.monotonic() + timeout_s, -1, time.monotonic()
        while time.monotonic() < deadline:
            count = self._status_pub.get_subscription_count()
            if count != last:
                last, since = count, time.monotonic()
            elif count > 0 and time.monotonic() - since >= steady_s:
                return
            time.sleep(0.05)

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
        return bag_path(self.settings.node.bag_dir, recipe_id)

    def _stamp(self) -> Any:
        return self.get_clock().now().to_msg()

    def _publish_status(self, ev: StatusEvent, recipe_id: str) -> None:
        self._status_pub.publish(C.status_msg(ev, recipe_id, self.bag_path(recipe_id), self._stamp()))

    def _on_event(self, ev: StatusEvent) -> None:
        self.executive.on_event(ev)

    def _publish_help(self, q: Any) -> None:
        self._help_pub.publish(C.help_msg(q, self._stamp()))
        self.get_logger().warning(f'HELP [{q.request_id}] step {q.step_index}: {q.question}')

    def _publish_diagnostics(self) -> None:
        self._diag_pub.publish(C.diagnostics_msg(f'{self.get_name()}: recipes', self.executive.diagnostics(),
                                                 self._stamp()))

    def _on_parsed(self, msg: ParsedRecipe) -> None:
        rid = msg.recipe_id or new_recipe_id()
        if not msg.ok:  # a parse error is a status "error" with the parser's message (the recipe never runs)
            self.executive.refuse(rid, f'parse error: {msg.error or "parser refused"}')
            return
        self.executive.submit(RecipeJob(rid, msg.text, C.parsed_from_msg(msg), source='topic'))

    def _on_plan_recipe(self, req: PlanRecipe.Request, resp: PlanRecipe.Response) -> PlanRecipe.Response:
        plan, _parsed, error = self.runner.preview(req.recipe_text)
        resp.ok, resp.error = plan is not None, error
        if plan is not None:
            resp.sentences, resp.plan_json = C.plan_to_msgs(plan), json.dumps(plan)
        return resp

    def _on_help_response(self, req: HelpResponse.Request, resp: HelpResponse.Response) -> HelpResponse.Response:
        resp.accepted, resp.message = self.help_desk.respond(req.request_id, req.answer, req.note)
        return resp

    def _on_goal(self, goal: ExecuteRecipe.Goal) -> GoalResponse:
        if self.executive.queue.would_accept(is_goal=True):
            return GoalResponse.ACCEPT
        self.executive.refuse(goal.recipe_id, 'shutting down' if self.executive.queue.closed else 'queue full')
        return GoalResponse.REJECT

    def _execute(self, goal_handle: Any) -> ExecuteRecipe.Result:
        req = goal_handle.request
        rid = req.recipe_id or new_recipe_id()
        entry = self.executive.submit(RecipeJob(rid, req.recipe_text, source='action'), goal_handle)
        while not entry.done.wait(0.1):
            if goal_handle.is_cancel_requested and not entry.job.cancel.is_set():
                self.executive.cancel(entry)
        rep = entry.report
        if rep.outcome == 'canceled' and goal_handle.is_cancel_requested:
            goal_handle.canceled()
        elif rep.success:
            goal_handle.succeed()
        else:
            goal_handle.abort()
        return C.result_msg(rep, self.bag_path(rid))


def main(args: list[str] | None = None) -> None:
    """Entry point `bakebot_executive`: the first SIGINT/SIGTERM stops it cleanly, later ones are ignored."""
    stop = stop_on_signals()      # later signals are ignored: launch and the terminal both send one
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    node, code = None, 0
    executor = MultiThreadedExecutor(num_threads=8)
    spinning = threading.Event()

    def spin() -> None:
        # our own loop, so that it has ended before executor.shutdown(): rclpy's shutdown racing a spin()
        # destroys the guard condition a callback still triggers
        while spinning.is_set():
            try:
                executor.spin_once(timeout_sec=0.1)
            except ExternalShutdownException:
                return
    spinner = threading.Thread(target=spin, name='spin')
    try:
        node = ExecutiveNode()
        executor.add_node(node)
        spinning.set()
        spinner.start()
        while not stop.wait(0.2) and spinner.is_alive():
            pass
        # stop while the executor still spins: the bridge goal is canceled, the status published
        node.executive.stop(timeout_s=float(node.settings.timeouts.cancel_wait_s) + 2.0)
        node._publish_status(StatusEvent('idle', message='executive stopped'), '')
    except ValueError as exc:  # a bad parameter value: say which and exit non-zero, no traceback
        rclpy.logging.get_logger('bakebot_executive').fatal(f'bad parameters: {exc}')
        code = 2
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        spinning.clear()
        if spinner.ident is not None:
            spinner.join(timeout=5.0)  # no thread may be inside rcl when the context goes (SIGABRT)
        executor.shutdown(timeout_sec=5.0)
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    if code:
        raise SystemExit(code)


if __name__ == '__main__':
    main()
