"""The journal and the executive core (service.Executive) across a restart, without DDS."""
import json
import threading

from fake_inference import FakeInferencer, simple_parse
from fakes import FakeBridge, FakeParser, FakeReasoner
from fixtures import AKG_TABLE
from graph_testing import wait_until

from bakebot_executive.executor import ExecConfig, PlanExecutor, StepResult
from bakebot_executive.help import HelpDesk
from bakebot_executive.journal import Journal
from bakebot_executive.pipeline import RecipeJob, RecipeRunner
from bakebot_executive.primitives import Param
from bakebot_executive.service import Executive


def _executive(path, bridge, statuses=None, settle=None):
    desk = HelpDesk(lambda q: threading.Timer(0.01, desk.respond, args=(q.request_id, 'done')).start(),
                    None, 2.0, 'skip')
    ex = PlanExecutor(bridge, desk, ExecConfig(unavailable_wait_s=0.5, availability_poll_s=0.02))
    runner = RecipeRunner(FakeParser(simple_parse), FakeReasoner(AKG_TABLE), FakeInferencer, ex)
    e = Executive(runner, 3, Journal(path), status=lambda ev, rid: (statuses if statuses is not None else []).append(
        (rid, ev.state, ev.message)), settle=settle)
    ex._report = runner._report = e.on_event
    return e


def test_step_records_round_trip_and_a_torn_line_is_ignored(tmp_path):
    j = Journal(tmp_path / 'j.jsonl')
    j.accepted(RecipeJob('r1', 'Add butter.'))
    j.planned('r1', ['0:robot:x'])
    step = StepResult(1, 0, 'Add butter.', 'pour', (Param.number('pouring_duration', 3.0, 's', 'default'),),
                      'succeeded', 'ok', 1, True)
    j.step('r1', step)
    with open(tmp_path / 'j.jsonl', 'ab') as f:
        f.write(b'{"ev": "step", "id": "r1", "st')      # killed mid-write
    j.close()
    j = Journal(tmp_path / 'j.jsonl')                    # the restarted executive
    jobs, broken = j.pending()
    assert [x.recipe_id for x in jobs] == ['r1'] and broken == []
    assert jobs[0].done == {1: step} and jobs[0].signature == ('0:robot:x',)
    j.ended('r1', 'done', 'ok')
    assert j.pending() == ([], [])


def test_pending_puts_the_started_recipe_first_and_reports_unreadable_ones(tmp_path):
    path = tmp_path / 'j.jsonl'
    j = Journal(path)
    j.accepted(RecipeJob('queued', 'Add sugar.'))
    j.accepted(RecipeJob('running', 'Add butter.'))
    j.planned('running', [])
    with open(path, 'a') as f:
        f.write(json.dumps({'ev': 'accepted', 'id': 'empty', 'text': '', 'parsed': None}) + '\n')
    jobs, broken = j.pending()
    assert [x.recipe_id for x in jobs] == ['running', 'queued']
    assert broken == [('empty', 'its journal record holds neither text nor a parsed recipe')]
    j.compact(jobs)
    assert {r['id'] for r in j.records()} == {'running', 'queued'}


def test_a_restarted_executive_resumes_the_running_recipe_after_its_done_steps_then_the_queued(tmp_path):
    path = tmp_path / 'journal.jsonl'
    hold = threading.Event()
    first = FakeBridge()
    first.on_run = lambda g: g.primitive == 'mix' and hold.wait(30)   # the executive "dies" in the mix
    e1 = _executive(path, first)
    e1.start()
    e1.submit(RecipeJob('r1', 'Add butter. Beat it.'))
    e1.submit(RecipeJob('r2', 'Add sugar.'))
    try:
        assert wait_until(lambda: any(g.primitive == 'mix' for g in first.goals), 10)
        e1.journal.close()                             # nothing more reaches the disk: as after a SIGKILL
        statuses = []
        second = FakeBridge()
        second.objects = dict(first.objects)           # the bridge kept its world (its checkpoint)
        e2 = _executive(path, second, statuses)
        e2.start()
        assert wait_until(lambda: e2.counts.done == 2, 10), (e2.diagnostics(), statuses)
        # r1's mise en place and pour were done before the restart: the bridge is probed for idleness (a 0 s
        # wait), only the mix runs again, then r2
        assert [g.primitive for g in second.goals] == ['wait', 'mix', 'mise_en_place', 'pour']
        assert e2.counts.resumed == 2 and e2.diagnostics()['received'] == 2
        assert Journal(path).pending() == ([], [])
        e2.stop(2.0)
    finally:
        hold.set()
        e1.stop(2.0)


def test_a_resumed_recipe_whose_kitchen_is_gone_is_redone_from_fresh_stock(tmp_path):
    path = tmp_path / 'journal.jsonl'
    j = Journal(path)
    e0 = _executive(tmp_path / 'scratch.jsonl', FakeBridge())
    prep = e0.runner.prepare(RecipeJob('r1', 'Add butter. Beat it.'), live=False)
    from bakebot_executive.pipeline import signature
    j.accepted(RecipeJob('r1', 'Add butter. Beat it.'))
    j.planned('r1', signature(prep.assembled))
    for s in prep.assembled.steps[:2]:
        j.step('r1', StepResult(s.index, s.sentence_index, s.sentence, s.primitive, s.parameters, 'succeeded',
                                '', 1, True))
    j.close()
    statuses = []
    fresh = FakeBridge()                               # a respawned bridge without a checkpoint: empty kitchen
    e = _executive(path, fresh, statuses)
    e.start()
    assert wait_until(lambda: e.counts.done == 1, 10), statuses
    assert [g.primitive for g in fresh.goals] == ['wait', 'mise_en_place', 'pour', 'mix']
    assert fresh.objects['mixing_bowl'].contents == ('butter',)
    assert any('world differs from the plan (the mixing bowl should hold butter but holds nothing)' in m for _r, _s, m in statuses), statuses
    e.stop(2.0)


def test_a_journaled_plan_that_no_longer_matches_ends_with_the_reason(tmp_path):
    path = tmp_path / 'journal.jsonl'
    j = Journal(path)
    j.accepted(RecipeJob('r1', 'Add butter. Beat it.'))
    j.planned('r1', ['0:robot:something else'])
    j.step('r1', StepResult(0, -1, 'x', 'mise_en_place', (), 'succeeded', '', 1, True))
    j.close()
    statuses = []
    e = _executive(path, FakeBridge(), statuses)
    e.start()
    assert wait_until(lambda: e.counts.failed == 1, 10)
    assert any(s == 'failed' and m.startswith('cannot resume: the plan differs') for _r, s, m in statuses)
    assert Journal(path).pending() == ([], [])
    e.stop(2.0)


def test_counts_add_up(tmp_path):
    e = _executive(tmp_path / 'j.jsonl', FakeBridge())
    e.start()
    e.refuse('bad', 'parse error: nothing')
    for i in range(3):
        e.submit(RecipeJob(f'r{i}', 'Add butter.'))
    assert wait_until(lambda: e.counts.done == 3, 10)
    d = e.diagnostics()
    assert (d['received'], d['done'], d['refused'], d['dropped'], d['queue_depth']) == (4, 3, 1, 0, 0)
    assert d['last_error'] == 'bad: parse error: nothing'
    e.stop(2.0)



def test_a_resume_journals_the_same_plan_again_without_losing_the_done_steps(tmp_path):
    """Every restart writes 'planned' once more: the same plan keeps the done steps (a third kill must not
    restart the recipe from scratch), another plan starts afresh; a 'started' step is replaced by its end."""
    from bakebot_executive.executor import STARTED

    def step(i, outcome):
        return StepResult(i, 0, 'Add butter.', 'pour', (), outcome, '', 1, True)
    j = Journal(tmp_path / 'j.jsonl')
    j.accepted(RecipeJob('r1', 'Add butter.'))
    for _restart in range(3):
        j.planned('r1', ['0:robot:x', '1:robot:y'])
    j.step('r1', step(0, STARTED))
    j.step('r1', step(0, 'succeeded'))
    j.planned('r1', ['0:robot:x', '1:robot:y'])
    j.step('r1', step(1, STARTED))
    (job,), _ = j.pending()
    assert {i: r.outcome for i, r in job.done.items()} == {0: 'succeeded', 1: STARTED}
    j.planned('r1', ['0:robot:z'])
    (job,), _ = j.pending()
    assert job.done == {} and job.signature == ('0:robot:z',)
    j.close()


def test_a_resumed_recipe_waits_for_the_settle_hook_before_it_speaks(tmp_path):
    path = tmp_path / 'journal.jsonl'
    Journal(path).accepted(RecipeJob('r1', 'Add butter.'))
    statuses, calls = [], []
    e = _executive(path, FakeBridge(), statuses, settle=lambda: calls.append(len(statuses)))
    e.start()
    try:
        assert wait_until(lambda: e.counts.done == 1, 10), statuses
        assert calls == [0]                     # once, before any status of the resumed recipe
        e.submit(RecipeJob('r2', 'Add sugar.'))
        assert wait_until(lambda: e.counts.done == 2, 10) and calls == [0]   # a new recipe does not wait
    finally:
        e.stop(2.0)
