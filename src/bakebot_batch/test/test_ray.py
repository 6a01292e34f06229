"""Two local Ray workers: the same results as in process; a worker killed mid-recipe is replaced and
its recipe retried. One local Ray (2 CPUs) for the module."""
import json
import os
import signal
import time

import pytest

pytestmark = pytest.mark.integration
ray = pytest.importorskip('ray')

from bakebot_batch.engine import Engine  # noqa: E402
from bakebot_batch.shards import ResultStore, plan_shards  # noqa: E402


@pytest.fixture(scope='module')
def local_ray():
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, logging_level='ERROR')
    yield
    ray.shutdown()


def _run(tmp_path, corpus, name, job, workers, chunk, on_progress=None):
    shards = plan_shards(corpus, 4)
    store = ResultStore(tmp_path / name, corpus, shards, job, {})
    eng = Engine(job, {}, workers=workers, log=lambda _m: None)
    stats = eng.run(store, store.open(False), chunk, on_progress(eng) if on_progress else None)
    return [{k: v for k, v in r.items() if k != 'parse_time_s'} for r in store.results()], stats


def test_two_workers_same_as_in_process(local_ray, tmp_path, write_corpus):
    corpus = write_corpus(tmp_path / 'c.jsonl', 12, bad_line=True)
    ref, _ = _run(tmp_path, corpus, 'one', 'recipe_parser.batch:ParseJob', 1, 16)
    got, stats = _run(tmp_path, corpus, 'two', 'recipe_parser.batch:ParseJob', 2, 2)
    assert stats.mode == 'ray' and stats.workers == 2 and got == ref and len(got) == 13
    assert sum(r['ok'] for r in got) == 12 and 'invalid JSON' in got[-1]['error']


def test_killed_worker_restarted_and_recipe_retried(local_ray, tmp_path, write_corpus):
    corpus = write_corpus(tmp_path / 'c.jsonl', 16)
    ref, _ = _run(tmp_path, corpus, 'ref', 'recipe_parser.batch:ParseJob', 1, 16)
    killed = []

    def kill_one(eng):
        pids = [w['pid'] for w in eng.worker_info()]

        def progress(_n):
            if not killed:   # the other worker is busy with its next recipe: kill it mid-recipe
                killed.append(pids[0])
                os.kill(pids[0], signal.SIGKILL)
                time.sleep(0.05)
        return progress
    got, stats = _run(tmp_path, corpus, 'killed', 'recipe_parser.batch:ParseJob', 2, 1, kill_one)
    assert killed and stats.restarts >= 1 and stats.retried >= 1 and stats.failed == 0
    assert got == ref
