"""The executive's recipe queue: one recipe runs, up to ``limit`` wait behind it.

Policy: action goals go before queued /recipe/parsed recipes and, when the queue is full, take the
place of the newest queued topic recipe (which is then refused: the caller is told which one).
Thread-safe, no rclpy.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field
import threading
from typing import Any

from .executor import RunReport
from .pipeline import RecipeJob


@dataclass
class Entry:
    """A queued recipe and how to report back (goal: the action goal handle, None for topic recipes)."""

    job: RecipeJob
    goal: Any = None
    done: threading.Event = field(default_factory=threading.Event)
    report: RunReport | None = None

    @property
    def is_goal(self) -> bool:
        """True for an action goal (it has a client waiting for its result)."""
        return self.goal is not None

    def finish(self, report: RunReport) -> None:
        """Set the report and wake the waiter."""
        self.report = report
        self.done.set()


class RecipeQueue:
    """The running recipe and the ones waiting behind it."""

    def __init__(self, limit: int) -> None:
        """limit: recipes that may wait behind the running one."""
        self.limit = int(limit)
        self._cv = threading.Condition()
        self._waiting: deque[Entry] = deque()
        self._current: Entry | None = None
        self._closed = False

    @property
    def current(self) -> Entry | None:
        """The running recipe."""
        return self._current

    @property
    def depth(self) -> int:
        """Recipes waiting (the running one not counted)."""
        return len(self._waiting)

    @property
    def closed(self) -> bool:
        """True once close() was called."""
        return self._closed

    def _full(self) -> bool:
        pending = len(self._waiting)
        busy = self._current is not None or pending > 0
        waiting = pending if self._current is not None else max(pending - 1, 0)
        return busy and waiting >= self.limit

    def _evictable(self) -> Entry | None:
        topic = [e for e in self._waiting if not e.is_goal]
        return topic[-1] if topic else None

    def would_accept(self, is_goal: bool) -> bool:
        """Whether offer() would take a recipe of that kind now."""
        with self._cv:
            return not self._closed and (not self._full() or (is_goal and self._evictable() is not None))

    def offer(self, entry: Entry, force: bool = False) -> tuple[str, Entry | None]:
        """('', displaced entry or None) when queued, else (why not, None). force: no limit (a resumed
        recipe was accepted before)."""
        with self._cv:
            if self._closed:
                return 'the executive is shutting down', None
            evicted = None
            if self._full() and not force:
                evicted = self._evictable() if entry.is_goal else None
                if evicted is None:
                    running = (self._current or self._waiting[0]).job.recipe_id
                    return f'queue full ({self.limit} waiting behind {running})', None
                self._waiting.remove(evicted)
            if entry.is_goal:
                pos = next((i for i, e in enumerate(self._waiting) if not e.is_goal), len(self._waiting))
                self._waiting.insert(pos, entry)
            else:
                self._waiting.append(entry)
            self._cv.notify_all()
            return '', evicted

    def take(self, timeout_s: float = 0.5) -> Entry | None:
        """The next recipe, now the running one; None after timeout_s or once closed."""
        with self._cv:
            if not self._waiting and not self._closed:
                self._cv.wait(timeout_s)
            if self._closed or not self._waiting:
                return None
            self._current = self._waiting.popleft()
            return self._current

    def done(self, entry: Entry) -> None:
        """The running recipe ended."""
        with self._cv:
            if self._current is entry:
                self._current = None
            self._cv.notify_all()

    def withdraw(self, entry: Entry) -> bool:
        """Take a recipe that never started out of the queue (True when it was waiting)."""
        with self._cv:
            if entry in self._waiting:
                self._waiting.remove(entry)
                return True
            return False

    def close(self) -> tuple[list[Entry], Entry | None]:
        """Accept nothing more; returns (the waiting recipes, now removed, and the running one)."""
        with self._cv:
            self._closed = True
            waiting = list(self._waiting)
            self._waiting.clear()
            self._cv.notify_all()
            return waiting, self._current
