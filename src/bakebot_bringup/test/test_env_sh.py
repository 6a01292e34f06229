"""env.sh: no empty entry in any PATH-like variable (an empty entry means "the current directory")."""
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
PATH_LIKE = ('PATH', 'LD_LIBRARY_PATH', 'PYTHONPATH', 'AMENT_PREFIX_PATH', 'CMAKE_PREFIX_PATH',
             'COLCON_PREFIX_PATH', 'PKG_CONFIG_PATH')


def _sourced_env(extra: dict) -> dict:
    """The environment after `source env.sh` twice in a clean bash with `extra` set beforehand."""
    env = {'HOME': os.environ.get('HOME', '/tmp'), 'PATH': '/usr/bin:/bin', **extra}
    out = subprocess.run(['bash', '-c', f'source {ROOT}/env.sh && source {ROOT}/env.sh && env -0'],
                         env=env, capture_output=True, check=True, timeout=60).stdout
    return dict(item.split('=', 1) for item in out.decode().split('\0') if '=' in item)


@pytest.mark.skipif(not (ROOT / 'ros2_ws' / 'install' / 'setup.bash').is_file(), reason='not set up')
@pytest.mark.parametrize('extra', [{}, {'LD_LIBRARY_PATH': ''}, {'LD_LIBRARY_PATH': '/opt/a::/opt/b:'},
                                   {'PYTHONPATH': ':/opt/py'}])
def test_no_empty_entries_after_sourcing(extra):
    env = _sourced_env(extra)
    for name in PATH_LIKE:
        if name in env:
            assert '' not in env[name].split(':'), f'{name}={env[name]!r} has an empty entry'
    assert 'bakebot_interfaces' in env['LD_LIBRARY_PATH']
    for kept in ('/opt/a', '/opt/b', '/opt/py'):
        if any(kept in v for v in extra.values()):
            assert any(kept in env.get(n, '').split(':') for n in PATH_LIKE), kept
