"""Input checking and verb/object normalization (lowercase, accents, lemma, particles, prefixes)."""
from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass
from typing import Callable, Iterable, Optional, Sequence, Tuple

_WORD_RE = re.compile(r"^[a-z][a-z'\-]*$")
_CONTROL_RE = re.compile(r'[\x00-\x08\x0b-\x1f\x7f-\x9f]')
DEFAULT_PREFIXES = ('post', 'pre', 'un', 're')
_OBJECT_STOP = frozenset(
    'a an the some of to into in on onto with and or your its their this that these those all remaining '
    'cup cups tablespoon tablespoons tbsp teaspoon teaspoons tsp gram grams g kg ml l oz ounce ounces pound '
    'pounds lb lbs pinch dash handful piece pieces slice slices large small medium fresh chopped sliced diced '
    'softened melted ground whole half it them they everything'.split())
_DEST_RE = re.compile(r"\b(?:into|onto|in|on|to)\s+((?:[a-z\-]+\s?){1,4}?)(?=\s*(?:[,.;:()]|$|\b(?:and|then|with|for|until|till|at|by|over|to|in|into)\b))")
_NOT_PLACES = frozenset('taste cool boil room temperature top pieces piece halves half cubes slices a'.split())


def destination_from(context: str, is_verb: Callable[[str], bool] = lambda w: False) -> str:
    """Return the symbol of the place a sentence puts something ('put into a blender' -> 'blender'), or ''.

    is_verb(word) rejects 'to <verb>' ('to cover them').
    """
    for m in _DEST_RE.finditer(context or ''):
        if is_verb(m.group(1).split(' ')[0]):
            continue
        sym = object_symbol(m.group(1))
        if sym and not set(sym.split('_')) & _NOT_PLACES:
            return sym
    return ''


class InputError(ValueError):
    """A verb or object that cannot be a recipe verb; the message explains why."""


@dataclass(frozen=True)
class NormalizedVerb:
    """A checked, normalized verb: its phrase, head lemma and particle tokens."""

    raw: str
    text: str          # cleaned, lowercase, accents removed
    head: str          # lemma of the first token
    rest: Tuple[str, ...]

    @property
    def phrase(self) -> str:
        """Head lemma plus particles ('stir in')."""
        return ' '.join((self.head,) + self.rest)


# Recipe punctuation and symbols spelled in ASCII (fractions are folded by NFKD to 1\u20442 first).
_ASCII_OF = {'\u2044': '/', '\u00b0': ' degrees ', '\u2013': '-', '\u2014': ' - ', '\u2012': '-', '\u2212': '-',
             '\u2018': "'", '\u2019': "'", '\u201a': "'", '\u201b': "'", '\u2032': "'", '\u201c': '"',
             '\u201d': '"', '\u201e': '"', '\u2033': '"', '\u00d7': 'x', '\u2026': '...', '\u00a0': ' ',
             '\u2022': ' ', '\u00b7': ' ', '\u00ab': '"', '\u00bb': '"', '\u00ae': ' ', '\u2122': ' '}
_GARBAGE_CATEGORIES = ('Cc', 'Cs', 'Co', 'Cn')   # control, surrogate, private use, unassigned: binary, not text


def clean_text(value: object, what: str, max_chars: int, unicode_ok: bool = False) -> str:
    """Check type, length and characters; return folded lowercase ASCII text.

    unicode_ok (objects and context sentences): recipe punctuation (1/2, degrees, dashes, curly quotes) is
    spelled in ASCII and any other printable non-ASCII character becomes a space, so ordinary recipe text
    is accepted; control characters and binary (surrogates, private-use, unassigned, U+FFFD) are refused.
    Verbs keep the strict rule: accented Latin letters only.
    """
    if not isinstance(value, str):
        raise InputError(f'{what} must be a string, got {type(value).__name__}')
    if len(value) > max_chars:
        raise InputError(f'{what} is too long ({len(value)} characters > {max_chars})')
    if _CONTROL_RE.search(value):
        raise InputError(f'{what} contains control characters')
    if unicode_ok and ('\ufffd' in value or any(unicodedata.category(c) in _GARBAGE_CATEGORIES for c in value)):
        raise InputError(f'{what} contains binary data (unassigned, private-use or replacement characters)')
    # a vulgar fraction after a digit is a mixed number: '1\u00bd' -> '1 1/2', not '11/2'
    spaced = ''.join(' ' + c if unicodedata.name(c, '').startswith('VULGAR FRACTION') else c for c in value)
    folded = unicodedata.normalize('NFKD', spaced)
    folded = ''.join(_ASCII_OF.get(c, c) for c in folded if not unicodedata.combining(c))
    if unicode_ok:
        folded = ''.join(c if ord(c) < 128 else ' ' for c in folded)
    elif any(ord(c) > 127 for c in folded):
        raise InputError(f'{what} contains non-ASCII characters that are not accented Latin letters')
    return ' '.join(folded.lower().split())


def normalize_verb(value: object, lemmatize: Callable[[str], Sequence[str]], known: Callable[[str], bool],
                   max_chars: int = 64, max_tokens: int = 4) -> NormalizedVerb:
    """Normalize a verb or phrasal verb ('Stirring in' -> head 'stir', rest ('in',)).

    lemmatize(word) returns candidate base forms; the first one known to the lexicon wins.
    Raises InputError with a clear message for anything that is not a plausible verb.
    """
    text = clean_text(value, 'verb', max_chars)
    text = text.strip(" .,;:!?\"'")
    if not text:
        raise InputError('verb is empty')
    tokens = text.split(' ')
    if len(tokens) > max_tokens:
        raise InputError(f'verb has {len(tokens)} words (at most {max_tokens}): not a verb')
    bad = [t for t in tokens if not _WORD_RE.match(t)]
    if bad:
        raise InputError(f'verb contains characters that no verb has: {bad[0]!r}')
    first = tokens[0].strip("'-")
    if not first:
        raise InputError('verb is empty')
    candidates = list(lemmatize(first)) or [first]
    head = next((c for c in candidates if known(c)), candidates[0])
    return NormalizedVerb(raw=str(value), text=text, head=head, rest=tuple(tokens[1:]))


def trim_prefix(word: str, known: Callable[[str], bool], exceptions: Iterable[str],
                prefixes: Sequence[str] = DEFAULT_PREFIXES) -> Optional[Tuple[str, str]]:
    """Return (prefix, stem) if word is prefix + a known verb ('reheat' -> ('re', 'heat'))."""
    if word in exceptions:
        return None
    for p in sorted(prefixes, key=len, reverse=True):
        if word.startswith(p) and len(word) - len(p) >= 3:
            stem = word[len(p):].lstrip('-')
            if known(stem):
                return p, stem
    return None


def object_candidates(text: str, singular: Callable[[str], str]) -> Tuple[str, ...]:
    """Return candidate food names of an object phrase, longest first ('the brown sugar' -> ...)."""
    tokens = [t for t in re.split(r"[^a-z\-]+", text) if t and t not in _OBJECT_STOP]
    out = []
    for n in range(min(3, len(tokens)), 0, -1):
        for i in range(len(tokens) - n + 1):
            words = tokens[i:i + n]
            out.append(' '.join(words))
            last = singular(words[-1])
            if last != words[-1]:
                out.append(' '.join(words[:-1] + [last]))
    return tuple(out)


def object_symbol(text: str) -> str:
    """Return the world-object symbol of an object phrase ('the Brown Sugar' -> 'brown_sugar')."""
    tokens = [t for t in re.split(r"[^a-z0-9]+", text.lower()) if t and t not in _OBJECT_STOP and not t.isdigit()]
    return '_'.join(tokens)


_LETTERS = 'abcdefghijklmnopqrstuvwxyz'


def edits1(word: str) -> set:
    """Return the strings one deletion, transposition, replacement or insertion away from word."""
    splits = [(word[:i], word[i:]) for i in range(len(word) + 1)]
    deletes = {a + b[1:] for a, b in splits if b}
    transposes = {a + b[1] + b[0] + b[2:] for a, b in splits if len(b) > 1}
    replaces = {a + c + b[1:] for a, b in splits if b for c in _LETTERS}
    inserts = {a + c + b for a, b in splits for c in _LETTERS}
    return (deletes | transposes | replaces | inserts) - {word}


def spell_correct(word: str, known: Callable[[str], bool], min_len: int = 4) -> Optional[str]:
    """Return the single lexicon verb one edit away from word ('stirr' -> 'stir'), else None."""
    if len(word) < min_len or not word.isalpha():
        return None
    hits = sorted(w for w in edits1(word) if known(w))
    return hits[0] if len(hits) == 1 else None
