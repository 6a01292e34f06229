"""`bakebot-run TEXT | -f FILE`: execute a recipe through /bakebot/execute_recipe with a progress bar.

Help requests of the executive (steps the robot cannot do) are asked at the terminal, or answered with
`--help-answer` when nobody is there. Prints the outcome per step and the path of the recorded bag.
"""
from __future__ import annotations

import argparse
import sys
import time

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
from rich.table import Table

from bakebot_commander.cli_common import add_recipe_args, read_recipe

ANSWERS = ('done', 'skip', 'abort')


def outcome_table(result) -> Table:
    """One row per step of an ExecuteRecipe result."""
    table = Table(title=f'outcome: {result.outcome}' + (f' - {result.message}' if result.message else ''))
    for col in ('step', 'sentence', 'primitive', 'outcome', 'tries', 'detail'):
        table.add_column(col, overflow='fold')
    for step in result.steps:
        table.add_row(str(step.step_index + 1), step.sentence[:60], step.primitive, step.outcome,
                      str(step.attempts), step.detail[:80])
    return table


def run_recipe(commander, text: str, *, help_answer: str, timeout_s: float, console: Console,
               recipe_id: str = '') -> int:
    """Send the goal, show progress, answer help requests, print the result; the process exit code."""
    missing = commander.wait_for_graph(timeout_s=30.0, services=['/bakebot/help_response'])
    if missing:
        console.print(f'[red]not available: {", ".join(missing)} (is `bakebot-up` running?)')
        return 2
    seen_help = len(commander.help_requests)
    if not commander.execute(text, recipe_id=recipe_id):
        console.print(f'[red]goal not accepted: {commander.error}')
        return 2
    deadline = time.monotonic() + timeout_s
    with Progress(TextColumn('[bold]{task.description}'), BarColumn(), MofNCompleteColumn(),
                  TimeElapsedColumn(), TextColumn('{task.fields[detail]}'), console=console,
                  transient=False) as progress:
        task = progress.add_task('cooking', total=None, detail='')
        while not commander.is_task_complete():
            fb = commander.get_feedback()
            if fb is not None:
                progress.update(task, total=max(fb.step_total, 1), completed=fb.step_index,
                                description=f'{fb.state or "running"}: {fb.primitive or "-"}',
                                detail=fb.sentence[:50])
            if len(commander.help_requests) > seen_help:
                request = commander.help_requests[seen_help]
                seen_help += 1
                answer = help_answer
                progress.stop()
                console.print(f'[yellow]help needed[/] (step {request.step_index + 1}): {request.question}')
                if answer == 'ask':
                    while answer not in ANSWERS:
                        answer = console.input('  answer [done/skip/abort]: ').strip().lower()
                else:
                    console.print(f'  answered automatically: {answer}')
                resp = commander.answer_help(answer, request_id=request.request_id)
                if resp is None or not resp.accepted:
                    console.print(f'[red]  answer not accepted: {getattr(resp, "message", "no reply")}')
                progress.start()
            if time.monotonic() > deadline:
                console.print(f'[red]no result after {timeout_s:.0f} s: canceling')
                commander.cancel()
                commander.wait_for_result(10.0)
                return 3
            time.sleep(0.1)
        result = commander.get_result()
        if result is not None and result.steps:
            progress.update(task, completed=len(result.steps), total=len(result.steps))
    if result is None:
        console.print('[red]no result')
        return 3
    console.print(outcome_table(result))
    if result.bag_path:
        console.print(f'bag: [bold]{result.bag_path}[/]')
    return 0 if result.success else 1


def main(argv: list[str] | None = None) -> int:
    """Entry point of `bakebot-run`."""
    parser = argparse.ArgumentParser(prog='bakebot-run', description=__doc__.splitlines()[0])
    add_recipe_args(parser)
    parser.add_argument('--help-answer', choices=('ask',) + ANSWERS, default=None,
                        help='how to answer help requests (default: ask at a terminal, else skip)')
    parser.add_argument('--timeout', type=float, default=1800.0, help='seconds before the goal is canceled')
    parser.add_argument('--recipe-id', default='', help='id of this execution (default: generated)')
    opts = parser.parse_args(argv)
    text = read_recipe(opts, parser)
    help_answer = opts.help_answer or ('ask' if sys.stdin.isatty() else 'skip')
    from bakebot_commander.commander import BakebotCommander
    console = Console()
    commander = BakebotCommander('bakebot_run')
    try:
        return run_recipe(commander, text, help_answer=help_answer, timeout_s=opts.timeout, console=console,
                          recipe_id=opts.recipe_id)
    except KeyboardInterrupt:
        console.print('[yellow]interrupted: canceling the goal')
        commander.cancel()
        commander.wait_for_result(10.0)
        return 130
    finally:
        commander.close()


if __name__ == '__main__':
    sys.exit(main())
