"""Clean stops for the graph's processes: the first SIGINT/SIGTERM sets an event, any later one is ignored.

Why: rclpy's default handler turns SIGINT into KeyboardInterrupt in the main thread. Under `ros2 launch` Ctrl-C
reaches a node twice (once from the terminal's process group, once from launch), so the second one landed inside
`destroy_node()` as a traceback and exit -2. Installed first thing in `main()` (with `rclpy.init(...,
signal_handler_options=SignalHandlerOptions.NO)`), the handler turns every stop into an orderly one, exit 0.
Later signals are set to SIG_IGN rather than handled: Python resets handled signals to SIG_DFL while the
interpreter finalizes, so a second Ctrl-C there would still kill the process with -2.

The other half of a clean exit is in each `main()`: no daemon thread may still be inside rclpy when the
interpreter exits (Python ends such threads with a forced unwind that C++ turns into `terminate called without an
active exception`, exit -6); spin in the main thread and join the threads that publish.
"""
from __future__ import annotations

import signal
import threading

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)


def stop_on_signals(signals=STOP_SIGNALS) -> threading.Event:
    """Install handlers: the first stop signal sets the returned event, the ones after it are ignored."""
    stop = threading.Event()

    def _request(_signum, _frame) -> None:
        for sig in signals:
            signal.signal(sig, signal.SIG_IGN)
        stop.set()

    for sig in signals:
        signal.signal(sig, _request)
    return stop
