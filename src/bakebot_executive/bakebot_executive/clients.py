"""The executive's ROS clients: the ports of ``ports.py`` over DDS (nav2-commander style).

- ``RosParserClient`` (ParserPort) over /recipe/parse
- ``RosReasonerClient`` (ReasonerPort) over /akg/resolve_action
- ``RosBridgeClient`` (BridgePort) over /pr2/world_state and /pr2/run_primitive, watching liveness

rclpy is imported lazily; each client takes an existing node (spun by a MultiThreadedExecutor
elsewhere) and waits on futures with deadlines. The result types live in ``ports``, the message
conversions in ``convert``, the test fakes in the package's test folder.
"""
from __future__ import annotations

from dataclasses import dataclass
import threading
import time
from typing import Any, Callable, Sequence

from .convert import param_from_msg, param_to_msg, parsed_from_msg, world_from_msg
from .ports import (BRIDGE_SILENT, CallStatus, ParseOutcome, PrimitiveResult, PrimitiveStatus,  # noqa: F401
                    Resolution, outcome_status)
from .primitives import MotionPrimitive, WorldView
from .settings import param


@dataclass(frozen=True)
class ClientTimeouts:
    """Deadlines of the clients (s)."""

    server_wait_s: float = param(2.0, 's to wait for a service/action server before calling it unavailable',
                                 (0.0, 60.0))
    service_call_s: float = param(5.0, 's for a service answer (resolve, world state)', (0.1, 600.0),
                                  name='service_timeout_s')
    parse_call_s: float = param(30.0, 's for a /recipe/parse answer', (0.1, 600.0), name='parse_timeout_s')
    primitive_timeout_s: float = param(600.0, 's for one /pr2/run_primitive result', (1.0, 86400.0))
    liveness_timeout_s: float = param(3.0, 's of heartbeat silence after which the bridge counts as lost',
                                      (0.1, 60.0), name='bridge_liveness_timeout_s')
    cancel_wait_s: float = param(1.5, 's to wait for the bridge to confirm a canceled goal (at most twice, so a '
                                      "stop fits launch's 5 s)", (0.1, 60.0), name='cancel_timeout_s')
    poll_period_s: float = 0.1
    #: s a running goal is kept while the heartbeat is silent but no other bridge took over (a busy bridge
    #: that stopped publishing, not a dead one: a dead one's respawn shows first, as a new heartbeat publisher)
    stall_timeout_s: float = 20.0


# ------------------------------------------------------------------------------------------
# Waiting on rclpy futures from a worker thread (the node is spun elsewhere)
# ------------------------------------------------------------------------------------------

def _wait_future(future: Any, timeout_s: float, cancel: threading.Event | None = None,
                 poll_s: float = 0.1, alive: Callable[[], str] | None = None) -> str:
    """Wait for future: '' when done, else 'timeout', 'canceled' or the reason alive() returned."""
    done = threading.Event()
    future.add_done_callback(lambda _f: done.set())
    deadline = time.monotonic() + timeout_s
    while not done.is_set() and not future.done():
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            return 'timeout'
        if done.wait(min(poll_s, remaining)):
            break
        if cancel is not None and cancel.is_set():
            return 'canceled'
        if alive is not None:
            why = alive()
            if why:
                return why
    return ''


def _wait_server(is_ready: Callable[[], bool], timeout_s: float, poll_s: float = 0.05) -> bool:
    deadline = time.monotonic() + timeout_s
    while True:
        if is_ready():
            return True
        if time.monotonic() >= deadline:
            return False
        time.sleep(poll_s)


class RosParserClient:
    """Facade over the /recipe/parse service."""

    def __init__(self, node: Any, timeouts: ClientTimeouts, callback_group: Any = None,
                 service: str = '/recipe/parse') -> None:
        """Create the client (no waiting)."""
        from bakebot_interfaces.srv import ParseRecipe
        self._srv_type = ParseRecipe
        self._t = timeouts
        self.name = service
        self._client = node.create_client(ParseRecipe, service, callback_group=callback_group)

    def available(self) -> bool:
        """True when the service is up."""
        return self._client.service_is_ready()

    def parse(self, text: str, recipe_id: str = '', ingredients: Sequence[str] = ()) -> ParseOutcome:
        """Parse text; UNAVAILABLE when the parser is missing or slow."""
        if not _wait_server(self._client.service_is_ready, self._t.server_wait_s):
            return ParseOutcome(CallStatus.UNAVAILABLE, error=f'service {self.name} not available')
        req = self._srv_type.Request(text=text, recipe_id=recipe_id, ingredients=list(ingredients))
        future = self._client.call_async(req)
        why = _wait_future(future, self._t.parse_call_s, poll_s=self._t.poll_period_s)
        if why:
            return ParseOutcome(CallStatus.UNAVAILABLE, error=f'{self.name}: no answer ({why})')
        recipe = parsed_from_msg(future.result().recipe)
        if not recipe.get('ok', False):
            return ParseOutcome(CallStatus.ERROR, recipe, recipe.get('error') or 'parser refused the text')
        return ParseOutcome(CallStatus.OK, recipe)


class RosReasonerClient:
    """Facade over /akg/resolve_action."""

    def __init__(self, node: Any, timeouts: ClientTimeouts, callback_group: Any = None,
                 service: str = '/akg/resolve_action') -> None:
        """Create the client (no waiting)."""
        from bakebot_interfaces.srv import ResolveAction
        self._srv_type = ResolveAction
        self._t = timeouts
        self.name = service
        self._client = node.create_client(ResolveAction, service, callback_group=callback_group)

    def available(self) -> bool:
        """True when the service is up."""
        return self._client.service_is_ready()

    def resolve(self, verb: str, obj: str = '', context: str = '') -> Resolution:
        """Resolve a verb; UNAVAILABLE instead of hanging."""
        if not _wait_server(self._client.service_is_ready, self._t.server_wait_s):
            return Resolution(CallStatus.UNAVAILABLE, verb=verb, error=f'service {self.name} not available')
        future = self._client.call_async(self._srv_type.Request(verb=verb, object=obj, context=context))
        why = _wait_future(future, self._t.service_call_s, poll_s=self._t.poll_period_s)
        if why:
            return Resolution(CallStatus.UNAVAILABLE, verb=verb, error=f'{self.name}: no answer ({why})')
        r = future.result()
        if not r.ok:
            return Resolution(CallStatus.ERROR, verb=r.verb or verb, match_kind='none', error=r.error)
        return Resolution(CallStatus.OK, r.verb or verb, r.action_core, r.action_group, r.match_kind or 'none',
                          float(r.score), tuple(param_from_msg(p) for p in r.parameters),
                          tuple(r.prior_tasks), r.explanation, non_action=r.non_action)


class RosBridgeClient:
    """Facade over /pr2/run_primitive and /pr2/world_state, watching the bridge's liveness.

    Liveness: the action server must stay discovered, and, once the bridge has been seen
    publishing its heartbeat topic (/joint_states, >= 50 Hz), the heartbeat must not pause for
    more than liveness_timeout_s. A SIGKILLed bridge is thus noticed in about liveness_timeout_s
    (DDS discovery alone can take the 20 s lease duration).
    """

    def __init__(self, node: Any, timeouts: ClientTimeouts, callback_group: Any = None,
                 action: str = '/pr2/run_primitive', world_service: str = '/pr2/world_state',
                 heartbeat_topic: str = '/joint_states') -> None:
        """Create clients and the heartbeat subscription (no waiting)."""
        from rclpy.action import ActionClient
        from rclpy.qos import qos_profile_sensor_data
        from bakebot_interfaces.action import RunPrimitive
        from bakebot_interfaces.srv import WorldState
        self._t = timeouts
        self._action_type = RunPrimitive
        self._srv_type = WorldState
        self.action_name = action
        self.world_name = world_service
        self._action = ActionClient(node, RunPrimitive, action, callback_group=callback_group)
        self._world = node.create_client(WorldState, world_service, callback_group=callback_group)
        self._last_beat: float | None = None
        self._node = node
        self._instance_checked = (0.0, frozenset())
        self._told_silent = False
        self.heartbeat_topic = heartbeat_topic
        if heartbeat_topic:
            from sensor_msgs.msg import JointState
            node.create_subscription(JointState, heartbeat_topic, self._beat, qos_profile_sensor_data,
                                     callback_group=callback_group)

    def _beat(self, _msg: Any) -> None:
        self._last_beat = time.monotonic()

    def heartbeat_age(self) -> float | None:
        """Seconds since the last heartbeat, None when never seen."""
        return None if self._last_beat is None else time.monotonic() - self._last_beat

    def bridge_instance(self) -> frozenset:
        """Identity of the bridge process: the GIDs of its heartbeat publishers (re-read at most every 0.5 s)."""
        checked_at, gids = self._instance_checked
        if self.heartbeat_topic and time.monotonic() - checked_at > 0.5:
            try:
                infos = self._node.get_publishers_info_by_topic(self.heartbeat_topic)
                gids = frozenset(bytes(i.endpoint_gid) for i in infos)
            except Exception:  # noqa: BLE001 - graph queries can fail during shutdown
                gids = frozenset()
            self._instance_checked = (time.monotonic(), gids)
        return gids

    def why_lost(self, instance: frozenset, on_silent: Callable[[str], None] | None = None) -> str:
        """'' while the bridge that took a goal is alive; else why the goal is lost (dead or restarted).

        A silent heartbeat alone does not lose the goal before stall_timeout_s: the bridge may be busy
        (on_silent hears why, once per silence); a restart or a vanished action server loses it at once.
        """
        # a dead bridge's endpoints stay in the graph until its DDS lease ends (~20 s), so a restart shows as a
        # new heartbeat publisher next to the old one
        current = self.bridge_instance()
        if instance and current - instance:
            return f'the bridge restarted (a new process publishes {self.heartbeat_topic}); its goal is lost'
        why = self.why_unavailable()
        age = self.heartbeat_age()
        if why and self._action.server_is_ready() and age is not None and age <= self._t.stall_timeout_s:
            if on_silent is not None and not self._told_silent:
                self._told_silent = True
                on_silent(why)
            return ''
        if not why:
            self._told_silent = False
        return why

    def why_unavailable(self) -> str:
        """'' when the bridge looks alive, else the reason."""
        if not self._action.server_is_ready():
            return f'action server {self.action_name} not available'
        age = self.heartbeat_age()
        if age is not None and age > self._t.liveness_timeout_s:
            return f'bridge heartbeat {self.heartbeat_topic} silent for {age:.1f} s'
        return ''

    def available(self) -> bool:
        """True when the action server and the world-state service are up and the heartbeat is fresh."""
        return not self.why_unavailable() and self._world.service_is_ready()

    def world_state(self) -> WorldView:
        """Read /pr2/world_state; ok=False with the reason instead of hanging."""
        if not _wait_server(self._world.service_is_ready, self._t.server_wait_s):
            return WorldView(status=CallStatus.UNAVAILABLE, error=f'service {self.world_name} not available')
        future = self._world.call_async(self._srv_type.Request())
        why = _wait_future(future, self._t.service_call_s, poll_s=self._t.poll_period_s, alive=self.why_unavailable)
        if why:
            return WorldView(status=CallStatus.UNAVAILABLE, error=f'{self.world_name}: no answer ({why})')
        return world_from_msg(future.result())

    def run_primitive(self, goal: MotionPrimitive, cancel: threading.Event | None = None,
                      on_feedback: Callable[[int, int, str, str], None] | None = None) -> PrimitiveResult:
        """Send one goal and wait for its result, the bridge's death, a timeout or a cancel."""
        t0 = time.monotonic()
        if not _wait_server(self._action.server_is_ready, self._t.server_wait_s):
            return PrimitiveResult(PrimitiveStatus.UNAVAILABLE, f'action server {self.action_name} not available',
                                   elapsed_s=time.monotonic() - t0)
        msg = self._action_type.Goal(primitive=goal.primitive, target=goal.target, destination=goal.destination,
                                     parameters=[param_to_msg(p) for p in goal.parameters])

        def fb(fmsg: Any) -> None:
            if on_feedback is not None:
                f = fmsg.feedback
                on_feedback(int(f.motion_index), int(f.motion_total), f.motion, f.detail)

        send = self._action.send_goal_async(msg, feedback_callback=fb)
        why = _wait_future(send, self._t.service_call_s, cancel, self._t.poll_period_s, self.why_unavailable)
        if why == 'canceled':
            send.add_done_callback(lambda f: f.result() and f.result().cancel_goal_async())
            return PrimitiveResult(PrimitiveStatus.CANCELED, 'canceled before the bridge accepted',
                                   elapsed_s=time.monotonic() - t0)
        if why:
            return PrimitiveResult(PrimitiveStatus.UNAVAILABLE, f'bridge did not accept the goal: {why}',
                                   elapsed_s=time.monotonic() - t0)
        handle = send.result()
        if handle is None or not handle.accepted:
            return PrimitiveResult(PrimitiveStatus.REJECTED, 'bridge rejected the goal',
                                   elapsed_s=time.monotonic() - t0)
        res_future = handle.get_result_async()
        instance = self.bridge_instance()
        self._told_silent = False

        def silent(why: str) -> None:
            if on_feedback is not None:
                on_feedback(-1, 0, BRIDGE_SILENT, why)
        why = _wait_future(res_future, self._t.primitive_timeout_s, cancel, self._t.poll_period_s,
                           lambda: self.why_lost(instance, silent))
        if why == 'canceled':
            cf = handle.cancel_goal_async()
            _wait_future(cf, self._t.cancel_wait_s, poll_s=self._t.poll_period_s)
            _wait_future(res_future, self._t.cancel_wait_s, poll_s=self._t.poll_period_s,
                         alive=self.why_unavailable)
            return PrimitiveResult(PrimitiveStatus.CANCELED, 'canceled: bridge goal canceled',
                                   elapsed_s=time.monotonic() - t0)
        if why == 'timeout':
            handle.cancel_goal_async()
            return PrimitiveResult(PrimitiveStatus.TIMEOUT,
                                   f'no result within {self._t.primitive_timeout_s:.0f} s',
                                   elapsed_s=time.monotonic() - t0)
        if why:
            handle.cancel_goal_async()
            return PrimitiveResult(PrimitiveStatus.UNAVAILABLE, f'bridge lost mid-primitive: {why}',
                                   elapsed_s=time.monotonic() - t0)
        wrapped = res_future.result()
        r = wrapped.result
        from action_msgs.msg import GoalStatus
        elapsed = time.monotonic() - t0
        if wrapped.status == GoalStatus.STATUS_CANCELED:
            return PrimitiveResult(PrimitiveStatus.CANCELED, r.failure_reason or 'canceled', r.detail,
                                   float(r.sim_duration_s), int(r.motion_steps_done), elapsed)
        status = outcome_status(r.outcome)
        if status is PrimitiveStatus.SUCCEEDED:
            return PrimitiveResult(status, '', r.detail, float(r.sim_duration_s), int(r.motion_steps_done), elapsed)
        reason = r.failure_reason or f'bridge reported {r.outcome or "no outcome"}'
        if r.outcome and status is PrimitiveStatus.FAILED and r.outcome != PrimitiveStatus.FAILED.value:
            reason = f'{reason} (unknown outcome {r.outcome!r})'
        return PrimitiveResult(status, reason, r.detail, float(r.sim_duration_s), int(r.motion_steps_done), elapsed)
