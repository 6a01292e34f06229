"""ROS messages to plain JSON-ready values (duck-typed: no rclpy import, works on any generated message)."""
from __future__ import annotations

import math
from typing import Any


def to_plain(value: Any, _depth: int = 0) -> Any:
    """Convert a message (anything with `get_fields_and_field_types`) recursively into dicts/lists/scalars."""
    if _depth > 32:
        raise ValueError('message nesting too deep')
    if value is None or isinstance(value, (bool, int, str)):
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, (bytes, bytearray)):
        return list(value)
    fields = getattr(value, 'get_fields_and_field_types', None)
    if callable(fields):
        return {name: to_plain(getattr(value, name), _depth + 1) for name in fields()}
    if isinstance(value, dict):
        return {str(k): to_plain(v, _depth + 1) for k, v in value.items()}
    tolist = getattr(value, 'tolist', None)  # numpy arrays and array.array
    if callable(tolist):
        return to_plain(tolist(), _depth + 1)
    if isinstance(value, (list, tuple)):
        return [to_plain(v, _depth + 1) for v in value]
    try:
        return [to_plain(v, _depth + 1) for v in value]
    except TypeError:
        return str(value)


def parameter_text(param: dict) -> str:
    """'name = value unit' for an ActionParameter dict (as shown on the page and in tests)."""
    unit = param.get('unit') or ''
    if param.get('has_numeric'):
        num = param.get('numeric_value')
        value = f'{num:g}' if isinstance(num, (int, float)) else str(param.get('value', ''))
    else:
        value = str(param.get('value', ''))
    return f"{param.get('name', '')} = {value}{' ' + unit if unit and unit != '1' else ''}"


def verb_rows(parsed: dict) -> list[dict]:
    """One row per verb of a ParsedRecipe dict, with its sentence text and its object (first object argument)."""
    sentences = {s['index']: s for s in parsed.get('sentences', [])}
    rows = []
    for verb in parsed.get('verbs', []):
        sent = sentences.get(verb.get('sentence_index'), {})
        objs = [a.get('text', '') for a in verb.get('arguments', []) if a.get('role') == 'object']
        rows.append({
            'index': verb.get('index'),
            'sentence_index': verb.get('sentence_index'),
            'step_index': verb.get('step_index'),
            'surface': verb.get('surface', ''),
            'lemma': verb.get('lemma', '') or verb.get('surface', '').lower(),
            'particle': verb.get('particle', ''),
            'start': verb.get('start', -1),
            'end': verb.get('end', -1),
            'object': objs[0] if objs else '',
            'sentence': sent.get('text', ''),
            'arguments': verb.get('arguments', []),
        })
    return rows


def highlight_spans(parsed: dict) -> list[dict]:
    """Per sentence: its text cut into plain and verb segments, using the character offsets of the parse.

    Offsets that fall outside the sentence (or overlap) are ignored rather than trusted.
    """
    text = parsed.get('text', '')
    out = []
    verbs = sorted(parsed.get('verbs', []), key=lambda v: (v.get('start', -1), v.get('index', 0)))
    for sent in parsed.get('sentences', []):
        s0, s1 = int(sent.get('start', -1)), int(sent.get('end', -1))
        stext = sent.get('text', '')
        if not (0 <= s0 <= s1 <= len(text)) or text[s0:s1] != stext:
            out.append({'index': sent.get('index'), 'step_index': sent.get('step_index'),
                        'segments': [{'text': stext, 'verb': None}]})
            continue
        segs, pos = [], s0
        for v in verbs:
            v0, v1 = int(v.get('start', -1)), int(v.get('end', -1))
            if v0 < pos or v1 > s1 or v1 <= v0:
                continue
            if v0 > pos:
                segs.append({'text': text[pos:v0], 'verb': None})
            segs.append({'text': text[v0:v1], 'verb': v.get('index')})
            pos = v1
        if pos < s1:
            segs.append({'text': text[pos:s1], 'verb': None})
        out.append({'index': sent.get('index'), 'step_index': sent.get('step_index'), 'segments': segs})
    return out
