"""The executive's journal: accepted recipes and finished steps, on disk before they count.

An append-only JSON-lines file; every record is written with one ``write`` on an ``O_APPEND``
descriptor and then ``fsync``ed, so a SIGKILL loses at most the record being written (a torn last
line is ignored when reading). Records::

    {"ev": "accepted", "id": ..., "text": ..., "parsed": ..., "source": ...}
    {"ev": "planned",  "id": ..., "signature": [...]}      # the steps, before the first one runs
    {"ev": "step",     "id": ..., "step": {StepResult}}  # outcome "started": before its first bridge goal
    {"ev": "ended",    "id": ..., "outcome": ..., "message": ...}

A restarted executive reads :meth:`Journal.pending` (accepted, not ended; the one that had started
first), rewrites the file with only those (:meth:`Journal.compact`, atomic rename) and resumes them.
No rclpy.
"""
from __future__ import annotations

from dataclasses import asdict
import json
import os
from pathlib import Path
import threading
import time
from typing import Iterable

from .executor import StepResult
from .pipeline import RecipeJob
from .primitives import Param


def step_to_dict(r: StepResult) -> dict:
    """StepResult -> a JSON-friendly dict."""
    return asdict(r)


def step_from_dict(d: dict) -> StepResult:
    """The inverse of step_to_dict."""
    params = tuple(Param(**p) for p in d.get('parameters') or ())
    return StepResult(**{**d, 'parameters': params})


class Journal:
    """An append-only, fsynced record of the executive's recipes."""

    def __init__(self, path: str | os.PathLike, fsync: bool = True) -> None:
        """Open (create) the file at path; fsync=False only for measuring what fsync costs."""
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._fsync = fsync
        self._lock = threading.Lock()
        self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        if self.path.stat().st_size and not self.path.read_bytes().endswith(b'\n'):
            os.write(self._fd, b'\n')   # end a record torn by a kill, so the next one stands on its own line

    # -- writing ------------------------------------------------------------------------------
    def _append(self, record: dict) -> None:
        line = (json.dumps(dict(record, t=round(time.time(), 3)), separators=(',', ':')) + '\n').encode()
        with self._lock:
            if self._fd < 0:
                return
            os.write(self._fd, line)
            if self._fsync:
                os.fsync(self._fd)

    def accepted(self, job: RecipeJob) -> None:
        """A recipe was queued."""
        self._append({'ev': 'accepted', 'id': job.recipe_id, 'text': job.text, 'parsed': job.parsed,
                      'source': job.source})

    def planned(self, recipe_id: str, signature: Iterable[str]) -> None:
        """Its plan, before the first step runs."""
        self._append({'ev': 'planned', 'id': recipe_id, 'signature': list(signature)})

    def step(self, recipe_id: str, result: StepResult) -> None:
        """A step finished."""
        self._append({'ev': 'step', 'id': recipe_id, 'step': step_to_dict(result)})

    def ended(self, recipe_id: str, outcome: str, message: str) -> None:
        """The recipe ended (for whatever reason): it is not resumed."""
        self._append({'ev': 'ended', 'id': recipe_id, 'outcome': outcome, 'message': message})

    def close(self) -> None:
        """Close the file (later writes are dropped)."""
        with self._lock:
            if self._fd >= 0:
                os.close(self._fd)
                self._fd = -1

    # -- reading ------------------------------------------------------------------------------
    def records(self) -> list[dict]:
        """Every readable record, in order (a torn or foreign line is skipped)."""
        out = []
        try:
            lines = self.path.read_bytes().splitlines()
        except FileNotFoundError:
            return out
        for line in lines:
            try:
                rec = json.loads(line)
            except ValueError:
                continue
            if isinstance(rec, dict) and isinstance(rec.get('id'), str) and rec.get('ev'):
                out.append(rec)
        return out

    def pending(self) -> tuple[list[RecipeJob], list[tuple[str, str]]]:
        """(recipes to resume, the started one first; [(recipe id, why it cannot resume)])."""
        order: list[str] = []
        jobs: dict[str, RecipeJob] = {}
        started: set[str] = set()
        broken: dict[str, str] = {}
        for rec in self.records():
            rid, ev = rec['id'], rec['ev']
            if ev == 'accepted':
                text, parsed = rec.get('text') or '', rec.get('parsed')
                if not text and not isinstance(parsed, dict):
                    broken[rid] = 'its journal record holds neither text nor a parsed recipe'
                    continue
                order.append(rid)
                jobs[rid] = RecipeJob(rid, text, parsed, str(rec.get('source') or 'action'), done={})
            elif rid not in jobs:
                continue
            elif ev == 'planned':
                started.add(rid)
                sig = tuple(rec.get('signature') or ())
                if sig != jobs[rid].signature:   # another plan: the recipe starts from scratch; the same plan
                    jobs[rid].done = {}          # again is a resume (each restart journals it once more)
                jobs[rid].signature = sig
            elif ev == 'step':
                try:
                    r = step_from_dict(rec['step'])
                except (KeyError, TypeError):
                    broken[rid] = 'a step record of the journal is unreadable'
                    continue
                jobs[rid].done[r.step_index] = r
            elif ev == 'ended':
                order.remove(rid)
                jobs.pop(rid)
                broken.pop(rid, None)
        live = [jobs[r] for r in order if r not in broken]
        live.sort(key=lambda j: j.recipe_id not in started)   # stable: the running one first, then in order
        return live, sorted(broken.items())

    def compact(self, keep: Iterable[RecipeJob]) -> None:
        """Rewrite the file with only the records of the recipes in keep (atomic replace)."""
        ids = {j.recipe_id for j in keep}
        tmp = self.path.with_suffix(self.path.suffix + '.tmp')
        data = b''.join((json.dumps(r, separators=(',', ':')) + '\n').encode()
                        for r in self.records() if r['id'] in ids)
        with open(tmp, 'wb') as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        with self._lock:
            os.replace(tmp, self.path)
            if self._fd >= 0:
                os.close(self._fd)
            self._fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)


def describe(job: RecipeJob) -> str:
    """'recipe-x (3 steps done)' for the log."""
    n = sum(r.outcome != 'started' for r in job.done.values())   # 'started': the step in flight
    return f'{job.recipe_id} ({n} steps done)' if n else job.recipe_id


__all__ = ['Journal', 'describe', 'step_from_dict', 'step_to_dict']
