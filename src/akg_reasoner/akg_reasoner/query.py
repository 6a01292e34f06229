"""Read-only, bounded SPARQL SELECT and ASK over the AKG (row limit, time limit; no update/LOAD/SERVICE/FROM).

rdflib orders a basic graph pattern's triples by their number of unbound terms only, so a query in the
published cutting graph's shape (``foodon:X rdfs:subClassOf* ?r . ?r owl:onProperty soma:hasDisposition .
?l rdf:first cut:Peelability ...``) starts with a cross product of the unconnected one-variable patterns and
evaluates the property path for each combination (4 s on the AKG). ``plan_bgps`` orders the triples instead
by the matches each is expected to give, estimated from the graph's counts with the variables already bound
(greedy join order): the same query takes milliseconds. A BGP is a conjunction, so the order changes no
answer. Parsed and planned queries are cached by text.

An ASK answers one row in one column ``ask``: ``"true"^^xsd:boolean`` or ``"false"^^xsd:boolean``
(QueryGraph has no boolean field; ``QueryResult.ask`` holds the bool).
"""
from __future__ import annotations

import ctypes
import re
import threading
import time
from collections import OrderedDict
from dataclasses import dataclass, field
from typing import Dict, List, Mapping, Optional, Sequence, Set, Tuple

import rdflib
from rdflib.paths import Path as RdfPath
from rdflib.plugins.sparql import CUSTOM_EVALS, prepareQuery
from rdflib.plugins.sparql.evaluate import evalBGP
from rdflib.plugins.sparql.parserutils import CompValue
from rdflib.term import BNode, Literal, Variable

from .published import PUBLISHED_PREFIXES

MAX_QUERY_CHARS = 20000
ALLOWED_FORMS = {'SelectQuery': 'SELECT', 'AskQuery': 'ASK'}
ASK_COLUMN = 'ask'
PREPARED_CACHE_SIZE = 256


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
    ask: Optional[bool] = None      # the answer of an ASK (also its one row: column 'ask', an xsd:boolean)

    def to_dict(self) -> dict:
        """Return the JSON form."""
        out = {'ok': self.ok, 'error': self.error, 'columns': self.columns, 'rows': self.rows,
               'truncated': self.truncated, 'elapsed_s': self.elapsed_s}
        if self.ask is not None:
            out['ask'] = self.ask
        return out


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
    """Parse text as a read-only SPARQL query (SELECT or ASK); return the prepared query or raise ValueError
    why it is not allowed. (The name is kept from when only SELECT was allowed.)"""
    if not isinstance(text, str) or not text.strip():
        raise ValueError('query is empty')
    if len(text) > MAX_QUERY_CHARS:
        raise ValueError(f'query is too long ({len(text)} > {MAX_QUERY_CHARS} characters)')
    try:
        q = prepareQuery(_with_published_prefixes(text))
    except Exception as exc:  # noqa: BLE001 - rdflib raises many parse error types
        msg = str(exc).splitlines()[0][:200]
        raise ValueError(f'not a read-only SPARQL query (updates, LOAD, CLEAR... are refused): {msg}') from exc
    if q.algebra.name not in ALLOWED_FORMS:
        raise ValueError(f'only SELECT and ASK are allowed, got {q.algebra.name}')
    if _contains(q.algebra, {'ServiceGraphPattern'}):
        raise ValueError('SERVICE (federated query) is refused')
    if q.algebra.get('datasetClause') or _contains(q.algebra, {'datasetClause'}):
        raise ValueError('FROM / FROM NAMED is refused (the query runs on the AKG only)')
    return q


# ---------------------------------------------------------------------- join order
def _is_var(term) -> bool:
    return isinstance(term, (Variable, BNode))


class GraphStats:
    """Counts the join-order estimates need: triples, distinct subjects and objects, per predicate."""

    def __init__(self, graph: rdflib.Graph):
        self.graph = graph
        self.size = len(graph)
        per: Dict[object, Tuple[int, Set, Set]] = {}
        subjects: Set = set()
        objects: Set = set()
        for s, p, o in graph:
            n, ss, oo = per.get(p, (0, set(), set()))
            ss.add(s)
            oo.add(o)
            per[p] = (n + 1, ss, oo)
            subjects.add(s)
            objects.add(o)
        self.predicates = {p: (n, len(ss), len(oo)) for p, (n, ss, oo) in per.items()}
        self.n_subjects = max(1, len(subjects))
        self.n_objects = max(1, len(objects))
        self.n_predicates = max(1, len(per))

    def count(self, s, p, o) -> int:
        """Triples matching (s, p, o), None a wildcard."""
        if s is None and o is None:
            return self.predicates.get(p, (0, 0, 0))[0] if p is not None else self.size
        return sum(1 for _ in self.graph.triples((s, p, o)))


def estimate(triple, bound: Set, stats: GraphStats) -> float:
    """Expected matches of one triple pattern for one binding of the variables in bound."""
    s, p, o = triple
    sb, ob = _is_var(s) and s in bound, _is_var(o) and o in bound
    s_const, o_const = not _is_var(s), not _is_var(o)
    if isinstance(p, RdfPath):
        # a path from a known node gives its closure (a few classes); with both ends open it is the whole graph
        if (s_const or sb) and (o_const or ob):
            return 1.0
        if s_const or sb or o_const or ob:
            return 20.0
        return float(stats.size) * 10.0
    p_const = not _is_var(p)
    if p_const:
        n, ds, do = stats.predicates.get(p, (0, 1, 1))
    else:
        n, ds, do = stats.size, stats.n_subjects, stats.n_objects
    est = float(stats.count(s if s_const else None, p if p_const else None, o if o_const else None))
    if sb:
        est /= max(1, ds)
    if ob:
        est /= max(1, do)
    if _is_var(p) and p in bound:
        est /= stats.n_predicates
    return est


def order_triples(triples: Sequence, stats: GraphStats, bound: Optional[Set] = None) -> List:
    """Greedy join order: next the triple expected to match least with the variables bound so far
    (bound: the variables the context binds already)."""
    left = list(enumerate(triples))
    bound = set(bound or ())
    out = []
    while left:
        k = min(range(len(left)), key=lambda i: (estimate(left[i][1], bound, stats), left[i][0]))
        _, t = left.pop(k)
        out.append(t)
        bound.update(x for x in t if _is_var(x))
    return out


PLAN_KEY = '_akg_join_order'


class JoinOrder:
    """The join order of one BGP, per set of variables bound when it is evaluated (inside EXISTS or the
    right side of a join, the outer variables are bound already)."""

    def __init__(self, triples: Sequence, stats: GraphStats):
        self.triples = list(triples)
        self.stats = stats
        self.vars = {x for t in self.triples for x in t if _is_var(x)}
        self._orders: Dict[frozenset, List] = {}

    def order(self, ctx) -> List:
        bound = frozenset(v for v in self.vars if ctx[v] is not None)
        got = self._orders.get(bound)
        if got is None:
            got = self._orders[bound] = order_triples(self.triples, self.stats, bound)
        return got


def _eval_planned_bgp(ctx, part):
    """rdflib custom evaluation: a BGP planned by plan_bgps runs in its join order. rdflib's evalPart would
    sort the triples again by their unbound terms, which undoes it; other BGPs are left to rdflib."""
    plan = part.get(PLAN_KEY) if part.name == 'BGP' else None
    if not isinstance(plan, JoinOrder):
        raise NotImplementedError
    return evalBGP(ctx, plan.order(ctx))


CUSTOM_EVALS[PLAN_KEY] = _eval_planned_bgp


def plan_bgps(algebra, stats: GraphStats) -> int:
    """Attach a JoinOrder to every basic graph pattern of more than one triple in a prepared query's algebra
    (in place); return how many."""
    planned = 0
    stack = [algebra]
    seen = set()
    while stack:
        n = stack.pop()
        if id(n) in seen:
            continue
        seen.add(id(n))
        if isinstance(n, CompValue):
            if n.name == 'BGP':
                if len(n.get('triples') or ()) > 1:
                    n[PLAN_KEY] = JoinOrder(n['triples'], stats)
                    planned += 1
                continue
            stack.extend(n.values())
        elif isinstance(n, (list, tuple)):
            stack.extend(x for x in n if isinstance(x, (CompValue, list, tuple, dict)))
        elif isinstance(n, dict):
            stack.extend(n.values())
    return planned


def _cell(value) -> str:
    return value.n3() if value is not None else ''


class BoundedQueryRunner:
    """Run one SELECT or ASK at a time in a worker thread, stop at max_rows or timeout_s.

    Queries are parsed, checked and join-ordered once per text (LRU cache of PREPARED_CACHE_SIZE); the graph's
    statistics are taken again when the graph's size changed (the LLM stage adds learned verbs)."""

    def __init__(self, graph: rdflib.Graph, lock: threading.RLock, plan: bool = True):
        self.graph = graph
        self.lock = lock
        self.plan = plan
        self._busy = threading.Lock()
        self._cache_lock = threading.Lock()
        self._prepared: 'OrderedDict[str, object]' = OrderedDict()
        self._stats: Optional[GraphStats] = None

    def prepare(self, text: str, timeout_s: float = 1.0):
        """The checked, join-ordered query for text (cached); ValueError when refused. When the graph is
        busy past timeout_s the query is returned in rdflib's order and not cached."""
        with self._cache_lock:
            q = self._prepared.get(text)
            if q is not None:
                self._prepared.move_to_end(text)
                return q
        q = check_select(text)
        if self.plan:
            if not self.lock.acquire(timeout=max(0.01, timeout_s)):
                return q
            try:
                if self._stats is None or self._stats.size != len(self.graph):
                    self._stats = GraphStats(self.graph)
                plan_bgps(q.algebra, self._stats)
            finally:
                self.lock.release()
        with self._cache_lock:
            self._prepared[text] = q
            while len(self._prepared) > PREPARED_CACHE_SIZE:
                self._prepared.popitem(last=False)
        return q

    def run(self, text: str, max_rows: int, timeout_s: float, bindings: Optional[Mapping[str, object]] = None) -> QueryResult:
        """Run a checked SELECT or ASK; bindings (variable -> rdflib term) go in as initBindings, never into the
        text. An ASK gives columns ['ask'] and one row with the xsd:boolean literal (and QueryResult.ask)."""
        t0 = time.perf_counter()
        try:
            q = self.prepare(text, timeout_s)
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
                    if res.type == 'ASK':
                        out.ask = bool(res.askAnswer)
                        out.columns = [ASK_COLUMN]
                        out.rows = [[Literal(out.ask).n3()]]
                        return
                    out.columns = [str(v) for v in (res.vars or [])]
                    for row in res:
                        if stop.is_set():
                            return
                        if len(out.rows) >= max_rows:
                            out.truncated = True
                            return
                        out.rows.append([_cell(v) for v in row])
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
