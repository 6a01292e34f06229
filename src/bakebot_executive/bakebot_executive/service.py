"""The executive without ROS: the queue, the worker thread, the journal and the counters.

The node (node.py) turns /recipe/parsed messages and /bakebot/execute_recipe goals into
:meth:`Executive.submit` calls and publishes what the injected ``status`` / ``feedback`` callbacks
receive. Recipes run one at a time on one worker thread. Each accepted recipe and each finished
step is journaled first (journal.py), so a restarted executive resumes the running recipe and the
queued ones (:meth:`Executive.start`); one that cannot resume ends with the reason.
"""
from __future__ import annotations

from dataclasses import dataclass
import threading
import time
from typing import Any, Callable

from .executor import ERROR, FAILED, RunReport, StatusEvent
from .journal import Journal, describe
from .pipeline import RecipeJob, RecipeRunner, signature
from .queue import Entry, RecipeQueue


@dataclass
class Counts:
    """What /diagnostics reports. received = done + failed + refused + dropped + waiting + running."""

    received: int = 0
    done: int = 0          # ran to the end (done or done_with_deviations)
    failed: int = 0        # ran and ended otherwise (failed, aborted, canceled)
    refused: int = 0       # never ran: queue full, parse error, nothing to execute, shutting down
    dropped: int = 0       # taken out of the queue: displaced by an action goal, or the executive stopped
    resumed: int = 0       # taken over from the journal of a previous executive
    last_error: str = ''


class Executive:
    """Queue + worker + journal around a RecipeRunner."""

    def __init__(self, runner: RecipeRunner, queue_limit: int, journal: Journal | None = None,
                 status: Callable[[StatusEvent, str], None] | None = None,
                 feedback: Callable[[Any, StatusEvent], None] | None = None,
                 log: Callable[[str, str], None] | None = None,
                 settle: Callable[[], None] | None = None) -> None:
        """status(event, recipe_id): /bakebot/status; feedback(goal, event): the action feedback;
        settle(): called once before a resumed recipe runs (the node waits there for its status subscribers,
        so that the resume is heard and recorded)."""
        self.runner = runner
        self.queue = RecipeQueue(queue_limit)
        self.journal = journal
        self._status = status or (lambda _e, _r: None)
        self._feedback = feedback or (lambda _g, _e: None)
        self._log = log or (lambda _l, _m: None)
        self._settle = settle
        self._resumed_ids: set[str] = set()
        self.counts = Counts()
        self._lock = threading.Lock()
        self._worker = threading.Thread(target=self._work, name='bakebot_recipes', daemon=True)

    # -- lifecycle ----------------------------------------------------------------------------
    def start(self) -> None:
        """Take over the journal's unfinished recipes, then start the worker."""
        if self.journal is not None:
            jobs, broken = self.journal.pending()
            for rid, why in broken:
                self.journal.ended(rid, 'failed', f'cannot resume: {why}')
                self._end_status(rid, f'cannot resume {rid}: {why}')
            self.journal.compact(jobs)
            for job in jobs:
                self.queue.offer(Entry(job), force=True)
                self._resumed_ids.add(job.recipe_id)
                self._count(received=1, resumed=1)
                self._log('warn', f'resuming {describe(job)} from the journal')
        self._worker.start()

    def stop(self, timeout_s: float = 10.0) -> None:
        """Cancel the waiting and the running recipes (the bridge goal is canceled); stop the worker."""
        waiting, current = self.queue.close()
        for e in waiting:
            self._drop(e, 'executive shut down')
        if current is not None:
            self._log('warn', f'shutting down: canceling recipe {current.job.recipe_id}')
            current.job.cancel.set()
            current.done.wait(timeout_s)
        self._worker.join(timeout=timeout_s)
        if self.journal is not None:
            self.journal.close()

    @property
    def stopped(self) -> bool:
        """True once the worker has ended."""
        return self._worker.ident is not None and not self._worker.is_alive()

    # -- requests -----------------------------------------------------------------------------
    def submit(self, job: RecipeJob, goal: Any = None) -> Entry:
        """Queue a recipe; the Entry's report is set at once when it is refused."""
        entry = Entry(job, goal)
        self._count(received=1)
        why, evicted = self.queue.offer(entry)
        if why:
            self.refuse(job.recipe_id, why, counted=True)
            entry.finish(RunReport('refused', why, []))
            return entry
        if self.journal is not None:
            self.journal.accepted(job)
        if evicted is not None:
            self._drop(evicted, f'displaced by the action goal {job.recipe_id}')
        return entry

    def refuse(self, recipe_id: str, reason: str, counted: bool = False) -> None:
        """A recipe that does not run: a status 'error' (no recipe id while another one records its bag)."""
        self._count(received=0 if counted else 1, refused=1, last_error=f'{recipe_id or "?"}: {reason}')
        self._log('warn', f'recipe {recipe_id or "?"} refused: {reason}')
        self._end_status(recipe_id, f'refused {recipe_id}: {reason}')

    def cancel(self, entry: Entry) -> None:
        """Cancel a recipe: a waiting one ends at once, a running one at its next safe point."""
        entry.job.cancel.set()
        if self.queue.withdraw(entry):
            self._ended(entry, RunReport('canceled', 'canceled while queued', []))

    def diagnostics(self) -> dict[str, Any]:
        """The counts, the queue depth and the running recipe."""
        with self._lock:
            c = Counts(**vars(self.counts))
        cur = self.queue.current
        return {**vars(c), 'queue_depth': self.queue.depth, 'running': cur.job.recipe_id if cur else ''}

    def on_event(self, ev: StatusEvent) -> None:
        """A state change of the running recipe -> status (and action feedback for step events)."""
        cur = self.queue.current
        self._status(ev, cur.job.recipe_id if cur else '')
        if cur is not None and cur.goal is not None and ev.level == 'step':
            try:
                self._feedback(cur.goal, ev)
            except Exception as exc:  # noqa: BLE001 - the goal may be gone
                self._log('debug', f'feedback not sent: {exc}')

    # -- internals ----------------------------------------------------------------------------
    def _count(self, **kw: Any) -> None:
        with self._lock:
            for k, v in kw.items():
                setattr(self.counts, k, v if isinstance(v, str) else getattr(self.counts, k) + v)

    def _end_status(self, recipe_id: str, message: str) -> None:
        busy = self.queue.current is not None
        self._status(StatusEvent(ERROR, message=message), '' if busy else recipe_id)

    def _drop(self, entry: Entry, reason: str) -> None:
        self._count(dropped=1, last_error=f'{entry.job.recipe_id}: {reason}')
        self._log('warn', f'recipe {entry.job.recipe_id} dropped: {reason}')
        self._end_status(entry.job.recipe_id, f'refused {entry.job.recipe_id}: {reason}')
        self._ended(entry, RunReport('canceled', reason, []), counted=True)

    def _ended(self, entry: Entry, report: RunReport, counted: bool = False) -> None:
        if self.journal is not None:
            self.journal.ended(entry.job.recipe_id, report.outcome, report.message)
        if not counted:
            key = 'done' if report.success else 'refused' if report.outcome == 'refused' else 'failed'
            self._count(**{key: 1}, **({} if report.success else {'last_error': report.message}))
        entry.finish(report)

    def _work(self) -> None:
        if self.runner.inferencer() is None:  # load the plan model before the first recipe arrives
            self._log('error', self.runner.inferencer_error)
        while not self.queue.closed:
            entry = self.queue.take(0.5)
            if entry is None:
                continue
            job = entry.job
            j = self.journal
            if job.recipe_id in self._resumed_ids and self._settle is not None:
                settle, self._settle = self._settle, None
                settle()
            t0 = time.monotonic()
            try:
                report = self.runner.run(
                    job, on_plan=(lambda p: j.planned(job.recipe_id, signature(p))) if j else None,
                    on_step=(lambda r: j.step(job.recipe_id, r)) if j else None)
            except Exception as exc:  # noqa: BLE001 - never lose the worker
                self._log('error', f'recipe {job.recipe_id} crashed: {exc}')
                report = RunReport('failed', f'internal error: {exc}', [])
                self._status(StatusEvent(FAILED, message=report.message, level='recipe'), job.recipe_id)
            self.queue.done(entry)
            self._ended(entry, report)
            self._log('info', f'recipe {job.recipe_id}: {report.outcome}: {report.message} '
                              f'({time.monotonic() - t0:.1f} s)')
