#!/usr/bin/env python3
"""Run a command and check that nothing under it speaks DDS: `python scripts/no_dds.py make test-unit`.

Every 0.3 s it lists the command's process tree (`ps`) and the UDP sockets those processes hold (`ss -uanp`);
a ROS node process (`--ros-args`, `python -m <pkg>.node`, bakebot-up) or any UDP socket counts. Prints the wall
time and the counts; exits with the command's code, or 3 when it saw DDS.
"""
from __future__ import annotations

import re
import subprocess
import sys
import time

NODE = re.compile(r'--ros-args|-m \w+\.node\b|bakebot-up|_node\.py')


def _descendants(root: int) -> dict[int, str]:
    rows = subprocess.run(['ps', '-e', '-o', 'pid=,ppid=,args='], capture_output=True, text=True).stdout
    kids: dict[int, list[int]] = {}
    args: dict[int, str] = {}
    for row in rows.splitlines():
        parts = row.split(None, 2)
        if len(parts) == 3:
            kids.setdefault(int(parts[1]), []).append(int(parts[0]))
            args[int(parts[0])] = parts[2]
    out, todo = {}, [root]
    while todo:
        for kid in kids.get(todo.pop(), []):
            out[kid] = args.get(kid, '')
            todo.append(kid)
    return out


def main(argv: list[str]) -> int:
    if not argv:
        print(__doc__.splitlines()[0], file=sys.stderr)
        return 2
    start = time.monotonic()
    proc = subprocess.Popen(argv)
    samples, nodes, sockets = 0, set(), set()
    while proc.poll() is None:
        tree = _descendants(proc.pid)
        samples += 1
        nodes |= {(pid, a[:160]) for pid, a in tree.items() if NODE.search(a)}
        ss = subprocess.run(['ss', '-uanp'], capture_output=True, text=True).stdout
        sockets |= {(pid, line.split()[3]) for line in ss.splitlines() for pid in tree if f'pid={pid},' in line}
        time.sleep(0.3)
    wall = time.monotonic() - start
    print(f'[no_dds] {" ".join(argv)}: exit {proc.returncode}, {wall:.0f} s wall; {samples} samples, '
          f'{len(nodes)} ROS node processes, {len(sockets)} UDP sockets', flush=True)
    for item in sorted(nodes | sockets)[:20]:
        print(f'[no_dds]   {item}')
    return proc.returncode if not (nodes or sockets) else 3


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
