"""The user-interaction state's core: ask a person, speak the question, wait for done/skip/abort.

Pure Python (threads only): the node injects ``publish`` (-> /bakebot/help_request) and routes the
/bakebot/help_response service to :meth:`HelpDesk.respond`.
"""
from __future__ import annotations

from dataclasses import dataclass
import threading
import time
from typing import Callable
import uuid

from .speech import Speaker, SpeechResult

ANSWERS = ('done', 'skip', 'abort')


@dataclass(frozen=True)
class HelpQuestion:
    """One request for a person (mirrors bakebot_interfaces/HelpRequest)."""

    request_id: str
    recipe_id: str
    step_index: int
    sentence: str
    verb: str
    question: str
    reason: str
    timeout_s: float


@dataclass(frozen=True)
class HelpAnswer:
    """How a help request ended."""

    answer: str            # done | skip | abort | canceled
    note: str = ''
    timed_out: bool = False
    waited_s: float = 0.0
    speech: SpeechResult | None = None


def compose_question(sentence: str, instruction: str, reason: str) -> str:
    """The text shown and spoken."""
    what = (instruction or sentence or 'this step').strip().rstrip('.')
    why = f' ({reason})' if reason else ''
    return f'I need your help: please {what[:1].lower() + what[1:]}. I cannot do it myself{why}. ' \
           f'Answer done, skip or abort.'


class HelpDesk:
    """One pending help request at a time; thread-safe."""

    def __init__(self, publish: Callable[[HelpQuestion], None], speaker: Speaker | None = None,
                 timeout_s: float = 120.0, default_answer: str = 'skip',
                 warn: Callable[[str], None] | None = None) -> None:
        """timeout_s <= 0 waits until an answer or a cancel; default_answer applies on timeout."""
        if default_answer not in ANSWERS:
            raise ValueError(f'default answer must be one of {ANSWERS}, not {default_answer!r}')
        self._publish = publish
        self._speaker = speaker
        self.timeout_s = float(timeout_s)
        self.default_answer = default_answer
        self._warn = warn or (lambda _m: None)
        self._cond = threading.Condition()
        self._pending: HelpQuestion | None = None
        self._answer: tuple[str, str] | None = None

    @property
    def pending(self) -> HelpQuestion | None:
        """The open request, if any."""
        with self._cond:
            return self._pending

    def ask(self, recipe_id: str, step_index: int, sentence: str, verb: str, instruction: str, reason: str,
            cancel: threading.Event | None = None) -> HelpAnswer:
        """Publish and speak a request, then wait for an answer, the timeout or a cancel."""
        q = HelpQuestion(uuid.uuid4().hex[:12], recipe_id, int(step_index), sentence, verb,
                         compose_question(sentence, instruction, reason), reason, self.timeout_s)
        with self._cond:
            self._pending, self._answer = q, None
        try:
            self._publish(q)
        except Exception as exc:  # noqa: BLE001 - a publishing problem must not fail the step
            self._warn(f'help request not published: {exc}')
        speech = None
        if self._speaker is not None:
            speech = self._speaker.say(q.question, name=f'{recipe_id}_step{step_index}_{q.request_id}')
            if speech.warning:
                self._warn(speech.warning)
        t0 = time.monotonic()
        deadline = t0 + self.timeout_s if self.timeout_s > 0 else None
        with self._cond:
            try:
                while self._answer is None:
                    if cancel is not None and cancel.is_set():
                        return HelpAnswer('canceled', 'recipe canceled', False, time.monotonic() - t0, speech)
                    wait = 0.1 if deadline is None else min(0.1, deadline - time.monotonic())
                    if wait <= 0:
                        return HelpAnswer(self.default_answer, f'no answer within {self.timeout_s:g} s', True,
                                          time.monotonic() - t0, speech)
                    self._cond.wait(wait)
                answer, note = self._answer
                return HelpAnswer(answer, note, False, time.monotonic() - t0, speech)
            finally:
                self._pending = None

    def respond(self, request_id: str, answer: str, note: str = '') -> tuple[bool, str]:
        """Answer the pending request ('' = whichever is pending); returns (accepted, message)."""
        answer = (answer or '').strip().lower()
        if answer not in ANSWERS:
            return False, f"answer must be one of {', '.join(ANSWERS)}, not {answer!r}"
        with self._cond:
            if self._pending is None:
                return False, 'no help request is pending'
            if request_id and request_id != self._pending.request_id:
                return False, f'request {request_id!r} is not pending (pending: {self._pending.request_id})'
            if self._answer is not None:
                return False, 'request already answered'
            self._answer = (answer, note)
            self._cond.notify_all()
            return True, f'{answer} accepted for step {self._pending.step_index}'
