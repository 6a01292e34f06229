"""Durations and temperatures found in recipe text, normalised to seconds and degrees Celsius.

Pure regular-expression code, no spaCy. ``find_durations(text)`` and ``find_temperatures(text)``
return :class:`Quantity` spans (character offsets into ``text``).
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import List, Optional

_WORD_NUMBERS = {
    'a': 1.0, 'an': 1.0, 'one': 1.0, 'two': 2.0, 'three': 3.0, 'four': 4.0, 'five': 5.0,
    'six': 6.0, 'seven': 7.0, 'eight': 8.0, 'nine': 9.0, 'ten': 10.0, 'eleven': 11.0,
    'twelve': 12.0, 'fifteen': 15.0, 'twenty': 20.0, 'thirty': 30.0, 'forty': 40.0,
    'forty-five': 45.0, 'sixty': 60.0, 'a few': 3.0, 'few': 3.0, 'several': 3.0,
    'a couple of': 2.0, 'couple of': 2.0, 'half an': 0.5, 'half a': 0.5,
}
_UNICODE_FRACTIONS = {'½': 0.5, '⅓': 1 / 3, '⅔': 2 / 3, '¼': 0.25, '¾': 0.75, '⅛': 0.125}

_NUM = (r'(?:\d+(?:[.,]\d+)?(?:\s+\d+/\d+)?|\d+/\d+|\d*\s?[½⅓⅔¼¾⅛]|'
        r'a\s+couple\s+of|couple\s+of|a\s+few|few|several|half\s+an?|an?|one|two|three|four|five|'
        r'six|seven|eight|nine|ten|eleven|twelve|fifteen|twenty|thirty|forty-five|forty|sixty)')
_RANGE = rf'{_NUM}(?:\s*(?:-|–|to|or)\s*{_NUM})?'
# Approximators stay outside the span ("about 15 minutes" -> "15 minutes", as RISeC marks it);
# bounds and additions are part of it ("at least 10 minutes", "another 5 minutes").
_APPROX = (r'(?:(?:at\s+least|at\s+most|another|an\s+additional|additional|a\s+further|'
           r'further|up\s+to|less\s+than|more\s+than|no\s+more\s+than|every)\s+)?')
_TIME_UNITS = {
    'second': 1.0, 'seconds': 1.0, 'sec': 1.0, 'secs': 1.0, 's': 1.0,
    'minute': 60.0, 'minutes': 60.0, 'min': 60.0, 'mins': 60.0, 'm': 60.0,
    'hour': 3600.0, 'hours': 3600.0, 'hr': 3600.0, 'hrs': 3600.0, 'h': 3600.0,
    'day': 86400.0, 'days': 86400.0, 'week': 604800.0, 'weeks': 604800.0,
}
_DURATION_RE = re.compile(
    rf'\b{_APPROX}(?P<num>{_RANGE})\s*(?:-\s*)?(?P<unit>seconds?|secs?|minutes?|mins?|hours?|hrs?|'
    rf'days?|weeks?|[smh])\b(?:\s+(?:and\s+)?(?P<extra>a\s+half|{_NUM}\s*(?:minutes?|mins?)))?'
    rf'(?:\s*(?:-|–|to|or)\s*(?P<num2>{_NUM})\s*(?P<unit2>seconds?|secs?|minutes?|mins?|hours?|hrs?)\b)?'
    r'(?P<per>\s+(?:per|each|on\s+each|a)\s+(?:side|pound|lb|batch|inch))?'
    r'|\b(?P<overnight>overnight)\b',
    re.IGNORECASE)
_TEMP_RE = re.compile(
    rf'(?P<num>-?\d+(?:[.,]\d+)?(?:\s*(?:-|–|to)\s*\d+(?:[.,]\d+)?)?)\s*'
    r'(?:(?P<deg>°|º|˚|degrees?|deg\.?)\s*(?P<unit>C(?:elsius)?|F(?:ahrenheit)?)?|(?P<unit2>C|F)(?![a-z]))'
    r'(?![A-Za-z])',
    re.IGNORECASE)
_HEAT_RE = re.compile(
    r'\b(?:(?:medium|moderately)[- ])?(?:high|low|medium|moderate|gentle|very\s+low)(?:[- ]high|[- ]low)?'
    r'\s+(?:heat|flame|temperature|setting|power)\b|\bmoderate\s+oven\b|\bhot\s+oven\b',
    re.IGNORECASE)
_OVERNIGHT_S = 8 * 3600.0


@dataclass
class Quantity:
    """A normalised quantity with its span in the text."""

    kind: str  # 'duration' | 'temperature'
    text: str
    start: int
    end: int
    value: Optional[float]
    unit: str


def parse_number(s: str) -> Optional[float]:
    """Parse '15', '1 1/2', '1/2', '½', 'an', 'half an', 'a few' into a float."""
    s = ' '.join(s.strip().lower().split())
    if not s:
        return None
    if s in _WORD_NUMBERS:
        return _WORD_NUMBERS[s]
    total = 0.0
    found = False
    for part in s.replace(',', '.').split():
        frac = 0.0
        while part and part[-1] in _UNICODE_FRACTIONS:
            frac += _UNICODE_FRACTIONS[part[-1]]
            part = part[:-1]
        if '/' in part:
            a, _, b = part.partition('/')
            try:
                total += float(a) / float(b)
                found = True
            except (ValueError, ZeroDivisionError):
                return None
        elif part:
            try:
                total += float(part)
                found = True
            except ValueError:
                return None
        if frac:
            total += frac
            found = True
    return total if found else None


def _parse_range(s: str) -> Optional[float]:
    """Midpoint of '35 to 45', '6-8'; the number itself otherwise."""
    parts = re.split(r'\s*(?:-|–|\bto\b|\bor\b)\s*', s.strip(), flags=re.IGNORECASE)
    vals = [parse_number(p) for p in parts if p.strip()]
    vals = [v for v in vals if v is not None]
    if not vals:
        return None
    return sum(vals) / len(vals)


def find_durations(text: str) -> List[Quantity]:
    """Return every duration span in ``text``, value in seconds (ranges -> midpoint)."""
    out = []
    for m in _DURATION_RE.finditer(text):
        if m.group('overnight'):
            out.append(Quantity('duration', m.group(0), m.start(), m.end(), _OVERNIGHT_S, 's'))
            continue
        unit = m.group('unit').lower()
        if len(unit) == 1:
            # a bare 's'/'m'/'h' needs a digit right before it: "15m", "2 h"
            if not re.search(r'\d\s*$', text[m.start('num'):m.start('unit')]):
                continue
        num = _parse_range(m.group('num'))
        if num is None:
            continue
        seconds = num * _TIME_UNITS[unit]
        extra = m.group('extra')
        if extra:
            if 'half' in extra.lower():
                seconds += 0.5 * _TIME_UNITS[unit]
            else:
                em = re.match(rf'({_NUM})', extra, re.IGNORECASE)
                ev = parse_number(em.group(1)) if em else None
                seconds += (ev or 0.0) * 60.0
        if m.group('num2') and m.group('unit2'):
            # "50 minutes to 1 hour": midpoint of the two durations
            v2 = parse_number(m.group('num2'))
            if v2 is not None:
                seconds = (seconds + v2 * _TIME_UNITS[m.group('unit2').lower()]) / 2.0
        out.append(Quantity('duration', m.group(0), m.start(), m.end(), seconds, 's'))
    return out


def fahrenheit_to_celsius(f: float) -> float:
    """Convert degrees Fahrenheit to Celsius."""
    return (f - 32.0) * 5.0 / 9.0


def find_temperatures(text: str) -> List[Quantity]:
    """Return temperature spans, value in degC.

    "180°C", "350 degrees F", "350°F" (converted), "gas mark" is not handled. A bare
    "350 degrees" with no scale is read as Fahrenheit when >= 250, Celsius otherwise (oven
    temperatures in °C rarely exceed 250). Heat levels ("medium heat") are returned with
    ``value`` None.
    """
    out = []
    for m in _TEMP_RE.finditer(text):
        unit = (m.group('unit') or m.group('unit2') or '').upper()[:1]
        if not m.group('deg') and not unit:
            continue
        v = _parse_range(m.group('num').replace(',', '.'))
        if v is None:
            continue
        if not unit:
            unit = 'F' if v >= 250 else 'C'
        c = fahrenheit_to_celsius(v) if unit == 'F' else v
        out.append(Quantity('temperature', m.group(0).strip(), m.start(),
                            m.start() + len(m.group(0).rstrip()), round(c, 1), 'degC'))
    for m in _HEAT_RE.finditer(text):
        out.append(Quantity('temperature', m.group(0), m.start(), m.end(), None, ''))
    out.sort(key=lambda q: q.start)
    return out
