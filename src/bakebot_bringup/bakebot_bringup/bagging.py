"""Rosbag2 (MCAP storage) writing for the recorder: one bag per recipe execution.

Plain Python over `rosbags`; the node hands it serialized CDR messages with the time it received them. Chunks are
closed and the file flushed at least every `flush_period_s`, so a SIGKILL loses at most that much (the bag is then
recovered with `bakebot-bag-reindex`). Each topic's `offered_qos_profiles` (what its publishers offered) go into
metadata.yaml and the MCAP channel, so a replay offers the same QoS and re-latches /robot_description.
"""
from __future__ import annotations

import re
import time
from collections import deque
from dataclasses import dataclass, field
from pathlib import Path

from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.typesys import Stores, get_typestore, get_types_from_msg

TERMINAL_STATES = frozenset({'done', 'done_with_deviations', 'failed', 'canceled', 'error'})
_SAFE_ID = re.compile(r'[^A-Za-z0-9_.-]+')
_INFINITE_NS = 2 ** 63 - 1
# custom_data keys of the bags (metadata.yaml); `bakebot-bag-info --check` reads them
META_RECIPE_ID = 'bakebot.recipe_id'
META_PREROLL_S = 'bakebot.preroll_s'
META_LINGER_S = 'bakebot.linger_s'
META_LATCHED_PREFIX = 'bakebot.latched_received_ns.'   # + topic: when the recorder really got the latched copy


def build_typestore(interface_dirs: list[Path]):
    """Jazzy's standard types plus every .msg of bakebot_interfaces found in `interface_dirs`."""
    store = get_typestore(Stores.ROS2_JAZZY)
    types: dict = {}
    seen: set[str] = set()
    for base in interface_dirs:
        for msg in sorted(Path(base).glob('msg/*.msg')):
            if msg.stem in seen:
                continue
            seen.add(msg.stem)
            types.update(get_types_from_msg(msg.read_text(), f'bakebot_interfaces/msg/{msg.stem}'))
    store.register(types)
    return store


def safe_bag_name(recipe_id: str) -> str:
    """A directory name derived from a recipe id (no path separators, never empty)."""
    name = _SAFE_ID.sub('_', recipe_id).strip('._')[:120]
    return name or 'recipe'


def qos_time(ns: int) -> QosTime:
    """A rosbag2 QoS duration; infinite as rosbag2 writes it (RMW_DURATION_INFINITE)."""
    if ns >= _INFINITE_NS:
        return QosTime(sec=2147483647, nsec=4294967295)
    sec, nsec = divmod(int(ns), 1_000_000_000)
    return QosTime(sec=sec, nsec=nsec)


def offered_qos(history: int, depth: int, reliability: int, durability: int, deadline_ns: int = _INFINITE_NS,
                lifespan_ns: int = _INFINITE_NS, liveliness: int = 1, lease_ns: int = _INFINITE_NS,
                avoid_ros_namespace_conventions: bool = False) -> Qos:
    """A rosbag2 offered QoS profile from rmw enum values (the same numbers rclpy's QoSProfile carries)."""
    return Qos(history=QosHistory(int(history)), depth=int(depth), reliability=QosReliability(int(reliability)),
               durability=QosDurability(int(durability)), deadline=qos_time(deadline_ns),
               lifespan=qos_time(lifespan_ns), liveliness=QosLiveliness(int(liveliness)),
               liveliness_lease_duration=qos_time(lease_ns),
               avoid_ros_namespace_conventions=bool(avoid_ros_namespace_conventions))


@dataclass
class BufferedMessage:
    """A serialized message waiting for a bag."""

    topic: str
    msgtype: str
    stamp_ns: int
    data: bytes


class McapBag:
    """One open rosbag2 bag with MCAP storage, with periodic chunk flushing."""

    def __init__(self, path: Path, typestore, flush_period_s: float = 0.5,
                 custom_data: dict[str, str] | None = None) -> None:
        self.path = Path(path)
        self._typestore = typestore
        self._writer = Writer(self.path, version=9, storage_plugin=StoragePlugin.MCAP)
        self._writer.open()
        for key, value in (custom_data or {}).items():
            self._writer.set_custom_data(key, str(value))
        self._connections: dict[str, object] = {}
        self._flush_period_s = flush_period_s
        self._last_flush = time.monotonic()
        self.counts: dict[str, int] = {}
        self.flushed_messages = 0   # messages on disk as of the last flush (what a SIGKILL cannot lose)

    def write(self, msg: BufferedMessage, qos: list[Qos] | None = None) -> None:
        """Append one serialized message; `qos` (its publishers' offered profiles) is used for a new topic."""
        conn = self._connections.get(msg.topic)
        if conn is None:
            conn = self._writer.add_connection(msg.topic, msg.msgtype, typestore=self._typestore,
                                               offered_qos_profiles=list(qos or ()))
            self._connections[msg.topic] = conn
        self._writer.write(conn, msg.stamp_ns, msg.data)
        self.counts[msg.topic] = self.counts.get(msg.topic, 0) + 1
        self.flush_if_due()

    def flush_if_due(self, force: bool = False) -> None:
        """Close the pending MCAP chunk and flush the file when the flush period has passed."""
        now = time.monotonic()
        if not force and now - self._last_flush < self._flush_period_s:
            return
        self._last_flush = now
        storage = getattr(self._writer, 'storage', None)
        chunk = getattr(storage, 'chunk', None)
        if storage is None or chunk is None:
            return
        if chunk.bio.tell():
            storage.close_chunk()
        bio = getattr(storage, 'bio', None)
        if bio is not None:
            bio.flush()
        self.flushed_messages = sum(self.counts.values())

    def set_custom_data(self, key: str, value: str) -> None:
        """A key of metadata.yaml's custom_data (written at close)."""
        self._writer.set_custom_data(key, str(value))

    def close(self) -> None:
        """Write the MCAP summary and metadata.yaml."""
        self._writer.close()


@dataclass
class ExecutionSegmenter:
    """Decides which bag a message goes to: a new bag per recipe execution, keyed by recipe id.

    Messages seen while no execution is active are kept in a pre-roll buffer (`preroll_s`) so the recipe text that
    started an execution lands in its bag.
    """

    preroll_s: float = 3.0
    max_preroll: int = 5000
    active_id: str | None = None
    preroll: deque = field(default_factory=deque)
    aged_out: int = 0   # messages seen while no execution ran, older than the pre-roll: in no bag, by design

    def on_status(self, recipe_id: str, state: str) -> tuple[str | None, str | None]:
        """Return (bag to open, bag to close) for a status update."""
        to_open = to_close = None
        # any state of a new recipe opens its bag; a terminal one too (a refused recipe: a bag with its status)
        if recipe_id and recipe_id != self.active_id and state != 'idle':
            to_close = self.active_id
            to_open = recipe_id
            self.active_id = recipe_id
        return to_open, to_close

    def buffer(self, msg: BufferedMessage) -> None:
        """Keep a message for the next bag (bounded by age and count); count the ones that age out unrecorded."""
        self.preroll.append(msg)
        horizon = msg.stamp_ns - int(self.preroll_s * 1e9)
        while self.preroll and (self.preroll[0].stamp_ns < horizon or len(self.preroll) > self.max_preroll):
            self.preroll.popleft()
            self.aged_out += 1

    def drain_preroll(self) -> list[BufferedMessage]:
        """Messages buffered so far, oldest first; the buffer is emptied."""
        out = list(self.preroll)
        self.preroll.clear()
        return out
