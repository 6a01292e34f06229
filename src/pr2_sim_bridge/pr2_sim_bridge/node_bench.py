"""``pr2-bench tf``: what /tf costs the bridge, as CPU seconds per wall second with and without it.

Starts the real bridge node twice (``publish_tf:=true`` then ``false``), each time with a listener on
/joint_states and /tf in this process (as RViz would be), waits until it publishes, then reads the
node's CPU time (``/proc/<pid>/stat`` utime + stime) over ``--seconds`` of idle running. The two runs
are in the same command, so the ratio is against the baseline on the same machine state.
"""
from __future__ import annotations

import os
import subprocess
import sys
import threading
import time
from pathlib import Path

from bakebot_config import find_config



def cpu_seconds(pid: int) -> float:
    """User + system CPU time of a process (Linux)."""
    fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def _measure(publish_tf: bool, seconds: float, domain: str) -> dict:
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from sensor_msgs.msg import JointState
    from tf2_msgs.msg import TFMessage

    env = dict(os.environ, ROS_DOMAIN_ID=domain, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    cmd = [sys.executable, '-m', 'pr2_sim_bridge.node', '--ros-args', '--params-file',
           str(find_config('pr2_sim_bridge', 'pr2_sim_bridge.yaml')), '-p', f'publish_tf:={str(publish_tf).lower()}',
           '-p', 'camera_rate_hz:=0.0']
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.environ['ROS_DOMAIN_ID'] = domain
    rclpy.init()
    node = Node('tf_cost_probe')
    counts = {'joint_states': 0, 'tf': 0}
    node.create_subscription(JointState, '/joint_states', lambda m: counts.__setitem__(
        'joint_states', counts['joint_states'] + 1), 100)
    node.create_subscription(TFMessage, '/tf', lambda m: counts.__setitem__('tf', counts['tf'] + 1), 100)
    ex = SingleThreadedExecutor()
    ex.add_node(node)
    stop = threading.Event()
    spin = threading.Thread(target=lambda: [ex.spin_once(timeout_sec=0.05) for _ in iter(stop.is_set, True)],
                            daemon=True)
    spin.start()
    try:
        t_end = time.monotonic() + 90.0
        while counts['joint_states'] < 50:
            if time.monotonic() > t_end or proc.poll() is not None:
                raise RuntimeError('the bridge did not publish /joint_states within 90 s')
            time.sleep(0.1)
        time.sleep(2.0)                                   # past start-up work
        c0, w0, n0 = cpu_seconds(proc.pid), time.monotonic(), dict(counts)
        time.sleep(seconds)
        c1, w1 = cpu_seconds(proc.pid), time.monotonic()
        return {'publish_tf': publish_tf, 'cpu_per_s': (c1 - c0) / (w1 - w0),
                'joint_states_hz': (counts['joint_states'] - n0['joint_states']) / (w1 - w0),
                'tf_hz': (counts['tf'] - n0['tf']) / (w1 - w0)}
    finally:
        stop.set()
        spin.join(timeout=2)
        node.destroy_node()
        rclpy.try_shutdown()
        proc.terminate()
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def run_tf(args) -> dict:
    """Both runs and the difference (the /tf cost)."""
    domain = str(args.domain)
    with_tf = _measure(True, args.seconds, domain)
    without = _measure(False, args.seconds, domain)
    out = {'seconds': args.seconds, 'with_tf': with_tf, 'without_tf': without,
           'tf_cpu_per_s': with_tf['cpu_per_s'] - without['cpu_per_s'], 'load_1min': os.getloadavg()[0]}
    for r in (with_tf, without):
        print(f"publish_tf={str(r['publish_tf']).lower():5s}  bridge CPU {r['cpu_per_s'] * 100:5.1f}% of a core  "
              f"/joint_states {r['joint_states_hz']:.1f} Hz  /tf {r['tf_hz']:.1f} Hz")
    print(f"/tf cost: {out['tf_cpu_per_s'] * 1000:.1f} ms CPU per s (load {out['load_1min']:.1f})")
    return out


def add_tf_arguments(parser) -> None:
    """Options of ``pr2-bench tf``."""
    parser.add_argument('--seconds', type=float, default=20.0, help='measurement window per run (s)')
    parser.add_argument('--domain', type=int, default=171, help='ROS_DOMAIN_ID of the measured bridge')
