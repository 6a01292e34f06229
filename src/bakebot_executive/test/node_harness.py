"""Helpers of the node tests: real processes on a private ROS domain and an in-process test client."""
import os
from pathlib import Path
import signal
import subprocess
import sys
import threading
import time

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
CONFIG = Path(os.environ.get('BAKEBOT_CONFIG_DIR', ROOT / 'config')) / 'bakebot_executive.yaml'


def wait_until(pred, timeout_s, period_s=0.05):
    """Poll pred until true or the deadline; returns the last value."""
    deadline = time.monotonic() + timeout_s
    while True:
        v = pred()
        if v or time.monotonic() > deadline:
            return v
        time.sleep(period_s)


class Graph:
    """Processes of one test, all killed in stop()."""

    def __init__(self, log_dir, domain):
        self.log_dir = Path(log_dir)
        self.env = dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
                        PYTHONUNBUFFERED='1',
                        PYTHONPATH=os.pathsep.join([str(HERE), os.environ.get('PYTHONPATH', '')]))
        self.procs = {}

    def start(self, name, argv, cwd=None):
        log = open(self.log_dir / f'{name}.log', 'ab')
        self.procs[name] = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, env=self.env,
                                            cwd=cwd or self.log_dir, start_new_session=True)
        return self.procs[name]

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

    def log(self, name):
        p = self.log_dir / f'{name}.log'
        return p.read_text(errors='replace') if p.exists() else ''

    def kill(self, name, sig=signal.SIGKILL):
        proc = self.procs.get(name)
        if proc is not None and proc.poll() is None:
            os.killpg(proc.pid, sig)
            try:
                proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
        return proc.returncode if proc is not None else None

    def stop(self):
        codes = {}
        for name in list(self.procs):
            codes[name] = self.kill(name, signal.SIGINT)
        return codes


class Client:
    """An rclpy client of the executive, on its own context."""

    def __init__(self, domain):
        os.environ['ROS_DOMAIN_ID'] = str(domain)
        os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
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
        rclpy.init(context=self.ctx)
        self.node = Node('executive_test_client', context=self.ctx)
        qos = QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE)
        self.lock = threading.Lock()
        self.statuses, self.helps, self.feedback = [], [], []
        self.node.create_subscription(ExecutionStatus, '/bakebot/status', self._status, qos)
        self.node.create_subscription(HelpRequest, '/bakebot/help_request', self._help, qos)
        self.action = ActionClient(self.node, ExecuteRecipe, '/bakebot/execute_recipe')
        self.help_client = self.node.create_client(HelpResponse, '/bakebot/help_response')
        self.parsed_pub = self.node.create_publisher(ParsedRecipe, '/recipe/parsed', qos)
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
