"""The executive's parameters, derived from its config dataclasses (one default per parameter).

Each parameter is a dataclass field declared with :func:`param` (default, description, range, and
the ROS name when it differs from ``<prefix><field>``). Fields without ``param`` are not parameters.
:func:`parameter_table` lists them for the node (and for the test that compares them with
``config/bakebot_executive.yaml``); :func:`build` turns the values back into the dataclasses.
No rclpy here.
"""
from __future__ import annotations

from dataclasses import dataclass, field, fields
from pathlib import Path
import re
from typing import Any

_SAFE_ID = re.compile(r'[^A-Za-z0-9_.-]+')


def param(default: Any, doc: str, rng: tuple | None = None, name: str = '') -> Any:
    """A dataclass field that is also a node parameter."""
    return field(default=default, metadata={'doc': doc, 'range': rng, 'param': name})


@dataclass(frozen=True)
class NodeConfig:
    """What only the node uses: queue, bags, help, speech, the plan model, the journal, diagnostics."""

    bag_dir: str = param('bags', 'folder of the recorder bags; result bag_path = <bag_dir>/<recipe_id>')
    queue_limit: int = param(3, 'recipes waiting behind the running one; more are refused (action goals go '
                                'before queued /recipe/parsed recipes and may displace the newest of them)', (0, 100))
    help_timeout_s: float = param(120.0, 's to wait for /bakebot/help_response (0 = forever)', (0.0, 86400.0))
    help_default: str = param('skip', 'answer applied when help_timeout_s passes: done | skip | abort')
    speech_mode: str = param('auto', 'espeak-ng: auto (play if an audio device exists, else write a WAV) | play | '
                                     'wav | off')
    speech_wav_dir: str = param('log/speech', 'folder of the WAV files in wav mode')
    speech_voice: str = param('en', 'espeak-ng voice')
    speech_speed_wpm: int = param(160, 'espeak-ng speed, words per minute', (80, 450))
    bridge_heartbeat_topic: str = param('/joint_states', 'bridge heartbeat topic (empty: discovery only)')
    inferencer: str = param('bakebot_executive.inference:PlanInferencer.load_default',
                            'module:callable returning the plan inferencer (infer(parsed, core_of=...))')
    plan_weights: str = param('', 'plan model weights file passed to the inferencer factory ("" = its packaged '
                                  'default)')
    journal_path: str = param('auto', 'append-only journal of accepted recipes and finished steps (fsync per '
                                      'record), from which a restarted executive resumes; auto = '
                                      '<bag_dir>/../log/bakebot_executive/journal.jsonl, "" = none')
    diagnostics_period_s: float = param(1.0, 's between /diagnostics messages (0 = none)', (0.0, 60.0))


def _sections() -> list[tuple[str, type, str]]:
    """(section, dataclass, parameter prefix), in declaration order."""
    from .clients import ClientTimeouts
    from .executor import ExecConfig
    from .machine import AssemblyConfig
    from .primitives import Defaults
    return [('node', NodeConfig, ''), ('execution', ExecConfig, ''), ('timeouts', ClientTimeouts, ''),
            ('assembly', AssemblyConfig, ''), ('defaults', Defaults, 'default_')]


def _params(cls: type, prefix: str):
    for f in fields(cls):
        if 'doc' in f.metadata:
            yield f.metadata['param'] or prefix + f.name, f


def parameter_table() -> dict[str, tuple[Any, str, tuple | None]]:
    """{parameter name: (default, description, range)}; tuples become lists (ROS array parameters)."""
    out = {}
    for _section, cls, prefix in _sections():
        for name, f in _params(cls, prefix):
            default = list(f.default) if isinstance(f.default, tuple) else f.default
            out[name] = (default, f.metadata['doc'], f.metadata['range'])
    return out


@dataclass(frozen=True)
class Settings:
    """Every configured part of the executive."""

    node: NodeConfig
    execution: Any      # ExecConfig, with its Defaults
    timeouts: Any       # ClientTimeouts
    assembly: Any       # AssemblyConfig


def build(values: dict[str, Any]) -> Settings:
    """Parameter values (a name missing = its default) -> the dataclasses; ValueError on a bad value."""
    made = {}
    for section, cls, prefix in _sections():
        kw = {}
        for name, f in _params(cls, prefix):
            if name in values:
                v = values[name]
                kw[f.name] = tuple(v) if isinstance(f.default, tuple) else v
        made[section] = kw
    from dataclasses import replace
    parts = {s: cls(**made[s]) for s, cls, _p in _sections()}
    execution = replace(parts['execution'], defaults=parts['defaults'])
    return Settings(parts['node'], execution, parts['timeouts'], parts['assembly'])


def safe_bag_name(recipe_id: str) -> str:
    """The recorder's directory name for a recipe id."""
    return _SAFE_ID.sub('_', recipe_id).strip('._')[:120] or 'recipe'


def bag_path(bag_dir: str, recipe_id: str) -> str:
    """<bag_dir>/<recipe_id>, where the recorder writes the recipe's bag ('' without a recipe, or when nothing
    is recorded: an empty bag_dir)."""
    return str(Path(bag_dir) / safe_bag_name(recipe_id)) if recipe_id and bag_dir else ''


def journal_file(node: NodeConfig) -> str:
    """The journal's path ('' = no journal); auto: next to the bags, <bag_dir>/../log/bakebot_executive/."""
    if node.journal_path != 'auto':
        return node.journal_path
    return str(Path(node.bag_dir).parent / 'log' / 'bakebot_executive' / 'journal.jsonl')
