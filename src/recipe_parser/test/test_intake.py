"""The text intake of the parser node (no ROS): bounded, counted, nothing lost without a count."""
import threading

import pytest

from recipe_parser.diagnostics import OK, WARN, level_for
from recipe_parser.flood import FloodTally, hostile_texts
from recipe_parser.intake import TextIntake, diagnostic_values


def test_a_full_queue_drops_and_counts_and_every_text_is_in_one_bucket():
    intake = TextIntake(max_queued=3)
    accepted = [intake.offer(f'text {i}') for i in range(5)]
    assert accepted == [True, True, True, False, False]
    counts = intake.counts()
    assert (counts.received, counts.dropped, counts.queued) == (5, 2, 3)
    assert counts.last_error == 'dropped: queue full (3 texts waiting)'
    assert intake.take(0.1) == 'text 0'
    assert intake.counts().in_progress == 1 and intake.counts().balanced()
    intake.finish(ok=True)
    assert intake.take(0.1) == 'text 1'
    intake.finish(ok=False, error='input is empty')
    counts = intake.counts()
    assert (counts.parsed, counts.refused, counts.queued, counts.in_progress) == (1, 1, 1, 0)
    assert counts.last_error == 'input is empty' and counts.balanced()


def test_close_hands_back_the_queued_texts_as_dropped_and_refuses_new_ones():
    intake = TextIntake(max_queued=10)
    for i in range(4):
        intake.offer(i)
    assert intake.take(0.1) == 0
    assert intake.close() == [1, 2, 3]
    assert intake.closed and intake.take(0.1) is None
    assert intake.offer('late') is False
    intake.finish(ok=True)
    counts = intake.counts()
    assert (counts.received, counts.parsed, counts.dropped) == (5, 1, 4) and counts.balanced()


def test_take_waits_for_a_text_from_another_thread():
    intake = TextIntake(max_queued=1)
    threading.Timer(0.05, intake.offer, args=('later',)).start()
    assert intake.take(timeout_s=5.0) == 'later'
    assert intake.take(timeout_s=0.05) is None


def test_bad_limit_is_refused():
    with pytest.raises(ValueError):
        TextIntake(0)


def test_diagnostic_values_are_strings_and_level_warns_on_drops():
    intake = TextIntake(2)
    for i in range(3):
        intake.offer(i)
    values = dict(diagnostic_values(intake.counts(), queue_limit=2))
    assert values['received'] == '3' and values['dropped'] == '1' and values['queue_depth'] == '2'
    assert all(isinstance(v, str) for v in values.values())
    assert level_for(1, 0, 200)[0] == WARN
    assert level_for(0, 190, 200)[0] == WARN
    assert level_for(0, 3, 200) == (OK, 'ok')


def test_hostile_texts_are_seeded_cover_every_kind_and_are_valid_utf8():
    a, b = hostile_texts(300, seed=4), hostile_texts(300, seed=4)
    assert a == b and len(a) == 300
    kinds = {k for k, _ in a}
    assert {'empty', 'oversize', 'many-sentences', 'attack', 'recipe', 'control'} <= kinds
    for _, text in a:
        text.encode('utf-8')
    assert any(len(t.encode()) > 100_000 for _, t in a)


def test_flood_tally_adds_up_only_when_every_bucket_matches():
    tally = FloodTally(sent=4)
    for ok, err in ((True, ''), (False, 'input is empty'), (False, 'dropped: queue full'), (True, '')):
        tally.add_answer(ok, err)
    tally.node = {'received': 4, 'parsed': 2, 'refused': 1, 'dropped': 1, 'queue_depth': 0, 'in_progress': 0,
                  'lost_in_transport': 0}
    assert tally.settled() and tally.report()['adds_up']
    tally.node = dict(tally.node, received=5, parsed=3)   # the node parsed one the client never saw answered
    report = tally.report()
    assert not report['adds_up']
    assert not report['checks']['one answer per text received']
