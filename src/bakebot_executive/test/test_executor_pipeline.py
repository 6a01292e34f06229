"""The whole recipe pipeline with fakes: parse -> resolve -> infer -> assemble -> execute."""
import threading

from fake_inference import FakeInferencer, simple_parse
from fakes import FakeBridge, FakeParser, FakeReasoner
from fixtures import AFGHAN_TEXT, AKG_TABLE, afghan_parsed

from bakebot_executive.executor import ExecConfig, PlanExecutor
from bakebot_executive.pipeline import RecipeJob, RecipeRunner
from bakebot_executive.help import HelpDesk


def _runner(parser=None, reasoner=None, inferencer=FakeInferencer, bridge=None, answer='skip'):
    events = []
    desk = HelpDesk(lambda q: threading.Timer(0.01, desk.respond, args=(q.request_id, answer)).start(),
                    None, 2.0, 'skip')
    ex = PlanExecutor(bridge or FakeBridge(), desk, ExecConfig(unavailable_wait_s=0.5, availability_poll_s=0.02),
                      events.append)
    r = RecipeRunner(parser or FakeParser(simple_parse), reasoner or FakeReasoner(AKG_TABLE), inferencer, ex,
                     report=events.append)
    return r, events


def test_text_to_done_with_a_human_step():
    r, events = _runner()
    rep = r.run(RecipeJob('r1', 'Add butter. Chop walnuts. Beat it. Stir it.'))
    assert rep.success, rep.message
    assert [s.outcome for s in rep.steps] == ['succeeded', 'succeeded', 'skipped', 'succeeded', 'skipped']
    assert "AKG has no action core for the verb 'stir'" in rep.steps[4].detail
    states = [e.state for e in events]
    # two steps were skipped: the run ends, but not as the recipe says
    assert states[:2] == ['parsing', 'planning'] and states[-1] == 'done_with_deviations'
    assert rep.outcome == 'done_with_deviations' and 'sentences not executed: 2, 4' in rep.message
    assert r.last_plan.steps[1].baking.args['ingredient'] == 'butter'


def test_core_of_reports_akg_cores_to_the_inferencer():
    inf = FakeInferencer()
    r, _ = _runner(inferencer=lambda: inf)
    r.run(RecipeJob('r1', 'Add butter. Frobnicate it.'))
    calls = dict(inf.core_calls)
    assert calls['add'].action_core == 'Pouring' and calls['add'].action_group == 'Pouring'
    assert calls['frobnicate'] is None


def test_parse_error_is_an_error_status_with_the_message():
    r, events = _runner()
    rep = r.run(RecipeJob('r2', 'PARSE-ERROR please'))
    assert rep.outcome == 'refused' and 'refused: test input' in rep.message
    assert events[-1].state == 'error' and 'parse error' in events[-1].message
    rep = r.run(RecipeJob('r3', ''))
    assert rep.outcome == 'refused' and events[-1].state == 'error'


def test_parsed_recipe_with_ok_false_is_an_error():
    r, events = _runner()
    rep = r.run(RecipeJob('r4', parsed={'ok': False, 'error': 'too long', 'sentences': [], 'verbs': []},
                          source='topic'))
    assert rep.outcome == 'refused' and events[-1].state == 'error' and 'too long' in events[-1].message


def test_missing_reasoner_pauses_then_fails_with_the_reason():
    r, events = _runner(reasoner=FakeReasoner(AKG_TABLE, available=False))
    rep = r.run(RecipeJob('r5', 'Add butter.'))
    assert rep.outcome == 'failed' and 'reasoner unavailable' in rep.message
    assert 'paused' in [e.state for e in events] and events[-1].state == 'failed'


def test_reasoner_back_resumes():
    reasoner = FakeReasoner(AKG_TABLE, available=False)
    threading.Timer(0.1, lambda: setattr(reasoner, 'up', True)).start()
    r, events = _runner(reasoner=reasoner)
    rep = r.run(RecipeJob('r6', 'Add butter.'))
    assert rep.success and any(e.message.startswith('resumed') for e in events)


def test_missing_parser_fails_and_missing_inference_is_an_error():
    r, events = _runner(parser=FakeParser(simple_parse, available=False))
    rep = r.run(RecipeJob('r7', 'Add butter.'))
    assert rep.outcome == 'failed' and 'parser unavailable' in rep.message

    def broken():
        raise FileNotFoundError('no plan weights')
    r, events = _runner(inferencer=broken)
    rep = r.run(RecipeJob('r8', 'Add butter.'))
    assert not rep.success and 'plan inference unavailable' in rep.message and events[-1].state == 'error'


def test_afghan_from_a_parsed_recipe():
    r, events = _runner()
    parsed = dict(afghan_parsed())
    rep = r.run(RecipeJob('afghan', parsed=parsed, source='topic'))
    assert rep.success and rep.sentences_without_human() == (6, 6)
    assert AFGHAN_TEXT.startswith('Soften')


def test_cancel_before_planning():
    r, events = _runner()
    job = RecipeJob('r9', 'Add butter.')
    job.cancel.set()
    rep = r.run(job)
    assert rep.outcome == 'canceled' and events[-1].state == 'canceled'


def test_a_text_without_actions_is_refused_at_once():
    r, events = _runner()
    rep = r.run(RecipeJob('r10', parsed={'ok': True, 'text': '<script>', 'sentences': [], 'verbs': []}))
    assert rep.outcome == 'refused' and 'no actions' in rep.message and events[-1].state == 'error'


def _real_parse(text, recipe_id=''):
    """The real recipe_parser (the unit under test is the runner's outcome, not the parser)."""
    from bakebot_executive import inference as I
    return dict(I.parse(text)[0], recipe_id=recipe_id)


def test_real_plan_with_every_ingredient_used_is_done():
    from bakebot_executive.inference import PlanInferencer
    r, events = _runner(parser=FakeParser(_real_parse), inferencer=PlanInferencer.load_default)
    text = '2 cups flour\n1 cup sugar\n\nAdd the flour and the sugar and beat.'
    rep = r.run(RecipeJob('r-full', text))
    assert rep.outcome == 'done', rep.message
    assert events[-1].state == 'done'


def test_real_plan_with_an_unused_listed_ingredient_is_done_with_deviations():
    from bakebot_executive.inference import PlanInferencer
    r, events = _runner(parser=FakeParser(_real_parse), inferencer=PlanInferencer.load_default)
    text = '2 cups flour\n1 cup sugar\n1 cup raisins\n\nAdd the flour and the sugar and beat.'
    rep = r.run(RecipeJob('r-dev', text))
    assert rep.outcome == 'done_with_deviations' and 'raisins' in rep.message, rep.message
    assert events[-1].state == 'done_with_deviations'
