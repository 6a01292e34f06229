"""Shard plans and result files: every record in exactly one shard, results complete or absent."""
import json

import pytest

from bakebot_batch.shards import CorpusError, ResultStore, atomic_write, plan_shards, write_sample


def test_one_jsonl_cut_by_byte_offsets(corpus):
    shards = plan_shards(corpus, 5)
    assert [s.count for s in shards] == [5, 5, 3]
    recs = [r for s in shards for r in s.records(corpus.parent)]
    assert [r['index'] for r in recs] == list(range(13))
    raw = [ln for ln in corpus.read_text().splitlines() if ln.strip()]
    assert [r['raw'] for r in recs] == raw
    lines = corpus.read_text().splitlines()
    assert all(lines[r['line'] - 1] == r['raw'] for r in recs)   # line numbers count the blank line


def test_folder_of_shards_and_of_texts(tmp_path, write_corpus):
    d = tmp_path / 'shards'
    d.mkdir()
    write_corpus(d / 'b.jsonl', 3)
    write_corpus(d / 'a.jsonl', 2)
    shards = plan_shards(d, 1)
    assert [(s.id, s.count, s.offset) for s in shards] == [('a', 2, 0), ('b', 3, 2)]
    t = tmp_path / 'texts' / 'sub'
    t.mkdir(parents=True)
    for i in range(3):
        (t / f'{i}.txt').write_text(f'Stir {i} times.')
    (t.parent / 'README.txt').write_text('not a recipe')
    shards = plan_shards(t.parent, 2)
    recs = [json.loads(r['raw']) for s in shards for r in s.records(t.parent)]
    assert [r['id'] for r in recs] == ['sub/0', 'sub/1', 'sub/2'] and recs[2]['text'] == 'Stir 2 times.'
    with pytest.raises(CorpusError):
        plan_shards(tmp_path / 'missing', 2)


def test_resume_checks_the_manifest(corpus, tmp_path):
    out = tmp_path / 'out'
    shards = plan_shards(corpus, 5)
    store = ResultStore(out, corpus, shards, 'job', {'a': 1})
    assert len(store.open(resume=False)) == 3
    store.write(shards[0], [{'id': i} for i in range(5)])
    assert [s.id for s in store.open(resume=True)] == ['part-00001', 'part-00002']
    with pytest.raises(CorpusError, match='already holds results'):
        store.open(resume=False)
    with pytest.raises(CorpusError, match='another options'):
        ResultStore(out, corpus, shards, 'job', {'a': 2}).open(resume=True)
    store.write(shards[1], [{'id': 0}])    # a result file that is not its shard's
    with pytest.raises(CorpusError, match='does not hold 5 results'):
        store.open(resume=True)
    assert not list(out.rglob('*.tmp'))


def test_atomic_write_replaces_whole(tmp_path):
    p = tmp_path / 'x' / 'f.json'
    atomic_write(p, 'old')
    atomic_write(p, 'new')
    assert p.read_text() == 'new' and [q.name for q in p.parent.iterdir()] == ['f.json']


def test_a_seeded_sample_is_a_stable_subset_in_corpus_order(corpus, tmp_path):
    raw = [ln for ln in corpus.read_text().splitlines() if ln.strip()]
    path = write_sample(corpus, 5, 3, tmp_path / 's.jsonl')
    got = path.read_text().splitlines()
    assert len(got) == 5 and set(got) <= set(raw)
    assert [raw.index(x) for x in got] == sorted(raw.index(x) for x in got)
    mtime = path.stat().st_mtime_ns
    assert write_sample(corpus, 5, 3, path).stat().st_mtime_ns == mtime    # same sample: untouched, resumable
    assert write_sample(corpus, 5, 4, tmp_path / 't.jsonl').read_text() != path.read_text()
    assert len(write_sample(corpus, 99, 0, tmp_path / 'all.jsonl').read_text().splitlines()) == len(raw)
    with pytest.raises(CorpusError):
        write_sample(corpus, 0, 0, tmp_path / 'none.jsonl')
