"""A sharded run killed with SIGKILL resumes without losing or duplicating a record; retry rules."""
import json
import os
import signal
import subprocess
import sys
import time

from bakebot_batch.engine import Engine
from bakebot_batch.shards import ResultStore, plan_shards


def _parse(args, **kw):
    return subprocess.Popen([sys.executable, '-m', 'recipe_parser.cli', '--batch', *map(str, args),
                             '--workers', '1', '--no-progress'], stderr=subprocess.PIPE, text=True, **kw)


def _strip(path):
    """Output lines without the timing field."""
    return [{k: v for k, v in json.loads(x).items() if k != 'parse_time_s'} for x in path.read_text().splitlines()]


def test_sigkill_then_resume(tmp_path, write_corpus):
    corpus = write_corpus(tmp_path / 'in.jsonl', 60, bad_line=True)
    out = tmp_path / 'out.jsonl'
    parts = tmp_path / 'out.jsonl.parts' / 'shards'
    proc = _parse([corpus, '--out', out, '--shard-size', '3', '--batch-size', '1'])
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and len(list(parts.glob('*.jsonl'))) < 2 and proc.poll() is None:
        time.sleep(0.01)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    done = len(list(parts.glob('*.jsonl')))
    assert 2 <= done < 21, f'kill not mid-run ({done} shards of 21 written)'
    assert not out.exists()
    res = _parse([corpus, '--out', out, '--shard-size', '3', '--batch-size', '1', '--resume'])
    _, err = res.communicate(timeout=120)
    assert res.returncode == 0, err
    counts = json.loads(err.strip().splitlines()[-1])
    assert counts['skipped_shards'] == done and counts['recipes'] == 61
    fresh = tmp_path / 'fresh.jsonl'
    ref = _parse([corpus, '--out', fresh, '--shard-size', '7'])
    assert ref.wait(timeout=120) == 0
    got = _strip(out)
    assert [r['id'] for r in got] == [f'r{i:03d}' for i in range(60)] + [62]   # each once, in order
    assert got == _strip(fresh)


class Flaky:
    """A job whose worker 'crashes' the first time it meets a record with 'crash' and always on 'poison'."""

    seen: set = set()

    def __init__(self, options):
        self.calls = []

    def run(self, records, timeout_s=0.0):
        self.calls.append([r['index'] for r in records])
        for r in records:
            text = json.loads(r['raw'])['text']
            if 'poison' in text or ('crash' in text and r['index'] not in Flaky.seen):
                Flaky.seen.add(r['index'])
                raise RuntimeError(f'worker crashed on {r["index"]}')
        return [{'id': json.loads(r['raw'])['id'], 'ok': True} for r in records]


def test_crash_retried_once_then_failed(tmp_path):
    corpus = tmp_path / 'c.jsonl'
    texts = ['ok', 'crash', 'ok', 'poison', 'ok']
    corpus.write_text(''.join(json.dumps({'id': i, 'text': t}) + '\n' for i, t in enumerate(texts)))
    shards = plan_shards(corpus, 5)
    store = ResultStore(tmp_path / 'out', corpus, shards, 'flaky', {})
    eng = Engine(Flaky, {}, workers=1, log=lambda _m: None)
    stats = eng.run(store, store.open(False), chunk_size=5)
    res = list(store.results())
    assert [r['ok'] for r in res] == [True, True, True, False, True]
    assert res[3]['failed'] and 'failed twice' in res[3]['error']
    assert stats.failed == 1 and stats.retried == 5 + 1   # the chunk split into single records; poison twice
    assert eng._local.job.calls[1:] == [[0], [1], [2], [3], [3], [4]]

