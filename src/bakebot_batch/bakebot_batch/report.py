"""The executability report of a bakebot-batch run: how much of a corpus the robot cooks alone.

Built from the per-recipe records only (the merge of the shard files), so it is the same for any
number of workers. Shares: sentences whose every step the robot did, recipes whose every sentence
the robot did; steps by who did them (robot, person taking over a robot step, unsupported = planned
for a person because the robot has no such primitive or the AKG no such verb, not_done).
"""
from __future__ import annotations

import statistics
from collections import Counter, defaultdict
from pathlib import Path
from typing import Iterable

from .cook import NOT_DONE, PERSON, ROBOT, UNSUPPORTED

CLASSES = (ROBOT, PERSON, UNSUPPORTED, NOT_DONE)


def _share(a: int, b: int) -> float:
    return a / b if b else 0.0


def summarize(records: Iterable[dict], top: int = 15) -> dict:
    """The corpus summary (JSON-friendly, no timings of the engine itself)."""
    recs = list(records)
    ok = [r for r in recs if r.get('ok')]
    cooked = [r for r in ok if r.get('sentences')]
    steps = [s for r in ok for s in r.get('steps', [])]
    by_primitive: dict[str, Counter] = defaultdict(Counter)
    for s in steps:
        by_primitive[s['primitive']][s['by']] += 1
    unsupported = [s for s in steps if s['by'] == UNSUPPORTED]
    taken_over = [s for s in steps if s['by'] == PERSON]
    walls = [r['wall_s'] for r in ok]
    sims = [r['sim_s'] for r in ok]
    sentences = sum(r['sentences'] for r in cooked)
    robot_sentences = sum(r['sentences_by_robot'] for r in cooked)
    return {
        'recipes': len(recs), 'recipes_ok': len(ok),
        'recipes_failed': [{'id': r.get('id'), 'error': r.get('error', '')} for r in recs if not r.get('ok')],
        'outcomes': dict(sorted(Counter(r['outcome'] for r in ok).items())),
        'recipes_with_sentences': len(cooked),
        'recipes_fully_by_robot': sum(r['sentences_by_robot'] == r['sentences'] for r in cooked),
        'recipes_fully_by_robot_share': _share(sum(r['sentences_by_robot'] == r['sentences'] for r in cooked),
                                               len(cooked)),
        'sentences': sentences, 'sentences_by_robot': robot_sentences,
        'sentences_by_robot_share': _share(robot_sentences, sentences),
        'steps': {c: sum(s['by'] == c for s in steps) for c in CLASSES} | {'total': len(steps)},
        'steps_by_primitive': {p: dict(c) for p, c in sorted(by_primitive.items())},
        'top_unsupported_verbs': Counter(s['verb'] or '?' for s in unsupported).most_common(top),
        'top_unsupported_reasons': Counter(s['reason'] or '?' for s in unsupported).most_common(top),
        'top_taken_over_primitives': Counter(s['primitive'] for s in taken_over).most_common(top),
        'violations': dict(sorted(Counter(v['kind'] for r in ok for v in r.get('violations', [])).items())),
        'recipes_with_deviations': sum(bool(r.get('deviations')) for r in ok),
        'cost': {'wall_s_total': round(sum(walls), 2), 'sim_s_total': round(sum(sims), 2),
                 'wall_s_mean': round(statistics.fmean(walls), 3) if walls else 0.0,
                 'wall_s_median': round(statistics.median(walls), 3) if walls else 0.0,
                 'sim_s_mean': round(statistics.fmean(sims), 3) if sims else 0.0,
                 'sim_per_wall': round(sum(sims) / sum(walls), 2) if sum(walls) else 0.0},
    }


def format_report(s: dict) -> str:
    """The text report (also written as report.md)."""
    st = s['steps']
    lines = [f"# Executability of {s['recipes']} recipes", '',
             f"- recipes cooked: {s['recipes_ok']} ({len(s['recipes_failed'])} failed in their worker), "
             f"outcomes {s['outcomes']}",
             f"- recipes the robot does alone: {s['recipes_fully_by_robot']}/{s['recipes_with_sentences']} "
             f"({100 * s['recipes_fully_by_robot_share']:.1f}%)",
             f"- sentences the robot does alone: {s['sentences_by_robot']}/{s['sentences']} "
             f"({100 * s['sentences_by_robot_share']:.1f}%)",
             f"- steps: {st['total']}: robot {st[ROBOT]}, person taking over {st[PERSON]}, "
             f"unsupported {st[UNSUPPORTED]}, not done {st[NOT_DONE]}",
             f"- plan invariant violations: {s['violations'] or 'none'}; recipes with deviations at the end: "
             f"{s['recipes_with_deviations']}",
             f"- cost per recipe: wall {s['cost']['wall_s_mean']:.2f} s mean ({s['cost']['wall_s_median']:.2f} s "
             f"median), sim {s['cost']['sim_s_mean']:.1f} s mean; sim/wall {s['cost']['sim_per_wall']:.1f}x", '',
             '## Top unsupported verbs', '']
    lines += [f'- {v}: {c}' for v, c in s['top_unsupported_verbs']] or ['- none']
    lines += ['', '## Why a person was asked (unsupported steps)', '']
    lines += [f'- {v}: {c}' for v, c in s['top_unsupported_reasons']] or ['- none']
    lines += ['', '## Robot primitives a person had to take over', '']
    lines += [f'- {v}: {c}' for v, c in s['top_taken_over_primitives']] or ['- none']
    if s['recipes_failed']:
        lines += ['', '## Failed recipes', ''] + [f"- {r['id']}: {r['error']}" for r in s['recipes_failed'][:20]]
    return '\n'.join(lines) + '\n'


def write_plots(s: dict, records: list, out: Path) -> list[Path]:
    """steps_by_primitive.png, sentence_share.png, unsupported_verbs.png, cost.png."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    out.mkdir(parents=True, exist_ok=True)
    files = []

    def save(fig, name):
        fig.tight_layout()
        fig.savefig(out / name, dpi=110)
        plt.close(fig)
        files.append(out / name)

    prims = list(s['steps_by_primitive'])
    fig, ax = plt.subplots(figsize=(8, 4.2))
    bottom = [0] * len(prims)
    for c in CLASSES:
        vals = [s['steps_by_primitive'][p].get(c, 0) for p in prims]
        ax.bar(prims, vals, bottom=bottom, label=c)
        bottom = [b + v for b, v in zip(bottom, vals)]
    ax.set_ylabel('steps')
    ax.set_title('Steps per plan primitive, by who did them')
    ax.legend(fontsize=8)
    plt.setp(ax.get_xticklabels(), rotation=30, ha='right')
    save(fig, 'steps_by_primitive.png')

    shares = [r['sentences_by_robot'] / r['sentences'] for r in records if r.get('ok') and r.get('sentences')]
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.hist(shares, bins=[i / 10 for i in range(11)], edgecolor='k')
    ax.set_xlabel("share of a recipe's sentences the robot does alone")
    ax.set_ylabel('recipes')
    ax.set_title(f"Robot-only sentences per recipe ({100 * s['sentences_by_robot_share']:.1f}% overall)")
    save(fig, 'sentence_share.png')

    verbs = s['top_unsupported_verbs'][:12]
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.barh([v for v, _ in verbs][::-1], [c for _, c in verbs][::-1])
    ax.set_xlabel('steps planned for a person')
    ax.set_title('Top unsupported verbs')
    save(fig, 'unsupported_verbs.png')

    ok = [r for r in records if r.get('ok')]
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.scatter([r['wall_s'] for r in ok], [r['sim_s'] for r in ok], s=12)
    ax.set_xlabel('wall time per recipe (s)')
    ax.set_ylabel('simulated time per recipe (s)')
    ax.set_title('Cost per recipe')
    save(fig, 'cost.png')
    return files
