"""`bakebot-record`: record the graph's topics into one rosbag2 (MCAP) bag per recipe execution.

The shell around `bagging`: raw (serialized) subscriptions, the execution segmentation driven by
`/bakebot/status`, and a clean close on SIGINT/SIGTERM so the bag stays readable.
"""
from __future__ import annotations

import argparse
import signal
import sys
from pathlib import Path

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message

from bakebot_bringup import paths
from bakebot_bringup.bagging import (TERMINAL_STATES, BufferedMessage, ExecutionSegmenter, McapBag,
                                     build_typestore, safe_bag_name)

DEFAULT_TOPICS = [
    ('/recipe/text', 'std_msgs/msg/String'),
    ('/recipe/parsed', 'bakebot_interfaces/msg/ParsedRecipe'),
    ('/recipe/verbs', 'bakebot_interfaces/msg/ActionVerb'),
    ('/bakebot/status', 'bakebot_interfaces/msg/ExecutionStatus'),
    ('/bakebot/help_request', 'bakebot_interfaces/msg/HelpRequest'),
    ('/joint_states', 'sensor_msgs/msg/JointState'),
    ('/robot_description', 'std_msgs/msg/String'),
]
_LATCHED = {'/robot_description'}


def _import_type(msgtype: str):
    pkg, kind, name = msgtype.split('/')
    module = __import__(f'{pkg}.{kind}', fromlist=[name])
    return getattr(module, name)


class Recorder(Node):
    """Records the configured topics; a new bag per recipe id seen on /bakebot/status."""

    def __init__(self, single_bag: str | None = None) -> None:
        super().__init__('bakebot_recorder')
        self.declare_parameter('bag_dir', 'bags')
        self.declare_parameter('topics', [t for t, _ in DEFAULT_TOPICS])
        self.declare_parameter('types', [m for _, m in DEFAULT_TOPICS])
        self.declare_parameter('flush_period_s', 0.5)
        self.declare_parameter('linger_s', 1.0)
        self.declare_parameter('preroll_s', 3.0)
        self.declare_parameter('single_bag', single_bag or '')
        gp = self.get_parameter
        self._bag_dir = Path(gp('bag_dir').value)
        topics = list(gp('topics').value)
        types = list(gp('types').value)
        if len(topics) != len(types):
            raise ValueError('recorder: parameters topics and types must have the same length')
        self._flush_period_s = float(gp('flush_period_s').value)
        self._linger_s = float(gp('linger_s').value)
        self._single = gp('single_bag').value or None
        self._typestore = build_typestore(paths.interface_dirs())
        self._segmenter = ExecutionSegmenter(preroll_s=float(gp('preroll_s').value))
        self._bag: McapBag | None = None
        self._latched: dict[str, BufferedMessage] = {}
        self._close_timer = None
        self.closed_bags: list[Path] = []
        from bakebot_interfaces.msg import ExecutionStatus
        self._status_type = ExecutionStatus
        for topic, msgtype in zip(topics, types):
            qos = QoSProfile(depth=500, reliability=ReliabilityPolicy.RELIABLE)
            if topic in _LATCHED:
                qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                                 durability=DurabilityPolicy.TRANSIENT_LOCAL)
            self.create_subscription(_import_type(msgtype), topic,
                                     lambda data, t=topic, m=msgtype: self._on_message(t, m, data),
                                     qos, raw=True)
        self.create_timer(self._flush_period_s, self._flush)
        if self._single:
            self._open(Path(self._single))
        self.get_logger().info(f'recording {len(topics)} topics into '
                               f'{self._single or str(self._bag_dir) + "/<recipe_id>"}')

    def _open(self, path: Path) -> None:
        if path.exists():
            suffix = 1
            while Path(f'{path}_{suffix}').exists():
                suffix += 1
            path = Path(f'{path}_{suffix}')
        path.parent.mkdir(parents=True, exist_ok=True)
        self._bag = McapBag(path, self._typestore, flush_period_s=self._flush_period_s)
        for msg in self._latched.values():
            self._bag.write(msg)
        self.get_logger().info(f'bag opened: {path}')

    def _close(self) -> None:
        if self._close_timer is not None:
            self._close_timer.cancel()
            self.destroy_timer(self._close_timer)
            self._close_timer = None
        if self._bag is None:
            return
        bag, self._bag = self._bag, None
        bag.close()
        self.closed_bags.append(bag.path)
        total = sum(bag.counts.values())
        self.get_logger().info(f'bag closed: {bag.path} ({total} messages)')

    def _on_message(self, topic: str, msgtype: str, data: bytes) -> None:
        msg = BufferedMessage(topic, msgtype, self.get_clock().now().nanoseconds, bytes(data))
        if topic in _LATCHED:
            self._latched[topic] = msg
        if topic == '/bakebot/status' and not self._single:
            self._on_status(msg)
        if self._bag is not None:
            self._bag.write(msg)
        elif not self._single:
            self._segmenter.buffer(msg)

    def _on_status(self, msg: BufferedMessage) -> None:
        status = deserialize_message(msg.data, self._status_type)
        to_open, to_close = self._segmenter.on_status(status.recipe_id, status.state)
        if to_close is not None or (to_open is not None and self._bag is not None):
            self._close()
        if to_open is not None:
            self._open(self._bag_dir / safe_bag_name(to_open))
            for old in self._segmenter.drain_preroll():
                self._bag.write(old)
        if status.state in TERMINAL_STATES and status.recipe_id == self._segmenter.active_id \
                and self._bag is not None and self._close_timer is None:
            # the terminal status itself is written by the caller; keep recording a little longer
            self._segmenter.active_id = None
            self._close_timer = self.create_timer(self._linger_s, self._close)

    def _flush(self) -> None:
        if self._bag is not None:
            self._bag.flush_if_due()

    def shutdown(self) -> None:
        """Close the open bag (summary + metadata.yaml)."""
        self._close()


def main(argv: list[str] | None = None) -> int:
    """Entry point of `bakebot-record`."""
    args_in = sys.argv[1:] if argv is None else argv
    ros_args = rclpy.utilities.remove_ros_args(['bakebot-record'] + list(args_in))[1:]
    parser = argparse.ArgumentParser(prog='bakebot-record', description=__doc__.splitlines()[0])
    parser.add_argument('-o', '--output', help='record everything into this one bag instead of one per recipe')
    opts = parser.parse_args(ros_args)
    rclpy.init(args=['bakebot-record'] + list(args_in))
    node = Recorder(single_bag=opts.output)
    signal.signal(signal.SIGTERM, lambda *_: rclpy.try_shutdown())
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
