"""Chaos on the real graph (issue 13): SIGKILLs at four fixed moments of one recipe, which must end `done` with the
plan's dish.

bakebot-up cooks Afghan Biscuits shortened to its butter and sugar (both poured and mixed, spooned onto the tray,
baked: every kind of step of the full recipe) and the test kills, one after the other: the executive before the
first pour (during the mise en place), the bridge in the middle of the second pour (the sugar in the air), the
bridge in the middle of the second mix (the issue's lost butter), the executive during the bake (the bridge finishes the bake alone). bakebot-up respawns the killed node; the bridge
restores its world checkpoint, the executive resumes from its journal. The recipe must end `done` (the executive's
end-of-recipe verification found the plan's dish in the world) with no help asked, and the dish read from
/pr2/world_state must be the plan's goal (what a fault-free run must show to be `done`): the same ingredients in
the bowl and on the sheet, baked. A killed bridge must be noticed, respawned and resumed within 10 s.

One graph start and one shortened recipe with four kills, instead of four full Afghan runs (~130 s each), keep
`make test` short; ``bakebot-chaos`` (bakebot_bench.chaos) makes the >= 10 seeded random runs of the full recipe against a fault-free
run.
"""
import json

import pytest
from bakebot_bench.chaos import ChaosGraph, Kill
from graph_testing import ROOT

# Opt-in until the mix was reliable: after the bridge's restore the mix levelled off near 0.84 against the 0.85
# threshold in its three tries, because the blade's outer edge ran at the AKG's 0.7 of the bowl's radius and
# never reached the ring by the wall where the first pour lay. The blade's centre runs there now.
pytestmark = pytest.mark.integration

_LINES = (ROOT / 'recipes' / 'afghan_biscuits.txt').read_text().splitlines()
#: title, the butter and sugar lines, 'Soften butter.', 'Add sugar and beat to a cream.', the tray, the bake
SHORT_AFGHAN = '\n'.join(_LINES[i] for i in (0, 1, 2, 6, 7, 10, 11)) + '\n'

#: each kill counts its step from the one before (ChaosGraph.run): pour #2 is the sugar's, mix #1 after it the second mix
KILLS = [
    Kill('bakebot_executive', 'mise_en_place', 1, 0.3),   # before the first pour
    Kill('pr2_sim_bridge', 'pour', 2, 1.0),               # mid-pour: the sugar in the air, the butter in the bowl
    Kill('pr2_sim_bridge', 'mix', 1, 1.5),                # mid-mix: butter and sugar in the bowl
    Kill('bakebot_executive', 'bake', 1, 0.5),            # during the bake
]
#: a killed bridge is noticed and its respawn resumed within this (the executive's own restart takes longer: it
#: first waits for the bridge's goal in flight)
BRIDGE_RESUMED_S = 10.0


def _goal_dish(commander, text):
    """The plan's goal dish: kitchen.py over the plan the executive would run (/bakebot/plan_recipe)."""
    from bakebot_executive.machine import assemble
    from bakebot_executive.verify import dish_of, goal_state
    plan = commander.plan(text, timeout_s=60)
    assert plan is not None and plan.ok, getattr(plan, 'error', 'no answer from /bakebot/plan_recipe')
    return dish_of(goal_state(assemble(json.loads(plan.plan_json)))).to_dict()


def test_four_sigkills_in_one_recipe_end_done_with_the_plans_dish(tmp_path, ros_domain):
    assert 'Soften butter.' in SHORT_AFGHAN and 'Bake about 15 minutes' in SHORT_AFGHAN
    g = ChaosGraph(tmp_path, ros_domain)
    try:
        goal = _goal_dish(g.commander, SHORT_AFGHAN)
        assert goal['sheet'] == ['butter', 'sugar'] and goal['baked'] is True and goal['bowl'] == [], goal
        rec = g.run(SHORT_AFGHAN, 'chaos-test', KILLS, reference=goal, timeout_s=300)
        print(f'{rec.describe_kills()} -> {rec.outcome}; dish {rec.dish}; sheet particles {rec.sheet_counts}; '
              f'{rec.duration_s:.0f} s')
        where = f'{rec.message}\n--- executive\n{g.log_tail("bakebot_executive")}'
        assert [k.during.split()[-1] for k in rec.kills] == ['mise_en_place', 'pour', 'mix', 'bake'], (rec.kills, where)
        assert rec.outcome == 'done', where
        assert not rec.help_asked, (rec.help_asked, where)
        assert rec.same_dish, (rec.dish, goal, where)
        assert all(k.recovery_s is not None and k.recovery_s < 60 for k in rec.kills), (rec.kills, where)
        bridge = [k for k in rec.kills if k.kill.startswith('pr2_sim_bridge')]
        assert all(k.resumed_s is not None and k.resumed_s <= BRIDGE_RESUMED_S for k in bridge), (bridge, where)
    finally:
        g.close()
