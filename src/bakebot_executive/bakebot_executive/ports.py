"""Ports of the executive: what it needs from the parser, the reasoner, the bridge and a person.

Plain types and ``typing.Protocol``s, no rclpy. The ROS clients (``clients.py``) implement them over
DDS; the tests' fakes (``test/fakes.py``) implement them in memory. Every call returns a value and
never hangs: a missing server is a status (``UNAVAILABLE``), never an exception or a text to parse.
"""
from __future__ import annotations

from dataclasses import dataclass, field
import enum
import threading
from typing import TYPE_CHECKING, Any, Callable, Mapping, Protocol, Sequence

if TYPE_CHECKING:  # annotations only: primitives imports CallStatus from here
    from .help import HelpAnswer
    from .primitives import MotionPrimitive, Param, WorldView


class CallStatus(enum.Enum):
    """How a call to another node ended."""

    OK = 'ok'
    ERROR = 'error'              # the other node answered with an error
    UNAVAILABLE = 'unavailable'  # no server, or no answer within the deadline


@dataclass(frozen=True)
class Resolution:
    """What /akg/resolve_action said about one verb."""

    status: CallStatus
    verb: str = ''
    action_core: str = ''
    action_group: str = ''
    match_kind: str = 'none'
    score: float = 0.0
    parameters: tuple[Param, ...] = ()
    prior_tasks: tuple[str, ...] = ()
    explanation: str = ''
    error: str = ''
    non_action: str = ''     # the AKG's class of a verb that is no robot action ('Waiting'), else ''

    @property
    def matched(self) -> bool:
        """True when the AKG knows an action core for the verb."""
        return self.status is CallStatus.OK and self.match_kind != 'none' and bool(self.action_core)

    @classmethod
    def of_reasoner(cls, x: Any, verb: str = '') -> 'Resolution':
        """The Resolution of an in-process ``akg_reasoner.Resolution`` (what the service would answer)."""
        from .primitives import Param
        if not x.ok:
            return cls(CallStatus.ERROR, verb or x.verb, error=x.error)
        params = tuple(Param(p.name, str(p.value), p.numeric, p.unit, p.source) for p in x.parameters)
        return cls(CallStatus.OK, x.verb, x.action_core, x.action_group, x.match_kind, float(x.score),
                   params, tuple(x.prior_tasks), x.explanation, non_action=x.non_action)


@dataclass(frozen=True)
class ParseOutcome:
    """The parser's answer: a ParsedRecipe as a dict (same field names as the message)."""

    status: CallStatus
    recipe: Mapping[str, Any] = field(default_factory=dict)
    error: str = ''


class PrimitiveStatus(enum.Enum):
    """How one /pr2/run_primitive goal ended.

    The first five are the bridge's RunPrimitive.Result outcomes (same strings); REJECTED and TIMEOUT
    are the client's own.
    """

    SUCCEEDED = 'succeeded'
    FAILED = 'failed'            # the bridge tried and failed (replan)
    UNSUPPORTED = 'unsupported'  # the bridge has no such primitive (ask a human)
    REJECTED = 'rejected'        # the bridge refused the goal
    UNAVAILABLE = 'unavailable'  # no bridge, or it vanished mid-primitive (pause, resume when back)
    TIMEOUT = 'timeout'          # no result within primitive_timeout_s
    CANCELED = 'canceled'


@dataclass(frozen=True)
class PrimitiveResult:
    """Result of one bridge goal."""

    status: PrimitiveStatus
    reason: str = ''
    detail: str = ''
    sim_duration_s: float = 0.0
    motion_steps_done: int = 0
    elapsed_s: float = 0.0

    @property
    def ok(self) -> bool:
        """True on success."""
        return self.status is PrimitiveStatus.SUCCEEDED


_BRIDGE_OUTCOMES = ('succeeded', 'failed', 'unsupported', 'canceled', 'unavailable')  # RunPrimitive.Result


def outcome_status(outcome: str) -> PrimitiveStatus:
    """RunPrimitive.Result.outcome -> PrimitiveStatus (an empty or unknown outcome counts as FAILED)."""
    return PrimitiveStatus(outcome) if outcome in _BRIDGE_OUTCOMES else PrimitiveStatus.FAILED


FeedbackSink = Callable[[int, int, str, str], None]   # (motion index, motion total, motion, detail)
#: The motion name of a feedback that is no motion: the bridge running the goal went silent (detail: why).
#: The goal is kept; it is lost only when another bridge takes over or the silence lasts.
BRIDGE_SILENT = '(bridge silent)'


class ParserPort(Protocol):
    """/recipe/parse."""

    def available(self) -> bool: ...

    def parse(self, text: str, recipe_id: str = '', ingredients: Sequence[str] = ()) -> ParseOutcome: ...


class ReasonerPort(Protocol):
    """/akg/resolve_action."""

    def available(self) -> bool: ...

    def resolve(self, verb: str, obj: str = '', context: str = '') -> Resolution: ...


class BridgePort(Protocol):
    """/pr2/world_state and /pr2/run_primitive."""

    def available(self) -> bool: ...

    def world_state(self) -> WorldView: ...

    def run_primitive(self, goal: MotionPrimitive, cancel: threading.Event | None = None,
                      on_feedback: FeedbackSink | None = None) -> PrimitiveResult: ...


class HelpPort(Protocol):
    """A person (HelpDesk: /bakebot/help_request and /bakebot/help_response)."""

    def ask(self, recipe_id: str, step_index: int, sentence: str, verb: str, instruction: str, reason: str,
            cancel: threading.Event | None = None) -> HelpAnswer: ...


class InferencerPort(Protocol):
    """Plan inference (``inference.PlanInferencer``)."""

    def infer(self, parsed: Any, core_of: Callable[..., Any] | None = None) -> Any: ...
