"""Execution: world-state reading, replanning, human fallback, pause/resume, cancel."""
import threading
import time

from fixtures import afghan_parsed, afghan_plan, afghan_resolutions

from bakebot_executive.ports import CallStatus, PrimitiveResult, PrimitiveStatus
from fakes import FakeBridge
from bakebot_executive.executor import ExecConfig, PlanExecutor
from bakebot_executive.help import HelpDesk
from bakebot_executive.machine import assemble


class AutoAnswer:
    """A person answering every help request with the given answer."""

    def __init__(self, answer):
        self.answer = answer
        self.questions = []
        self.desk = HelpDesk(self._publish, None, timeout_s=2.0, default_answer='skip')

    def _publish(self, q):
        self.questions.append(q)
        threading.Timer(0.01, self.desk.respond, args=(q.request_id, self.answer)).start()


def _run(bridge, answer='done', cfg=None, plan=None, cancel=None):
    person = AutoAnswer(answer)
    events = []
    ex = PlanExecutor(bridge, person.desk, cfg or ExecConfig(max_attempts=3, unavailable_wait_s=1.0,
                                                             availability_poll_s=0.02), events.append)
    plan = plan or assemble(afghan_plan(), afghan_parsed(), afghan_resolutions(), recipe_id='afghan')
    return ex.run(plan, cancel), events, person, ex


def test_afghan_biscuits_all_by_the_robot():
    b = FakeBridge()
    rep, events, person, ex = _run(b)
    assert rep.success and rep.outcome == 'done' and rep.machine_state == 'done'
    assert [g.primitive for g in b.goals] == ['mise_en_place', 'pour', 'mix', 'pour', 'mix', 'pour', 'pour',
                                              'pour', 'mix', 'scrape', 'preheat', 'bake']
    assert rep.sentences_without_human() == (6, 6)
    assert not person.questions
    assert b.world_reads >= 12  # the world state is read before every baking primitive
    assert events[-1].state == 'done'
    assert ex.last_trail[-1] == 'advance->done'
    motion = [e for e in events if e.level == 'motion' and 'motion 1/1: pour' in e.message]
    assert motion and motion[0].primitive == 'pour'  # the bridge's motion feedback reaches the status


def test_failed_pour_replans_with_the_next_grasp_orientation():
    b = FakeBridge(script={'pour': [PrimitiveStatus.FAILED, PrimitiveStatus.FAILED]})
    rep, _, person, _ = _run(b)
    pours = [g for g in b.goals if g.primitive == 'pour' and g.target == 'butter']
    assert [g.param('grasp_orientation').value for g in pours] == ['12', '3', '6']
    step = rep.steps[1]
    assert step.outcome == 'succeeded' and step.attempts == 3 and 'failed' in step.detail
    assert rep.success and not person.questions


def test_tries_exhausted_asks_a_person_and_done_counts_as_human():
    b = FakeBridge(script={'scrape': [PrimitiveStatus.FAILED] * 3})
    rep, events, person, ex = _run(b, 'done')
    scrape = rep.steps[9]
    assert scrape.outcome == 'human_done' and scrape.attempts == 3 and not scrape.by_robot
    assert len(person.questions) == 1 and person.questions[0].step_index == 9
    assert 'help_9' in ' '.join(ex.last_trail)
    assert any(e.state == 'waiting_for_help' for e in events)
    assert rep.success and rep.sentences_without_human() == (5, 6)


def test_skip_moves_on_and_abort_stops():
    b = FakeBridge(script={'mix': [PrimitiveStatus.FAILED] * 3})
    rep, _, _, _ = _run(b, 'skip')
    assert rep.steps[2].outcome == 'skipped' and rep.success
    assert b.goals[-1].primitive == 'bake'
    b = FakeBridge(script={'mix': [PrimitiveStatus.FAILED] * 3})
    rep, events, _, _ = _run(b, 'abort')
    assert rep.outcome == 'aborted' and not rep.success and rep.machine_state == 'aborted'
    assert rep.steps[2].outcome == 'aborted' and all(s.outcome == 'aborted' for s in rep.steps[3:])
    assert len(rep.steps) == 12 and b.goals[-1].primitive == 'mix'
    assert events[-1].state == 'failed'


def test_unsupported_primitive_goes_to_a_person_without_retries():
    b = FakeBridge(unsupported=['preheat'])
    rep, _, person, ex = _run(b, 'done')
    assert rep.steps[10].outcome == 'human_done' and rep.steps[10].attempts == 1
    assert 'unsupported' in rep.steps[10].detail
    assert 'preheat' in ex.unsupported
    # bake's own preheat motion is also unsupported -> person too
    assert rep.steps[11].outcome in ('human_done', 'succeeded')


def test_unmet_precondition_asks_a_person():
    plan = assemble({'sentences': [{'index': 0, 'text': 'Stir.', 'actions': [{'primitive': 'mix', 'args': {}}]}]})
    rep, _, person, _ = _run(FakeBridge(), 'skip', plan=plan)
    assert rep.steps[0].outcome == 'skipped' and 'precondition not met: the mixing bowl is empty' in rep.steps[0].detail
    rep, _, _, _ = _run(FakeBridge(), 'skip', plan=plan, cfg=ExecConfig(precondition_policy='fail'))
    assert rep.outcome == 'failed'
    b = FakeBridge()
    rep, _, _, _ = _run(b, 'skip', plan=plan, cfg=ExecConfig(precondition_policy='run'))
    assert rep.steps[0].outcome == 'succeeded' and b.goals[-1].primitive == 'mix'


def test_bridge_lost_mid_primitive_pauses_and_resumes_when_back():
    b = FakeBridge()
    calls = {'n': 0}

    def on_run(goal):
        if goal.primitive == 'mix' and calls['n'] == 0:
            calls['n'] += 1
            b.up = False
            threading.Timer(0.2, lambda: setattr(b, 'up', True)).start()
    b.on_run = on_run
    rep, events, _, _ = _run(b)
    assert rep.success
    states = [e.state for e in events]
    assert 'paused' in states and 'error' not in states
    i = states.index('paused')
    assert events[i].message.startswith('paused: step failure: fake bridge down')
    assert any(e.message.startswith('resumed') for e in events[i:])
    assert rep.steps[2].outcome == 'succeeded' and rep.steps[2].attempts == 1  # the loss costs no try


def test_bridge_gone_for_good_fails_the_recipe_with_the_reason():
    b = FakeBridge()
    b.on_run = lambda g: setattr(b, 'up', g.primitive != 'pour')
    t0 = time.monotonic()
    rep, events, _, _ = _run(b)
    assert time.monotonic() - t0 < 5
    assert rep.outcome == 'failed' and rep.machine_state == 'failed'
    assert 'bridge unavailable' in rep.steps[1].detail
    assert events[-1].state == 'failed' and 'failed' in events[-1].message


def test_cancel_mid_recipe_leaves_a_consistent_machine():
    b = FakeBridge()
    cancel = threading.Event()
    b.on_run = lambda g: cancel.set() if g.primitive == 'scrape' else None
    b.script = {'scrape': [PrimitiveResult(PrimitiveStatus.CANCELED, 'canceled')]}
    rep, events, _, _ = _run(b, cancel=cancel)
    assert rep.outcome == 'canceled' and rep.machine_state == 'canceled'
    assert rep.steps[9].outcome == 'canceled'
    assert [s.outcome for s in rep.steps[10:]] == ['canceled', 'canceled']
    assert [g.primitive for g in b.goals][-1] == 'scrape'
    assert events[-1].state == 'canceled'


def test_world_state_errors_count_as_tries():
    class Broken(FakeBridge):
        def world_state(self):
            from bakebot_executive.primitives import WorldView
            return WorldView(status=CallStatus.ERROR, error='simulator exploded')
    rep, _, person, _ = _run(Broken(), 'skip')
    assert rep.steps[0].outcome == 'skipped' and 'world state error' in rep.steps[0].detail


def test_a_cancel_the_executive_did_not_ask_for_is_a_failure_and_replanned():
    b = FakeBridge(script={'mix': [PrimitiveResult(PrimitiveStatus.CANCELED, 'bridge shutting down')]})
    rep, _, _, _ = _run(b)
    assert rep.success and rep.steps[2].outcome == 'succeeded' and rep.steps[2].attempts == 2
    assert 'canceled the goal itself' in rep.steps[2].detail


def test_a_help_step_reports_primitive_human_like_its_feedback():
    b = FakeBridge(script={'scrape': [PrimitiveStatus.FAILED] * 3})
    rep, events, _, _ = _run(b, 'done')
    assert rep.steps[9].primitive == 'human' and rep.steps[9].outcome == 'human_done'
    asked = [e for e in events if e.state == 'waiting_for_help']
    assert asked and all(e.primitive == 'human' for e in asked)
    assert rep.steps[8].primitive == 'mix'       # robot steps keep their primitive


def test_motion_counts_never_exceed_their_total():
    b = FakeBridge()

    def run_primitive(goal, cancel=None, on_feedback=None, _orig=b.run_primitive):
        if on_feedback is not None:
            for i in range(12):          # a bridge reporting more motions than it announced
                on_feedback(i, 10, 'circle', '')
        return _orig(goal, cancel, None)
    b.run_primitive = run_primitive
    _, events, _, _ = _run(b)
    import re
    counts = [tuple(map(int, m.groups())) for e in events for m in [re.search(r'motion (\d+)/(\d+)', e.message)] if m]
    assert counts and all(i <= n for i, n in counts) and (10, 10) in counts


def _restart_empty_during_the_second_mix(b):
    """The bridge dies in the second mix and comes back with an empty kitchen (no checkpoint)."""
    calls = {'mix': 0}

    def on_run(goal):
        if goal.primitive == 'mix':
            calls['mix'] += 1
            if calls['mix'] == 2:
                b.up = False
                b.objects.clear()
                threading.Timer(0.1, lambda: setattr(b, 'up', True)).start()
    b.on_run = on_run


def test_after_a_bridge_restart_with_an_empty_kitchen_the_done_steps_are_redone_from_fresh_stock():
    b = FakeBridge()
    _restart_empty_during_the_second_mix(b)
    rep, events, person, _ = _run(b)
    assert rep.outcome == 'done' and not person.questions, rep.message
    goals = [g.primitive for g in b.goals if g.primitive != 'wait']
    # the bridge is probed for idleness (a 0 s wait) before the world is compared
    assert [g.primitive for g in b.goals][5] == 'wait'
    # mise, pour butter, mix, pour sugar, mix (lost) -> fresh stock, the three done steps again, the mix, the rest
    assert goals[:11] == ['mise_en_place', 'pour', 'mix', 'pour', 'mix', 'mise_en_place', 'pour', 'mix', 'pour',
                          'mix', 'pour'], goals
    assert b.objects['cookie_sheet'].contents[:2] == ('butter', 'sugar')
    assert any('world differs from the plan (no stock of flour, cocoa, cornflakes; the mixing bowl should hold '
               'butter, sugar but holds nothing); re-doing steps 0, 1, 2, 3 from fresh stock' in e.message for e in events)


def test_when_the_kitchen_cannot_be_redone_a_person_is_told_the_difference():
    b = FakeBridge()
    _restart_empty_during_the_second_mix(b)
    b.script['mise_en_place'] = [PrimitiveStatus.SUCCEEDED] + [PrimitiveStatus.FAILED] * 3
    rep, _, person, _ = _run(b, 'skip')
    assert person.questions and 'the mixing bowl should hold butter, sugar but holds nothing' in \
        person.questions[0].reason
    # the person left it as it is: the run goes on, the difference is a deviation
    assert rep.outcome == 'done_with_deviations' and any('differed from the plan' in d for d in rep.deviations)
