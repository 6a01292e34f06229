"""Read the reasoner's parameters from akg_reasoner/config/akg_reasoner.yaml (the node's params file) for the CLIs."""
from __future__ import annotations

from dataclasses import fields
from pathlib import Path
from typing import Optional

from bakebot_config import find_config

from .reasoner import ReasonerConfig

NODE_NAME = 'akg_reasoner'


def config_path() -> Optional[Path]:
    """Return the params file (akg_reasoner/config/akg_reasoner.yaml, see bakebot_config.find_config), else None."""
    return find_config('akg_reasoner', f'{NODE_NAME}.yaml', required=False)


def load_config(path: Optional[Path] = None) -> dict:
    """Return the ReasonerConfig keyword arguments found in the params file ({} if none)."""
    import yaml
    path = path or config_path()
    if path is None:
        return {}
    data = yaml.safe_load(Path(path).read_text(encoding='utf-8')) or {}
    params = (data.get(NODE_NAME) or data.get('/' + NODE_NAME) or {}).get('ros__parameters', {})
    names = {f.name for f in fields(ReasonerConfig)}
    return {k: v for k, v in params.items() if k in names}
