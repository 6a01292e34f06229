"""`BakebotCommander`: a plain Python API over the graph (nav2_simple_commander style).

Callers get plain verbs and never see futures: `execute(text) -> bool` (accepted), `is_task_complete()`,
`get_feedback()`, `get_result()`, `cancel()`, `answer_help()`, `wait_for_graph()`. It runs its own executor in a
background thread so it can be used from scripts, the CLI, the web view and tests alike.
"""
from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field

import rclpy
from rclpy.action import ActionClient
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import String

from bakebot_interfaces.action import ExecuteRecipe
from bakebot_interfaces.msg import ExecutionStatus, HelpRequest, ParsedRecipe
from bakebot_interfaces.srv import HelpResponse, ParseRecipe, PlanRecipe, ResolveAction, WorldState


@dataclass
class TaskState:
    """What the commander knows about the current goal."""

    accepted: bool = False
    done: bool = False
    feedback: list = field(default_factory=list)
    result: object | None = None
    status: int = 0
    error: str = ''


class BakebotCommander:
    """Talk to a running BakeBot-AKG graph."""

    def __init__(self, node_name: str = 'bakebot_commander', context=None) -> None:
        self._own_context = False
        if context is None and not rclpy.ok():
            rclpy.init()
            self._own_context = True
        self.node = Node(node_name, context=context)
        self._exec = MultiThreadedExecutor(num_threads=2, context=context)
        self._exec.add_node(self.node)
        self._action = ActionClient(self.node, ExecuteRecipe, '/bakebot/execute_recipe')
        self._text_pub = self.node.create_publisher(String, '/recipe/text', QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE))
        self._help = self.node.create_client(HelpResponse, '/bakebot/help_response')
        self._resolve = self.node.create_client(ResolveAction, '/akg/resolve_action')
        self._parse = self.node.create_client(ParseRecipe, '/recipe/parse')
        self._world = self.node.create_client(WorldState, '/pr2/world_state')
        self._plan = self.node.create_client(PlanRecipe, '/bakebot/plan_recipe')
        self._lock = threading.Lock()
        self.statuses: list[ExecutionStatus] = []
        self.help_requests: list[HelpRequest] = []
        self.parsed: list[ParsedRecipe] = []
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
        self.node.create_subscription(ExecutionStatus, '/bakebot/status', self._on_status, qos)
        self.node.create_subscription(HelpRequest, '/bakebot/help_request', self._on_help, qos)
        self.node.create_subscription(ParsedRecipe, '/recipe/parsed', self._on_parsed, qos)
        self._task = TaskState()
        self._goal_handle = None
        self._thread = threading.Thread(target=self._spin, daemon=True)
        self._running = True
        self._thread.start()

    # -- plumbing ------------------------------------------------------------------------------
    def _spin(self) -> None:
        while self._running and rclpy.ok(context=self.node.context):
            try:
                self._exec.spin_once(timeout_sec=0.05)
            except Exception:  # noqa: BLE001 - shutdown races
                if not self._running:
                    break

    def _on_status(self, msg: ExecutionStatus) -> None:
        with self._lock:
            self.statuses.append(msg)
            del self.statuses[:-20000]

    def _on_help(self, msg: HelpRequest) -> None:
        with self._lock:
            self.help_requests.append(msg)

    def _on_parsed(self, msg: ParsedRecipe) -> None:
        with self._lock:
            self.parsed.append(msg)
            del self.parsed[:-5000]

    def _wait(self, future, timeout_s: float):
        deadline = time.monotonic() + timeout_s
        while not future.done():
            if time.monotonic() > deadline:
                return None
            time.sleep(0.01)
        return future.result()

    # -- the graph -----------------------------------------------------------------------------
    def wait_for_graph(self, timeout_s: float = 60.0, services: list[str] | None = None,
                       actions: bool = True) -> list[str]:
        """Wait until the graph's servers answer; return the names still missing (empty = ready)."""
        clients = {'/bakebot/help_response': self._help, '/akg/resolve_action': self._resolve,
                   '/recipe/parse': self._parse, '/pr2/world_state': self._world}
        deadline = time.monotonic() + timeout_s
        missing: list[str] = []
        while True:
            missing = [n for n, c in clients.items()
                       if (services is None or n in services) and not c.service_is_ready()]
            if actions and not self._action.server_is_ready():
                missing.append('/bakebot/execute_recipe')
            if not missing or time.monotonic() > deadline:
                return missing
            time.sleep(0.1)

    def publish_text(self, text: str) -> None:
        """Publish a recipe on /recipe/text (the topic path: parsed, then executed)."""
        self._text_pub.publish(String(data=text))

    def resolve(self, verb: str, obj: str = '', context: str = '', timeout_s: float = 5.0):
        """Call /akg/resolve_action; None on timeout."""
        if not self._resolve.wait_for_service(timeout_sec=timeout_s):
            return None
        return self._wait(self._resolve.call_async(ResolveAction.Request(verb=verb, object=obj,
                                                                           context=context)), timeout_s)

    def parse(self, text: str, timeout_s: float = 30.0):
        """Call /recipe/parse; the ParsedRecipe or None on timeout."""
        if not self._parse.wait_for_service(timeout_sec=timeout_s):
            return None
        resp = self._wait(self._parse.call_async(ParseRecipe.Request(text=text)), timeout_s)
        return None if resp is None else resp.recipe

    def world_state(self, timeout_s: float = 5.0):
        """Call /pr2/world_state; the WorldState response or None on timeout."""
        if not self._world.wait_for_service(timeout_sec=timeout_s):
            return None
        return self._wait(self._world.call_async(WorldState.Request()), timeout_s)

    def plan(self, recipe_text: str, timeout_s: float = 30.0):
        """Call /bakebot/plan_recipe (the inferred plan, not executed); the response or None."""
        if not self._plan.wait_for_service(timeout_sec=timeout_s):
            return None
        return self._wait(self._plan.call_async(PlanRecipe.Request(recipe_text=recipe_text)), timeout_s)

    def answer_help(self, answer: str, request_id: str = '', note: str = '', timeout_s: float = 5.0):
        """Answer a help request (done | skip | abort); the HelpResponse or None on timeout."""
        if not self._help.wait_for_service(timeout_sec=timeout_s):
            return None
        req = HelpResponse.Request(request_id=request_id, answer=answer, note=note)
        return self._wait(self._help.call_async(req), timeout_s)

    # -- the ExecuteRecipe action ---------------------------------------------------------------
    def execute(self, recipe_text: str, recipe_id: str = '', timeout_s: float = 30.0) -> bool:
        """Send an ExecuteRecipe goal; True when accepted."""
        self._task = TaskState()
        if not self._action.wait_for_server(timeout_sec=timeout_s):
            self._task.error = '/bakebot/execute_recipe is not available'
            self._task.done = True
            return False
        goal = ExecuteRecipe.Goal(recipe_text=recipe_text, recipe_id=recipe_id)
        handle = self._wait(self._action.send_goal_async(goal, feedback_callback=self._on_feedback), timeout_s)
        if handle is None or not handle.accepted:
            self._task.error = 'goal rejected' if handle is not None else 'no answer to the goal'
            self._task.done = True
            return False
        self._goal_handle = handle
        self._task.accepted = True
        handle.get_result_async().add_done_callback(self._on_result)
        return True

    def _on_feedback(self, msg) -> None:
        with self._lock:
            self._task.feedback.append(msg.feedback)

    def _on_result(self, future) -> None:
        res = future.result()
        with self._lock:
            self._task.result = res.result
            self._task.status = res.status
            self._task.done = True

    def is_task_complete(self) -> bool:
        """True when the goal has ended (or never started)."""
        return self._task.done

    def get_feedback(self):
        """The latest feedback, or None."""
        with self._lock:
            return self._task.feedback[-1] if self._task.feedback else None

    def all_feedback(self) -> list:
        """Every feedback message of the current goal."""
        with self._lock:
            return list(self._task.feedback)

    def get_result(self):
        """The ExecuteRecipe result once complete, else None."""
        return self._task.result

    @property
    def error(self) -> str:
        """Why a goal could not be sent."""
        return self._task.error

    def cancel(self, timeout_s: float = 10.0) -> bool:
        """Ask the executive to cancel the current goal."""
        if self._goal_handle is None:
            return False
        return self._wait(self._goal_handle.cancel_goal_async(), timeout_s) is not None

    def wait_for_result(self, timeout_s: float) -> bool:
        """Block until the goal completes or the timeout passes."""
        deadline = time.monotonic() + timeout_s
        while not self._task.done and time.monotonic() < deadline:
            time.sleep(0.05)
        return self._task.done

    def close(self) -> None:
        """Stop the background executor and destroy the node."""
        self._running = False
        self._thread.join(timeout=2.0)
        try:
            self._exec.shutdown(timeout_sec=1.0)
        except Exception:  # noqa: BLE001
            pass
        self.node.destroy_node()
        if self._own_context:
            rclpy.try_shutdown()
