"""Shards of a corpus and their result files.

A corpus is a folder of JSONL shards (each file one shard), one JSONL file (cut into shards of
``shard_size`` records by byte offset, so nothing is copied), a folder of ``.txt`` recipes
(searched recursively, e.g. RISeC) or one ``.txt`` recipe. Every record reaches a job as one JSON
line (``raw``) with its line number, so a broken line is the job's to report, never a lost record.

Results go to ``OUT/shards/<shard>.jsonl``, one line per record in input order, written to a
temporary file, fsynced and renamed: a result file exists only when its shard is complete, so a
killed run resumes (``--resume``) by skipping the shards that have one, without losing or
duplicating a record. ``OUT/manifest.json`` pins the corpus, the shard plan and the job options;
a resume with other ones is refused.
"""
from __future__ import annotations

import hashlib
import json
import os
import random
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Iterator

MANIFEST = 'manifest.json'


class CorpusError(ValueError):
    """The corpus or the output folder cannot be used (the message says why)."""


@dataclass(frozen=True)
class Shard:
    """Where a shard's records are: a byte range of a JSONL file, or a list of .txt files."""

    id: str
    path: str                 # the JSONL file ('' for .txt shards)
    start: int = 0            # byte offsets in path
    end: int = -1
    first_line: int = 1
    count: int = 0
    files: tuple[str, ...] = ()   # .txt recipes (relative to the corpus folder)
    offset: int = 0           # records before this shard in the corpus

    def records(self, root: Path) -> list[dict]:
        """[{'n', 'index', 'line', 'raw'}] in order (index: in the corpus); blank lines are skipped."""
        if self.files:
            return [{'n': n, 'index': self.offset + n, 'line': 1, 'raw': json.dumps({'id': str(Path(f).with_suffix('')),
                                                           'text': (root / f).read_text(encoding='utf-8',
                                                                                        errors='replace')})}
                    for n, f in enumerate(self.files)]
        with open(self.path, 'rb') as f:
            f.seek(self.start)
            data = f.read(self.end - self.start if self.end >= 0 else -1)
        out = []
        for k, line in enumerate(data.split(b'\n')):
            text = line.decode('utf-8', errors='replace')
            if text.strip():
                out.append({'n': len(out), 'index': self.offset + len(out), 'line': self.first_line + k, 'raw': text})
        return out


def _jsonl_shards(path: Path, shard_size: int, prefix: str = 'part') -> list[Shard]:
    """Cut one JSONL file into shards of shard_size non-blank lines (one pass, byte offsets only)."""
    shards, start, first, count, offset, lineno = [], 0, 1, 0, 0, 0
    with open(path, 'rb') as f:
        for line in f:
            lineno += 1
            if count == 0:
                start, first = offset, lineno
            offset += len(line)
            if line.strip():
                count += 1
            if count == shard_size:
                shards.append(Shard(f'{prefix}-{len(shards):05d}', str(path), start, offset, first, count))
                count = 0
    if count:
        shards.append(Shard(f'{prefix}-{len(shards):05d}', str(path), start, offset, first, count))
    return shards


def plan_shards(corpus: Path, shard_size: int = 500) -> list[Shard]:
    """The shard plan of a corpus (see the module doc)."""
    shards, offset = [], 0
    for s in _plan(corpus, shard_size):
        shards.append(replace(s, offset=offset))
        offset += s.count
    return shards


def _plan(corpus: Path, shard_size: int) -> list[Shard]:
    if shard_size < 1:
        raise CorpusError('shard size must be >= 1')
    if not corpus.exists():
        raise CorpusError(f'{corpus} does not exist')
    if corpus.is_file():
        if corpus.suffix == '.txt':
            return [Shard('part-00000', '', count=1, files=(corpus.name,))]
        return _jsonl_shards(corpus, shard_size)
    files = sorted(corpus.glob('*.jsonl'))
    if files:
        shards = []
        for f in files:
            parts = _jsonl_shards(f, 10 ** 12, prefix=f.stem)
            shards += [Shard(f.stem, p.path, p.start, p.end, p.first_line, p.count) for p in parts]
        return shards
    texts = sorted(str(p.relative_to(corpus)) for p in corpus.rglob('*.txt')
                   if p.name.lower() not in ('readme.txt', 'license.txt'))
    if not texts:
        raise CorpusError(f'{corpus}: no .jsonl shards and no .txt recipes in it')
    return [Shard(f'part-{i // shard_size:05d}', '', count=len(texts[i:i + shard_size]),
                  files=tuple(texts[i:i + shard_size])) for i in range(0, len(texts), shard_size)]


def write_sample(corpus: Path, n: int, seed: int, path: Path) -> Path:
    """A seeded random sample of n records of the corpus, in corpus order, as one JSONL at path.

    The file is rewritten only when its content changes, so a --resume of the same sample finds the
    same corpus fingerprint.
    """
    if n < 1:
        raise CorpusError('sample size must be >= 1')
    root = corpus_root(corpus)
    raws = [r['raw'] for s in plan_shards(corpus, 10 ** 6) for r in s.records(root)]
    keep = sorted(random.Random(seed).sample(range(len(raws)), min(n, len(raws))))
    text = ''.join(raws[i] + '\n' for i in keep)
    if not path.exists() or path.read_text(encoding='utf-8') != text:
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write(path, text)
    return path


def corpus_root(corpus: Path) -> Path:
    """The folder .txt shard files are relative to."""
    return corpus.parent if corpus.is_file() else corpus


def fingerprint(corpus: Path) -> dict:
    """What identifies the corpus for --resume: each input file's size and modification time."""
    files = [corpus] if corpus.is_file() else sorted(p for p in corpus.rglob('*') if p.is_file())
    h = hashlib.sha256()
    for p in files:
        st = p.stat()
        h.update(f'{p.relative_to(corpus_root(corpus))}\0{st.st_size}\0{st.st_mtime_ns}\n'.encode())
    return {'path': str(corpus.resolve()), 'files': len(files), 'sha256': h.hexdigest()[:32]}


def atomic_write(path: Path, text: str) -> None:
    """Write text to path so that path is either absent/old or complete (tmp + fsync + rename)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f'.{path.name}.{os.getpid()}.tmp')
    with open(tmp, 'w', encoding='utf-8') as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    fd = os.open(path.parent, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


class ResultStore:
    """OUT/manifest.json and OUT/shards/<id>.jsonl of one corpus run."""

    def __init__(self, out: Path, corpus: Path, shards: list[Shard], job: str, options: dict) -> None:
        self.out, self.corpus, self.shards = out, corpus, shards
        self.manifest = {'job': job, 'options': options, 'corpus': fingerprint(corpus),
                         'shards': [asdict(s) | {'files': list(s.files)} for s in shards]}

    def path(self, shard: Shard) -> Path:
        return self.out / 'shards' / f'{shard.id}.jsonl'

    def open(self, resume: bool) -> list[Shard]:
        """Check or write the manifest; return the shards still to run."""
        mpath = self.out / MANIFEST
        done = [s for s in self.shards if self.path(s).is_file()]
        if mpath.is_file():
            old = json.loads(mpath.read_text(encoding='utf-8'))
            if resume and old != self.manifest:
                what = [k for k in ('job', 'options', 'corpus', 'shards') if old.get(k) != self.manifest[k]]
                raise CorpusError(f'{self.out} holds a run with another {", ".join(what)}; '
                                  'give a new --out, or drop --resume to start over')
            if not resume and any(self.out.glob('shards/*.jsonl')):
                raise CorpusError(f'{self.out} already holds results: add --resume to go on with them, '
                                  'or give a new --out')
        elif any(self.out.glob('shards/*.jsonl')):
            raise CorpusError(f'{self.out} holds shard results without a manifest; give a new --out')
        atomic_write(mpath, json.dumps(self.manifest, indent=1))
        for s in done:   # a complete file has one line per record: anything else is not a finished shard
            if sum(1 for _ in self.read(s)) != s.count:
                raise CorpusError(f'{self.path(s)} does not hold {s.count} results; delete it and resume')
        done_ids = {s.id for s in done} if resume else set()
        return [s for s in self.shards if s.id not in done_ids]

    def write(self, shard: Shard, results: list[dict]) -> None:
        """One shard's results, atomically."""
        atomic_write(self.path(shard), ''.join(json.dumps(r, ensure_ascii=False) + '\n' for r in results))

    def read(self, shard: Shard) -> Iterator[dict]:
        with open(self.path(shard), encoding='utf-8') as f:
            for line in f:
                if line.strip():
                    yield json.loads(line)

    def results(self) -> Iterator[dict]:
        """Every record's result, in corpus order (the merge of all shards)."""
        for s in self.shards:
            yield from self.read(s)
