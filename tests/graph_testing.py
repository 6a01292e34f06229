"""The one helper module of the tests that start processes or DDS (tests/ and the package tests).

- :func:`wait_until`: poll with a deadline (fail the test with a reason, or return the last value)
- :class:`Processes`: processes of one test, each in its own process group, all stopped afterwards
- :func:`free_domain_id` / :class:`DomainLease`: a ROS domain no other test or process on this machine
  uses (a lock file per domain, plus a look at the environment of the running processes)
- :func:`node_pids`, :func:`start_graph`: the real graph under ``bakebot-up``

Importable by name (pytest.ini puts tests/ on the path); the fixtures built on it (``ros_domain``,
``processes``, ``rclpy_context``) are in the repository's conftest.py, and every test that uses one
of them counts as ``integration``.
"""
from __future__ import annotations

import fcntl
import os
import random
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PYTHON = sys.executable
#: ROS domains the tests may take (0-100 are left to people and their graphs).
TEST_DOMAINS = range(101, 230)
_LOCK_DIR = Path(tempfile.gettempdir()) / 'bakebot-ros-domains'


def wait_until(predicate, timeout_s: float, what: str = '', interval_s: float = 0.05):
    """Poll `predicate` until it returns a true value, and return it.

    After the deadline: fail the test saying `what` was waited for, or, without `what`, return the
    last (false) value for the caller to assert on.
    """
    deadline = time.monotonic() + timeout_s
    while True:
        value = predicate()
        if value or time.monotonic() >= deadline:
            break
        time.sleep(interval_s)
    if not value and what:
        pytest.fail(f'timed out after {timeout_s:.0f} s waiting for {what}')
    return value


def _domains_in_use() -> set[int]:
    """ROS_DOMAIN_IDs in the environment of the running processes (those not taken by a lock)."""
    used = set()
    for entry in os.listdir('/proc'):
        if not entry.isdigit():
            continue
        try:
            env = open(f'/proc/{entry}/environ', 'rb').read().split(b'\0')
        except OSError:
            continue
        for item in env:
            if item.startswith(b'ROS_DOMAIN_ID='):
                try:
                    used.add(int(item.split(b'=', 1)[1]))
                except ValueError:
                    pass
    return used


class DomainLease:
    """A ROS domain held by this process until release() (an flock on a per-domain file)."""

    def __init__(self, domain: int, fd: int) -> None:
        self.id = domain
        self._fd = fd

    def release(self) -> None:
        """Give the domain back (its lock file's mtime says when: see QUIET_S)."""
        if self._fd >= 0:
            os.utime(self._fd)
            os.close(self._fd)
            self._fd = -1

    def __enter__(self) -> 'DomainLease':
        return self

    def __exit__(self, *_exc) -> None:
        self.release()


#: how long a given-back domain rests before it is leased again, if another is free (s)
QUIET_S = 120.0


def _released_at(domain: int) -> float:
    """When the domain was last given back (its lock file's mtime; 0 for never)."""
    try:
        return (_LOCK_DIR / f'{domain}.lock').stat().st_mtime
    except OSError:
        return 0.0


def lease_domain() -> DomainLease:
    """A free ROS domain of TEST_DOMAINS, held until the lease is released."""
    _LOCK_DIR.mkdir(exist_ok=True)
    used = _domains_in_use()
    candidates = [d for d in TEST_DOMAINS if d not in used] or list(TEST_DOMAINS)
    random.Random(os.getpid() * 7919 + time.monotonic_ns()).shuffle(candidates)
    # domains given back in the last QUIET_S last: a SIGKILLed node of the last test there may still be
    # announced (its DDS lease has not run out), and a new test would discover its servers
    now = time.time()
    candidates.sort(key=lambda d: now - _released_at(d) < QUIET_S)
    for domain in candidates:
        fd = os.open(_LOCK_DIR / f'{domain}.lock', os.O_RDWR | os.O_CREAT, 0o666)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)
            continue
        return DomainLease(domain, fd)
    raise RuntimeError(f'no free ROS domain in {TEST_DOMAINS.start}-{TEST_DOMAINS.stop - 1}')


_process_leases: list[DomainLease] = []


def free_domain_id() -> int:
    """A free ROS domain, held for the rest of this process (prefer the ros_domain fixture)."""
    lease = lease_domain()
    _process_leases.append(lease)
    return lease.id


def ros_env(domain: int, **extra: str) -> dict:
    """os.environ for a child process on `domain`, discovery on this machine only."""
    return dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
                PYTHONUNBUFFERED='1', **extra)


class Processes:
    """Start processes for a test (each leads its own process group) and make sure they are gone afterwards."""

    def __init__(self, log_dir: Path, env: dict | None = None) -> None:
        """Logs go to <log_dir>/<name>.log; env: the default environment of the children."""
        self.log_dir = Path(log_dir)
        self.env = env
        self.procs: list[tuple[str, subprocess.Popen]] = []

    def start(self, name: str, argv: list[str], **kwargs) -> subprocess.Popen:
        """Start argv as `name` (kwargs as for Popen; env defaults to this group's)."""
        log = open(self.log_dir / f'{name}.log', 'ab')
        kwargs.setdefault('env', self.env)
        proc = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
                                cwd=kwargs.pop('cwd', None), **kwargs)
        log.close()
        self.procs.append((name, proc))
        return proc

    def get(self, name: str) -> subprocess.Popen | None:
        """The newest process started as `name`."""
        return next((p for n, p in reversed(self.procs) if n == name), None)

    def log(self, name: str) -> str:
        """What the process `name` wrote so far."""
        path = self.log_dir / f'{name}.log'
        return path.read_text(errors='replace') if path.exists() else ''

    def stop(self, proc: subprocess.Popen, sig=signal.SIGINT, timeout: float = 20.0) -> int:
        """Send sig to the process group, SIGKILL after timeout; the exit code."""
        if proc.poll() is None:
            try:
                os.killpg(proc.pid, sig)
            except ProcessLookupError:
                pass
            try:
                proc.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
        return proc.returncode

    def stop_all(self) -> dict[str, int]:
        """Stop every process, newest first; {name: exit code} (of the newest of each name)."""
        codes: dict[str, int] = {}
        for name, proc in reversed(self.procs):
            code = self.stop(proc)
            codes.setdefault(name, code)
        return codes


def node_pids(domain: int, names) -> dict:
    """PIDs of the node processes named `names` (`__node:=<name>` on the command line) in ROS domain `domain`."""
    pids = {}
    for entry in os.listdir('/proc'):
        if not entry.isdigit():
            continue
        try:
            cmd = open(f'/proc/{entry}/cmdline', 'rb').read().decode(errors='replace')
            env = open(f'/proc/{entry}/environ', 'rb').read().split(b'\0')
        except OSError:
            continue
        if f'ROS_DOMAIN_ID={domain}'.encode() not in env:
            continue
        for name in names:
            if f'__node:={name}' in cmd:
                pids[name] = int(entry)
    return pids


def start_graph(tmp_path: Path, processes: Processes, client_name: str, timeout_s: float = 240.0):
    """`bakebot-up` with bags and logs under tmp_path, and a BakebotCommander once every server answers."""
    from bakebot_commander.commander import BakebotCommander
    up = processes.start('bakebot-up', [PYTHON, '-m', 'bakebot_bringup.up', '--bag-dir', str(tmp_path / 'bags'),
                                        '--log-dir', str(tmp_path / 'logs')])
    commander = BakebotCommander(client_name)
    missing = commander.wait_for_graph(timeout_s=timeout_s)
    if missing:
        commander.close()
        logs = '\n'.join(f'--- {p.name}\n{p.read_text(errors="replace")[-3000:]}'
                         for p in sorted((tmp_path / 'logs').glob('*.log')))
        pytest.fail(f'graph not up, missing {missing}\n{processes.log("bakebot-up")}\n{logs}')
    return up, commander
