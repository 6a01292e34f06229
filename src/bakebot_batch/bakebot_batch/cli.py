"""``bakebot-batch RECIPES --workers N``: cook a corpus in the simulator, report how much the robot does alone.

RECIPES: a JSONL of ``{"id", "text"}`` (optional ``"ingredients"``: lines or names), a folder of
JSONL shards, a folder of ``.txt`` recipes (searched recursively: a RISeC folder works as is) or one
``.txt``. Each worker holds the parser, the reasoner, plan inference and a headless PyBullet kitchen
(no DDS) and resets the kitchen between recipes. Per recipe: the plan, every step's outcome and who
did it, the plan invariant violations, the deviations at the end, sim and wall time
(OUT/shards/*.jsonl). Then OUT/summary.json, OUT/report.md and PNG plots.

    bakebot-batch $BAKEBOT_RISEC_DIR --out runs/risec --workers 2
    bakebot-batch $BAKEBOT_RISEC_DIR --out runs/risec --resume          # after a kill: go on
    bakebot-batch recipes.jsonl --out runs/x --address auto             # on a running Ray cluster
    bakebot-batch $BAKEBOT_RISEC_DIR --out runs/s --sample 20 --seed 1  # a seeded sample of 20 recipes
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from . import report as R
from .runner import CorpusError, add_arguments, run_corpus
from .shards import write_sample

JOB = 'bakebot_batch.cook:CookJob'


def main(argv=None) -> int:
    """Entry point of bakebot-batch."""
    ap = argparse.ArgumentParser(prog='bakebot-batch', description=__doc__.split('\n')[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog='\n'.join(__doc__.split('\n')[2:]))
    ap.add_argument('recipes', type=Path, help='JSONL, folder of JSONL shards, folder of .txt recipes, or a .txt')
    ap.add_argument('--out', type=Path, default=Path('bakebot-batch-out'), help='output folder (default %(default)s)')
    ap.add_argument('--plan-only', action='store_true',
                    help='no simulator: class steps by the plan alone (robot = planned for the robot)')
    ap.add_argument('--weights', default='', help='plan weights (default: the packaged ones)')
    ap.add_argument('--json', action='store_true', help='print the summary as JSON')
    ap.add_argument('--sample', type=int, default=0, metavar='N',
                    help='cook a seeded random sample of N recipes of the corpus (written beside OUT, OUT.sample.jsonl)')
    ap.add_argument('--seed', type=int, default=0, help='seed of --sample (default 0)')
    add_arguments(ap, shard_size=10, timeout_s=900.0)
    args = ap.parse_args(argv)
    options = {'weights': args.weights, 'plan_only': args.plan_only}
    try:
        corpus = write_sample(args.recipes, args.sample, args.seed, args.out.parent / f'{args.out.name}.sample.jsonl') \
            if args.sample else args.recipes
        store, stats = run_corpus(JOB, options, corpus, args.out, args, chunk_size=1, desc='bakebot-batch')
    except CorpusError as exc:
        print(f'bakebot-batch: {exc}', file=sys.stderr)
        return 2
    records = list(store.results())
    summary = R.summarize(records)
    summary['plan_only'] = args.plan_only
    (args.out / 'summary.json').write_text(json.dumps(summary, indent=1), encoding='utf-8')
    (args.out / 'report.md').write_text(R.format_report(summary), encoding='utf-8')
    plots = R.write_plots(summary, records, args.out)
    engine = stats.to_dict()
    (args.out / 'engine.json').write_text(json.dumps(engine, indent=1), encoding='utf-8')
    if args.json:
        print(json.dumps(summary, indent=1))
    else:
        print(R.format_report(summary))
        print(f"{engine['mode']}, {engine['workers']} workers: {engine['records']} recipes in {engine['wall_s']:.1f} s "
              f"({engine['skipped_shards']} shards already done, {engine['retried']} retried, {engine['failed']} failed, "
              f"{engine['restarts']} worker restarts)")
        print(f'wrote {args.out}/summary.json, report.md, engine.json, ' + ', '.join(p.name for p in plots))
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
