"""find_config: each package's config/ folder, the override order, and that setup.py installs every file there."""
import ast
import subprocess
import sys
from pathlib import Path

import pytest

from bakebot_config import config_candidates, find_config

SRC = Path(__file__).resolve().parents[2]


@pytest.fixture(autouse=True)
def _no_env(monkeypatch):
    monkeypatch.delenv('BAKEBOT_CONFIG_DIR', raising=False)
    monkeypatch.delenv('BAKEBOT_ROOT', raising=False)


def _config_files():
    return sorted(p for p in SRC.glob('*/config/*') if p.is_file())


def test_every_packages_config_file_is_found_in_its_own_folder():
    files = _config_files()
    assert {p.parent.parent.name for p in files} >= {'akg_reasoner', 'bakebot_executive', 'recipe_parser',
                                                     'pr2_sim_bridge', 'bakebot_web', 'bakebot_bringup'}
    for f in files:
        found = find_config(f.parent.parent.name, f.name)
        assert found.resolve() == f.resolve(), f   # the checkout (or its symlinked share copy)
    assert find_config('pr2_sim_bridge', 'kitchen.yaml').parent.parent.name == 'pr2_sim_bridge'


def test_no_config_folder_outside_the_packages():
    assert not (SRC.parent / 'config').exists()


def test_override_then_env_then_the_package(tmp_path, monkeypatch):
    own = find_config('recipe_parser', 'recipe_parser.yaml')
    env_dir, arg_dir = tmp_path / 'env', tmp_path / 'arg'
    env_dir.mkdir()
    arg_dir.mkdir()
    monkeypatch.setenv('BAKEBOT_CONFIG_DIR', str(env_dir))
    assert find_config('recipe_parser', 'recipe_parser.yaml') == own           # the env dir lacks it
    (env_dir / 'recipe_parser.yaml').write_text('x: 1\n')
    assert find_config('recipe_parser', 'recipe_parser.yaml') == env_dir / 'recipe_parser.yaml'
    assert find_config('recipe_parser', 'recipe_parser.yaml', override=arg_dir) == env_dir / 'recipe_parser.yaml'
    (arg_dir / 'recipe_parser.yaml').write_text('x: 2\n')
    assert find_config('recipe_parser', 'recipe_parser.yaml', override=arg_dir) == arg_dir / 'recipe_parser.yaml'


def test_a_missing_file_names_where_it_looked(tmp_path):
    assert find_config('recipe_parser', 'nope.yaml', required=False) is None
    with pytest.raises(FileNotFoundError) as err:
        find_config('recipe_parser', 'nope.yaml', override=tmp_path)
    assert str(tmp_path / 'nope.yaml') in str(err.value)
    assert str(SRC / 'recipe_parser' / 'config' / 'nope.yaml') in str(err.value)
    assert config_candidates('recipe_parser', 'nope.yaml', tmp_path)[0] == tmp_path / 'nope.yaml'


def _installed_config_globs(setup_py: Path) -> list[str]:
    """The glob patterns of setup.py's ('share/<pkg>/config', glob(...) + ...) data_files entry."""
    pats = []
    for node in ast.walk(ast.parse(setup_py.read_text())):
        if isinstance(node, ast.Tuple) and len(node.elts) == 2 and isinstance(node.elts[0], ast.BinOp):
            if any(isinstance(c, ast.Constant) and c.value == '/config' for c in ast.walk(node.elts[0])):
                pats += [c.value for c in ast.walk(node.elts[1]) if isinstance(c, ast.Constant)]
    return pats


def test_setup_py_installs_every_config_file_to_the_share():
    for f in _config_files():
        pats = _installed_config_globs(f.parent.parent / 'setup.py')
        assert any(f.match(p) for p in pats), (f, pats)


def test_importing_it_pulls_in_no_ros():
    code = ('import sys, bakebot_config; bakebot_config.config_candidates("x", "y.yaml"); '
            'print(sorted(m for m in sys.modules if m.split(".")[0] in ("rclpy", "rosidl_parser", "launch")))')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == '[]'
