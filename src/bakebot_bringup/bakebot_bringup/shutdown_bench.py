"""`bakebot-shutdown-bench`: start the whole graph and stop it, N times each way, and count the clean stops.

Two ways to stop, both as people do it:
- `bakebot-up`, then Ctrl-C twice (SIGINT to its process group, then again while it stops);
- the graph the way `ros2 launch` runs it: every node in one process group, Ctrl-C reaches the whole group, then
  launch sends each node its own SIGINT; after 5 s SIGTERM, after 5 s more SIGKILL (launch's defaults).
A stop is clean when every node exits 0 within that time, no node log holds a traceback or
`terminate called` (and bakebot-up itself exits 0). Every other round stops the graph while a recipe runs.
"""
from __future__ import annotations

import argparse
import json
import os
import random
import re
import signal
import subprocess
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

from bakebot_bringup.up import build_specs, load_config, parse_exit_codes

MODES = ('bakebot-up', 'launch-group')
LAUNCH_SIGTERM_AFTER_S = 5.0    # launch's sigterm_timeout
LAUNCH_SIGKILL_AFTER_S = 5.0    # launch's sigkill_timeout
BUSY_RECIPE = 'Soften the butter. Add the sugar and beat to a cream. Add the flour and cocoa.'
_BAD_OUTPUT = re.compile(r'Traceback \(most recent call last\)|terminate called|KeyboardInterrupt|Aborted')


@dataclass
class StopOutcome:
    """One stop of the graph."""

    mode: str
    round: int
    busy: bool
    exit_codes: dict = field(default_factory=dict)      # node -> exit code (None: was not running)
    bad_output: dict = field(default_factory=dict)      # node -> first offending log line
    escalated: list = field(default_factory=list)       # nodes that needed SIGTERM/SIGKILL
    runner_exit: int | None = None                      # bakebot-up's own exit code
    stop_s: float = 0.0
    error: str = ''

    @property
    def clean(self) -> bool:
        """Every node exited 0 by itself, with nothing alarming in its log."""
        return (not self.error and bool(self.exit_codes) and all(c == 0 for c in self.exit_codes.values())
                and not self.bad_output and not self.escalated and self.runner_exit in (None, 0))

    def failing_nodes(self) -> dict:
        """node -> why this stop was not clean for it."""
        out = {n: f'exit {c}' for n, c in self.exit_codes.items() if c != 0}
        for n, line in self.bad_output.items():
            out[n] = (out[n] + '; ' if n in out else '') + line
        for n in self.escalated:
            out[n] = (out[n] + '; ' if n in out else '') + 'did not stop on SIGINT'
        if self.runner_exit not in (None, 0):
            out['bakebot-up'] = f'exit {self.runner_exit}'
        return out


def bad_output(log_dir: Path) -> dict:
    """node -> the first traceback/abort line of its log in `log_dir`."""
    found = {}
    for log in sorted(log_dir.glob('*.log')):
        for line in log.read_text(errors='replace').splitlines():
            if _BAD_OUTPUT.search(line):
                found[log.stem] = line.strip()[:200]
                break
    return found


class GraphClient:
    """A node in the bench process: is every server of the started nodes up, and publish a recipe."""

    def __init__(self, cfg: dict, started: set[str]) -> None:
        import rclpy
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from std_msgs.msg import String
        from bakebot_bringup.up import ReadinessProbe
        self._rclpy = rclpy
        self._String = String
        self.context = rclpy.Context()
        rclpy.init(context=self.context, signal_handler_options=rclpy.signals.SignalHandlerOptions.NO)
        self.node = rclpy.create_node('bakebot_shutdown_bench', context=self.context)
        self._executor = rclpy.executors.SingleThreadedExecutor(context=self.context)
        self._executor.add_node(self.node)
        self._probe = ReadinessProbe(self.node, [r for r in cfg.get('ready', []) if r['node'] in started])
        self._text = self.node.create_publisher(String, '/recipe/text',
                                                QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))

    def wait_ready(self, timeout_s: float, died=lambda: '') -> list[str]:
        """Spin until every configured server answers; the names still missing after the timeout or once
        `died()` names a node that exited (it will not come back: the bench does not respawn)."""
        deadline = time.monotonic() + timeout_s
        while True:
            self._executor.spin_once(timeout_sec=0.1)
            missing = self._probe.missing()
            if not missing or time.monotonic() > deadline:
                return missing
            if died():
                return missing + [f'{died()} exited while starting']

    def send_recipe(self, text: str) -> None:
        """Publish on /recipe/text (the executive then runs it) and let DDS deliver it."""
        self._text.publish(self._String(data=text))
        end = time.monotonic() + 0.3
        while time.monotonic() < end:
            self._executor.spin_once(timeout_sec=0.05)

    def close(self) -> None:
        """Destroy the node and the context."""
        self.node.destroy_node()
        self._rclpy.try_shutdown(context=self.context)


def _wait_then_pause(client: GraphClient, outcome: StopOutcome, rng: random.Random, ready_timeout_s: float,
                     died) -> None:
    """Wait for the graph, then stop it a random moment later: idle, or while a recipe runs."""
    missing = client.wait_ready(ready_timeout_s, died)
    if missing:
        outcome.error = f'graph not ready after {ready_timeout_s:.0f} s: {missing}'
    elif outcome.busy:
        client.send_recipe(BUSY_RECIPE)
        time.sleep(rng.uniform(1.5, 3.0))   # the executive is parsing, planning or moving when the stop comes
    else:
        time.sleep(rng.uniform(0.0, 1.5))


def stop_bakebot_up(workdir: Path, cfg: dict, rng: random.Random, busy: bool, round_no: int,
                    ready_timeout_s: float = 180.0) -> StopOutcome:
    """Start `bakebot-up`, wait until the graph answers, Ctrl-C it twice; collect every node's exit code."""
    outcome = StopOutcome('bakebot-up', round_no, busy)
    log_dir = workdir / 'logs'
    log_dir.mkdir(parents=True, exist_ok=True)
    out_path = workdir / 'bakebot-up.out'
    with open(out_path, 'wb') as out:
        up = subprocess.Popen([sys.executable, '-m', 'bakebot_bringup.up', '--bag-dir', str(workdir / 'bags'),
                               '--log-dir', str(log_dir), '--no-respawn'],
                              stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
    client = GraphClient(cfg, {n['name'] for n in cfg['nodes'] if not n.get('optional')})

    def died() -> str:
        found = re.search(r'\] (\w+) exited with code', out_path.read_text(errors='replace'))
        return found.group(1) if found else ''

    try:
        _wait_then_pause(client, outcome, rng, ready_timeout_s, died)
        t0 = time.monotonic()
        _sigint_twice(up.pid, rng.uniform(0.05, 0.5))
        try:
            outcome.runner_exit = up.wait(timeout=90)
        except subprocess.TimeoutExpired:
            outcome.error = outcome.error or 'bakebot-up did not exit within 90 s'
            os.killpg(up.pid, signal.SIGKILL)
            outcome.runner_exit = up.wait()
        outcome.stop_s = round(time.monotonic() - t0, 2)
    finally:
        client.close()
    text = out_path.read_text(errors='replace')
    lines = [ln for ln in text.splitlines() if 'exit codes:' in ln and 'not a clean stop' not in ln]
    if lines:
        outcome.exit_codes = parse_exit_codes(lines[-1])
    elif not outcome.error:
        outcome.error = 'bakebot-up printed no exit codes'
    outcome.escalated = [n for n in outcome.exit_codes if f'{n} did not stop' in text]
    outcome.bad_output = bad_output(log_dir)
    if _BAD_OUTPUT.search(text):
        outcome.bad_output['bakebot-up'] = next(ln for ln in text.splitlines() if _BAD_OUTPUT.search(ln))[:200]
    return outcome


def stop_launch_group(workdir: Path, cfg: dict, config_dir: Path | None, rng: random.Random, busy: bool, round_no: int,
                      ready_timeout_s: float = 180.0) -> StopOutcome:
    """Run the nodes as `ros2 launch` does (one process group), Ctrl-C the group, then SIGINT each node."""
    outcome = StopOutcome('launch-group', round_no, busy)
    log_dir = workdir / 'logs'
    log_dir.mkdir(parents=True, exist_ok=True)
    specs = build_specs(cfg, config_dir, bag_dir=str(workdir / 'bags'))
    procs: dict[str, subprocess.Popen] = {}
    pgid = 0
    for spec in specs:
        with open(log_dir / f'{spec.name}.log', 'wb') as log:
            kwargs = {'process_group': pgid}   # 0 for the first: a new group the others join
            procs[spec.name] = subprocess.Popen(spec.argv, stdout=log, stderr=subprocess.STDOUT,
                                                stdin=subprocess.DEVNULL, **kwargs)
        pgid = pgid or procs[spec.name].pid
    client = GraphClient(cfg, set(procs))

    def died() -> str:
        return next((n for n, p in procs.items() if p.poll() is not None), '')

    try:
        _wait_then_pause(client, outcome, rng, ready_timeout_s, died)
        t0 = time.monotonic()
        try:
            os.killpg(pgid, signal.SIGINT)          # the terminal's Ctrl-C reaches every node
        except ProcessLookupError:
            pass
        time.sleep(rng.uniform(0.0, 0.3))
        for proc in procs.values():                 # then launch's own SIGINT to each node
            if proc.poll() is None:
                proc.send_signal(signal.SIGINT)
        outcome.exit_codes, outcome.escalated = _wait_like_launch(procs)
        outcome.stop_s = round(time.monotonic() - t0, 2)
    finally:
        client.close()
        for proc in procs.values():
            if proc.poll() is None:
                proc.kill()
                proc.wait()
    outcome.bad_output = bad_output(log_dir)
    return outcome


def _sigint_twice(pid: int, gap_s: float) -> None:
    for i in range(2):
        try:
            os.killpg(pid, signal.SIGINT)
        except ProcessLookupError:
            return
        if i == 0:
            time.sleep(gap_s)


def _wait_like_launch(procs: dict[str, subprocess.Popen]) -> tuple[dict, list]:
    """Wait as launch does: SIGTERM whoever is left after 5 s, SIGKILL after 5 s more; (exit codes, escalated)."""
    escalated = []
    deadline = time.monotonic() + LAUNCH_SIGTERM_AFTER_S
    for step, sig in ((LAUNCH_SIGKILL_AFTER_S, signal.SIGTERM), (5.0, signal.SIGKILL)):
        while time.monotonic() < deadline and any(p.poll() is None for p in procs.values()):
            time.sleep(0.05)
        left = [n for n, p in procs.items() if p.poll() is None]
        if not left:
            break
        escalated += [n for n in left if n not in escalated]
        for name in left:
            procs[name].send_signal(sig)
        deadline = time.monotonic() + step
    return {n: p.wait() for n, p in procs.items()}, escalated


def run_bench(rounds: int, workdir: Path, *, modes=MODES, seed: int = 0, busy_every: int = 2,
              on_outcome=None) -> list[StopOutcome]:
    """`rounds` stops per mode, alternating the modes; every `busy_every`-th round stops a running recipe."""
    config_dir = None   # each node's params file from its own package
    cfg = load_config(config_dir)
    rng = random.Random(seed)
    outcomes = []
    for i in range(rounds):
        for mode in modes:
            busy = busy_every > 0 and i % busy_every == busy_every - 1
            round_dir = workdir / f'{mode}-{i:02d}'
            if mode == 'bakebot-up':
                outcome = stop_bakebot_up(round_dir, cfg, rng, busy, i)
            else:
                outcome = stop_launch_group(round_dir, cfg, config_dir, rng, busy, i)
            outcomes.append(outcome)
            if on_outcome:
                on_outcome(outcome)
    return outcomes


def summary(outcomes: list[StopOutcome]) -> dict:
    """Clean stops overall and per mode, and which nodes failed how often."""
    per_mode = {m: [o for o in outcomes if o.mode == m] for m in MODES}
    failing: dict[str, int] = {}
    for o in outcomes:
        for node in o.failing_nodes():
            failing[node] = failing.get(node, 0) + 1
    return {'clean': sum(o.clean for o in outcomes), 'stops': len(outcomes),
            'per_mode': {m: f'{sum(o.clean for o in os_)}/{len(os_)}' for m, os_ in per_mode.items() if os_},
            'failing_nodes': failing,
            'stop_s_max': max((o.stop_s for o in outcomes), default=0.0)}


def main(argv: list[str] | None = None) -> int:
    """Entry point of `bakebot-shutdown-bench`."""
    parser = argparse.ArgumentParser(prog='bakebot-shutdown-bench', description=__doc__.splitlines()[0])
    parser.add_argument('--rounds', type=int, default=20, help='stops per mode (default 20: 40 stops)')
    parser.add_argument('--mode', choices=MODES, action='append', help='only this mode (repeatable)')
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--busy-every', type=int, default=2, help='every k-th round stops a running recipe (0: never)')
    parser.add_argument('--workdir', type=Path, default=Path('log') / 'shutdown-bench')
    parser.add_argument('--domain', type=int, default=None, help='ROS_DOMAIN_ID (default: a random one, 150-229)')
    parser.add_argument('--json', action='store_true')
    opts = parser.parse_args(argv)
    os.environ['ROS_DOMAIN_ID'] = str(opts.domain if opts.domain is not None
                                      else random.Random(os.getpid()).randint(150, 229))
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')

    def show(o: StopOutcome) -> None:
        if not opts.json:
            verdict = 'clean' if o.clean else f'NOT clean: {o.error or o.failing_nodes()}'
            print(f'{o.mode:12s} round {o.round:2d} {"busy" if o.busy else "idle"}: stop {o.stop_s:5.1f} s, '
                  f'{verdict}', flush=True)

    outcomes = run_bench(opts.rounds, opts.workdir, modes=tuple(opts.mode or MODES), seed=opts.seed,
                         busy_every=opts.busy_every, on_outcome=show)
    result = summary(outcomes)
    if opts.json:
        print(json.dumps({**result, 'outcomes': [dict(asdict(o), clean=o.clean) for o in outcomes]}))
    else:
        print(f'clean stops: {result["clean"]} out of {result["stops"]} ({result["per_mode"]}); '
              f'longest stop {result["stop_s_max"]:.1f} s; logs in {opts.workdir}')
        if result['failing_nodes']:
            print(f'nodes not stopping cleanly (stops): {result["failing_nodes"]}')
    return 0 if result['clean'] == result['stops'] else 1


if __name__ == '__main__':
    sys.exit(main())
