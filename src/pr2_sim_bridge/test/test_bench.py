"""pr2-bench command line: output contract (last stdout line is one JSON object)."""
import json

import pytest

from pr2_sim_bridge import bench


def _last_json(capsys):
    out = capsys.readouterr().out.strip().splitlines()
    assert out, 'no output'
    return json.loads(out[-1])


def test_ik_json_contract(capsys):
    assert bench.main(['ik', '--n', '20', '--seed', '3', '--json']) == 0
    d = _last_json(capsys)
    assert d['n'] == 20
    assert 0.0 <= d['success_rate'] <= 1.0
    assert d['median_ms'] > 0 and d['p95_ms'] >= d['median_ms']
    assert 'baseline_median_ms' in d and d['median_speedup'] > 0


def test_plan_json_contract(capsys):
    assert bench.main(['plan', '--n', '2', '--seed', '1', '--json', '--no-baseline',
                       '--scenes', 'tabletop,toaster_oven', '--timeout', '3']) == 0
    d = _last_json(capsys)
    assert d['n'] == 4 and set(d['scenes']) == {'tabletop', 'toaster_oven'}
    for key in ('solved_rate', 'median_total_s', 'p95_total_s', 'collisions_on_recheck',
                'second_checker_rejections'):
        assert key in d and key in d['scenes']['toaster_oven']
    assert d['solved_rate'] == 1.0
    assert d['collisions_on_recheck'] == 0


def test_plan_scenes_queries_are_free_and_narrow():
    """Every scene yields queries whose ends are free, and the narrow scenes block the
    straight joint-space line of most of them."""
    import numpy as np
    from pr2_sim_bridge import plan_scenes
    from pr2_sim_bridge.kinematics import PR2Kinematics
    kin = PR2Kinematics(seed_table_size=2000)
    for name, make in plan_scenes.SCENES.items():
        scene = make()
        cc = plan_scenes.make_checker(scene)
        qs = plan_scenes.queries(scene, kin, cc, np.random.default_rng(2), 4)
        blocked = 0
        for q in qs:
            cc.set_joint_positions(q.joints)
            assert cc.is_valid(q.arm, q.start, 0.009) and cc.is_valid(q.arm, q.goal, 0.009)
            blocked += not cc.path_is_valid(q.arm, [q.start, q.goal])
        if name in ('toaster_oven', 'crowded_table'):
            assert blocked >= 3, name
        cc.close()
    with pytest.raises(SystemExit):
        bench.main(['plan', '--scenes', 'kitchen_sink'])


def test_table_without_json(capsys):
    assert bench.main(['ik', '--n', '5', '--no-baseline']) == 0
    out = capsys.readouterr().out
    assert 'success' in out and not out.strip().splitlines()[-1].startswith('{')


def test_sim_missing_module_is_reported(monkeypatch, capsys):
    real = bench.importlib.import_module

    def fake(name, *a, **k):
        if name == 'pr2_sim_bridge.sim_bench':
            raise ModuleNotFoundError(name=name)
        return real(name, *a, **k)

    monkeypatch.setattr(bench.importlib, 'import_module', fake)
    assert bench.main(['sim', '--json']) == 2
    assert 'sim_bench is not available' in capsys.readouterr().err


def test_bad_arguments():
    with pytest.raises(SystemExit):
        bench.main(['ik', '--n', '0'])
    with pytest.raises(SystemExit):
        bench.main(['nonsense'])
    with pytest.raises(SystemExit):
        bench.main(['plan', '--planner', 'NoSuchPlanner'])


def test_bench_planner_choices_match_planning():
    from pr2_sim_bridge.planning import PLANNERS
    parser = bench.build_parser()
    plan = parser._subparsers._group_actions[0].choices['plan']
    choices = next(a.choices for a in plan._actions if a.dest == 'planner')
    assert tuple(choices) == PLANNERS


def test_sim_delegates_to_sim_bench(monkeypatch, capsys):
    import argparse
    import types
    seen = {}

    def add_arguments(parser):
        parser.add_argument('--recipe', default='afghan')

    def run(args):
        seen['args'] = args
        print('{"sim_s": 1.0, "wall_s": 0.1, "real_time_factor": 10.0}')
        return 0

    mod = types.SimpleNamespace(add_arguments=add_arguments, run=run)
    real = bench.importlib.import_module
    monkeypatch.setattr(bench.importlib, 'import_module',
                        lambda name, *a, **k: mod if name == 'pr2_sim_bridge.sim_bench'
                        else real(name, *a, **k))
    assert bench.main(['sim', '--recipe', 'x', '--json']) == 0
    assert isinstance(seen['args'], argparse.Namespace)
    assert seen['args'].recipe == 'x' and seen['args'].json is True
    assert _last_json(capsys)['real_time_factor'] == 10.0


def test_rtf_phases_count_wall_time_and_steps_and_leave_the_waits_out():
    from pr2_sim_bridge.plan_bench import PhaseClock
    t, steps, wait = [0.0], [0], [0.0]
    clock = PhaseClock(lambda: steps[0], lambda: wait[0], now=lambda: t[0])
    clock.switch('pour/tilt')
    t[0], steps[0] = 2.0, 100
    clock.switch('pour/shake')
    t[0], steps[0], wait[0] = 10.0, 150, 5.0      # a 5 s wait (no steps) inside the shake
    clock.switch(None)
    t[0] = 50.0                                    # between primitives: no phase runs
    clock.switch('pour/tilt')
    t[0], steps[0] = 51.5, 180
    clock.switch()
    assert clock.phases == {'pour/tilt': {'wall_s': pytest.approx(3.5), 'physics_steps': 130},
                            'pour/shake': {'wall_s': pytest.approx(3.0), 'physics_steps': 50}}


def test_rtf_baseline_ratio_is_ours_over_the_baseline():
    from pr2_sim_bridge.plan_bench import baseline_ratios

    def row(name, sim, wall, cpu, ok=3):
        return {'recipe': name, 'motion_sim_s': sim, 'motion_wall_s': wall, 'motion_cpu_s': cpu,
                'motion_rtf': sim / wall, 'ok': ok, 'n': 3}
    ours = [row('a', 100.0, 20.0, 25.0), row('b', 50.0, 25.0, 25.0)]
    base = {'a': row('a', 100.0, 50.0, 50.0), 'b': row('b', 50.0, 50.0, 50.0, ok=2)}
    out = baseline_ratios(ours, base)
    assert out['per_recipe']['a']['ratio'] == pytest.approx(2.5)
    assert out['per_recipe']['b']['ratio'] == pytest.approx(2.0) and out['per_recipe']['b']['baseline_steps_ok'] == 2
    assert out['ratio_wall'] == pytest.approx((150 / 45) / (150 / 100))
    assert out['ratio_cpu'] == pytest.approx((150 / 50) / (150 / 100))
