#!/usr/bin/env python3
"""Chaos on the real graph (issue 13): Afghan Biscuits under SIGKILLs of the bridge or the executive.

Starts the whole graph once with ``bakebot-up`` on a leased ROS domain (bags, logs, the executive's
journal and the bridge's checkpoint under one work folder), cooks the recipe once without faults
(the reference), then ``-n`` times with one SIGKILL each: of pr2_sim_bridge or bakebot_executive,
chosen by a seeded random generator, at a random moment of a random motion step of the reference
(counted from that step's first motion in the run itself, so a slow run still gets its kill). bakebot-up respawns the killed node; the recipe must go on by itself (the
bridge restores its world checkpoint, the executive resumes from its journal).

Per run it reports the seed, the kill (node, when, the step then running), the outcome, the final
dish (what the mixing bowl and the cookie sheet hold, baked, from /pr2/world_state) against the
reference's, and the recovery time: from the kill to the first bridge motion of the recipe after it
(the recipe progressing again). Help requests are answered 'skip' at once and counted: a run that
needed a person is not a clean recovery, and its outcome says so.

    source env.sh && bakebot-chaos -n 10 --seed 13 [--json out.json]

The runner (ChaosGraph) is also what tests/test_chaos.py drives, with kills at fixed moments.
"""
from __future__ import annotations

import argparse
from dataclasses import asdict, dataclass, field
import json
import os
from pathlib import Path
import random
import re
import signal
import statistics
import sys
import tempfile
import threading
import time

from bakebot_bench.checkout import use_test_helpers  # noqa: E402

ROOT = use_test_helpers()

from graph_testing import Processes, lease_domain, node_pids, ros_env, start_graph  # noqa: E402

from bakebot_executive.convert import world_from_msg  # noqa: E402
from bakebot_executive.verify import dish_in_world  # noqa: E402

AFGHAN = ROOT / 'recipes' / 'afghan_biscuits.txt'
NODES = ('pr2_sim_bridge', 'bakebot_executive')
TERMINAL = ('done', 'done_with_deviations', 'failed', 'canceled', 'error')
_MOTION = re.compile(r'motion \d+/\d+')


@dataclass(frozen=True)
class Kill:
    """One SIGKILL: of `node`, `delay_s` after the `nth` bridge motion of a `primitive` step (or, with
    primitive '', after the recipe's first running status)."""

    node: str
    primitive: str = ''
    nth: int = 1
    delay_s: float = 0.0

    def describe(self) -> str:
        """'pr2_sim_bridge 1.5 s into mix #2'."""
        at = f'{self.primitive} #{self.nth}' if self.primitive else 'the first step'
        return f'{self.node} {self.delay_s:.1f} s into {at}'


@dataclass
class KillRecord:
    """One kill of a run and what followed."""

    kill: str
    at_s: float | None = None               # after the recipe's first running status
    during: str = ''                        # the step running at the kill
    recovery_s: float | None = None         # kill -> the recipe progressing again (a bridge motion, or its end)
    resumed_s: float | None = None          # kill -> the first 'resumed ...' status of the recipe


@dataclass
class RunRecord:
    """How one run went."""

    name: str
    seed: int | None
    kills: list = field(default_factory=list)     # KillRecord per kill, in order
    outcome: str = 'timeout'
    message: str = ''
    dish: dict = field(default_factory=dict)
    sheet_counts: dict = field(default_factory=dict)
    same_dish: bool | None = None
    help_asked: list = field(default_factory=list)
    duration_s: float = 0.0

    @property
    def clean(self) -> bool:
        """Ended done, with the reference's dish, and without a person."""
        return self.outcome == 'done' and self.same_dish is not False and not self.help_asked

    def describe_kills(self) -> str:
        """'pr2_sim_bridge 1.5 s into mix #2 (step 4 mix): recovery 3.6 s' per kill."""
        return '; '.join(f'{k.kill} ({k.during}): recovery {_s(k.recovery_s)}, resumed {_s(k.resumed_s)}'
                         for k in self.kills) or 'no kill'


def _s(v: float | None) -> str:
    return 'never' if v is None else f'{v:.2f} s'


def _stamp(msg) -> float:
    return msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9


class ChaosGraph:
    """The real graph under bakebot-up, a commander, and one recipe run at a time with an optional kill."""

    def __init__(self, work_dir: Path, domain: int | None = None) -> None:
        """Start bakebot-up in work_dir (domain: a leased one when None) and wait until every server answers."""
        self.work_dir = Path(work_dir)
        (self.work_dir / 'logs').mkdir(parents=True, exist_ok=True)
        self._lease = None
        if domain is None:
            self._lease = lease_domain()
            domain = self._lease.id
        self.domain = domain
        os.environ['ROS_DOMAIN_ID'] = str(domain)           # the commander's own context
        os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
        self.procs = Processes(self.work_dir / 'logs', env=ros_env(domain))
        self.up, self.commander = start_graph(self.work_dir, self.procs, f'chaos_{os.getpid()}')
        from bakebot_interfaces.msg import ExecutionStatus
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        self._lock = threading.Lock()
        self._statuses: list = []
        self.commander.node.create_subscription(ExecutionStatus, '/bakebot/status', self._on_status,
                                                QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE))

    def _on_status(self, msg) -> None:
        with self._lock:
            self._statuses.append(msg)

    def statuses(self, recipe_id: str) -> list:
        """The statuses of one recipe so far."""
        with self._lock:
            return [m for m in self._statuses if m.recipe_id == recipe_id]

    def close(self) -> dict:
        """Stop the graph; {process: exit code}."""
        try:
            self.commander.close()
        finally:
            codes = self.procs.stop_all()
            if self._lease is not None:
                self._lease.release()
        return codes

    def log_tail(self, node: str, chars: int = 3000) -> str:
        """The end of a node's log (for failure messages)."""
        return ''.join(p.read_text(errors='replace')[-chars:] for p in sorted((self.work_dir / 'logs').glob(
            f'*{node}*.log'))) or f'(no {node} log)'

    # -- one run --------------------------------------------------------------------------------
    def run(self, text: str, recipe_id: str, kills: list[Kill] = (), seed: int | None = None,
            reference: dict | None = None, timeout_s: float = 900.0) -> RunRecord:
        """Cook text as recipe_id, killing as told (each kill counts its trigger after the previous kill);
        the record once the recipe ended (or timeout_s passed)."""
        rec = RunRecord(recipe_id, seed, [KillRecord(k.describe()) for k in kills])
        c = self.commander
        t0 = time.monotonic()
        why = self._send(text, recipe_id)
        if why:
            rec.outcome, rec.message = 'not accepted', why
            return rec
        start_wall = None
        pending = list(kills)
        kill_due = None
        t_kills: list[float] = []
        answered: set[str] = set()
        while time.monotonic() - t0 < timeout_s:
            mine = self.statuses(recipe_id)
            for q in list(c.help_requests):
                if q.recipe_id == recipe_id and q.request_id not in answered:
                    answered.add(q.request_id)
                    rec.help_asked.append(f'step {q.step_index}: {q.question}')
                    c.answer_help('skip', request_id=q.request_id)
            if start_wall is None:
                first = next((m for m in mine if m.state == 'running'), None)
                start_wall = _stamp(first) if first is not None else None
            if pending:
                if kill_due is None:
                    since = t_kills[-1] if t_kills else 0.0
                    trigger = self._trigger([m for m in mine if _stamp(m) > since], pending[0])
                    kill_due = None if trigger is None else trigger + pending[0].delay_s
                if kill_due is not None and time.time() >= kill_due:
                    t_kills.append(self._kill(pending.pop(0).node))
                    kill_due = None
                    last = mine[-1] if mine else None
                    k = rec.kills[len(t_kills) - 1]
                    k.during = f'step {last.step_index} {last.primitive}' if last else ''
                    k.at_s = t_kills[-1] - start_wall if start_wall else None
            end = next((m for m in mine if m.state in TERMINAL), None)
            if end is not None:
                rec.outcome, rec.message = end.state, end.message
                break
            time.sleep(0.05)
        rec.duration_s = time.monotonic() - t0
        final = self.statuses(recipe_id)
        for k, t_kill, t_next in zip(rec.kills, t_kills, t_kills[1:] + [float('inf')]):
            after = [m for m in final if t_kill < _stamp(m) < t_next]
            moving = [m for m in after if (_MOTION.search(m.message) and m.state == 'running') or m.state in TERMINAL]
            resumed = [m for m in after if m.message.startswith('resumed')]
            k.recovery_s = _stamp(moving[0]) - t_kill if moving else None
            k.resumed_s = _stamp(resumed[0]) - t_kill if resumed else None
        rec.dish, rec.sheet_counts = self.dish()
        if reference is not None:
            rec.same_dish = same_food(rec.dish, reference)
        return rec

    def _send(self, text: str, recipe_id: str, deadline_s: float = 120.0) -> str:
        """Send the recipe goal until the executive accepts it ('' then; else why not). A goal request can be
        lost while the action server of a just (re)started executive is discovered by half (the client sees
        it, its reader has not matched the request yet): no answer, try again. Statuses under the recipe's id
        mean a lost answer, not a lost goal: the recipe runs, do not send it twice."""
        c = self.commander
        t_end = time.monotonic() + deadline_s
        why = ''
        while time.monotonic() < t_end:
            missing = c.wait_for_graph(timeout_s=max(1.0, t_end - time.monotonic()), services=[])
            if missing:
                return f'{", ".join(missing)} not available'
            if c.execute(text, recipe_id=recipe_id, timeout_s=min(20.0, max(1.0, t_end - time.monotonic()))):
                return ''
            why = c.error or 'not accepted'
            if self.statuses(recipe_id):
                return ''
            if 'rejected' in why:      # the executive said no (queue full, shutting down): not a transport loss
                return why
            print(f'{recipe_id}: {why}; sending the goal again', flush=True)
            time.sleep(1.0)
        return why or 'not accepted'

    @staticmethod
    def _trigger(statuses: list, kill: Kill) -> float | None:
        """Wall time of the status the kill counts from (None: not yet)."""
        if not kill.primitive:
            first = next((m for m in statuses if m.state == 'running'), None)
            return _stamp(first) if first is not None else None
        steps_seen: list[int] = []
        for m in statuses:
            if m.primitive == kill.primitive and _MOTION.search(m.message):
                if m.step_index not in steps_seen:
                    steps_seen.append(m.step_index)
                if len(steps_seen) == kill.nth:
                    return _stamp(m)
        return None

    def _kill(self, node: str) -> float:
        pid = node_pids(self.domain, [node]).get(node)
        if pid is None:
            raise RuntimeError(f'{node} is not running')
        os.kill(pid, signal.SIGKILL)
        return time.time()

    def dish(self) -> tuple[dict, dict]:
        """(the dish in the world, particles per ingredient on the cookie sheet)."""
        for _try in range(20):          # a just respawned bridge may not answer yet
            resp = self.commander.world_state(timeout_s=5.0)
            if resp is not None and resp.ok:
                counts = {}
                for o in json.loads(resp.debug_json or '{}').get('objects', []):
                    if o.get('name') == 'cookie_sheet':
                        counts = dict(o.get('content_counts') or {})
                return dish_in_world(world_from_msg(resp)).to_dict(), counts
            time.sleep(1.0)
        return {}, {}


def same_food(dish: dict, reference: dict) -> bool:
    """The same ingredients in the bowl and on the sheet, and baked alike. As in the executive's own check
    (verify.differences), a residue in the bowl of what went onto the sheet is not another dish: a scrape
    leaves 5-12% of the particles behind, and whether one ingredient's count passes the bowl's threshold is
    physics noise, not the fault."""
    def food(d: dict) -> tuple:
        sheet = tuple(d.get('sheet') or ())
        bowl = tuple(x for x in (d.get('bowl') or ()) if x not in sheet)
        return bowl, sheet, d.get('baked')
    return food(dish) == food(reference)


@dataclass(frozen=True)
class MotionStep:
    """A step of the reference run that moved the robot: its primitive, which such step it was (nth), and
    how long its motions ran (first motion status to the next step's first status)."""

    primitive: str
    nth: int
    duration_s: float


def motion_steps(statuses: list) -> list[MotionStep]:
    """The reference run's motion steps, in order, from its /recipe/status messages."""
    first: dict[int, tuple[str, float]] = {}
    starts: dict[int, float] = {}
    end = None
    for m in statuses:
        starts.setdefault(m.step_index, _stamp(m))
        if m.state == 'running' and m.primitive and _MOTION.search(m.message):
            first.setdefault(m.step_index, (m.primitive, _stamp(m)))
        if m.state in TERMINAL:
            end = _stamp(m)
    order = sorted(starts)
    out: list[MotionStep] = []
    seen: dict[str, int] = {}
    for i, step in enumerate(order):
        if step not in first:
            continue
        primitive, t0 = first[step]
        t1 = next((starts[s] for s in order[i + 1:]), end if end is not None else t0)
        seen[primitive] = seen.get(primitive, 0) + 1
        out.append(MotionStep(primitive, seen[primitive], max(0.0, t1 - t0)))
    return out


def random_kill(seed: int, steps: list[MotionStep]) -> Kill:
    """The seeded kill of one run: which node, in which motion step of the reference, and how far into it.

    The kill counts from that step's first motion, not from the start of the recipe: under a loaded machine
    a run takes longer than its reference, and a kill drawn from the reference's clock would land after the
    recipe ended."""
    rng = random.Random(seed)
    node = rng.choice(NODES)
    if not steps:
        return Kill(node, '', 1, 0.5)
    step = rng.choice(steps)
    return Kill(node, step.primitive, step.nth, round(rng.uniform(0.0, 0.8 * step.duration_s), 2))


def summary(runs: list[RunRecord]) -> dict:
    """Outcomes, dishes and recovery times of the chaos runs (median and max, per killed node too)."""
    kills = [k for r in runs for k in r.kills if k.at_s is not None]
    outcomes: dict[str, int] = {}
    for r in runs:
        outcomes[r.outcome] = outcomes.get(r.outcome, 0) + 1

    def stats(ks: list[KillRecord]) -> dict:
        rec = [k.recovery_s for k in ks if k.recovery_s is not None]
        return {'kills': len(ks), 'recovered': len(rec),
                'recovery_median_s': round(statistics.median(rec), 2) if rec else None,
                'recovery_max_s': round(max(rec), 2) if rec else None}
    return {'runs': len(runs), 'outcomes': outcomes, 'clean': sum(r.clean for r in runs),
            'same_dish': sum(bool(r.same_dish) for r in runs), **stats(kills),
            'by_node': {n: stats([k for k in kills if k.kill.startswith(n)]) for n in NODES}}


def main(argv: list[str] | None = None) -> int:
    """bench entry point: a reference run, then -n runs with one seeded SIGKILL each."""
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('-n', type=int, default=10, help='runs with a kill (default 10)')
    ap.add_argument('--seed', type=int, default=13, help='base seed; run i uses seed*1000+i')
    ap.add_argument('-f', '--recipe', type=Path, default=AFGHAN)
    ap.add_argument('--json', type=Path, default=None, help='write every record and the summary here')
    ap.add_argument('--work-dir', type=Path, default=None, help='bags, logs, journal (default: a temp folder)')
    ap.add_argument('--timeout', type=float, default=900.0, help='s per run')
    args = ap.parse_args(argv)
    work = args.work_dir or Path(tempfile.mkdtemp(prefix='bakebot-chaos-'))
    text = args.recipe.read_text()
    g = ChaosGraph(work)
    runs: list[RunRecord] = []
    try:
        ref = g.run(text, f'chaos-reference-{os.getpid()}', timeout_s=args.timeout)
        print(f'reference: {ref.outcome} in {ref.duration_s:.0f} s, dish {ref.dish}', flush=True)
        steps = motion_steps(g.statuses(ref.name))
        print(f'reference motion steps: {", ".join(f"{m.primitive}#{m.nth} {m.duration_s:.0f} s" for m in steps)}',
              flush=True)
        for i in range(args.n):
            seed = args.seed * 1000 + i
            r = g.run(text, f'chaos-{args.seed}-{i}', [random_kill(seed, steps)], seed, ref.dish, args.timeout)
            runs.append(r)
            print(f'run {i} seed {seed}: kill {r.describe_kills()} -> {r.outcome}; same dish {r.same_dish}; '
                  f'help {len(r.help_asked)}; {r.duration_s:.0f} s', flush=True)
            if r.outcome != 'done':
                print(f'    {r.message}', flush=True)
            if r.same_dish is False:
                print(f'    dish {r.dish}, the fault-free run {ref.dish}', flush=True)
    finally:
        codes = g.close()
    s = summary(runs)
    print(f'summary: {json.dumps(s)}')
    print(f'work dir {work}; exit codes {codes}')
    if args.json:
        args.json.write_text(json.dumps({'summary': s, 'reference': asdict(ref), 'runs': [asdict(r) for r in runs]},
                                        indent=1))
    return 0 if s['clean'] == len(runs) else 1


if __name__ == '__main__':
    sys.exit(main())
