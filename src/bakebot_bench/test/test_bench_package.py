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


def _status(t: float, step: int, state: str, primitive: str, message: str):
    from types import SimpleNamespace
    stamp = SimpleNamespace(sec=int(t), nanosec=int(round((t - int(t)) * 1e9)))
    return SimpleNamespace(header=SimpleNamespace(stamp=stamp), step_index=step, state=state,
                           primitive=primitive, message=message)


def test_chaos_kills_count_from_a_motion_step_of_the_reference_not_from_its_clock():
    from bakebot_bench.chaos import Kill, MotionStep, motion_steps, random_kill
    statuses = [
        _status(10.0, 0, 'running', 'preheat', 'preheat 177 C'),
        _status(11.0, 1, 'running', 'pour', 'pour butter: motion 1/6'),
        _status(15.0, 1, 'running', 'pour', 'pour butter: motion 6/6'),
        _status(20.0, 2, 'running', 'pour', 'pour sugar: motion 1/6'),
        _status(26.0, 3, 'running', 'mix', 'mix: motion 1/12'),
        _status(60.0, 4, 'running', 'bake', 'bake 15 min'),
        _status(61.0, 4, 'done', 'bake', 'done: 5 steps'),
    ]
    steps = motion_steps(statuses)
    assert steps == [MotionStep('pour', 1, 9.0), MotionStep('pour', 2, 6.0), MotionStep('mix', 1, 34.0)]
    kills = [random_kill(seed, steps) for seed in range(40)]
    assert kills == [random_kill(seed, steps) for seed in range(40)]          # seeded
    assert {k.node for k in kills} == {'pr2_sim_bridge', 'bakebot_executive'}
    for k in kills:
        step = next(s for s in steps if (s.primitive, s.nth) == (k.primitive, k.nth))
        assert 0.0 <= k.delay_s <= 0.8 * step.duration_s
    assert {(k.primitive, k.nth) for k in kills} == {('pour', 1), ('pour', 2), ('mix', 1)}
    assert random_kill(1, []) == Kill(random_kill(1, []).node, '', 1, 0.5)
