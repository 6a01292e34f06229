"""What the reasoner reports on /diagnostics: requests received, answered, refused and failed, the last error.

Plain Python (no ROS): the node counts every /akg/resolve_action and /akg/query request here and publishes
``values()`` with the graph's helper (``recipe_parser.diagnostics.diagnostic_array``).

- answered: an ``ok`` response (a verb the AKG does not place is still answered: ``match_kind: none``, ok);
- refused: an ``ok: false`` response to bad input (empty or oversized verb, a refused SPARQL query);
- failed: an exception inside the reasoner (the service still answers ``ok: false``, "internal error").
"""
from __future__ import annotations

import threading

OK, WARN = 0, 1   # diagnostic_msgs/DiagnosticStatus levels
SERVICES = ('resolve', 'query')


class ReasonerDiagnostics:
    """Thread-safe counters per service (the node may serve resolve and query in parallel)."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self.counts = {s: {'received': 0, 'answered': 0, 'refused': 0, 'failed': 0} for s in SERVICES}
        self.last_error = ''
        self._last_failed = False

    def received(self, service: str) -> None:
        with self._lock:
            self.counts[service]['received'] += 1

    def answered(self, service: str, ok: bool, error: str = '') -> None:
        """One response sent: ``ok`` or refused with ``error``."""
        with self._lock:
            self.counts[service]['answered' if ok else 'refused'] += 1
            if not ok:
                self.last_error = f'{service} refused: {error}'
            self._last_failed = False

    def failed(self, service: str, error: str) -> None:
        with self._lock:
            self.counts[service]['failed'] += 1
            self.last_error = f'{service} failed: {error}'
            self._last_failed = True

    def values(self) -> list[tuple[str, str]]:
        """Totals first (received, answered, refused, failed, last_error), then per service."""
        with self._lock:
            totals = {k: sum(c[k] for c in self.counts.values()) for k in ('received', 'answered', 'refused',
                                                                            'failed')}
            pairs = list(totals.items()) + [('last_error', self.last_error)]
            pairs += [(f'{s}_{k}', v) for s in SERVICES for k, v in self.counts[s].items()]
        return [(k, str(v)) for k, v in pairs]

    def level(self) -> tuple[int, str]:
        """WARN after an internal error until the next request is answered; else OK."""
        with self._lock:
            return (WARN, f'last error: {self.last_error}') if self._last_failed else (OK, 'ok')
