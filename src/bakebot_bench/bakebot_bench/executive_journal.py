"""What the executive's journal costs per step: the same recipes run with and without it.

Runs Afghan Biscuits (12 steps) ``-n`` times through the executive core (service.Executive: queue,
worker, pipeline, state machine) against the in-memory fake bridge, three ways in one process:
without a journal (the baseline), with the journal (an fsync per record, as the node runs it), and
with the journal without fsync. Prints the wall time per step of each and the journal's cost per
step in ms (journal minus baseline). The fake bridge takes no time, so the figure is the journal's
own cost, not hidden behind motion.

    bakebot-executive-journal -n 30 [--dir DIR]

--dir: where the journal is written (default: a temporary folder; pick the disk the node uses).
"""
from __future__ import annotations

import argparse
from pathlib import Path
import statistics
import sys
import tempfile
import threading
import time

from bakebot_bench.checkout import use_test_helpers  # noqa: E402

use_test_helpers()

from fake_inference import FakeInferencer  # noqa: E402
from fakes import FakeBridge, FakeParser, FakeReasoner  # noqa: E402
from fixtures import AFGHAN_TEXT, AKG_TABLE, afghan_parsed  # noqa: E402

from bakebot_executive.executor import ExecConfig, PlanExecutor  # noqa: E402
from bakebot_executive.help import HelpDesk  # noqa: E402
from bakebot_executive.journal import Journal  # noqa: E402
from bakebot_executive.pipeline import RecipeJob, RecipeRunner  # noqa: E402
from bakebot_executive.service import Executive  # noqa: E402


def run(n: int, journal: Journal | None) -> tuple[float, int]:
    """(seconds for n recipes, steps executed)."""
    desk = HelpDesk(lambda q: None, None, 1.0, 'skip')
    ex = PlanExecutor(FakeBridge(), desk, ExecConfig())
    runner = RecipeRunner(FakeParser(lambda t, r: dict(afghan_parsed(), recipe_id=r)), FakeReasoner(AKG_TABLE),
                          FakeInferencer, ex)
    e = Executive(runner, n, journal)
    e.start()
    done = threading.Event()
    t0 = time.perf_counter()
    entries = [e.submit(RecipeJob(f'bench-{i}', AFGHAN_TEXT)) for i in range(n)]
    for entry in entries:
        entry.done.wait(120)
    elapsed = time.perf_counter() - t0
    steps = sum(len(x.report.steps) for x in entries if x.report is not None)
    assert all(x.report is not None and x.report.outcome == 'done' for x in entries), \
        [x.report and x.report.message for x in entries]
    done.set()
    e.stop(5.0)
    return elapsed, steps


def main() -> int:
    """Entry point."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('-n', type=int, default=30, help='recipes per variant and round')
    ap.add_argument('--rounds', type=int, default=3, help='rounds (the median is reported)')
    ap.add_argument('--dir', type=Path, default=None, help='folder of the journal file')
    args = ap.parse_args()
    base = args.dir or Path(tempfile.mkdtemp(prefix='bakebot-journal-bench-'))
    base.mkdir(parents=True, exist_ok=True)
    run(2, None)    # warm up (imports, first plan)
    per_step: dict[str, list[float]] = {'without journal': [], 'journal (fsync)': [], 'journal (no fsync)': []}
    for r in range(args.rounds):
        for name in per_step:
            journal = None if name == 'without journal' else \
                Journal(base / f'journal-{r}-{len(per_step[name])}.jsonl', fsync=name == 'journal (fsync)')
            seconds, steps = run(args.n, journal)
            per_step[name].append(seconds / steps * 1000.0)
    med = {k: statistics.median(v) for k, v in per_step.items()}
    print(f'executive journal cost, Afghan Biscuits x {args.n} recipes (12 steps each), median of {args.rounds} '
          f'rounds, journal in {base}')
    for name, ms in med.items():
        print(f'  {name:20s} {ms:8.3f} ms per step')
    base_ms = med['without journal']
    print(f'  journal cost per step: {med["journal (fsync)"] - base_ms:.3f} ms with fsync '
          f'({med["journal (fsync)"] / base_ms:.2f}x), {med["journal (no fsync)"] - base_ms:.3f} ms without')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
