"""Durations and temperatures stated in a recipe sentence ('bake 15 min at 180 C' -> 900 s, 180 degC)."""
from __future__ import annotations

import re
from typing import Optional

_Q = r'(?:\d+ \d+/\d+|\d+/\d+|\d+(?:\.\d+)?)'      # 1 1/2, 1/2, 1.5 (the reasoner spells 1\u00bd as 1 1/2)
_NUM = r'(?<![\d/])(' + _Q + r')(?:\s*(?:-|to)\s*(' + _Q + r'))?'
_DURATION_RE = re.compile(_NUM + r'\s*(seconds?|secs?|minutes?|mins?|hours?|hrs?|h)\b', re.I)
_TEMP_RES = (
    re.compile(_NUM + r'\s*(?:°|degrees?|deg\.?)\s*(c|f|celsius|fahrenheit)?\b', re.I),
    re.compile(_NUM + r'\s*(celsius|fahrenheit)\b', re.I),
    re.compile(_NUM + r' ?([CF])\b'),
)
_AN_RE = re.compile(r'\b(?:an?|one)\s+(hour|minute)\b', re.I)
_UNIT_S = {'s': 1.0, 'm': 60.0, 'h': 3600.0}


def _number(text: str) -> float:
    whole, _, frac = text.rpartition(' ') if ' ' in text else ('', '', text)
    if '/' in frac:
        num, den = frac.split('/')
        return (float(whole) if whole else 0.0) + float(num) / float(den or 1)
    return float(text)


def _value(lo: str, hi: Optional[str]) -> float:
    a = _number(lo)
    return (a + _number(hi)) / 2.0 if hi else a


def duration_s(text: str) -> Optional[float]:
    """Return the first duration in text, in s (a range gives its middle), or None."""
    m = _DURATION_RE.search(text or '')
    if not m:
        a = _AN_RE.search(text or '')
        return _UNIT_S[a.group(1).lower()[0]] if a else None
    return _value(m.group(1), m.group(2)) * _UNIT_S[m.group(3).lower()[0]]


def temperature_c(text: str) -> Optional[float]:
    """Return the first temperature in text, in degC (Fahrenheit converted), or None.

    A bare 'degrees' above 250 is read as Fahrenheit.
    """
    found = [m for rx in _TEMP_RES for m in [rx.search(text or '')] if m]
    if not found:
        return None
    m = min(found, key=lambda x: x.start())
    x = _value(m.group(1), m.group(2))
    unit = (m.group(3) or '').lower()
    if unit.startswith('f') or (not unit and x > 250):
        x = (x - 32.0) * 5.0 / 9.0
    return round(x, 1)
