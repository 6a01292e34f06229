"""The bench package: every console script names a function of a module that imports (no graph started), and no
runtime package ships a bench folder any more."""
import importlib
import re
from pathlib import Path

PKG = Path(__file__).resolve().parents[1]


def _console_scripts() -> dict[str, str]:
    return dict(re.findall(r"'([\w-]+) = ([\w.]+:\w+)'", (PKG / 'setup.py').read_text()))


def test_every_console_script_is_a_main_that_imports():
    scripts = _console_scripts()
    assert set(scripts) == {'bakebot-chaos', 'bakebot-executive-coverage', 'bakebot-executive-faults',
                            'bakebot-executive-journal'}
    for target in scripts.values():
        module, func = target.split(':')
        assert callable(getattr(importlib.import_module(module), func)), target


def test_the_benches_left_the_executive_package():
    assert not (PKG.parent / 'bakebot_executive' / 'bench').exists()
    assert sorted(p.stem for p in (PKG / 'bakebot_bench').glob('*.py')) == [
        '__init__', 'chaos', 'checkout', 'executive_coverage', 'executive_faults', 'executive_journal']


def test_same_food_tolerates_a_residue_of_the_sheets_ingredients_in_the_bowl_only():
    from bakebot_bench.chaos import same_food
    ref = {'bowl': [], 'sheet': ['butter', 'sugar'], 'baked': True}
    assert same_food({'bowl': ['sugar'], 'sheet': ['butter', 'sugar'], 'baked': True}, ref)
    assert not same_food({'bowl': ['cocoa'], 'sheet': ['butter', 'sugar'], 'baked': True}, ref)
    assert not same_food({'bowl': ['sugar'], 'sheet': ['butter'], 'baked': True}, ref)
    assert not same_food({'bowl': [], 'sheet': ['butter', 'sugar'], 'baked': False}, ref)
    assert not same_food({'bowl': [], 'sheet': ['butter', 'sugar'], 'baked': None}, ref)
