"""`recipe-parse-flood`: flood a real recipe_parser node with hostile texts and check that every one is accounted for.

It starts the node in its own ROS domain, publishes N texts on /recipe/text at a fixed rate, collects every
/recipe/parsed answer and the node's /diagnostics, and prints received / parsed / refused / dropped. The counts
must add up twice over: the node's (received = parsed + refused + dropped, nothing left queued) and the answers
seen by the client (one per text received, ok ones = parsed, "dropped:" ones = dropped).

The texts are a seeded mix of what a hostile or careless sender produces (see :func:`hostile_texts`).
"""
from __future__ import annotations

import argparse
import json
import os
import random
import signal
import string
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

DIAGNOSTIC_NAME = 'recipe_parser: text intake'

_ATTACKS = ['SELECT ?s WHERE { ?s ?p ?o } ; DROP ALL', "Mix'); DELETE { ?a ?b ?c } WHERE {#", '$(reboot)',
            '`cat /proc/self/environ`', '/../../../root/.ssh/id_rsa', '<img src=x onerror=alert(2)>', '{{config}}',
            '%x%x%x%x%n', '\\u0000\\x00 null', 'A' * 64 + '\u202e' + 'ekab']
_FOREIGN = ['Mélangez la farine et le sucre.', 'Mescolare la farina con lo zucchero.', 'Μίξτε το αλεύρι.',
            'שים את הקמח בקערה.', 'ミキサーで混ぜる。', '밀가루를 섞으세요.']
_KITCHEN = ['Cream the butter and sugar.', 'Bake for 15 minutes at 180 C.', 'Sift the flour and cocoa.',
            'Fold in the cornflakes.', 'Do not stir.', 'Preheat the oven to 9000000 degrees.', 'Add -3 cups of salt.']


def hostile_texts(n: int, seed: int = 0, max_bytes: int = 100_000) -> list[tuple[str, str]]:
    """`n` seeded (kind, text) pairs: empty, control characters, oversize, too many sentences, markup, injections,
    foreign scripts, random bytes and unicode, absurd recipes; a few are fine recipes."""
    rng = random.Random(seed)
    kinds = {
        'empty': lambda: '',
        'blank': lambda: rng.choice([' ', '\n\n\t', '\u2003\u00a0 ', '\r\n' * 50]),
        'control': lambda: ''.join(chr(rng.randrange(1, 32)) for _ in range(rng.randint(1, 64))),
        'nul': lambda: 'Add\x00the\x00sugar.' * rng.randint(1, 5),
        'oversize': lambda: 'Stir the batter. ' * (max_bytes // 17 + rng.randint(1, 500)),
        'many-sentences': lambda: 'Mix. ' * rng.randint(501, 2000),
        'markup': lambda: f'<html><body><ol><li>{rng.choice(_KITCHEN)}</li></ol></body></html>',
        'attack': lambda: rng.choice(_ATTACKS) + ' ' + rng.choice(_KITCHEN),
        'foreign': lambda: ' '.join(rng.sample(_FOREIGN, rng.randint(1, 3))),
        'random-unicode': lambda: ''.join(_printable_char(rng) for _ in range(rng.randint(1, 400))),
        'random-latin1': lambda: bytes(rng.getrandbits(8) for _ in range(rng.randint(1, 400))).decode('latin-1'),
        'random-ascii': lambda: ''.join(rng.choice(string.printable) for _ in range(rng.randint(1, 600))),
        'long-token': lambda: 'Whisk ' + rng.choice('xyz') * rng.randint(500, 30_000),
        'emoji': lambda: '🥣🧁🔥' * rng.randint(1, 300),
        'absurd-recipe': lambda: ' '.join(rng.choice(_KITCHEN + _ATTACKS[:3]) for _ in range(rng.randint(1, 20))),
        'recipe': lambda: ' '.join(rng.sample(_KITCHEN, rng.randint(2, 5))),
    }
    names = sorted(kinds)
    out = [(name, kinds[name]()) for name in names]   # every kind at least once
    while len(out) < n:
        name = rng.choice(names)
        out.append((name, kinds[name]()))
    rng.shuffle(out)
    return out[:n]


def _printable_char(rng: random.Random) -> str:
    """A random code point from the BMP that UTF-8 can carry (no surrogates)."""
    code = rng.randint(0x20, 0xFFFD)
    return chr(code + 0x800) if 0xD800 <= code <= 0xDFFF else chr(code)


@dataclass
class FloodTally:
    """What the client saw: texts sent, answers on /recipe/parsed, the node's last /diagnostics counts."""

    sent: int = 0
    answers: int = 0
    answered_ok: int = 0
    answered_dropped: int = 0
    answered_refused: int = 0
    node: dict = field(default_factory=dict)   # the node's counts (ints) and last_error

    def add_answer(self, ok: bool, error: str) -> None:
        """Count one ParsedRecipe."""
        self.answers += 1
        if ok:
            self.answered_ok += 1
        elif error.startswith('dropped'):
            self.answered_dropped += 1
        else:
            self.answered_refused += 1

    def settled(self) -> bool:
        """True when the node has nothing left to do and the client has every answer the node gave."""
        n = self.node
        return bool(n) and n.get('queue_depth', 1) == 0 and n.get('in_progress', 1) == 0 and \
            n.get('received', -1) + n.get('lost_in_transport', 0) >= self.sent and self.answers >= n['received']

    def report(self) -> dict:
        """The figures and whether they add up."""
        n = self.node
        got = {k: int(n.get(k, 0)) for k in ('received', 'parsed', 'refused', 'dropped', 'queue_depth',
                                             'in_progress', 'lost_in_transport')}
        node_sum = got['parsed'] + got['refused'] + got['dropped'] + got['queue_depth'] + got['in_progress']
        checks = {
            'node: received = parsed + refused + dropped (+ queued + in progress)': got['received'] == node_sum,
            'every text sent reached the node or was reported lost': got['received'] + got['lost_in_transport']
            == self.sent,
            'one answer per text received': self.answers == got['received'],
            'answers ok = parsed': self.answered_ok == got['parsed'],
            'answers "dropped" = dropped': self.answered_dropped == got['dropped'],
            'answers refused = refused': self.answered_refused == got['refused'],
        }
        return {'sent': self.sent, **got, 'answers': self.answers, 'answered_ok': self.answered_ok,
                'answered_refused': self.answered_refused, 'answered_dropped': self.answered_dropped,
                'last_error': n.get('last_error', ''), 'checks': checks, 'adds_up': all(checks.values())}


def diagnostic_counts(status) -> dict:
    """The node's counts from a DiagnosticStatus (ints where they are ints)."""
    out: dict = {}
    for kv in status.values:
        out[kv.key] = int(kv.value) if kv.value.lstrip('-').isdigit() else kv.value
    return out


def run_flood(texts: list[str], rate_hz: float, *, domain: int, max_queued: int | None = None,
              settle_timeout_s: float = 120.0, log_path: Path | None = None, config: Path | None = None) -> dict:
    """Start a recipe_parser node in ROS domain `domain`, flood it, stop it with SIGINT; return
    :meth:`FloodTally.report` with the flood's duration and the node's exit code."""
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    cmd = [sys.executable, '-m', 'recipe_parser.node', '--ros-args']
    if config is not None and config.is_file():
        cmd += ['--params-file', str(config)]
    if max_queued is not None:
        cmd += ['-p', f'max_queued_texts:={int(max_queued)}']
    log = open(log_path, 'wb') if log_path else subprocess.DEVNULL
    proc = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    old_domain = os.environ.get('ROS_DOMAIN_ID')
    os.environ['ROS_DOMAIN_ID'] = str(domain)
    try:
        report = _flood(texts, rate_hz, settle_timeout_s)
    finally:
        if old_domain is None:
            os.environ.pop('ROS_DOMAIN_ID', None)
        else:
            os.environ['ROS_DOMAIN_ID'] = old_domain
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        if log_path:
            log.close()
    report['node_exit_code'] = proc.returncode
    return report


def _flood(texts: list[str], rate_hz: float, settle_timeout_s: float) -> dict:
    """The client side: publish at `rate_hz`, count the answers, wait for the node to settle."""
    import rclpy
    from bakebot_interfaces.msg import ParsedRecipe
    from diagnostic_msgs.msg import DiagnosticArray
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from std_msgs.msg import String

    context = rclpy.Context()
    rclpy.init(context=context)
    node = rclpy.create_node('recipe_parse_flood', context=context)
    executor = rclpy.executors.SingleThreadedExecutor(context=context)
    executor.add_node(node)
    tally = FloodTally()
    node.create_subscription(ParsedRecipe, '/recipe/parsed', lambda m: tally.add_answer(m.ok, m.error),
                             QoSProfile(depth=5000, reliability=ReliabilityPolicy.RELIABLE))

    def on_diag(msg) -> None:
        for status in msg.status:
            if status.name == DIAGNOSTIC_NAME:
                tally.node = diagnostic_counts(status)

    node.create_subscription(DiagnosticArray, '/diagnostics', on_diag, 50)
    # the QoS of bakebot-send, the commander and the web view
    pub = node.create_publisher(String, '/recipe/text', QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE))

    def spin_for(seconds: float) -> None:
        end = time.monotonic() + seconds
        while True:
            executor.spin_once(timeout_sec=max(0.0, min(0.01, end - time.monotonic())))
            if time.monotonic() >= end:
                return

    try:
        deadline = time.monotonic() + 120.0
        while not (pub.get_subscription_count() and tally.node) and time.monotonic() < deadline:
            spin_for(0.1)   # the node is up when it subscribes and has published its first diagnostics
        if not tally.node:
            raise RuntimeError('recipe_parser did not come up within 120 s')
        period = 1.0 / rate_hz
        start = time.monotonic()
        for i, text in enumerate(texts):
            pub.publish(String(data=text))
            tally.sent += 1
            spin_for(max(0.0, start + (i + 1) * period - time.monotonic()))
        flood_s = time.monotonic() - start
        deadline = time.monotonic() + settle_timeout_s
        while not tally.settled() and time.monotonic() < deadline:
            spin_for(0.2)
        spin_for(1.2)   # one more diagnostics period: the final counts
        report = tally.report()
        report['flood_s'] = round(flood_s, 2)
        report['rate_hz'] = round(len(texts) / flood_s, 1) if flood_s else 0.0
        return report
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=context)


def main(argv: list[str] | None = None) -> int:
    """Entry point of `recipe-parse-flood`."""
    parser = argparse.ArgumentParser(prog='recipe-parse-flood', description=__doc__.splitlines()[0])
    parser.add_argument('-n', type=int, default=2000, help='texts to publish')
    parser.add_argument('--rate', type=float, default=50.0, help='texts per second')
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--max-queued', type=int, default=None, help='the node\'s max_queued_texts (default: YAML)')
    parser.add_argument('--domain', type=int, default=None, help='ROS_DOMAIN_ID (default: a random free one)')
    parser.add_argument('--config', type=Path, default=None,
                        help='params file (default: config/recipe_parser.yaml of recipe_parser)')
    parser.add_argument('--log', type=Path, default=Path('log') / 'recipe-parse-flood.log')
    parser.add_argument('--json', action='store_true')
    opts = parser.parse_args(argv)
    from bakebot_config import find_config
    config = opts.config or find_config('recipe_parser', 'recipe_parser.yaml')
    domain = opts.domain if opts.domain is not None else random.Random(os.getpid()).randint(150, 229)
    pairs = hostile_texts(opts.n, seed=opts.seed)
    opts.log.parent.mkdir(parents=True, exist_ok=True)
    report = run_flood([t for _, t in pairs], opts.rate, domain=domain, max_queued=opts.max_queued,
                       log_path=opts.log, config=config)
    if opts.json:
        print(json.dumps(report))
    else:
        print(f'flood: {report["sent"]} hostile texts in {report["flood_s"]} s ({report["rate_hz"]} per s), '
              f'seed {opts.seed}')
        print(f'node:    received {report["received"]}, parsed {report["parsed"]}, refused {report["refused"]}, '
              f'dropped {report["dropped"]}, lost in transport {report["lost_in_transport"]}, '
              f'still queued {report["queue_depth"] + report["in_progress"]}')
        print(f'answers: {report["answers"]} on /recipe/parsed ({report["answered_ok"]} ok, '
              f'{report["answered_refused"]} refused, {report["answered_dropped"]} dropped)')
        for check, ok in report['checks'].items():
            print(f'  [{"ok" if ok else "FAIL"}] {check}')
        print(f'node exit code after SIGINT: {report["node_exit_code"]}; log: {opts.log}')
    return 0 if report['adds_up'] and report['node_exit_code'] == 0 else 1


if __name__ == '__main__':
    sys.exit(main())
