"""The corpus-run options and loop shared by recipe-parse --batch, akg-coverage and bakebot-batch."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Callable

from .engine import Engine, RunStats
from .shards import CorpusError, ResultStore, plan_shards

__all__ = ['add_arguments', 'run_corpus', 'CorpusError']


def add_arguments(ap: argparse.ArgumentParser, shard_size: int = 500, timeout_s: float = 120.0) -> None:
    """--workers, --address, --ray, --shard-size, --resume, --timeout, --no-progress."""
    g = ap.add_argument_group('corpus run (bakebot_batch engine)')
    g.add_argument('--workers', type=int, default=None,
                   help='parallel workers (default: all cores; 1 = in this process, without Ray)')
    g.add_argument('--address', default=None,
                   help='join this Ray cluster (e.g. auto, or ray://head:10001) instead of a local Ray')
    g.add_argument('--shard-size', type=int, default=shard_size,
                   help=f'records per shard when one big JSONL is cut (default {shard_size})')
    g.add_argument('--ray', action='store_true', help='use Ray even with --workers 1')
    g.add_argument('--resume', action='store_true', help='keep the finished shards of an earlier run of --out')
    g.add_argument('--timeout', type=float, default=timeout_s,
                   help=f'seconds per record before its worker is restarted and it is retried (default {timeout_s:g})')
    if not any(a.dest == 'no_progress' for a in ap._actions):
        g.add_argument('--no-progress', action='store_true', help='no progress bar')


def run_corpus(job: str, options: dict, corpus: Path, work: Path, args: argparse.Namespace,
               chunk_size: int = 16, desc: str = 'recipes',
               on_engine: Callable[[Engine], None] | None = None) -> tuple[ResultStore, RunStats]:
    """Shard corpus, run job over the shards still to do (args: see add_arguments), write them to work.

    Raises CorpusError for an unusable corpus or output folder.
    """
    from tqdm import tqdm
    shards = plan_shards(corpus, args.shard_size)
    store = ResultStore(work, corpus, shards, job, options)
    todo = store.open(args.resume)
    total = sum(s.count for s in shards)
    left = sum(s.count for s in todo)
    engine = Engine(job, options, args.workers, args.address, args.timeout, force_ray=getattr(args, 'ray', False))
    try:
        if on_engine is not None:
            on_engine(engine)
        with tqdm(total=total, initial=total - left, unit='recipe', desc=desc, file=sys.stderr,
                  disable=args.no_progress, smoothing=0.1, dynamic_ncols=True) as bar:
            stats = engine.run(store, todo, chunk_size, bar.update)
        stats.worker_info = engine.worker_info()
    finally:
        engine.close()
    return store, stats
