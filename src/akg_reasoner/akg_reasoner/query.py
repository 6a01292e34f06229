"""Read-only, bounded SPARQL SELECT over the AKG (row limit, time limit; no update/LOAD/SERVICE/FROM)."""
from __future__ import annotations

import ctypes
import re
import threading
import time
from dataclasses import dataclass, field
from typing import List, Mapping, Optional

import rdflib
from rdflib.plugins.sparql import prepareQuery
from rdflib.plugins.sparql.parserutils import CompValue

from .published import PUBLISHED_PREFIXES

MAX_QUERY_CHARS = 20000


class QueryTimeout(Exception):
    """Raised inside the worker thread to stop a query that ran past its time limit."""


def _interrupt(thread: threading.Thread) -> None:
    """Raise QueryTimeout in a thread (rdflib evaluates in pure Python, so it stops promptly)."""
    if thread.ident is not None:
        ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(thread.ident), ctypes.py_object(QueryTimeout))


@dataclass
class QueryResult:
    """Result of a bounded SELECT: columns, rows of N3 strings, truncation flag, error."""

    ok: bool
    columns: List[str] = field(default_factory=list)
    rows: List[List[str]] = field(default_factory=list)
    truncated: bool = False
    error: str = ''
    elapsed_s: float = 0.0

    def to_dict(self) -> dict:
        """Return the JSON form."""
        return {'ok': self.ok, 'error': self.error, 'columns': self.columns, 'rows': self.rows,
                'truncated': self.truncated, 'elapsed_s': self.elapsed_s}


def _contains(node, names) -> bool:
    stack = [node]
    while stack:
        n = stack.pop()
        if isinstance(n, CompValue):
            if n.name in names:
                return True
            stack.extend(n.values())
        elif isinstance(n, (list, tuple)):
            stack.extend(n)
        elif isinstance(n, dict):
            stack.extend(n.values())
    return False


_PREFIX_DECL = re.compile(r'(?i)\bPREFIX\s+([A-Za-z][\w.-]*)?\s*:')


def _with_published_prefixes(text: str) -> str:
    """Declare the published graphs' prefixes (cut:, soma:, foodon:/obo:, mix:...) the query does not declare
    itself, so a query written for the published cutting graph's notebooks (no PREFIX lines) runs as is."""
    declared = {m.group(1) or '' for m in _PREFIX_DECL.finditer(text)}
    # only the prefixes the text uses: rdflib keeps one prefix per namespace (foodon: and obo: are one)
    head = ''.join(f'PREFIX {k}: <{v}>\n' for k, v in PUBLISHED_PREFIXES.items()
                   if k not in declared and re.search(rf'(?<![\w.-]){k}:', text))
    return head + text


def check_select(text: str):
    """Parse text as a SPARQL query; return the prepared query or raise ValueError why not allowed."""
    if not isinstance(text, str) or not text.strip():
        raise ValueError('query is empty')
    if len(text) > MAX_QUERY_CHARS:
        raise ValueError(f'query is too long ({len(text)} > {MAX_QUERY_CHARS} characters)')
    try:
        q = prepareQuery(_with_published_prefixes(text))
    except Exception as exc:  # noqa: BLE001 - rdflib raises many parse error types
        msg = str(exc).splitlines()[0][:200]
        raise ValueError(f'not a read-only SPARQL query (updates, LOAD, CLEAR... are refused): {msg}') from exc
    if q.algebra.name != 'SelectQuery':
        raise ValueError(f'only SELECT is allowed, got {q.algebra.name}')
    if _contains(q.algebra, {'ServiceGraphPattern'}):
        raise ValueError('SERVICE (federated query) is refused')
    if q.algebra.get('datasetClause') or _contains(q.algebra, {'datasetClause'}):
        raise ValueError('FROM / FROM NAMED is refused (the query runs on the AKG only)')
    return q


class BoundedQueryRunner:
    """Run one SELECT at a time in a worker thread, stop at max_rows or timeout_s."""

    def __init__(self, graph: rdflib.Graph, lock: threading.RLock):
        self.graph = graph
        self.lock = lock
        self._busy = threading.Lock()

    def run(self, text: str, max_rows: int, timeout_s: float, bindings: Optional[Mapping[str, object]] = None) -> QueryResult:
        """Run a checked SELECT; bindings (variable -> rdflib term) go in as initBindings, never into the text."""
        t0 = time.perf_counter()
        try:
            q = check_select(text)
        except ValueError as exc:
            return QueryResult(False, error=str(exc))
        if not self._busy.acquire(timeout=timeout_s):
            return QueryResult(False, error='another query is still running (time limit exceeded earlier); retry later')
        out = QueryResult(True)
        stop = threading.Event()

        def work() -> None:
            try:
                with self.lock:
                    res = self.graph.query(q, initBindings=dict(bindings) if bindings else None)
                    out.columns = [str(v) for v in (res.vars or [])]
                    for row in res:
                        if stop.is_set():
                            return
                        if len(out.rows) >= max_rows:
                            out.truncated = True
                            return
                        out.rows.append([v.n3() if v is not None else '' for v in row])
            except QueryTimeout:
                out.ok = False
                out.error = 'stopped at the time limit'
            except Exception as exc:  # noqa: BLE001 - report evaluation errors to the caller
                out.ok = False
                out.error = f'query failed: {str(exc)[:200]}'
            finally:
                self._busy.release()

        th = threading.Thread(target=work, daemon=True, name='akg-query')
        th.start()
        th.join(timeout_s)
        out.elapsed_s = time.perf_counter() - t0
        if th.is_alive():
            stop.set()
            # rdflib swallows some exceptions (broad excepts in its evaluation), so one async exception may be
            # lost: keep raising it until the worker is gone (bounded), so the next query is not blocked
            deadline = time.perf_counter() + 5.0
            while th.is_alive() and time.perf_counter() < deadline:
                _interrupt(th)
                th.join(0.02)
            return QueryResult(False, columns=list(out.columns), rows=[], error=f'query exceeded the time limit of {timeout_s:g} s',
                               elapsed_s=out.elapsed_s)
        return out
