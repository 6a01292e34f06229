"""The parser node's text intake: a bounded queue between DDS and the parsing thread, with counts.

Why: a flood of /recipe/text used to overflow the DDS reader history, and texts vanished without a word. Here the
subscription only hands texts to :class:`TextIntake` (fast, never blocks), one worker thread parses them, and a
text that finds the queue full is dropped *and counted* (the node answers it with an error). Every text is in
exactly one bucket: ``received == parsed + refused + dropped + queued + in_progress``.
Plain Python, no ROS.
"""
from __future__ import annotations

import threading
import time
from collections import deque
from dataclasses import dataclass, field
from typing import Any


@dataclass
class IntakeCounts:
    """What happened to the texts received so far."""

    received: int = 0
    parsed: int = 0       # answered with ok=true
    refused: int = 0      # answered with ok=false by the parser (limits, bad input, parser error)
    dropped: int = 0      # answered with ok=false because the queue was full (never parsed)
    queued: int = 0
    in_progress: int = 0
    lost_in_transport: int = 0   # DDS reported samples lost before they reached the node
    last_error: str = ''
    last_error_time: float = 0.0

    def balanced(self) -> bool:
        """True when every received text is in exactly one bucket."""
        return self.received == self.parsed + self.refused + self.dropped + self.queued + self.in_progress


@dataclass
class _Item:
    payload: Any
    received_at: float = field(default_factory=time.monotonic)


class TextIntake:
    """Bounded FIFO of texts waiting for the parser; thread-safe."""

    def __init__(self, max_queued: int) -> None:
        if max_queued < 1:
            raise ValueError(f'max_queued must be at least 1, got {max_queued}')
        self.max_queued = int(max_queued)
        self._queue: deque[_Item] = deque()
        self._cv = threading.Condition()
        self._counts = IntakeCounts()
        self._closed = False

    def offer(self, payload: Any) -> bool:
        """Queue a text; False (and counted as dropped) when the queue is full or the intake is closed."""
        with self._cv:
            self._counts.received += 1
            if self._closed or len(self._queue) >= self.max_queued:
                self._counts.dropped += 1
                why = 'shutting down' if self._closed else f'queue full ({self.max_queued} texts waiting)'
                self._note_error(f'dropped: {why}')
                return False
            self._queue.append(_Item(payload))
            self._counts.queued = len(self._queue)
            self._cv.notify()
            return True

    def take(self, timeout_s: float | None = None) -> Any | None:
        """The oldest queued text (now in progress), or None on timeout or after close."""
        with self._cv:
            if not self._cv.wait_for(lambda: self._queue or self._closed, timeout=timeout_s) or not self._queue:
                return None
            item = self._queue.popleft()
            self._counts.queued = len(self._queue)
            self._counts.in_progress += 1
            return item.payload

    def finish(self, ok: bool, error: str = '') -> None:
        """Account for the text taken last: parsed (ok) or refused (with the parser's error)."""
        with self._cv:
            self._counts.in_progress -= 1
            if ok:
                self._counts.parsed += 1
            else:
                self._counts.refused += 1
                self._note_error(error)

    def note_transport_loss(self, count: int) -> None:
        """DDS said `count` samples were lost before the node got them (counted apart: they were never received)."""
        with self._cv:
            self._counts.lost_in_transport += int(count)
            self._note_error(f'{count} texts lost in transport (DDS)')

    def close(self) -> list[Any]:
        """Stop accepting texts; return the ones still queued (the caller answers them as dropped)."""
        with self._cv:
            self._closed = True
            left = [item.payload for item in self._queue]
            self._queue.clear()
            self._counts.dropped += len(left)
            self._counts.queued = 0
            if left:
                self._note_error(f'dropped: shutting down with {len(left)} texts queued')
            self._cv.notify_all()
            return left

    @property
    def closed(self) -> bool:
        """True after :meth:`close`."""
        return self._closed

    def counts(self) -> IntakeCounts:
        """A consistent copy of the counts."""
        with self._cv:
            return IntakeCounts(**vars(self._counts))

    def _note_error(self, error: str) -> None:
        self._counts.last_error = error[:300]
        self._counts.last_error_time = time.time()


def diagnostic_values(counts: IntakeCounts, **extra: Any) -> list[tuple[str, str]]:
    """Key/value pairs for a diagnostic_msgs/DiagnosticStatus (all values as strings, as the message wants)."""
    values = [('received', counts.received), ('parsed', counts.parsed), ('refused', counts.refused),
              ('dropped', counts.dropped), ('queue_depth', counts.queued), ('in_progress', counts.in_progress),
              ('lost_in_transport', counts.lost_in_transport), ('last_error', counts.last_error)]
    values += list(extra.items())
    return [(key, str(value)) for key, value in values]
