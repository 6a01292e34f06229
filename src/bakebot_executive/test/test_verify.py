"""End-of-recipe verification (verify.py): `done` only when the dish in the world is the plan's, and what
a restart leaves behind (a step the bridge finished meanwhile, a bridge still busy) is found in the world."""
import threading

from fakes import FakeBridge
from fixtures import afghan_parsed, afghan_plan, afghan_resolutions

from bakebot_executive import kitchen as K
from bakebot_executive.executor import STARTED, ExecConfig, PlanExecutor, StepResult
from bakebot_executive.help import HelpDesk
from bakebot_executive.machine import assemble
from bakebot_executive.ports import CallStatus, PrimitiveStatus
from bakebot_executive.primitives import ObjectView, WorldView
from bakebot_executive.verify import Dish, differences, dish_in_world, goal_state, verify

AFGHAN_DISH = ('butter', 'cocoa', 'cornflakes', 'flour', 'sugar')


def _plan():
    return assemble(afghan_plan(), afghan_parsed(), afghan_resolutions(), recipe_id='afghan')


def _executor(bridge, answer='done'):
    asked = []

    def publish(q):
        asked.append(q)
        threading.Timer(0.01, desk.respond, args=(q.request_id, answer)).start()
    desk = HelpDesk(publish, None, timeout_s=2.0, default_answer='skip')
    events = []
    ex = PlanExecutor(bridge, desk, ExecConfig(max_attempts=2, unavailable_wait_s=1.0, availability_poll_s=0.02),
                      events.append)
    return ex, asked, events


def _world(bowl=(), sheet=(), sheet_state='baked', sheet_at='counter'):
    return WorldView(objects={'mixing_bowl': ObjectView('mixing_bowl', 'mixing_bowl', tuple(bowl), len(bowl), 'table',
                                                        'mixed'),
                              'cookie_sheet': ObjectView('cookie_sheet', 'cookie_sheet', tuple(sheet), len(sheet),
                                                         sheet_at, sheet_state)})


class LosingBridge(FakeBridge):
    """Reports success but does not do it: a pour of `lose` never arrives, or the bake never bakes."""

    def __init__(self, lose='', no_bake=False):
        super().__init__()
        self.lose, self.no_bake = lose, no_bake

    def _apply(self, g):
        if (g.primitive == 'pour' and g.target == self.lose) or (g.primitive == 'bake' and self.no_bake):
            return
        super()._apply(g)


def test_the_goal_of_the_afghan_plan_is_all_five_on_the_baked_sheet():
    goal = goal_state(_plan())
    assert sorted(goal.sheet) == list(AFGHAN_DISH) and goal.sheet_baked and not goal.bowl
    assert differences(goal, _world(sheet=AFGHAN_DISH)) == []
    # residue of the scraped dough may stay in the bowl; an ingredient the plan never puts there may not
    assert differences(goal, _world(bowl=('butter',), sheet=AFGHAN_DISH)) == []
    assert differences(goal, _world(sheet=AFGHAN_DISH + ('salt',))) == \
        ['the cookie sheet holds salt, which the plan does not put there']


def test_each_kind_of_difference_is_named():
    goal = goal_state(_plan())
    assert differences(goal, _world(sheet=AFGHAN_DISH[1:])) == \
        ['the cookie sheet should hold butter, cocoa, cornflakes, flour, sugar but holds cocoa, cornflakes, flour, sugar']
    assert differences(goal, _world(sheet=AFGHAN_DISH, sheet_state='filled')) == ['the cookie sheet was not baked']
    assert differences(goal, _world(sheet=AFGHAN_DISH, sheet_at='oven')) == \
        ['the cookie sheet is not put down (it is at oven)']
    assert differences(goal, _world(sheet=AFGHAN_DISH, sheet_at='r_gripper')) == \
        ['the cookie sheet is not put down (it is at r_gripper)']
    assert differences(goal, WorldView(objects={})) == ['there is no cookie sheet in the world']
    # a world that reports no object states cannot say baked or not: not a difference
    stateless = WorldView(objects={'cookie_sheet': ObjectView('cookie_sheet', 'cookie_sheet', AFGHAN_DISH, 5, 'table')})
    assert dish_in_world(stateless).baked is None and differences(goal, stateless) == []


def test_a_fault_free_run_is_done_and_its_dish_is_the_plans():
    b = FakeBridge()
    ex, asked, events = _executor(b)
    rep = ex.run(_plan())
    assert rep.outcome == 'done' and not rep.deviations, rep.message
    world = b.world_state()
    assert dish_in_world(world).same_food(Dish((), AFGHAN_DISH, True))
    assert [e.state for e in events if e.level == 'recipe'][-1] == 'done'


def test_an_ingredient_that_never_reached_the_dish_is_a_deviation_though_every_step_succeeded():
    rep = _executor(LosingBridge(lose='cocoa'))[0].run(_plan())
    assert rep.outcome == 'done_with_deviations', rep.message
    assert rep.deviations == ('the dish differs from the plan: the cookie sheet should hold butter, cocoa, cornflakes, '
                              'flour, sugar but holds butter, cornflakes, flour, sugar',)
    assert 'deviations from the recipe: the dish differs' in rep.message


def test_a_bake_that_did_not_bake_is_a_deviation_and_the_one_final_status_says_so():
    ex, _asked, events = _executor(LosingBridge(no_bake=True))
    rep = ex.run(_plan())
    assert rep.outcome == 'done_with_deviations' and 'the cookie sheet was not baked' in rep.message
    finals = [e.state for e in events if e.level == 'recipe' and e.state in ('done', 'done_with_deviations')]
    assert finals == ['done_with_deviations']


def test_a_skipped_help_step_is_a_deviation_and_its_pour_is_missing_from_the_dish():
    b = FakeBridge(script={'pour': [PrimitiveStatus.FAILED] * 2})     # butter: both tries fail, a person skips
    ex, asked, _ = _executor(b, answer='skip')
    rep = ex.run(_plan())
    # the mix after it finds the bowl empty and asks too (skipped as well)
    assert [q.step_index for q in asked] == [1, 2] and rep.outcome == 'done_with_deviations'
    assert rep.deviations[:2] == ("step 1 pour(ingredient=butter, destination=mixing_bowl) was skipped ('Soften butter.')",
                                  "step 2 mix(container=mixing_bowl) was skipped ('Soften butter.')")
    assert 'the cookie sheet should hold butter, cocoa' in rep.deviations[2]


def test_a_step_a_person_did_is_taken_on_their_word():
    b = FakeBridge(script={'pour': [PrimitiveStatus.FAILED] * 2})
    ex, asked, _ = _executor(b, answer='done')
    rep = ex.run(_plan())
    assert len(asked) == 1 and rep.outcome == 'done' and not rep.deviations, rep.message


def test_an_unreadable_world_at_the_end_is_a_deviation():
    plan = _plan()
    outcomes = [(s.index, 'succeeded') for s in plan.steps]
    down = WorldView(status=CallStatus.UNAVAILABLE, error='service /pr2/world_state not available')
    assert verify(plan, outcomes, down) == ['the dish could not be checked: the world state is unavailable '
                                            '(service /pr2/world_state not available)']


def _done_until(plan, n):
    return {s.index: StepResult(s.index, s.sentence_index, s.sentence, s.primitive, s.parameters, 'succeeded', '', 1,
                                True) for s in plan.steps[:n]}


def _in_flight(plan, n):
    """The journal of an executive killed while step n's goals were out: steps before it done, step n started."""
    s = plan.steps[n]
    return {**_done_until(plan, n),
            n: StepResult(s.index, s.sentence_index, s.sentence, s.primitive, s.parameters, STARTED, '', 0, True)}


def test_a_pour_the_bridge_finished_while_the_executive_was_down_is_not_poured_again():
    plan = _plan()
    b = FakeBridge()
    # the previous executive ran steps 0-2 and sent pour(sugar) (journaled 'started'); the bridge finished it
    b.objects = {i: ObjectView(i, 'ingredient_bowl', () if i in ('butter', 'sugar') else (i,), 0, 'table', 'raw')
                 for i in AFGHAN_DISH}
    b.objects['mixing_bowl'] = ObjectView('mixing_bowl', 'mixing_bowl', ('butter', 'sugar'), 20, 'table', 'raw')
    b.objects['cookie_sheet'] = ObjectView('cookie_sheet', 'cookie_sheet', (), 0, 'table', 'raw')
    ex, asked, _ = _executor(b)
    rep = ex.run(plan, done=_in_flight(plan, 3))
    pours = [g.target for g in b.goals if g.primitive == 'pour']
    assert pours == ['flour', 'cocoa', 'cornflakes'] and rep.outcome == 'done' and not asked, (pours, rep.message)
    assert rep.steps[3].detail == 'done by the bridge before the restart (found in the world)'


def test_a_mix_still_running_when_the_executive_came_back_is_not_mixed_again():
    plan = _plan()
    b = FakeBridge(script={'wait': [PrimitiveStatus.REJECTED] * 2})    # the old executive's mix(butter) still runs
    b.objects = {i: ObjectView(i, 'ingredient_bowl', () if i == 'butter' else (i,), 0, 'table', 'raw')
                 for i in AFGHAN_DISH}
    b.objects['mixing_bowl'] = ObjectView('mixing_bowl', 'mixing_bowl', ('butter',), 10, 'table', 'mixed')
    b.objects['cookie_sheet'] = ObjectView('cookie_sheet', 'cookie_sheet', (), 0, 'table', 'raw')
    ex, asked, _ = _executor(b)
    rep = ex.run(plan, done=_done_until(plan, 2))
    assert [g.primitive for g in b.goals][:4] == ['wait', 'wait', 'wait', 'pour'], rep.message
    assert rep.outcome == 'done' and rep.steps[2].detail.startswith('done by the bridge before the restart')
    # without a goal running at the resume, a mixed bowl proves nothing (mixed before the last pour): mix again
    b2 = FakeBridge()
    b2.objects = dict(b.objects)
    b2.objects['mixing_bowl'] = ObjectView('mixing_bowl', 'mixing_bowl', ('butter',), 10, 'table', 'mixed')
    b2.objects['butter'] = ObjectView('butter', 'ingredient_bowl', (), 0, 'table', 'raw')
    for i in AFGHAN_DISH[1:]:
        b2.objects[i] = ObjectView(i, 'ingredient_bowl', (i,), 10, 'table', 'raw')
    ex2, _a, _e = _executor(b2)
    ex2.run(plan, done=_done_until(plan, 2))
    assert [g.primitive for g in b2.goals][:2] == ['wait', 'mix']


def test_a_busy_bridge_is_waited_for_without_losing_a_try():
    b = FakeBridge(script={'mix': [PrimitiveStatus.REJECTED], 'wait': [PrimitiveStatus.REJECTED] * 3})
    ex, asked, events = _executor(b)
    rep = ex.run(_plan())
    assert rep.outcome == 'done' and not asked, rep.message
    probes = [g for g in b.goals if g.primitive == 'wait']
    assert len(probes) == 4 and probes[0].param('duration').numeric == 0.0
    assert any(e.state == 'paused' and 'still runs an earlier goal' in e.message for e in events)
    assert rep.steps[2].attempts == 1


def test_a_kitchen_state_without_a_bake_wants_no_baked_sheet():
    state = K.run(K.KitchenState.initial(['butter']), [K.pour('butter'), K.scrape()])
    assert differences(state, _world(sheet=('butter',), sheet_state='filled')) == []
    assert differences(state, _world(sheet=('butter',))) == ['the cookie sheet was baked, which the plan does not do']


def test_a_mix_in_flight_that_the_bridge_finished_before_the_executive_came_back_is_not_mixed_again():
    """The issue's chaos seed: the executive killed mid-mix, the bridge ends the mix alone before the respawned
    executive probes it (so nothing runs on). The journal says the mix was in flight and the bridge says the bowl
    is mixed since the last addition: done. The same bowl after a bridge restart from the pre-mix checkpoint
    (not mixed) is mixed again."""
    plan = _plan()
    mix = next(s for s in plan.steps if s.primitive == 'mix')
    poured = [s.args.get('ingredient') for s in plan.steps[:mix.index] if s.primitive == 'pour']

    def world(bowl_state):
        b = FakeBridge()
        b.objects = {i: ObjectView(i, 'ingredient_bowl', () if i in poured else (i,), 0 if i in poured else 10,
                                   'table', 'raw') for i in AFGHAN_DISH}
        b.objects['mixing_bowl'] = ObjectView('mixing_bowl', 'mixing_bowl', tuple(poured), 10, 'table', bowl_state)
        b.objects['cookie_sheet'] = ObjectView('cookie_sheet', 'cookie_sheet', (), 0, 'table', 'raw')
        return b
    b = world('mixed')
    ex, asked, _ = _executor(b)
    rep = ex.run(plan, done=_in_flight(plan, mix.index))
    assert [g.primitive for g in b.goals][:2] == ['wait', 'pour'], [g.primitive for g in b.goals]
    assert rep.steps[mix.index].detail.startswith('done by the bridge before the restart') and not asked
    b2 = world('')
    ex2, _a, _e = _executor(b2)
    ex2.run(plan, done=_in_flight(plan, mix.index))
    assert [g.primitive for g in b2.goals][:2] == ['wait', 'mix']


def test_the_executor_journals_a_robot_step_as_started_before_its_first_goal():
    b = FakeBridge()
    ex, _asked, _e = _executor(b)
    seen = []

    def on_step(r):
        seen.append((r.step_index, r.outcome, len(b.goals)))
    rep = ex.run(_plan(), on_step=on_step)
    assert rep.outcome == 'done', rep.message
    robot = [s.index for s in _plan().steps if s.kind == 'robot']
    assert [(i, o) for i, o, _n in seen if o == STARTED] == [(i, STARTED) for i in robot]
    for i in robot:   # each robot step: 'started', then its goals, then its end
        (at_start,), (at_end,) = ([n for j, o, n in seen if j == i and (o == STARTED) == first] for first in (1, 0))
        assert seen.index((i, STARTED, at_start)) < [k for k, (j, o, _n) in enumerate(seen) if j == i][-1]
    pours = [s.index for s in _plan().steps if s.primitive == 'pour']
    assert all([n for j, o, n in seen if j == i and o != STARTED][0] > [n for j, o, n in seen if j == i
               and o == STARTED][0] for i in pours)
