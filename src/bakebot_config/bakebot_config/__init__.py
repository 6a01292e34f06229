"""Where a package's configuration files are: one lookup for every node, the bring-up, the benches and the tests.

Each package keeps its params files in its own ``config/`` folder (``src/pr2_sim_bridge/config/kitchen.yaml``),
installed to ``share/<package>/config/``. :func:`find_config` looks, in this order, in

1. ``override`` (a directory given by the caller, e.g. ``bakebot-up --config-dir``),
2. ``$BAKEBOT_CONFIG_DIR`` (one directory of edited copies for every package), when it holds the file,
3. the source tree: ``$BAKEBOT_ROOT/src/<package>/config``, then the ``src/`` this module sits in
   (the workspace installs the packages editable, so this is the checkout),
4. the installed share directory (``ament_index_python``, imported only here, when the others miss).

It imports nothing outside the standard library: a lookup never pulls in rclpy or a node package.
"""
from __future__ import annotations

import os
from pathlib import Path

__all__ = ['config_candidates', 'find_config']

_SRC = Path(__file__).resolve().parents[2]   # src/ of the checkout (bakebot_config/bakebot_config/__init__.py)


def _share(package: str) -> Path | None:
    try:
        from ament_index_python.packages import get_package_share_directory
        return Path(get_package_share_directory(package))
    except Exception:  # noqa: BLE001 - ament index absent or the package not installed
        return None


def config_candidates(package: str, name: str, override: str | os.PathLike | None = None) -> list[Path]:
    """The places :func:`find_config` tries, first to last (the share directory only if it is installed)."""
    out: list[Path] = []
    if override:
        out.append(Path(override) / name)
    if os.environ.get('BAKEBOT_CONFIG_DIR'):
        out.append(Path(os.environ['BAKEBOT_CONFIG_DIR']) / name)
    if os.environ.get('BAKEBOT_ROOT'):
        out.append(Path(os.environ['BAKEBOT_ROOT']) / 'src' / package / 'config' / name)
    out.append(_SRC / package / 'config' / name)
    share = _share(package)
    if share is not None:
        out.append(share / 'config' / name)
    seen: set[Path] = set()
    return [p for p in out if not (p in seen or seen.add(p))]


def find_config(package: str, name: str, *, override: str | os.PathLike | None = None,
                required: bool = True) -> Path | None:
    """The file ``name`` of ``package``'s config (e.g. ``find_config('pr2_sim_bridge', 'kitchen.yaml')``).

    Raises FileNotFoundError naming every place tried, or returns None when ``required`` is false.
    """
    tried = config_candidates(package, name, override)
    for path in tried:
        if path.is_file():
            return path
    if not required:
        return None
    raise FileNotFoundError(f'config file {name!r} of {package} not found; tried: ' + ', '.join(map(str, tried)))
