"""Node test against the REAL recipe_parser and akg_reasoner nodes and the real plan model (fake bridge).

Skipped when the plan weights are missing (packaged data/plan_weights.json, or BAKEBOT_PLAN_WEIGHTS).
"""
import os
from pathlib import Path
import sys

from node_harness import CONFIG, Client, Graph, ROOT, find_config
import pytest

import bakebot_executive

pytestmark = pytest.mark.integration

WEIGHTS = os.environ.get('BAKEBOT_PLAN_WEIGHTS') or str(
    Path(bakebot_executive.__file__).resolve().parent / 'data' / 'plan_weights.json')
AFGHAN = ROOT / 'recipes' / 'afghan_biscuits.txt'


@pytest.mark.skipif(not Path(WEIGHTS).is_file(), reason=f'no plan weights at {WEIGHTS}')
def test_afghan_biscuits_through_the_real_parser_reasoner_and_plan_model(tmp_path, ros_domain):
    domain = ros_domain
    g = Graph(tmp_path, domain)
    c = None
    try:
        for pkg in ('recipe_parser', 'akg_reasoner'):
            g.start(pkg, [sys.executable, '-m', f'{pkg}.node', '--ros-args', '--params-file',
                          str(find_config(pkg, f'{pkg}.yaml'))])
        g.start_bridge('--primitive-s', '0.02')
        g.start('executive', [sys.executable, '-m', 'bakebot_executive.node', '--ros-args', '--params-file',
                              str(CONFIG), '-p', f'plan_weights:={WEIGHTS}', '-p', 'speech_mode:=off',
                              '-p', 'help_timeout_s:=1.0'])
        c = Client(domain)
        h = c.send(AFGHAN.read_text(), 'afghan-real', timeout_s=60)
        assert h is not None and h.accepted, {n: g.log(n)[-2000:] for n in g.procs}
        res = c.result(h, 120)
        assert res is not None, g.log('executive')
        r = res.result
        assert r.success, (r.message, g.log('executive'))
        prims = [s.primitive for s in r.steps]
        assert prims[0] == 'mise_en_place'
        for p in ('pour', 'mix', 'scrape', 'preheat', 'bake'):
            assert p in prims, prims
        bake = next(s for s in r.steps if s.primitive == 'bake')
        got = {p.name: p.numeric_value for p in bake.parameters}
        assert got.get('temperature_c') == pytest.approx(180.0) and got.get('duration') == pytest.approx(900.0)
        goals = [ln.split()[1] for ln in g.log('bridge').splitlines() if ln.startswith('GOAL')]
        assert goals[0] == 'mise_en_place' and goals[-1] == 'bake'
        print('REAL plan:', prims, [s.outcome for s in r.steps])
    finally:
        if c is not None:
            c.close()
        g.stop()
