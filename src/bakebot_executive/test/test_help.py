"""The user-interaction state: help desk and speech."""
import threading
import time

import pytest

from bakebot_executive.help import HelpDesk, compose_question
from bakebot_executive.speech import Speaker


def _desk(timeout=5.0, default='skip', speaker=None):
    published = []
    warnings = []
    return HelpDesk(published.append, speaker, timeout, default, warnings.append), published, warnings


def _answer_later(desk, answer, rid=''):
    def run():
        for _ in range(200):
            q = desk.pending
            if q is not None:
                desk.respond(rid or q.request_id, answer, 'from test')
                return
            time.sleep(0.01)
    t = threading.Thread(target=run)
    t.start()
    return t


@pytest.mark.parametrize('answer', ['done', 'skip', 'abort'])
def test_answers_end_the_wait(answer):
    desk, published, _ = _desk()
    t = _answer_later(desk, answer)
    a = desk.ask('r', 3, 'Chop walnuts.', 'chop', 'chop the walnuts', 'no primitive')
    t.join()
    assert a.answer == answer and not a.timed_out and a.note == 'from test'
    assert published[0].step_index == 3 and 'chop the walnuts' in published[0].question
    assert desk.pending is None


def test_timeout_applies_the_default():
    desk, _, _ = _desk(timeout=0.2, default='done')
    a = desk.ask('r', 1, 's', 'v', 'do it', 'why')
    assert a.answer == 'done' and a.timed_out and a.waited_s >= 0.2


def test_cancel_ends_the_wait():
    desk, _, _ = _desk(timeout=0)
    cancel = threading.Event()
    threading.Timer(0.1, cancel.set).start()
    assert desk.ask('r', 1, 's', 'v', 'do it', 'why', cancel).answer == 'canceled'


def test_bad_answers_are_refused():
    desk, _, _ = _desk()
    assert desk.respond('', 'done') == (False, 'no help request is pending')
    ok, msg = desk.respond('', 'maybe')
    assert not ok and 'done, skip, abort' in msg
    t = threading.Thread(target=lambda: desk.ask('r', 1, 's', 'v', 'x', 'y'))
    t.start()
    while desk.pending is None:
        time.sleep(0.01)
    ok, msg = desk.respond('not-this-one', 'done')
    assert not ok and 'not pending' in msg
    assert desk.respond('', 'skip')[0]
    t.join()
    with pytest.raises(ValueError):
        HelpDesk(lambda q: None, None, 1.0, 'later')


def test_question_text():
    q = compose_question('Chop walnuts.', 'Chop the walnuts', 'no robot primitive')
    assert q.startswith('I need your help: please chop the walnuts.') and 'done, skip or abort' in q


def test_speech_writes_a_wav_with_espeak(tmp_path):
    s = Speaker('wav', str(tmp_path))
    r = s.say('Please chop the walnuts.', 'r1_step2')
    if r.mode == 'skipped':
        pytest.skip(r.warning)
    assert r.ok and r.path.endswith('r1_step2.wav')
    assert (tmp_path / 'r1_step2.wav').read_bytes()[:4] == b'RIFF'


def test_speech_missing_binary_is_a_warning_not_an_error(tmp_path):
    desk, published, warnings = _desk(timeout=0.05, speaker=Speaker('auto', str(tmp_path), binary='no-such-tts'))
    a = desk.ask('r', 1, 's', 'v', 'x', 'y')
    assert a.answer == 'skip' and a.speech.mode == 'skipped'
    assert published and any('not found' in w for w in warnings)
    with pytest.raises(ValueError):
        Speaker('loud')
    assert Speaker('off').say('hi').mode == 'off'
