"""/diagnostics (diagnostic_msgs/DiagnosticArray, read by rqt_robot_monitor and Foxglove) for the graph's nodes.

`Level` is plain Python; `diagnostic_array` imports the message lazily, so this module imports without ROS.
The recorder (bakebot_bringup) uses it too.
"""
from __future__ import annotations

from typing import Iterable

OK, WARN, ERROR = 0, 1, 2   # diagnostic_msgs/DiagnosticStatus levels


def level_for(dropped_since_last: int, queue_depth: int, queue_limit: int) -> tuple[int, str]:
    """WARN while texts are being dropped or the queue is over 80 % full; else OK."""
    if dropped_since_last > 0:
        return WARN, f'overloaded: {dropped_since_last} dropped in the last period'
    if queue_limit and queue_depth > 0.8 * queue_limit:
        return WARN, f'queue {queue_depth}/{queue_limit}'
    return OK, 'ok'


def diagnostic_array(stamp, name: str, level: int, message: str, values: Iterable[tuple[str, str]],
                     hardware_id: str = ''):
    """One DiagnosticArray with one DiagnosticStatus `name` ("<node>: <what>", the ROS convention)."""
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
    status = DiagnosticStatus(level=bytes([level]), name=name, message=message, hardware_id=hardware_id,
                              values=[KeyValue(key=k, value=v) for k, v in values])
    array = DiagnosticArray(status=[status])
    array.header.stamp = stamp
    return array
