"""Helpers of the multi-node tests (importable by name: `from graph_testing import ...`)."""
from __future__ import annotations

import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PYTHON = sys.executable


def free_domain_id() -> int:
    """A ROS_DOMAIN_ID for this test (150-229: the range kept for tests/)."""
    return random.Random(os.getpid() * 7919 + time.monotonic_ns()).randint(150, 229)


def wait_until(predicate, timeout_s: float, what: str, interval_s: float = 0.05):
    """Poll `predicate` until true; fail the test with `what` after the deadline."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(interval_s)
    pytest.fail(f'timed out after {timeout_s:.0f} s waiting for {what}')


class Processes:
    """Start processes for a test and make sure they are gone afterwards."""

    def __init__(self, log_dir: Path) -> None:
        self.log_dir = log_dir
        self.procs: list[tuple[str, subprocess.Popen]] = []

    def start(self, name: str, argv: list[str], **kwargs) -> subprocess.Popen:
        log = open(self.log_dir / f'{name}.log', 'wb')
        proc = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
                                cwd=kwargs.pop('cwd', None), **kwargs)
        self.procs.append((name, proc))
        return proc

    def log(self, name: str) -> str:
        path = self.log_dir / f'{name}.log'
        return path.read_text(errors='replace') if path.exists() else ''

    def stop(self, proc: subprocess.Popen, sig=signal.SIGINT, timeout: float = 20.0) -> int:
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

    def stop_all(self) -> None:
        for _name, proc in reversed(self.procs):
            self.stop(proc)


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
    from bakebot_bringup.commander import BakebotCommander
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
