"""Validation of the page's input (no ROS)."""
import json

import pytest

from bakebot_web import validation as V
from bakebot_web.validation import InputError, Limits

LIM = Limits(max_body_bytes=2048, max_text_chars=300)


def test_body_must_be_bounded_utf8_json_object():
    assert V.decode_json_body(b'{"text": "Mix."}', LIM) == {'text': 'Mix.'}
    assert V.decode_json_body(b'', LIM) == {}
    with pytest.raises(InputError, match='too large') as exc:
        V.decode_json_body(b'{"text": "' + b'a' * 3000 + b'"}', LIM)
    assert exc.value.status == 413
    with pytest.raises(InputError, match='UTF-8'):
        V.decode_json_body(b'{"text": "\xff\xfe"}', LIM)
    with pytest.raises(InputError, match='JSON'):
        V.decode_json_body(b'{text: 1}', LIM)
    with pytest.raises(InputError, match='object'):
        V.decode_json_body(b'[1, 2]', LIM)
    with pytest.raises(TypeError):
        V.decode_json_body('{}', LIM)


def test_recipe_text():
    assert V.recipe_text({'text': 'Add sugar.\r\nBake 10 minutes at 180\u00b0C.'}, LIM) == \
        'Add sugar.\nBake 10 minutes at 180\u00b0C.'
    for bad, msg in [({}, 'empty'), ({'text': '   \n'}, 'empty'), ({'text': 5}, 'string'),
                     ({'text': 'a' * 301}, 'too long'), ({'text': 'Mix\x00 it'}, 'control'),
                     ({'text': 'Mix\x1b[31m'}, 'control')]:
        with pytest.raises(InputError, match=msg):
            V.recipe_text(bad, LIM)


def test_help_answer_is_one_of_three():
    assert V.help_answer({'answer': 'done', 'request_id': 'ab12_x'}, LIM) == ('done', 'ab12_x', '')
    assert V.help_answer({'answer': 'skip'}, LIM) == ('skip', '', '')
    for bad in [{'answer': 'DONE'}, {'answer': 'yes'}, {}, {'answer': ['done']}, {'answer': 'done; rm -rf /'}]:
        with pytest.raises(InputError, match='done, skip, abort'):
            V.help_answer(bad, LIM)
    for rid in ['a b', 'x' * 65, '../etc', '"; DROP', 7]:
        with pytest.raises(InputError, match='request_id'):
            V.help_answer({'answer': 'done', 'request_id': rid}, LIM)


def test_verb_query():
    assert V.verb_query({'verb': ' whisk ', 'object': 'the eggs'}, LIM) == ('whisk', 'the eggs', '')
    assert V.verb_query({'verb': 'set aside'}, LIM)[0] == 'set aside'
    assert V.verb_query({'verb': 'pr\u00e9chauffer'}, LIM)[0] == 'pr\u00e9chauffer'
    for bad in ['', 'a' * 41, 'cut}', 'x" . ?s ?p ?o', 'mix;ls', '12', 'stir\n']:
        with pytest.raises(InputError):
            V.verb_query({'verb': bad}, LIM)


def test_recipe_name_must_be_listed():
    assert V.recipe_name('short_test', ['short_test']) == 'short_test'
    for bad in ['../../etc/passwd', 'short_test.txt', None, 3]:
        with pytest.raises(InputError):
            V.recipe_name(bad, ['short_test'])


def test_unicode_is_normalised_not_refused():
    text = V.recipe_text({'text': 'Cre\u0301me the butter.'}, LIM)
    assert text == 'Cr\u00e9me the butter.'
    assert json.dumps(text)
