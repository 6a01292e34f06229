"""Validation of everything the page sends (no rclpy, no I/O).

Every value that reaches a ROS request passes through one of these functions first. They return clean Python
values or raise `InputError` with a message meant for the person at the page. Nothing here builds query text or
shell commands: the values travel as fields of ROS requests only.
"""
from __future__ import annotations

import json
import re
import unicodedata
from dataclasses import dataclass

HELP_ANSWERS = ('done', 'skip', 'abort')

_REQUEST_ID = re.compile(r'[A-Za-z0-9_.:-]{0,64}')
_VERB = re.compile(r"[^\W\d_]+(?:[ '\-][^\W\d_]+)*")
_ALLOWED_CONTROL = {'\n', '\r', '\t'}


class InputError(ValueError):
    """Input from the page that is refused; the message says why (shown as is)."""

    def __init__(self, message: str, status: int = 400) -> None:
        super().__init__(message)
        self.status = status


@dataclass(frozen=True)
class Limits:
    """Size limits of the page's requests."""

    max_body_bytes: int = 65536
    max_text_chars: int = 20000
    max_verb_chars: int = 40
    max_object_chars: int = 200
    max_context_chars: int = 1000
    max_note_chars: int = 500


def decode_json_body(body: bytes, limits: Limits) -> dict:
    """Parse a request body: at most `max_body_bytes`, strict UTF-8, a JSON object."""
    if not isinstance(body, (bytes, bytearray)):
        raise TypeError('body must be bytes')
    if len(body) > limits.max_body_bytes:
        raise InputError(f'request body too large ({len(body)} bytes, at most {limits.max_body_bytes})', 413)
    try:
        text = bytes(body).decode('utf-8', errors='strict')
    except UnicodeDecodeError as exc:
        raise InputError(f'request body is not valid UTF-8 (byte {exc.start})') from None
    try:
        data = json.loads(text) if text.strip() else {}
    except json.JSONDecodeError as exc:
        raise InputError(f'request body is not valid JSON: {exc.msg} at line {exc.lineno} column {exc.colno}') from None
    if not isinstance(data, dict):
        raise InputError('request body must be a JSON object')
    return data


def _text_field(data: dict, key: str, max_chars: int, *, required: bool, multiline: bool) -> str:
    value = data.get(key, '')
    if value is None:
        value = ''
    if not isinstance(value, str):
        raise InputError(f'"{key}" must be a string')
    if len(value) > max_chars:
        raise InputError(f'"{key}" is too long ({len(value)} characters, at most {max_chars})', 413)
    for ch in value:
        if ch in _ALLOWED_CONTROL and multiline:
            continue
        cat = unicodedata.category(ch)
        if cat in ('Cc', 'Cs', 'Co', 'Cn'):
            raise InputError(f'"{key}" contains a control or unassigned character (U+{ord(ch):04X})')
    value = unicodedata.normalize('NFC', value)
    if required and not value.strip():
        raise InputError(f'"{key}" is empty')
    return value


def recipe_text(data: dict, limits: Limits) -> str:
    """The recipe text of an analyze/run request: non-empty, bounded, printable (newlines allowed)."""
    return _text_field(data, 'text', limits.max_text_chars, required=True, multiline=True).replace('\r\n', '\n')


def help_answer(data: dict, limits: Limits) -> tuple[str, str, str]:
    """(answer, request_id, note) of a help answer; answer is one of done | skip | abort."""
    answer = data.get('answer')
    if not isinstance(answer, str) or answer not in HELP_ANSWERS:
        raise InputError(f'"answer" must be one of {", ".join(HELP_ANSWERS)}')
    request_id = data.get('request_id', '')
    if request_id is None:
        request_id = ''
    if not isinstance(request_id, str) or not _REQUEST_ID.fullmatch(request_id):
        raise InputError('"request_id" must be up to 64 letters, digits or _ . : -')
    note = _text_field(data, 'note', limits.max_note_chars, required=False, multiline=False)
    return answer, request_id, note


def verb_query(data: dict, limits: Limits) -> tuple[str, str, str]:
    """(verb, object, context) of a single-verb look-up: the verb is one word or a short phrase of letters."""
    verb = _text_field(data, 'verb', limits.max_verb_chars, required=True, multiline=False).strip()
    if not _VERB.fullmatch(verb):
        raise InputError('"verb" must be letters only (words may be joined by a space, hyphen or apostrophe)')
    obj = _text_field(data, 'object', limits.max_object_chars, required=False, multiline=False).strip()
    context = _text_field(data, 'context', limits.max_context_chars, required=False, multiline=False).strip()
    return verb, obj, context


def recipe_name(name: object, available: list[str]) -> str:
    """A bundled recipe's name, only if it is one of `available` (never used as a path as given)."""
    if not isinstance(name, str) or name not in available:
        raise InputError('unknown recipe; choose one of the bundled examples', 404)
    return name
