"""The checkout the benches run in: they drive the nodes with the tests' own helpers (tests/graph_testing.py,
the executive's fakes and node harness in src/bakebot_executive/test), which ship in no package.

The package is installed editable (colcon --symlink-install), so this file sits in src/bakebot_bench/ of the
checkout; BAKEBOT_ROOT (set by env.sh) names it otherwise.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

ROOT = Path(os.environ.get('BAKEBOT_ROOT') or Path(__file__).resolve().parents[3])
HELPERS = (ROOT / 'tests', ROOT / 'src' / 'bakebot_executive' / 'test')


def use_test_helpers() -> Path:
    """Put the test helper folders on sys.path (once); return the checkout's root."""
    missing = [str(d) for d in HELPERS if not d.is_dir()]
    if missing:
        raise SystemExit(f'the benches need a checkout (not found: {", ".join(missing)}); source env.sh there')
    for d in reversed(HELPERS):
        if str(d) not in sys.path:
            sys.path.insert(0, str(d))
    return ROOT
