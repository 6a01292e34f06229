#!/usr/bin/env python3
"""Fault figures of the executive (issue 5): bridge killed mid-primitive, help 'skip', cancel.

Runs the REAL bakebot_executive node against the fake bridge / fake parser+reasoner nodes of the
test folder (or the real pr2_sim_bridge with --real-bridge) on a private ROS domain, repeats each
scenario, and prints median figures. Baseline for the kill figure: the same run with the bridge
heartbeat disabled (bridge_heartbeat_topic:=''), i.e. detection by DDS discovery alone.

    source env.sh && bakebot-executive-faults [-n 3]
"""
import argparse
import os
import signal
import statistics
import sys
import tempfile
import time

from bakebot_bench.checkout import use_test_helpers  # noqa: E402

use_test_helpers()

from node_harness import Client, Graph, find_config, wait_until  # noqa: E402
from graph_testing import lease_domain  # noqa: E402  (node_harness put tests/ on the path)


def _start_bridge(g, real_bridge, bridge_args):
    if real_bridge:
        cfg = find_config('pr2_sim_bridge', 'pr2_sim_bridge.yaml')
        g.start('bridge', [sys.executable, '-m', 'pr2_sim_bridge.node', '--ros-args', '--params-file', str(cfg)])
    else:
        g.start_bridge(*bridge_args)


def _graph(tmp, domain, real_bridge, bridge_args):
    g = Graph(tmp, domain)
    g.start_services()
    _start_bridge(g, real_bridge, bridge_args)
    return g


def kill_run(domain, real_bridge, heartbeat, sig, resume=False):
    """Seconds from killing the bridge mid-primitive to the failure on /bakebot/status; with resume,
    (that, seconds from the bridge's restart to 'resumed', whether the recipe then ended done)."""
    with tempfile.TemporaryDirectory() as tmp:
        g = _graph(tmp, domain, real_bridge, ['--primitive-s', '30', '--steps', '30'])
        c = Client(domain)
        try:
            params = ['unavailable_wait_s:=5.0']
            if not heartbeat:
                params.append("bridge_heartbeat_topic:=''")
            g.start_executive(*params)
            h = c.send('Add butter. Beat it.', f'bench-kill-{time.monotonic_ns()}')
            if h is None or not h.accepted:
                return None
            if not wait_until(lambda: 'GOAL ' in g.log('bridge') or c.find_status(
                    lambda m: m.state == 'running' and m.primitive == 'mise_en_place'), 60):
                return None
            time.sleep(1.0)
            t0 = time.monotonic()
            g.kill('bridge', sig)
            hit = wait_until(lambda: c.find_status(lambda m: m.state == 'paused' and 'step failure' in m.message), 40)
            detect = hit[0] - t0 if hit else float('inf')
            if not resume:
                return detect
            _start_bridge(g, real_bridge, ['--primitive-s', '0.05'])
            t1 = time.monotonic()
            back = wait_until(lambda: c.find_status(lambda m: m.message.startswith('resumed')), 120)
            res = c.result(h, 300)
            return detect, (back[0] - t1 if back else float('inf')), bool(res and res.result.success)
        finally:
            c.close()
            g.stop()


def skip_run(domain):
    """Seconds from the 'skip' answer to the next step running (and to the recipe's end)."""
    with tempfile.TemporaryDirectory() as tmp:
        g = _graph(tmp, domain, False, ['--primitive-s', '0.05'])
        c = Client(domain)
        try:
            g.start_executive('speech_mode:=wav')
            h = c.send('Add butter. Chop walnuts. Beat it.', f'bench-skip-{time.monotonic_ns()}')
            if h is None or not wait_until(lambda: c.helps, 60):
                return None
            t0 = time.monotonic()
            c.answer('skip')
            nxt = wait_until(lambda: c.find_status(lambda m: m.state == 'running' and m.step_index == 3), 20)
            res = c.result(h, 30)
            t_end = time.monotonic()
            ok = res is not None and res.result.success and res.result.steps[2].outcome == 'skipped'
            return (nxt[0] - t0 if nxt else float('inf'), t_end - t0) if ok else None
        finally:
            c.close()
            g.stop()


def cancel_run(domain):
    """Seconds from the cancel request to the bridge goal canceled and to the canceled result."""
    with tempfile.TemporaryDirectory() as tmp:
        g = _graph(tmp, domain, False, ['--primitive-s', '20', '--steps', '100'])
        c = Client(domain)
        try:
            g.start_executive()
            h = c.send('Add butter. Beat it.', f'bench-cancel-{time.monotonic_ns()}')
            if h is None or not wait_until(lambda: 'GOAL mise_en_place' in g.log('bridge'), 60):
                return None
            time.sleep(1.0)
            t0 = time.monotonic()
            h.cancel_goal_async()
            res = c.result(h, 30)
            t_res = time.monotonic() - t0
            t_bridge = wait_until(lambda: 'CANCELED' in g.log('bridge'), 5)
            ok = res is not None and res.result.outcome == 'canceled' and t_bridge
            return t_res if ok else None
        finally:
            c.close()
            g.stop()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('-n', type=int, default=3, help='repetitions per scenario')
    ap.add_argument('--real-bridge', action='store_true', help='use pr2_sim_bridge instead of the fake')
    args = ap.parse_args()
    lease = lease_domain()          # held until the bench ends
    domain = lease.id
    os.environ.update(ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')  # this process only

    def med(xs):
        xs = [x for x in xs if x is not None]
        return (statistics.median(xs), len(xs)) if xs else (float('nan'), 0)

    runs = [kill_run(domain, args.real_bridge, True, signal.SIGKILL, resume=True) for _ in range(args.n)]
    k9 = med([r[0] if r else None for r in runs])
    back = med([r[1] if r else None for r in runs])
    done = sum(1 for r in runs if r and r[2])
    k9b = med([kill_run(domain, args.real_bridge, False, signal.SIGKILL) for _ in range(args.n)])
    k2 = med([kill_run(domain, args.real_bridge, True, signal.SIGINT) for _ in range(args.n)])
    sk = [skip_run(domain) for _ in range(args.n)]
    sk_next = med([x[0] if x else None for x in sk])
    sk_end = med([x[1] if x else None for x in sk])
    ca = med([cancel_run(domain) for _ in range(args.n)])
    bridge = 'pr2_sim_bridge' if args.real_bridge else 'fake bridge'
    print(f'executive fault figures ({bridge}, median of n={args.n})')
    print(f'  bridge SIGKILL mid-primitive -> failure on /bakebot/status: {k9[0]:.2f} s ({k9[1]} ok)')
    print(f'    bridge restarted -> recipe resumed: {back[0]:.2f} s; recipes then done: {done}/{args.n}')
    print(f'    baseline without heartbeat (DDS discovery only):      {k9b[0]:.2f} s ({k9b[1]} ok) '
          f'-> heartbeat is {k9b[0] / k9[0]:.1f}x faster')
    print(f'  bridge SIGINT mid-primitive  -> failure on /bakebot/status: {k2[0]:.2f} s ({k2[1]} ok)')
    print(f'  help answered skip -> next step running: {sk_next[0]:.3f} s; -> recipe done: {sk_end[0]:.3f} s '
          f'({sk_next[1]} ok)')
    print(f'  cancel mid-primitive -> canceled result (bridge goal canceled): {ca[0]:.2f} s ({ca[1]} ok)')
    return 0


if __name__ == '__main__':
    sys.exit(main())
