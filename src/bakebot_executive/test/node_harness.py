"""Helpers of the executive's node tests: its processes on a leased ROS domain and an in-process client.

Built on the repository's one test-helper module (tests/graph_testing.py: wait_until, process groups,
free ROS domains); this adds what is the executive's own: the fake nodes and the test client.
"""
import os
from pathlib import Path
import sys
import threading
import time

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
if str(ROOT / 'tests') not in sys.path:   # outside pytest (the benches): the helper module by path
    sys.path.insert(0, str(ROOT / 'tests'))

from bakebot_config import find_config  # noqa: E402
from graph_testing import Processes, ros_env, wait_until  # noqa: E402,F401

CONFIG = find_config('bakebot_executive', 'bakebot_executive.yaml')


class Graph(Processes):
    """The executive and its fake neighbours on one ROS domain; all stopped in stop()."""

    def __init__(self, log_dir, domain):
        super().__init__(log_dir, ros_env(domain, PYTHONPATH=os.pathsep.join(
            [str(HERE), os.environ.get('PYTHONPATH', '')])))
        self.domain = domain

    def start(self, name, argv, cwd=None):
        return super().start(name, argv, cwd=cwd or self.log_dir)

    def start_bridge(self, *args):
        return self.start('bridge', [sys.executable, str(HERE / 'fake_bridge_node.py'), *args])

    def start_services(self):
        return self.start('services', [sys.executable, str(HERE / 'fake_services_node.py')])

    def start_executive(self, *params):
        argv = [sys.executable, '-m', 'bakebot_executive.node', '--ros-args', '--params-file', str(CONFIG),
                '-p', 'inferencer:=fake_inference:load_default', '-p', 'speech_mode:=wav']
        for p in params:
            argv += ['-p', p]
        return self.start('executive', argv)

    def kill(self, name, sig=None):
        """Signal the newest process `name` (SIGKILL by default) and wait for it; its exit code."""
        import signal
        proc = self.get(name)
        if proc is None:
            return None
        return self.stop(proc, signal.SIGKILL if sig is None else sig, timeout=15)

    def stop(self, proc=None, sig=None, timeout=20.0):
        """Without arguments: stop every process with SIGINT; {name: exit code}."""
        import signal
        if proc is None:
            return self.stop_all()
        return super().stop(proc, signal.SIGINT if sig is None else sig, timeout)


class Client:
    """An rclpy client of the executive, on its own context."""

    def __init__(self, domain):
        """A node on its own context, on `domain` (discovery on localhost: the ros_domain fixture's env)."""
        import rclpy
        from rclpy.action import ActionClient
        from rclpy.executors import MultiThreadedExecutor
        from rclpy.node import Node
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from bakebot_interfaces.action import ExecuteRecipe
        from bakebot_interfaces.msg import ExecutionStatus, HelpRequest, ParsedRecipe
        from bakebot_interfaces.srv import HelpResponse
        self.rclpy = rclpy
        self.ExecuteRecipe, self.HelpResponse, self.ParsedRecipe = ExecuteRecipe, HelpResponse, ParsedRecipe
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx, domain_id=int(domain))
        self.node = Node('executive_test_client', context=self.ctx)
        qos = QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE)
        self.lock = threading.Lock()
        self.statuses, self.helps, self.feedback = [], [], []
        self.node.create_subscription(ExecutionStatus, '/bakebot/status', self._status, qos)
        self.node.create_subscription(HelpRequest, '/bakebot/help_request', self._help, qos)
        self.action = ActionClient(self.node, ExecuteRecipe, '/bakebot/execute_recipe')
        self.help_client = self.node.create_client(HelpResponse, '/bakebot/help_response')
        self.parsed_pub = self.node.create_publisher(ParsedRecipe, '/recipe/parsed', qos)
        from diagnostic_msgs.msg import DiagnosticArray
        self.diagnostics = []
        self.node.create_subscription(DiagnosticArray, '/diagnostics', self._diag, 10)
        self.executor = MultiThreadedExecutor(num_threads=2, context=self.ctx)
        self.executor.add_node(self.node)
        self.thread = threading.Thread(target=self.executor.spin, daemon=True)
        self.thread.start()

    def _status(self, msg):
        with self.lock:
            self.statuses.append((time.monotonic(), msg))

    def _help(self, msg):
        with self.lock:
            self.helps.append(msg)

    def _diag(self, msg):
        with self.lock:
            self.diagnostics.append((time.monotonic(), {kv.key: kv.value for st in msg.status for kv in st.values}))

    def states(self, recipe_id=None):
        with self.lock:
            return [m.state for _, m in self.statuses if recipe_id is None or m.recipe_id == recipe_id]

    def find_status(self, pred):
        with self.lock:
            return next(((t, m) for t, m in self.statuses if pred(m)), None)

    def send(self, text, recipe_id='', timeout_s=60.0):
        """Send a goal; returns the goal handle (accepted or not) or None."""
        if not self.action.wait_for_server(timeout_sec=timeout_s):
            return None
        goal = self.ExecuteRecipe.Goal(recipe_text=text, recipe_id=recipe_id)
        fut = self.action.send_goal_async(goal, feedback_callback=lambda f: self.feedback.append(f.feedback))
        wait_until(fut.done, timeout_s)
        return fut.result() if fut.done() else None

    def result(self, handle, timeout_s):
        fut = handle.get_result_async()
        wait_until(fut.done, timeout_s)
        return fut.result() if fut.done() else None

    def answer(self, answer, request_id='', timeout_s=5.0):
        if not self.help_client.wait_for_service(timeout_sec=timeout_s):
            return None
        fut = self.help_client.call_async(self.HelpResponse.Request(request_id=request_id, answer=answer))
        wait_until(fut.done, timeout_s)
        return fut.result() if fut.done() else None

    def close(self):
        self.executor.shutdown(timeout_sec=1.0)
        self.node.destroy_node()
        self.rclpy.try_shutdown(context=self.ctx)
