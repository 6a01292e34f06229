"""`bakebot-web`: serve the BakeBot-AKG web view on localhost, talking to the graph over ROS.

    bakebot-web [--host 127.0.0.1] [--port 8765] [--coverage-dir DIR] [--recipes-dir DIR]
                [--ros-args --params-file config/bakebot_web.yaml]

Command-line options override the ROS parameters of the `bakebot_web` node (config/bakebot_web.yaml).
"""
from __future__ import annotations

import argparse
import faulthandler
import sys
import threading

import rclpy
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.executors import ExternalShutdownException
from rclpy.utilities import remove_ros_args

from bakebot_web.app import WebApp, WebConfig, WebServer
from bakebot_web.graph import GraphSettings, RosGraphBackend
from bakebot_web.validation import Limits


class RosLogger:
    """The `logging.Logger` subset WebApp uses, over a node's rclpy logger."""

    def __init__(self, logger) -> None:
        self._log = logger

    def debug(self, fmt, *args) -> None:
        """Debug message."""
        self._log.debug(fmt % args if args else fmt)

    def info(self, fmt, *args) -> None:
        """Info message."""
        self._log.info(fmt % args if args else fmt)

    def exception(self, fmt, *args) -> None:
        """Error with the current exception's traceback."""
        import traceback
        self._log.error((fmt % args if args else fmt) + '\n' + traceback.format_exc())


SHUTDOWN_WATCHDOG_S = 10.0

PARAMS = {
    # name: (default, description, range)
    'host': ('127.0.0.1', 'address to bind; 127.0.0.1 keeps the page local', None),
    'port': (8765, 'TCP port of the page (0 = any free port)', IntegerRange(from_value=0, to_value=65535, step=1)),
    'coverage_dir': ('', 'output directory of `akg-coverage CORPUS --out DIR --json` shown on /coverage', None),
    'recipes_dir': ('', 'directory of the bundled example recipes (*.txt); empty = the project recipes/', None),
    'camera_topic': ('/head_camera/rgb/image_raw', 'sensor_msgs/Image topic shown as the live camera view, '
                     'subscribed only while a page is open; empty = none', None),
    'plan_service': ('/bakebot/plan_recipe', 'PlanRecipe service of the executive (the plan per sentence before '
                     'running); empty = none', None),
    'plan_timeout_s': (30.0, 'time-out of a plan service call (s)', FloatingPointRange(
        from_value=0.5, to_value=600.0, step=0.0)),
    'world_state_service': ('/pr2/world_state', 'WorldState service of the bridge for the kitchen view; empty = '
                            'none', None),
    'world_state_period_s': (1.0, 'period of the kitchen view updates (s)', FloatingPointRange(
        from_value=0.1, to_value=60.0, step=0.0)),
    'parse_timeout_s': (30.0, 'time-out of a /recipe/parse call (s)', FloatingPointRange(
        from_value=0.5, to_value=600.0, step=0.0)),
    'resolve_timeout_s': (5.0, 'time-out of one /akg/resolve_action call (s)', FloatingPointRange(
        from_value=0.5, to_value=120.0, step=0.0)),
    'goal_timeout_s': (10.0, 'time to wait for the ExecuteRecipe goal to be accepted (s)', FloatingPointRange(
        from_value=0.5, to_value=120.0, step=0.0)),
    'help_timeout_s': (5.0, 'time-out of a /bakebot/help_response call (s)', FloatingPointRange(
        from_value=0.5, to_value=60.0, step=0.0)),
    'sse_period_s': (0.2, 'period of the live-progress event stream (s)', FloatingPointRange(
        from_value=0.02, to_value=5.0, step=0.0)),
    'robot_period_s': (0.2, 'period of the robot drawing updates (s)', FloatingPointRange(
        from_value=0.02, to_value=5.0, step=0.0)),
    'max_text_chars': (20000, 'longest recipe text accepted (characters)', IntegerRange(
        from_value=100, to_value=1000000, step=1)),
    'max_body_bytes': (65536, 'largest request body accepted (bytes)', IntegerRange(
        from_value=1024, to_value=4000000, step=1)),
}


def declare(node) -> dict:
    """Declare the node's parameters (defaults + descriptors) and return their values."""
    values = {}
    for name, (default, description, rng) in PARAMS.items():
        desc = ParameterDescriptor(description=description, read_only=True)
        if isinstance(rng, IntegerRange):
            desc.integer_range = [rng]
        elif isinstance(rng, FloatingPointRange):
            desc.floating_point_range = [rng]
        values[name] = node.declare_parameter(name, default, desc).value
    return values


def build_parser() -> argparse.ArgumentParser:
    """Command-line options (they override the ROS parameters)."""
    p = argparse.ArgumentParser(prog='bakebot-web', description=__doc__.splitlines()[0])
    p.add_argument('--host', help='address to bind (default: parameter host, 127.0.0.1)')
    p.add_argument('--port', type=int, help='TCP port (default: parameter port, 8765)')
    p.add_argument('--coverage-dir', help='akg-coverage output directory for the coverage page')
    p.add_argument('--recipes-dir', help='directory of the example recipes')
    p.add_argument('--camera-topic', help='sensor_msgs/Image topic for the live camera view')
    return p


def default_recipes_dir() -> str:
    """The project's recipes/ (bakebot_bringup.paths, when installed: an optional dependency), or '' when not found."""
    try:
        from bakebot_bringup import paths
        return str(paths.recipes_dir())
    except (ImportError, FileNotFoundError):
        return ''


def main(argv: list[str] | None = None) -> int:
    """Entry point of `bakebot-web`."""
    argv = list(sys.argv if argv is None else [sys.argv[0]] + list(argv))
    args = build_parser().parse_args(remove_ros_args(argv)[1:])
    rclpy.init(args=argv)
    from bakebot_commander.commander import BakebotCommander
    commander = BakebotCommander('bakebot_web')
    node = commander.node
    server = None
    try:
        p = declare(node)
        for key in ('host', 'port', 'coverage_dir', 'recipes_dir', 'camera_topic'):
            if getattr(args, key) is not None:
                p[key] = getattr(args, key)
        if not (0 <= int(p['port']) <= 65535):
            node.get_logger().error(f'port {p["port"]} out of range')
            return 2
        limits = Limits(max_body_bytes=int(p['max_body_bytes']), max_text_chars=int(p['max_text_chars']))
        config = WebConfig(host=p['host'], port=int(p['port']), coverage_dir=p['coverage_dir'],
                           recipes_dir=p['recipes_dir'] or default_recipes_dir(),
                           sse_period_s=float(p['sse_period_s']), robot_period_s=float(p['robot_period_s']),
                           limits=limits)
        settings = GraphSettings(parse_timeout_s=float(p['parse_timeout_s']),
                                 resolve_timeout_s=float(p['resolve_timeout_s']),
                                 goal_timeout_s=float(p['goal_timeout_s']),
                                 help_timeout_s=float(p['help_timeout_s']), camera_topic=p['camera_topic'],
                                 plan_service=p['plan_service'], plan_timeout_s=float(p['plan_timeout_s']),
                                 world_state_service=p['world_state_service'],
                                 world_state_period_s=float(p['world_state_period_s']),
                                 robot_period_s=float(p['robot_period_s']))
        backend = RosGraphBackend(commander, settings)
        try:
            server = WebServer(WebApp(backend, config, RosLogger(node.get_logger())))
        except OSError as exc:
            node.get_logger().error(f'cannot listen on {config.host}:{config.port}: {exc}')
            return 1
        server.start()
        node.get_logger().info(f'bakebot-web serving {server.url}/ (coverage: {config.coverage_dir or "none"}, '
                               f'recipes: {config.recipes_dir or "none"})')
        done = threading.Event()
        while rclpy.ok() and not done.wait(0.2):
            pass
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if server is not None:
            server.stop()
        commander.close()
        rclpy.try_shutdown()
        # Watchdog for the interpreter's exit: once (seen once, with the whole graph stopping at the same time) the
        # deferred DDS participant teardown at garbage collection hung; this dumps the stacks and exits instead.
        faulthandler.dump_traceback_later(SHUTDOWN_WATCHDOG_S, exit=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
