"""`bakebot-up`: start the whole BakeBot-AKG graph, each node its own process.

Reads config/bringup.yaml of this package (the same nodes and params files as launch/bakebot.launch.py), respawns
a node that dies (back-off as launch's `respawn`), reports when every server answers, and on Ctrl-C/SIGTERM stops all
children cleanly (SIGINT, then SIGKILL after a timeout), in the configured order. No orphans: children die with
the runner. Further Ctrl-Cs during the stop are ignored; it prints every node's exit code and exits 0 when all
exited 0 (1 otherwise).
"""
from __future__ import annotations

import argparse
import os
import shutil
import sys
import time
from pathlib import Path

import yaml

from bakebot_config import find_config

from bakebot_bringup.supervisor import BackoffPolicy, ProcessSpec, Supervisor
from recipe_parser.shutdown import stop_on_signals


def load_config(config_dir: Path | None = None) -> dict:
    """The `bakebot_up` section of bringup.yaml (``config_dir``'s copy if it has one, else bakebot_bringup's)."""
    with open(find_config('bakebot_bringup', 'bringup.yaml', override=config_dir), encoding='utf-8') as fh:
        return yaml.safe_load(fh)['bakebot_up']


def executable_path(package: str, executable: str) -> list[str]:
    """argv prefix for a package's executable: install/<pkg>/lib/<pkg>/<exe>, as `ros2 run` finds it."""
    try:
        from ament_index_python.packages import get_package_prefix
        candidate = Path(get_package_prefix(package)) / 'lib' / package / executable
        if candidate.exists():
            return [str(candidate)]
    except Exception:  # noqa: BLE001 - package not in the ament index
        pass
    found = shutil.which(executable)
    if found:
        return [found]
    raise FileNotFoundError(f'executable {executable!r} of package {package!r} not found; '
                            'run `make setup` and `source env.sh`')


def build_specs(cfg: dict, config_dir: Path | None = None, *, record: bool = True, gui: bool = False,
                bag_dir: str | None = None, only: list[str] | None = None,
                respawn: bool | None = None, options: set[str] | None = None) -> list[ProcessSpec]:
    """ProcessSpecs for the configured nodes, with command-line overrides applied as ROS parameters.

    A node's params file is its package's own (``find_config(package, params_file)``), or the copy in
    ``config_dir`` when that directory has one.
    """
    specs = []
    for node in cfg['nodes']:
        name = node['name']
        if only and name not in only:
            continue
        if not record and name == 'bakebot_recorder':
            continue
        if node.get('optional') and node['optional'] not in (options or set()):
            continue
        argv = executable_path(node['package'], node['executable']) + ['--ros-args', '-r', f'__node:={name}']
        params = find_config(node['package'], node['params_file'], override=config_dir, required=False)
        if params is not None:
            argv += ['--params-file', str(params)]
        if name == 'pr2_sim_bridge' and gui:
            argv += ['-p', 'gui:=true']
        if bag_dir and name in ('bakebot_recorder', 'bakebot_executive'):
            argv += ['-p', f'bag_dir:={bag_dir}']
        if not record and name == 'bakebot_executive':
            argv += ['-p', "bag_dir:=''"]   # nothing is recorded: the executive names no bag
        specs.append(ProcessSpec(name=name, argv=argv,
                                 respawn=cfg.get('respawn', True) if respawn is None else respawn))
    return specs


def _import_interface(type_name: str):
    pkg, kind, name = type_name.split('/')
    return getattr(__import__(f'{pkg}.{kind}', fromlist=[name]), name)


class ReadinessProbe:
    """Clients for the configured servers: ready means a server is matched, not just a name in the graph."""

    def __init__(self, node, servers: list[dict]) -> None:
        from rclpy.action import ActionClient
        self._clients = []
        for server in servers:
            iface = _import_interface(server['type'])
            if server['kind'] == 'action':
                client = ActionClient(node, iface, server['name'])
                self._clients.append((server['name'], client.server_is_ready))
            else:
                client = node.create_client(iface, server['name'])
                self._clients.append((server['name'], client.service_is_ready))

    def missing(self) -> list[str]:
        """Names of the servers not yet available."""
        return [name for name, is_ready in self._clients if not is_ready()]


def main(argv: list[str] | None = None) -> int:
    """Entry point of `bakebot-up`."""
    stop = stop_on_signals()
    parser = argparse.ArgumentParser(prog='bakebot-up', description=__doc__.splitlines()[0])
    parser.add_argument('--config-dir', type=Path, default=None,
                        help="a directory of params files used instead of the packages' own (those it has)")
    parser.add_argument('--no-record', action='store_true', help='do not start the recorder')
    parser.add_argument('--gui', action='store_true', help='open the PyBullet GUI')
    parser.add_argument('--web', action='store_true', help='also start the web view (bakebot-web)')
    parser.add_argument('--bag-dir', default=None, help='where the recorder writes one bag per execution')
    parser.add_argument('--log-dir', type=Path, default=None, help='per-node log files (default: log/bakebot-up)')
    parser.add_argument('--only', nargs='*', default=None, help='start only these nodes')
    parser.add_argument('--no-respawn', action='store_true', help='do not restart nodes that die')
    parser.add_argument('--quiet', action='store_true', help='only print errors and the ready line')
    opts = parser.parse_args(argv)

    config_dir = opts.config_dir
    cfg = load_config(config_dir)
    log_dir = opts.log_dir or Path('log') / 'bakebot-up'

    def event(msg: str) -> None:
        if not opts.quiet or 'died' in msg or 'SIGKILL' in msg:
            print(f'[bakebot-up] {msg}', flush=True)

    specs = build_specs(cfg, config_dir, record=not opts.no_record, gui=opts.gui, bag_dir=opts.bag_dir,
                        only=opts.only, respawn=False if opts.no_respawn else None,
                        options={'web'} if opts.web else set())
    policy = BackoffPolicy(initial_s=float(cfg.get('respawn_initial_delay_s', 1.0)),
                           max_s=float(cfg.get('respawn_max_delay_s', 10.0)),
                           stable_after_s=float(cfg.get('respawn_stable_after_s', 30.0)))
    sup = Supervisor(specs, policy=policy, log_dir=log_dir, on_event=event)

    import rclpy
    rclpy.init(args=None, signal_handler_options=rclpy.signals.SignalHandlerOptions.NO)
    probe = rclpy.create_node('bakebot_up_probe')
    sup.start()
    started = time.monotonic()
    ready = False
    started_nodes = {s.name for s in specs}
    wanted = [r for r in cfg.get('ready', []) if r['node'] in started_nodes]
    readiness = ReadinessProbe(probe, wanted)
    ready_timeout = float(cfg.get('ready_timeout_s', 120.0))
    warned = False
    try:
        while not stop.is_set():
            sup.poll()
            if not ready:
                rclpy.spin_once(probe, timeout_sec=0.0)
                missing = readiness.missing()
                if not missing:
                    ready = True
                    print(f'[bakebot-up] graph ready in {time.monotonic() - started:.1f} s '
                          f'({", ".join(sup.names)}); logs in {log_dir}; Ctrl-C to stop', flush=True)
                elif not warned and time.monotonic() - started > ready_timeout:
                    warned = True
                    print(f'[bakebot-up] still waiting after {ready_timeout:.0f} s for: {", ".join(missing)} '
                          f'(see {log_dir}/*.log)', file=sys.stderr, flush=True)
            stop.wait(0.2)
    finally:
        print('[bakebot-up] stopping', flush=True)
        codes = sup.stop(timeout_s=float(cfg.get('shutdown_timeout_s', 10.0)), order=cfg.get('stop_order'))
        probe.destroy_node()
        rclpy.try_shutdown()
    print(f'[bakebot-up] {format_exit_codes(codes)}', flush=True)
    bad = {n: c for n, c in codes.items() if c not in (0, None)}
    if bad:
        print(f'[bakebot-up] not a clean stop: {format_exit_codes(bad)}', file=sys.stderr, flush=True)
    return 1 if bad else 0


def format_exit_codes(codes: dict[str, int | None]) -> str:
    """`exit codes: name=code ...` (the line tests and people read after a stop)."""
    return 'exit codes: ' + ' '.join(f'{n}={"-" if c is None else c}' for n, c in codes.items())


def parse_exit_codes(line: str) -> dict[str, int | None]:
    """The inverse of :func:`format_exit_codes` for a line of bakebot-up's output."""
    text = line.split('exit codes:', 1)[1]
    return {n: None if c == '-' else int(c) for n, c in (item.split('=') for item in text.split())}


if __name__ == '__main__':
    os.environ.setdefault('PYTHONUNBUFFERED', '1')
    sys.exit(main())
