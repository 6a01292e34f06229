"""`bakebot-record`: record the graph's topics into one rosbag2 (MCAP) bag per recipe execution.

The shell around `bagging`: raw (serialized) subscriptions, the execution segmentation driven by
`/bakebot/status`, and a clean close on SIGINT/SIGTERM (any number of them) so the bag stays readable.

Times in the bag are when the recorder received each message (the middleware's reception time). A latched topic
(/robot_description) received long before an execution is written into its bag at the bag's start, with the real
reception time kept in metadata.yaml's custom_data: it must not stretch the bag's Duration. `/diagnostics` carries
the counts at 1 Hz.
"""
from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message
from rclpy.signals import SignalHandlerOptions

from bakebot_bringup import paths
from bakebot_bringup.bagging import (META_LATCHED_PREFIX, META_LINGER_S, META_PREROLL_S, META_RECIPE_ID,
                                     TERMINAL_STATES, BufferedMessage, ExecutionSegmenter, McapBag, build_typestore,
                                     offered_qos, safe_bag_name)
from recipe_parser.diagnostics import OK, WARN, diagnostic_array
from recipe_parser.shutdown import stop_on_signals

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


def _bag_qos(profile: QoSProfile):
    """rclpy QoSProfile -> the rosbag2 offered QoS profile."""
    return offered_qos(int(profile.history), int(profile.depth), int(profile.reliability), int(profile.durability),
                       profile.deadline.nanoseconds, profile.lifespan.nanoseconds, int(profile.liveliness),
                       profile.liveliness_lease_duration.nanoseconds, profile.avoid_ros_namespace_conventions)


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
        self.declare_parameter('diagnostics_period_s', 1.0)
        gp = self.get_parameter
        self._bag_dir = Path(gp('bag_dir').value)
        topics = list(gp('topics').value)
        types = list(gp('types').value)
        if len(topics) != len(types):
            raise ValueError('recorder: parameters topics and types must have the same length')
        self._flush_period_s = float(gp('flush_period_s').value)
        self._linger_s = float(gp('linger_s').value)
        self._preroll_s = float(gp('preroll_s').value)
        self._single = gp('single_bag').value or None
        self._typestore = build_typestore(paths.interface_dirs())
        self._segmenter = ExecutionSegmenter(preroll_s=self._preroll_s)
        self._bag: McapBag | None = None
        self._bag_qos: dict[str, list] = {}     # topic -> offered QoS written into the open bag
        self._latched: dict[str, BufferedMessage] = {}
        self._close_timer = None
        self.closed_bags: list[Path] = []
        self._received = self._written = self._lost = self._write_errors = 0
        self._last_error = ''
        from bakebot_interfaces.msg import ExecutionStatus
        self._status_type = ExecutionStatus
        self._sub_qos: dict[str, QoSProfile] = {}
        for topic, msgtype in zip(topics, types):
            qos = QoSProfile(depth=500, reliability=ReliabilityPolicy.RELIABLE)
            if topic in _LATCHED:
                qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                                 durability=DurabilityPolicy.TRANSIENT_LOCAL)
            self._sub_qos[topic] = qos
            events = SubscriptionEventCallbacks(message_lost=lambda info, t=topic: self._on_lost(t, info))
            self.create_subscription(_import_type(msgtype), topic,
                                     lambda data, info, t=topic, m=msgtype: self._on_message(t, m, data, info),
                                     qos, raw=True, event_callbacks=events)
        self.create_timer(self._flush_period_s, self._flush)
        self._diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.create_timer(float(gp('diagnostics_period_s').value), self._publish_diagnostics)
        if self._single:
            self._open(Path(self._single), self.get_clock().now().nanoseconds, recipe_id='')
        self.get_logger().info(f'recording {len(topics)} topics into '
                               f'{self._single or str(self._bag_dir) + "/<recipe_id>"}')

    # -- bags ---------------------------------------------------------------------------------
    def _open(self, path: Path, start_ns: int, recipe_id: str) -> None:
        if path.exists():
            suffix = 1
            while Path(f'{path}_{suffix}').exists():
                suffix += 1
            path = Path(f'{path}_{suffix}')
        path.parent.mkdir(parents=True, exist_ok=True)
        self._bag = McapBag(path, self._typestore, flush_period_s=self._flush_period_s,
                            custom_data={META_RECIPE_ID: recipe_id, META_PREROLL_S: self._preroll_s,
                                         META_LINGER_S: self._linger_s})
        self._bag_qos = {}
        for msg in self._latched.values():
            # the latched copy goes in at the bag's start; when it really arrived is kept in custom_data
            self._bag.set_custom_data(META_LATCHED_PREFIX + msg.topic, str(msg.stamp_ns))
            self._write(replace(msg, stamp_ns=max(msg.stamp_ns, start_ns)))
        self.get_logger().info(f'bag opened: {path}')

    def _close(self) -> None:
        if self._close_timer is not None:
            self._close_timer.cancel()
            self.destroy_timer(self._close_timer)
            self._close_timer = None
        if self._bag is None:
            return
        bag, self._bag = self._bag, None
        try:
            bag.close()
        except Exception as exc:  # noqa: BLE001 - disk full or gone: say so, keep recording the next one
            self._error(f'closing {bag.path} failed: {exc}')
            return
        self.closed_bags.append(bag.path)
        total = sum(bag.counts.values())
        self.get_logger().info(f'bag closed: {bag.path} ({total} messages)')

    def _write(self, msg: BufferedMessage) -> None:
        if msg.topic not in self._bag_qos:
            self._bag_qos[msg.topic] = self._offered_qos(msg.topic)
        try:
            self._bag.write(msg, self._bag_qos[msg.topic])
            self._written += 1
        except Exception as exc:  # noqa: BLE001 - count and report; the node keeps recording
            self._write_errors += 1
            self._error(f'writing {msg.topic} to {self._bag.path} failed: {exc}')

    def _offered_qos(self, topic: str) -> list:
        """What the topic's publishers offer (as `ros2 bag record` stores it); our own profile if none is left."""
        infos = self.get_publishers_info_by_topic(topic)
        profiles = [_bag_qos(info.qos_profile) for info in infos]
        if not profiles:
            own = self._sub_qos[topic]
            profiles = [_bag_qos(QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=own.depth,
                                            reliability=own.reliability, durability=own.durability))]
        return profiles

    # -- messages -----------------------------------------------------------------------------
    def _on_message(self, topic: str, msgtype: str, data: bytes, info: dict) -> None:
        self._received += 1
        stamp = int(info.get('received_timestamp') or 0) or self.get_clock().now().nanoseconds
        msg = BufferedMessage(topic, msgtype, stamp, bytes(data))
        if topic in _LATCHED:
            self._latched[topic] = msg
        if topic == '/bakebot/status' and not self._single:
            self._on_status(msg)
        if self._bag is not None:
            self._write(msg)
        elif not self._single and topic not in _LATCHED:   # latched copies are written when a bag opens
            self._segmenter.buffer(msg)

    def _on_status(self, msg: BufferedMessage) -> None:
        status = deserialize_message(msg.data, self._status_type)
        to_open, to_close = self._segmenter.on_status(status.recipe_id, status.state)
        if to_close is not None or (to_open is not None and self._bag is not None):
            self._close()
        if to_open is not None:
            preroll = self._segmenter.drain_preroll()
            start_ns = min([m.stamp_ns for m in preroll] + [msg.stamp_ns])
            self._open(self._bag_dir / safe_bag_name(to_open), start_ns, recipe_id=to_open)
            for old in preroll:
                self._write(old)
        if status.state in TERMINAL_STATES and status.recipe_id == self._segmenter.active_id \
                and self._bag is not None and self._close_timer is None:
            # the terminal status itself is written by the caller; keep recording a little longer
            self._segmenter.active_id = None
            self._close_timer = self.create_timer(self._linger_s, self._close)

    def _on_lost(self, topic: str, info) -> None:
        self._lost += info.total_count_change
        self._error(f'{topic}: DDS lost {info.total_count_change} messages before the recorder got them')

    def _error(self, text: str) -> None:
        self._last_error = text[:300]
        self.get_logger().error(text)

    def _flush(self) -> None:
        if self._bag is not None:
            self._bag.flush_if_due()

    def _publish_diagnostics(self) -> None:
        values = [('received', self._received), ('written', self._written),
                  ('not_in_any_bag', self._segmenter.aged_out), ('lost_in_transport', self._lost),
                  ('write_errors', self._write_errors), ('bags_closed', len(self.closed_bags)),
                  ('open_bag', str(self._bag.path) if self._bag else ''), ('last_error', self._last_error)]
        bad = self._lost or self._write_errors
        self._diag_pub.publish(diagnostic_array(
            self.get_clock().now().to_msg(), 'bakebot_recorder: bags', WARN if bad else OK,
            self._last_error if bad else ('recording' if self._bag else 'waiting for an execution'),
            [(k, str(v)) for k, v in values]))

    def shutdown(self) -> None:
        """Close the open bag (summary + metadata.yaml)."""
        self._close()


def main(argv: list[str] | None = None) -> int:
    """Entry point of `bakebot-record`; SIGINT/SIGTERM (any number) close the bag and exit 0."""
    stop = stop_on_signals()
    args_in = sys.argv[1:] if argv is None else argv
    ros_args = rclpy.utilities.remove_ros_args(['bakebot-record'] + list(args_in))[1:]
    parser = argparse.ArgumentParser(prog='bakebot-record', description=__doc__.splitlines()[0])
    parser.add_argument('-o', '--output', help='record everything into this one bag instead of one per recipe')
    opts = parser.parse_args(ros_args)
    rclpy.init(args=['bakebot-record'] + list(args_in), signal_handler_options=SignalHandlerOptions.NO)
    node = None
    executor = SingleThreadedExecutor()
    try:
        node = Recorder(single_bag=opts.output)
        executor.add_node(node)
        while not stop.is_set():   # spun here, not in a daemon thread: nothing is inside rclpy at exit
            executor.spin_once(timeout_sec=0.1)
    except ExternalShutdownException:
        pass
    finally:
        if node is not None:
            node.shutdown()
        executor.shutdown(timeout_sec=2.0)
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
