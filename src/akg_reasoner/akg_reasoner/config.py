"""Read the reasoner's parameters from config/akg_reasoner.yaml (the node's params file) for the CLIs."""
from __future__ import annotations

import os
from dataclasses import fields
from pathlib import Path
from typing import Optional

from .reasoner import ReasonerConfig

NODE_NAME = 'akg_reasoner'


def config_path() -> Optional[Path]:
    """Return the params file: $BAKEBOT_CONFIG_DIR/akg_reasoner.yaml, else $BAKEBOT_ROOT/config/..., else None."""
    for env, sub in (('BAKEBOT_CONFIG_DIR', ''), ('BAKEBOT_ROOT', 'config')):
        base = os.environ.get(env)
        if base:
            p = Path(base) / sub / f'{NODE_NAME}.yaml'
            if p.is_file():
                return p
    here = Path(__file__).resolve()
    for parent in here.parents:
        p = parent / 'config' / f'{NODE_NAME}.yaml'
        if p.is_file():
            return p
    return None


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
