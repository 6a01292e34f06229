"""Run a job over a sharded corpus: on Ray actors, or in this process with the same code.

A *job* is a class built once per worker from a dict of options (it loads its models there) with
``run(records) -> results`` (one result dict per record, same order; a bad record is an
``ok: false`` result, never an exception). The engine cuts each shard into chunks, gives one chunk
at a time to each worker, and writes a shard's results (ResultStore, atomically) as soon as all
its chunks are back. The records of a failed chunk are run again one by one; a record that fails on
its own is retried once, then reported ``ok: false, failed: true`` with the reason.

Ray: ``workers`` actors (one CPU each) on a local Ray started here, or on the cluster at
``address``. A worker that dies, or runs past ``timeout_s`` per record, is killed and replaced by a
fresh one. In process (``workers == 1`` without an address, or Ray not installed) the same chunks
and the same retry rule apply; a hang can only be bounded by the job itself there (the cooking job
cancels its recipe at the timeout).
"""
from __future__ import annotations

import importlib
import json
import os
import sys
import time
from collections import deque
from dataclasses import dataclass, field
from typing import Any, Callable

from .shards import ResultStore, Shard


def load_job(job: str | type, options: dict) -> Any:
    """Build the job 'module:Class' (or a class, in process only) with its options."""
    if isinstance(job, type):
        return job(options)
    mod, _, name = job.partition(':')
    return getattr(importlib.import_module(mod), name)(options)


def rss_mb() -> float:
    """Resident memory of this process (MB)."""
    with open('/proc/self/status', encoding='ascii') as f:
        for line in f:
            if line.startswith('VmRSS:'):
                return int(line.split()[1]) / 1024.0
    return 0.0


def peak_rss_mb() -> float:
    """Peak resident memory of this process (MB)."""
    with open('/proc/self/status', encoding='ascii') as f:
        for line in f:
            if line.startswith('VmHWM:'):
                return int(line.split()[1]) / 1024.0
    return 0.0


class JobWorker:
    """What runs in a worker (a Ray actor, or this process): the job and a few probes."""

    def __init__(self, job: str | type, options: dict) -> None:
        t0 = time.perf_counter()
        self.job = load_job(job, options)
        self.load_s = time.perf_counter() - t0

    def run(self, records: list[dict], timeout_s: float) -> list[dict]:
        return self.job.run(records, timeout_s)

    def info(self) -> dict:
        return {'pid': os.getpid(), 'rss_mb': rss_mb(), 'peak_rss_mb': peak_rss_mb(), 'load_s': self.load_s}


def failed_result(record: dict, why: str) -> dict:
    """The result of a record its worker could not finish twice."""
    try:
        rid = json.loads(record['raw']).get('id', record['line'])
    except (ValueError, AttributeError):
        rid = record['line']
    return {'id': rid, 'ok': False, 'failed': True, 'error': why}


@dataclass
class Task:
    """A chunk of one shard; attempts counts the tries already made."""

    shard: int
    slots: list[int]
    records: list[dict]
    attempts: int = 0
    last_error: str = ''


@dataclass
class RunStats:
    """What the engine did (for the summary and the bench)."""

    mode: str = 'in-process'
    workers: int = 1
    records: int = 0
    skipped_shards: int = 0
    written_shards: int = 0
    retried: int = 0
    failed: int = 0
    restarts: int = 0
    wall_s: float = 0.0
    worker_info: list = field(default_factory=list)

    def to_dict(self) -> dict:
        return dict(vars(self))


def ray_available() -> bool:
    try:
        import ray  # noqa: F401
    except ImportError:
        return False
    return True


class Engine:
    """Workers for one job: Ray actors or one in-process worker."""

    def __init__(self, job: str | type, options: dict, workers: int | None = None, address: str | None = None,
                 timeout_s: float = 600.0, log: Callable[[str], None] | None = None, grace_s: float = 30.0,
                 force_ray: bool = False) -> None:
        """grace_s: past timeout_s per record, a Ray worker is killed (the job's own timeout comes first);
        force_ray: Ray even for one local worker (the bench's 1-worker figure)."""
        self.job, self.options = job, options
        self.timeout_s, self.grace_s = float(timeout_s), float(grace_s)
        self._log = log or (lambda m: print(m, file=sys.stderr))
        n = workers or os.cpu_count() or 1
        wants_ray = n > 1 or bool(address) or force_ray
        self.use_ray = wants_ray and ray_available()
        if wants_ray and not self.use_ray:
            self._log('bakebot-batch: Ray is not installed: running in this process (pip install ray)')
        self.stats = RunStats('ray' if self.use_ray else 'in-process', n if self.use_ray else 1)
        self.on_started: Callable[[Any], None] | None = None   # called with each actor (tests, bench)
        self._ray = None
        self._actors: list = []
        self._local: JobWorker | None = None
        self._started_ray = False
        if self.use_ray:
            import ray
            self._ray = ray
            if not ray.is_initialized():
                if address:
                    ray.init(address=address, log_to_driver=False)
                else:
                    ray.init(num_cpus=n, include_dashboard=False, log_to_driver=False,
                             logging_level='ERROR', configure_logging=True)
                self._started_ray = True
            self._actor_cls = ray.remote(num_cpus=1, max_restarts=0)(JobWorker)
            self._actors = [self._new_actor() for _ in range(n)]
            self.worker_info()   # wait until every worker has loaded its job: the run times the work only
        else:
            self._local = JobWorker(job, options)

    def _new_actor(self):
        a = self._actor_cls.remote(self.job, self.options)
        if self.on_started is not None:
            self.on_started(a)
        return a

    # ------------------------------------------------------------------ probes
    def worker_info(self) -> list[dict]:
        """pid, memory and load time of each worker."""
        if not self.use_ray:
            return [self._local.info()]
        return self._ray.get([a.info.remote() for a in self._actors])

    def close(self) -> None:
        if self._started_ray:
            self._ray.shutdown()
        self._actors = []

    # ------------------------------------------------------------------ the run
    def run(self, store: ResultStore, todo: list[Shard], chunk_size: int = 16,
            progress: Callable[[int], None] | None = None) -> RunStats:
        """Run every shard of todo; write each one as it completes; return the stats."""
        t0 = time.monotonic()
        progress = progress or (lambda _n: None)
        self.stats.skipped_shards = len(store.shards) - len(todo)
        root = store.corpus if store.corpus.is_dir() else store.corpus.parent
        pending: deque[Task] = deque()
        slots: list[list] = []
        missing: list[int] = []
        for si, shard in enumerate(todo):
            recs = shard.records(root)
            slots.append([None] * len(recs))
            missing.append(len(recs))
            self.stats.records += len(recs)
            for i in range(0, len(recs), chunk_size):
                pending.append(Task(si, list(range(i, min(i + chunk_size, len(recs)))), recs[i:i + chunk_size]))
            if not recs:
                store.write(shard, [])
                self.stats.written_shards += 1

        def done(task: Task, results: list[dict]) -> None:
            for slot, res in zip(task.slots, results):
                slots[task.shard][slot] = res
            missing[task.shard] -= len(task.slots)
            progress(len(task.slots))
            if missing[task.shard] == 0:
                store.write(todo[task.shard], slots[task.shard])
                slots[task.shard] = []
                self.stats.written_shards += 1

        def failed(task: Task, why: str) -> None:
            """A failed chunk is split into single records; a single record is retried once, then failed."""
            if len(task.records) == 1 and task.attempts >= 1:
                self.stats.failed += 1
                self._log(f'bakebot-batch: record at line {task.records[0]["line"]} failed twice: {why}')
                done(task, [failed_result(task.records[0], f'failed twice: {task.last_error}; then {why}')])
                return
            self.stats.retried += len(task.records)
            tries = task.attempts + 1 if len(task.records) == 1 else 0
            pending.extendleft(reversed([Task(task.shard, [slot], [rec], tries, why)
                                         for slot, rec in zip(task.slots, task.records)]))

        if self.use_ray:
            self._run_ray(pending, done, failed)
        else:
            self._run_local(pending, done, failed)
        self.stats.wall_s = time.monotonic() - t0
        return self.stats

    def _run_local(self, pending: deque, done, failed) -> None:
        while pending:
            task = pending.popleft()
            try:
                res = self._local.run(task.records, self.timeout_s)
                if len(res) != len(task.records):
                    raise RuntimeError(f'job returned {len(res)} results for {len(task.records)} records')
            except Exception as exc:  # noqa: BLE001 - a job bug is retried, then reported per record
                failed(task, f'{type(exc).__name__}: {exc}')
                continue
            done(task, res)

    def _run_ray(self, pending: deque, done, failed) -> None:
        ray = self._ray
        idle = list(range(len(self._actors)))
        running: dict = {}    # ref -> (actor index, task, started)
        while pending or running:
            while pending and idle:
                k = idle.pop()
                task = pending.popleft()
                ref = self._actors[k].run.remote(task.records, self.timeout_s)
                running[ref] = (k, task, time.monotonic())
            ready, _ = ray.wait(list(running), num_returns=1, timeout=0.5)
            for ref in ready:
                k, task, _t = running.pop(ref)
                try:
                    res = ray.get(ref)
                    if len(res) != len(task.records):
                        raise RuntimeError(f'job returned {len(res)} results for {len(task.records)} records')
                except ray.exceptions.RayActorError as exc:
                    self._replace(k, f'worker died: {type(exc).__name__}')
                    failed(task, 'worker died')
                except Exception as exc:  # noqa: BLE001 - a job bug: retried, then reported per record
                    failed(task, f'{type(exc).__name__}: {str(exc)[:300]}')
                else:
                    done(task, res)
                idle.append(k)
            now = time.monotonic()
            for ref, (k, task, started) in list(running.items()):
                limit = self.timeout_s * len(task.records) + self.grace_s
                if now - started > limit:
                    running.pop(ref)
                    self._replace(k, f'no answer within {limit:.0f} s')
                    failed(task, f'hung: no answer within {limit:.0f} s')
                    idle.append(k)

    def _replace(self, k: int, why: str) -> None:
        """Kill worker k (if still alive) and start a fresh one in its place."""
        self._log(f'bakebot-batch: restarting worker {k}: {why}')
        try:
            self._ray.kill(self._actors[k], no_restart=True)
        except Exception:  # noqa: BLE001 - already gone
            pass
        self._actors[k] = self._new_actor()
        self.stats.restarts += 1
