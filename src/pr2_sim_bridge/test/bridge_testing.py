"""The bridge node process and a probe node spinning beside it, shared by the node tests."""
import contextlib
import os
import subprocess
import sys
import threading
from pathlib import Path

from bakebot_config import find_config

PARAMS = find_config('pr2_sim_bridge', 'pr2_sim_bridge.yaml')


def start_bridge(domain: str, checkpoint: Path) -> subprocess.Popen:
    """`pr2_sim_bridge` on its params file, in `domain`, with its own checkpoint file (a fresh kitchen)."""
    env = dict(os.environ, ROS_DOMAIN_ID=domain, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST', PYTHONUNBUFFERED='1')
    return subprocess.Popen([sys.executable, '-m', 'pr2_sim_bridge.node', '--ros-args', '--params-file',
                             str(PARAMS), '-p', f'checkpoint_path:={checkpoint}'], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT)


@contextlib.contextmanager
def probe_and_bridge(domain: str, proc: subprocess.Popen, name: str):
    """A probe node spun in a thread while the test runs; then the probe goes and the bridge must stop cleanly."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    rclpy.init(domain_id=int(domain))   # this process's env stays as it is
    node = Node(name)
    ex = SingleThreadedExecutor()
    ex.add_node(node)
    stop = threading.Event()
    spin = threading.Thread(target=lambda: [ex.spin_once(timeout_sec=0.05) for _ in iter(stop.is_set, True)],
                            daemon=True)
    spin.start()
    try:
        yield node
    finally:
        stop.set()
        spin.join(timeout=2)
        node.destroy_node()
        rclpy.try_shutdown()
        proc.terminate()
        try:
            rc = proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            rc = proc.wait(timeout=5)
        assert rc in (0, -15), proc.stdout.read().decode(errors='replace')[-2000:]
