"""What the bridge reports on /diagnostics: goal counts, the last error and the real-time factor.

Plain Python (no ROS): the node feeds it and publishes ``values()`` with the graph's helper
(``recipe_parser.diagnostics.diagnostic_array``, the one the parser and the recorder use).

The real-time factor is measured as ``pr2-bench rtf`` does (plan_bench.run_recipe): simulated time over wall
time, once over the last ``window_s`` of wall time (idle time included: nothing is stepped between goals) and
once over the motion phases only, i.e. the primitives' time minus the clock jumps of waits
(``World.advance_clock``: baking, cooling, preheating), which run thousands of times faster than real time.
"""
from __future__ import annotations

import threading
import time
from collections import deque
from typing import Callable

OK, WARN = 0, 1   # diagnostic_msgs/DiagnosticStatus levels


class BridgeDiagnostics:
    """Counts of /pr2/run_primitive goals and the real-time factors; every method is thread-safe."""

    def __init__(self, sim_time: Callable[[], float], window_s: float = 10.0,
                 clock: Callable[[], float] = time.monotonic):
        self._sim_time = sim_time
        self._clock = clock
        self.window_s = float(window_s)
        self._lock = threading.Lock()
        self.received = self.done = self.refused = self.failed = self.canceled = 0
        self.last_error = ''
        self.running = ''
        self._samples: deque[tuple[float, float]] = deque()   # (wall, sim), one per sample()
        self._goal_start: tuple[float, float, float, float] | None = None   # wall, sim, wait wall, wait sim
        self.wait_wall_s = self.wait_sim_s = 0.0     # advance_clock totals
        self.motion_wall_s = self.motion_sim_s = 0.0  # primitive time minus the waits inside it
        self.last_motion_rtf: float | None = None
        self._last_failed = False

    # -- goals --------------------------------------------------------------------------------
    def goal_received(self) -> None:
        with self._lock:
            self.received += 1

    def goal_refused(self, primitive: str, reason: str) -> None:
        with self._lock:
            self.refused += 1
            self.last_error = f'{primitive} refused: {reason}'
            self._last_failed = True

    def goal_started(self, primitive: str) -> None:
        with self._lock:
            self.running = primitive
            self._goal_start = (self._clock(), self._sim_time(), self.wait_wall_s, self.wait_sim_s)

    def goal_ended(self, primitive: str, outcome: str, reason: str = '') -> None:
        """outcome: 'succeeded' | 'canceled' | anything else (a failure, `reason` kept as the last error)."""
        with self._lock:
            self.running = ''
            self._last_failed = outcome not in ('succeeded', 'canceled')
            if outcome == 'succeeded':
                self.done += 1
            elif outcome == 'canceled':
                self.canceled += 1
            else:
                self.failed += 1
                self.last_error = f'{primitive} {outcome}: {reason}'
            if self._goal_start is not None:
                w0, s0, ww0, ws0 = self._goal_start
                wall = self._clock() - w0 - (self.wait_wall_s - ww0)
                sim = self._sim_time() - s0 - (self.wait_sim_s - ws0)
                self._goal_start = None
                if wall > 0 and sim > 0:     # a goal without motion (or a clock reset) is no motion phase
                    self.motion_wall_s += wall
                    self.motion_sim_s += sim
                    self.last_motion_rtf = sim / wall

    # -- clock --------------------------------------------------------------------------------
    def timed_wait(self, advance: Callable[[float], None]) -> Callable[[float], None]:
        """Wrap ``World.advance_clock`` so the waits are kept out of the motion phases (as pr2-bench rtf)."""
        def advance_clock(seconds: float) -> None:
            t = self._clock()
            advance(seconds)
            with self._lock:
                self.wait_wall_s += self._clock() - t
                self.wait_sim_s += float(seconds)
        return advance_clock

    def sample(self) -> None:
        """Record (wall, sim) now; the window RTF is measured between samples (the node calls it at 1 Hz)."""
        now, sim = self._clock(), self._sim_time()
        with self._lock:
            if self._samples and sim < self._samples[-1][1]:   # the clock was reset (/pr2/reset, mise_en_place)
                self._samples.clear()
            self._samples.append((now, sim))
            while len(self._samples) > 2 and now - self._samples[1][0] >= self.window_s:
                self._samples.popleft()

    def window_rtf(self) -> tuple[float | None, float]:
        """(sim advanced / wall time over the window, the window's length in s); None before two samples."""
        with self._lock:
            if len(self._samples) < 2:
                return None, 0.0
            (w0, s0), (w1, s1) = self._samples[0], self._samples[-1]
        span = w1 - w0
        return ((s1 - s0) / span if span > 0 else None), span

    # -- report -------------------------------------------------------------------------------
    def values(self) -> list[tuple[str, str]]:
        """Key/value pairs of the DiagnosticStatus (strings, as the message wants)."""
        rtf, span = self.window_rtf()
        with self._lock:
            motion = self.motion_sim_s / self.motion_wall_s if self.motion_wall_s > 0 else None
            waits = self.wait_sim_s / self.wait_wall_s if self.wait_wall_s > 0 else None
            pairs = [('goals_received', self.received), ('goals_done', self.done),
                     ('goals_refused', self.refused), ('goals_failed', self.failed),
                     ('goals_canceled', self.canceled), ('running', self.running),
                     ('last_error', self.last_error), ('sim_time_s', _num(self._sim_time())),
                     ('rtf_window', _num(rtf)), ('rtf_window_s', _num(span)),
                     ('rtf_motion', _num(motion)), ('rtf_motion_last_goal', _num(self.last_motion_rtf)),
                     ('motion_sim_s', _num(self.motion_sim_s)), ('motion_wall_s', _num(self.motion_wall_s)),
                     ('rtf_waits', _num(waits))]
        return [(k, str(v)) for k, v in pairs]

    def level(self) -> tuple[int, str]:
        """WARN from a failed or refused goal until the next one ends well (the message names it); else OK."""
        with self._lock:
            if self._last_failed:
                return WARN, f'last error: {self.last_error}'
            return OK, f'running {self.running}' if self.running else 'idle'


def _num(v: float | None) -> str:
    return '' if v is None else f'{v:.3f}'
