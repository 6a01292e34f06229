"""Process supervision for `bakebot-up`: each node its own process, respawn with back-off, clean stop.

Plain Python, no ROS: it is what `ros2 launch` with `respawn=True` does for the nodes of this graph on machines
without `ros2 launch`. Children get SIGTERM from the kernel if the supervisor itself dies (PR_SET_PDEATHSIG), so a
SIGKILLed supervisor leaves no orphans.
"""
from __future__ import annotations

import ctypes
import os
import signal
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, IO

_PR_SET_PDEATHSIG = 1


def _die_with_parent() -> None:  # pragma: no cover - runs in the child between fork and exec
    for sig in (signal.SIGINT, signal.SIGTERM):   # an ignored signal would stay ignored across exec
        signal.signal(sig, signal.SIG_DFL)
    os.setsid()
    try:
        ctypes.CDLL('libc.so.6', use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)
    except OSError:
        pass


@dataclass
class ProcessSpec:
    """How to start one node."""

    name: str
    argv: list[str]
    respawn: bool = True
    env: dict[str, str] = field(default_factory=dict)


@dataclass
class BackoffPolicy:
    """Respawn delays: initial, doubled per quick crash, capped; reset after a stable run."""

    initial_s: float = 1.0
    max_s: float = 10.0
    stable_after_s: float = 30.0

    def next_delay(self, previous_delay_s: float, ran_for_s: float) -> float:
        """Delay before the next start, given the last delay and how long the process ran."""
        if ran_for_s >= self.stable_after_s or previous_delay_s <= 0.0:
            return self.initial_s
        return min(self.max_s, previous_delay_s * 2.0)


@dataclass
class _Child:
    spec: ProcessSpec
    proc: subprocess.Popen | None = None
    started_at: float = 0.0
    delay_s: float = 0.0
    restart_at: float | None = None
    restarts: int = 0
    exit_codes: list[int] = field(default_factory=list)


class Supervisor:
    """Start, watch, respawn and stop a set of processes."""

    def __init__(self, specs: list[ProcessSpec], policy: BackoffPolicy | None = None,
                 log_dir: Path | None = None,
                 on_event: Callable[[str], None] | None = None) -> None:
        self._children = {s.name: _Child(s) for s in specs}
        self._policy = policy or BackoffPolicy()
        self._log_dir = log_dir
        self._logs: dict[str, IO[bytes]] = {}
        self._on_event = on_event or (lambda _msg: None)
        self._stopping = False

    @property
    def names(self) -> list[str]:
        """Names of the supervised processes."""
        return list(self._children)

    def pid(self, name: str) -> int | None:
        """PID of a running child, else None."""
        proc = self._children[name].proc
        return proc.pid if proc and proc.poll() is None else None

    def restarts(self, name: str) -> int:
        """How many times a child was respawned."""
        return self._children[name].restarts

    def exit_codes(self) -> dict[str, list[int]]:
        """Exit codes seen per child, in order."""
        return {n: list(c.exit_codes) for n, c in self._children.items()}

    def _start(self, child: _Child) -> None:
        env = dict(os.environ)
        env.update(child.spec.env)
        out: int | IO[bytes] = subprocess.DEVNULL
        if self._log_dir is not None:
            self._log_dir.mkdir(parents=True, exist_ok=True)
            if child.spec.name not in self._logs:
                self._logs[child.spec.name] = open(self._log_dir / f'{child.spec.name}.log', 'ab')
            out = self._logs[child.spec.name]
        child.proc = subprocess.Popen(child.spec.argv, env=env, stdout=out, stderr=subprocess.STDOUT,
                                      stdin=subprocess.DEVNULL, preexec_fn=_die_with_parent)
        child.started_at = time.monotonic()
        child.restart_at = None
        self._on_event(f'started {child.spec.name} (pid {child.proc.pid})')

    def start(self) -> None:
        """Start every process."""
        for child in self._children.values():
            self._start(child)

    def poll(self) -> None:
        """Reap dead children and respawn them when due; call this periodically."""
        now = time.monotonic()
        for child in self._children.values():
            if child.proc is not None and child.proc.poll() is not None:
                code = child.proc.returncode
                child.exit_codes.append(code)
                ran_for = now - child.started_at
                child.proc = None
                if self._stopping or not child.spec.respawn:
                    self._on_event(f'{child.spec.name} exited with code {code}')
                    continue
                child.delay_s = self._policy.next_delay(child.delay_s, ran_for)
                child.restart_at = now + child.delay_s
                self._on_event(f'{child.spec.name} died (code {code}) after {ran_for:.1f} s; '
                               f'respawning in {child.delay_s:.1f} s')
            if child.proc is None and child.restart_at is not None and now >= child.restart_at \
                    and not self._stopping:
                child.restarts += 1
                self._start(child)

    def all_running(self) -> bool:
        """True when every child is alive."""
        return all(c.proc is not None and c.proc.poll() is None for c in self._children.values())

    def stop(self, timeout_s: float = 10.0, order: list[str] | None = None) -> dict[str, int | None]:
        """Stop the children one after the other: `order` first, the others after; return their exit codes.

        Each gets SIGINT and `timeout_s` to exit (then SIGKILL) before the next one is asked, so a node that
        reports the end (the recorder, last) still hears the ones stopped before it.
        """
        self._stopping = True
        first = [n for n in (order or []) if n in self._children]
        names = first + [n for n in self._children if n not in first]
        codes: dict[str, int | None] = {}
        for name in names:
            proc = self._children[name].proc
            if proc is None:
                codes[name] = None
                continue
            if proc.poll() is None:
                try:
                    os.killpg(proc.pid, signal.SIGINT)
                except ProcessLookupError:
                    pass
            try:
                codes[name] = proc.wait(timeout=timeout_s)
            except subprocess.TimeoutExpired:
                self._on_event(f'{name} did not stop in {timeout_s:.0f} s: SIGKILL')
                try:
                    os.killpg(proc.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                codes[name] = proc.wait()
            self._children[name].exit_codes.append(codes[name])
            self._children[name].proc = None
        for log in self._logs.values():
            log.close()
        self._logs.clear()
        return codes
