"""`bakebot-demo`: the main job. Starts the whole graph (`bakebot-up`), cooks a recipe (Afghan Biscuits, BakeBot
Fig. 4, by default) through /bakebot/execute_recipe with a progress bar, prints the outcome per step and the
recorded bag, then stops the graph.
"""
from __future__ import annotations

import argparse
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from rich.console import Console

from bakebot_bringup import paths


def main(argv: list[str] | None = None) -> int:
    """Entry point of `bakebot-demo`."""
    parser = argparse.ArgumentParser(prog='bakebot-demo', description=__doc__.splitlines()[0])
    parser.add_argument('-f', '--file', type=Path, default=None,
                        help='recipe file (default: recipes/afghan_biscuits.txt)')
    parser.add_argument('--gui', action='store_true', help='open the PyBullet GUI')
    parser.add_argument('--bag-dir', default='bags', help='where the bag of this execution goes')
    parser.add_argument('--help-answer', choices=('ask', 'done', 'skip', 'abort'), default=None,
                        help='how to answer help requests (default: ask at a terminal, else skip)')
    parser.add_argument('--timeout', type=float, default=1200.0, help='seconds before the recipe is canceled')
    opts = parser.parse_args(argv)
    console = Console()
    recipe_file = opts.file or paths.recipes_dir() / 'afghan_biscuits.txt'
    text = recipe_file.read_text(encoding='utf-8')
    bag_dir = str(Path(opts.bag_dir).resolve())
    log_dir = Path('log') / 'bakebot-demo'
    cmd = [sys.executable, '-m', 'bakebot_bringup.up', '--bag-dir', bag_dir, '--log-dir', str(log_dir), '--quiet']
    if opts.gui:
        cmd.append('--gui')
    console.rule(f'[bold]BakeBot-AKG demo: {recipe_file.name}')
    console.print(f'starting the graph (logs in {log_dir}/) ...')
    up = subprocess.Popen(cmd, start_new_session=True)
    from bakebot_commander.commander import BakebotCommander
    from bakebot_commander.run import run_recipe
    commander = BakebotCommander('bakebot_demo')
    code = 1
    try:
        t0 = time.monotonic()
        missing = commander.wait_for_graph(timeout_s=180.0)
        if missing:
            console.print(f'[red]the graph did not come up: missing {", ".join(missing)}; see {log_dir}/*.log')
            return 2
        console.print(f'graph ready in {time.monotonic() - t0:.1f} s')
        help_answer = opts.help_answer or ('ask' if sys.stdin.isatty() else 'skip')
        t1 = time.monotonic()
        code = run_recipe(commander, text, help_answer=help_answer, timeout_s=opts.timeout, console=console)
        console.print(f'wall time of the recipe: {time.monotonic() - t1:.1f} s')
        result = commander.get_result()
        if result is not None and result.bag_path:
            time.sleep(1.5)  # the recorder lingers 1 s after the terminal status, then closes the bag
            from bakebot_bringup.bag_tools import info_main
            info_main([result.bag_path, '--check'])
        return code
    except KeyboardInterrupt:
        commander.cancel()
        return 130
    finally:
        commander.close()
        if up.poll() is None:
            os.killpg(up.pid, signal.SIGINT)
            try:
                up.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(up.pid, signal.SIGKILL)


if __name__ == '__main__':
    sys.exit(main())
