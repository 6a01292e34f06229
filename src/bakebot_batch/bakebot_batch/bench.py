"""``bakebot-batch-bench``: what the engine costs and how it scales, measured in one run.

    bakebot-batch-bench throughput --risec DIR [--recipes 120]
        recipe-parse jobs over RISeC texts: the plain in-process loop (the job called directly, no
        engine), the engine in process, Ray with 1 and with 2 workers; recipes/s of each, the 2/1
        worker ratio, the engine's overhead against the plain loop, memory per worker.
    bakebot-batch-bench coverage-scale --risec DIR [--sizes 10000 100000]
        akg-coverage on corpora made by recombining RISeC sentences (written to a temporary folder,
        never kept): wall time and peak memory per size, and the marginal cost per recipe between
        consecutive sizes (the same marginal cost = linear growth on top of the fixed start-up).
        The sentences are parsed once and each generated recipe carries its sentences' verbs
        (parser batch output), so the sizes measure sharding, merge and analysis; parsing is
        linear per recipe by construction and is measured by ``throughput``.

``--json``: the last line printed is one JSON object.
"""
from __future__ import annotations

import argparse
import json
import os
import random
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

PARSE_JOB = 'recipe_parser.batch:ParseJob'


def risec_texts(risec: Path) -> list[dict]:
    """Every RISeC recipe text as {"id", "text"} (train and dev)."""
    files = sorted(p for p in risec.rglob('*.txt') if p.name.lower() not in ('readme.txt', 'license.txt'))
    if not files:
        raise SystemExit(f'bakebot-batch-bench: no RISeC .txt recipes under {risec} (--risec or BAKEBOT_RISEC_DIR)')
    return [{'id': str(p.relative_to(risec).with_suffix('')), 'text': p.read_text(encoding='utf-8')} for p in files]


def _args(workers: int) -> argparse.Namespace:
    return argparse.Namespace(workers=max(1, workers), address=None, shard_size=20, resume=False, timeout=120.0,
                              no_progress=True, ray=workers == -1)


def throughput(args) -> dict:
    """Plain loop vs engine in process vs Ray 1 and 2 workers on the same corpus."""
    from .engine import load_job
    from .runner import run_corpus
    from .shards import plan_shards
    texts = risec_texts(args.risec)
    rows = [texts[i % len(texts)] | {'id': f'{texts[i % len(texts)]["id"]}#{i}'} for i in range(args.recipes)]
    out: dict = {'recipes': len(rows), 'chunk': args.chunk}
    with tempfile.TemporaryDirectory(prefix='bakebot-bench-') as tmp:
        corpus = Path(tmp) / 'corpus.jsonl'
        corpus.write_text(''.join(json.dumps(r) + '\n' for r in rows), encoding='utf-8')
        job = load_job(PARSE_JOB, {})
        records = [r for s in plan_shards(corpus, 20) for r in s.records(corpus.parent)]
        job.run(records[:args.chunk])   # warm-up, as every worker gets before its timed work
        t0 = time.perf_counter()
        for i in range(0, len(records), args.chunk):
            job.run(records[i:i + args.chunk])
        out['plain_loop'] = {'wall_s': round(time.perf_counter() - t0, 2)}
        del job
        for name, workers in (('engine_in_process', 1), ('ray_1_worker', -1), ('ray_2_workers', 2)):
            # -1: one Ray actor, the same transport as 2 workers
            _, stats = run_corpus(PARSE_JOB, {}, corpus, Path(tmp) / name, _args(workers), chunk_size=args.chunk)
            out[name] = {'wall_s': round(stats.wall_s, 2), 'mode': stats.mode, 'workers': stats.workers,
                         'worker_rss_mb': [round(w['rss_mb'], 1) for w in stats.worker_info],
                         'worker_load_s': [round(w['load_s'], 2) for w in stats.worker_info]}
    for k in ('plain_loop', 'engine_in_process', 'ray_1_worker', 'ray_2_workers'):
        out[k]['recipes_per_s'] = round(len(rows) / out[k]['wall_s'], 2)
    out['ratio_2_over_1_workers'] = round(out['ray_2_workers']['recipes_per_s'] / out['ray_1_worker']['recipes_per_s'], 2)
    out['overhead_engine_in_process_pct'] = round(100 * (out['engine_in_process']['wall_s'] / out['plain_loop']['wall_s'] - 1), 1)
    out['overhead_ray_1_worker_pct'] = round(100 * (out['ray_1_worker']['wall_s'] / out['plain_loop']['wall_s'] - 1), 1)
    return out


def sentence_verbs(risec: Path) -> list[list[dict]]:
    """Each RISeC sentence's verbs (the parser's batch output), parsed once."""
    from recipe_parser import RecipeParser
    parser = RecipeParser()
    sentences = []
    for r in risec_texts(risec):
        d = parser.parse(r['text']).to_dict()
        by = {}
        for v in d.get('verbs') or []:
            by.setdefault(v.get('sentence_index', -1), []).append(
                {k: v.get(k) for k in ('lemma', 'lemma_untrimmed', 'particle')})
        sentences += [vs for _, vs in sorted(by.items())]
    return sentences


def generate(sentences: list, n: int, path: Path, seed: int = 0) -> None:
    """n recipes of 4-14 sentences drawn from the RISeC sentences (seeded)."""
    rng = random.Random(seed)
    with open(path, 'w', encoding='utf-8') as f:
        for i in range(n):
            verbs = [v for _ in range(rng.randint(4, 14)) for v in rng.choice(sentences)]
            f.write(json.dumps({'id': f'g{i:07d}', 'verbs': verbs}) + '\n')


def coverage_scale(args) -> dict:
    """akg-coverage wall time and peak memory per size, in a child process each."""
    sentences = sentence_verbs(args.risec)
    out: dict = {'sentences': len(sentences), 'workers': args.workers, 'sizes': {}}
    with tempfile.TemporaryDirectory(prefix='bakebot-scale-') as tmp:
        for n in args.sizes:
            corpus = Path(tmp) / f'recombined_{n}.jsonl'
            generate(sentences, n, corpus)
            cmd = [sys.executable, '-c', 'import sys, resource, time; t=time.perf_counter();'
                   'from akg_reasoner.coverage import main; rc=main(sys.argv[1:]);'
                   'print("BENCH", time.perf_counter()-t, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss, rc)',
                   str(corpus), '--out', str(Path(tmp) / f'out_{n}'), '--workers', str(args.workers),
                   '--no-progress', '--json', '--shard-size', '5000']
            before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
            res = subprocess.run(cmd, capture_output=True, text=True, check=False)
            line = next((ln for ln in res.stdout.splitlines() if ln.startswith('BENCH')), None)
            if line is None:
                raise SystemExit(f'akg-coverage failed on {n} recipes:\n{res.stderr[-2000:]}')
            _, wall, rss, rc = line.split()
            summary = json.loads((Path(tmp) / f'out_{n}' / 'summary.json').read_text())
            out['sizes'][str(n)] = {'wall_s': round(float(wall), 2), 'peak_rss_mb': round(int(rss) / 1024, 1),
                                    'ms_per_recipe': round(1000 * float(wall) / n, 3),
                                    'verb_tokens': summary['verb_tokens'], 'exit': int(rc),
                                    'children_peak_rss_mb': round(max(before, resource.getrusage(
                                        resource.RUSAGE_CHILDREN).ru_maxrss) / 1024, 1)}
            corpus.unlink()
    # fixed cost (loading the reasoner, plots) + a marginal cost per recipe: linear growth means the
    # marginal cost between consecutive sizes stays the same
    sizes = sorted(args.sizes)
    marg = []
    for a, b in zip(sizes, sizes[1:]):
        ra, rb = out['sizes'][str(a)], out['sizes'][str(b)]
        marg.append({'from': a, 'to': b, 'ms_per_recipe': round(1000 * (rb['wall_s'] - ra['wall_s']) / (b - a), 4),
                     'kb_per_recipe': round(1024 * (rb['peak_rss_mb'] - ra['peak_rss_mb']) / (b - a), 3)})
    out['marginal'] = marg
    if len(marg) >= 2:
        out['marginal_time_ratio_last_over_first'] = round(marg[-1]['ms_per_recipe'] / marg[0]['ms_per_recipe'], 2)
    return out


def main(argv=None) -> int:
    """Entry point of bakebot-batch-bench."""
    ap = argparse.ArgumentParser(prog='bakebot-batch-bench', description=__doc__.split('\n')[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog='\n'.join(__doc__.split('\n')[2:]))
    sub = ap.add_subparsers(dest='what', required=True)
    for name in ('throughput', 'coverage-scale'):
        p = sub.add_parser(name)
        p.add_argument('--risec', type=Path, default=os.environ.get('BAKEBOT_RISEC_DIR'),
                       help='RISeC folder (default $BAKEBOT_RISEC_DIR)')
        p.add_argument('--json', action='store_true')
    sub.choices['throughput'].add_argument('--recipes', type=int, default=120)
    sub.choices['throughput'].add_argument('--chunk', type=int, default=8)
    sub.choices['coverage-scale'].add_argument('--sizes', type=int, nargs='+', default=[1_000, 10_000, 100_000])
    sub.choices['coverage-scale'].add_argument('--workers', type=int, default=1)
    args = ap.parse_args(argv)
    if not args.risec:
        ap.error('give --risec DIR or set BAKEBOT_RISEC_DIR')
    args.risec = Path(args.risec)
    out = throughput(args) if args.what == 'throughput' else coverage_scale(args)
    if not args.json:
        for k, v in out.items():
            print(f'{k:32s} {v}')
    print(json.dumps(out))
    return 0


if __name__ == '__main__':
    sys.exit(main())
