"""Where the project's recipes and interface definitions live (a package's params files: bakebot_config).

Order: an explicit environment variable, the source tree this module sits in, then the installed share
directory (ament index). No absolute paths of any machine are baked in.
"""
from __future__ import annotations

import os
from pathlib import Path

_SOURCE_ROOT = Path(__file__).resolve().parents[3]


def _share(package: str) -> Path | None:
    try:
        from ament_index_python.packages import get_package_share_directory
        return Path(get_package_share_directory(package))
    except Exception:  # noqa: BLE001 - ament index absent or package not installed
        return None


def project_root() -> Path:
    """Repository root (BAKEBOT_ROOT when set, else the source tree of this file)."""
    env = os.environ.get('BAKEBOT_ROOT')
    return Path(env) if env else _SOURCE_ROOT


def recipes_dir() -> Path:
    """Directory of the bundled example recipes."""
    candidate = project_root() / 'recipes'
    if candidate.is_dir():
        return candidate
    share = _share('bakebot_bringup')
    if share and (share / 'recipes').is_dir():
        return share / 'recipes'
    raise FileNotFoundError('recipes directory not found: source env.sh')


def interface_dirs() -> list[Path]:
    """Share directories holding the .msg files of bakebot_interfaces (for the bag typestore)."""
    dirs = []
    share = _share('bakebot_interfaces')
    if share:
        dirs.append(share)
    src = project_root() / 'src' / 'bakebot_interfaces'
    if src.is_dir():
        dirs.append(src)
    return dirs
