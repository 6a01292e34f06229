"""Recipe text layout: validation, ingredient/instruction split, steps, and the parse text.

No spaCy here. :func:`layout` classifies every line (title, header, ingredient, instruction),
finds step numbers, and builds ``parse_text``: a string of exactly the same length as the input
in which everything that is not instruction text (ingredient lines, headers, step numbers, HTML
entities) is blanked with spaces and the first letter of each instruction line is lowercased
(the tagger mis-tags capitalised sentence-initial imperatives such as "Peel" or "Soften"). Offsets
found in ``parse_text`` are therefore offsets into the original text.
"""
from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

_UNITS = (r'(?:g|gr|gram|grams|kg|mg|ml|l|litre|litres|liter|liters|dl|cl|oz|ounces?|lbs?|pounds?|'
          r'cups?|c\.|tbsps?|tbs|tablespoons?|tsps?|teaspoons?|pinch(?:es)?|dash(?:es)?|cloves?|'
          r'cans?|packages?|pkgs?|packets?|sticks?|slices?|pieces?|bunch(?:es)?|handfuls?|'
          r'quarts?|qts?|pints?|pts?|sprigs?|stalks?|heads?|jars?|bottles?|envelopes?|inch|in\.|cm|'
          r'large|medium|small|whole)')
_QTY = r'(?:\d+(?:[.,]\d+)?(?:\s*[-/]\s*\d+)?(?:\s+\d+/\d+)?|[½⅓⅔¼¾⅛]|\d+\s*[½⅓⅔¼¾⅛])'
_INGREDIENT_RE = re.compile(
    rf'^\s*(?:[-*•·]\s*)?(?:{_QTY}\s*(?:{_UNITS}\b\.?)?|a\s+(?:pinch|dash|handful)\b|'
    rf'(?:one|two|three|four|five|six)\s+{_UNITS}\b)',
    re.IGNORECASE)
_STEP_RE = re.compile(
    r'^(?P<lead>\s*)(?P<num>(?:step\s*)?\d{1,3}\s*[.):\-]\s*|step\s*\d{1,3}\s*[.):\-]?\s*|[-*•·]\s+)',
    re.IGNORECASE)
_HEADER_WORDS = {
    'ingredients', 'ingredient', 'directions', 'direction', 'method', 'instructions',
    'instruction', 'preparation', 'steps', 'procedure', 'note', 'notes', 'tip', 'tips',
    'variation', 'variations', 'serves', 'servings', 'yield', 'for the filling', 'for the dough',
    'for the sauce', 'for the topping', 'for the cake', 'for the frosting', 'for the glaze',
}
_INSTRUCTION_HEADERS = {'directions', 'direction', 'method', 'instructions', 'instruction',
                        'preparation', 'steps', 'procedure'}
_INGREDIENT_HEADERS = {'ingredients', 'ingredient'}
_NOTE_RE = re.compile(r'^\s*(?:notes?|tips?|variations?|serves|servings|yield)\s*[:.\-]', re.IGNORECASE)
_HTML_RE = re.compile(r'<\s*(?:/?\s*[a-zA-Z][a-zA-Z0-9]*(?:\s[^<>]*)?/?|!--.*?--|!doctype[^<>]*)>',
                      re.DOTALL)


_ASCII_CTRL_RE = re.compile(r'[\x00-\x08\x0b\x0c\x0e-\x1f\x7f]')


class InputError(ValueError):
    """Raised by :func:`validate` with a clear, user-facing message."""


@dataclass
class Limits:
    """Input limits (bytes of UTF-8, instruction sentences)."""

    max_bytes: int = 100_000
    max_sentences: int = 500
    max_parse_time_s: float = 10.0


@dataclass
class Line:
    """One line of the recipe text."""

    kind: str  # 'blank' | 'title' | 'header' | 'ingredient' | 'instruction'
    start: int
    end: int  # exclusive, without the newline
    text: str
    body_start: int = 0  # where the instruction text starts (after a step number)
    step_number: Optional[int] = None


@dataclass
class Layout:
    """The classified text."""

    text: str
    lines: List[Line] = field(default_factory=list)
    parse_text: str = ''
    steps: List[Tuple[int, int]] = field(default_factory=list)  # (start, end) per step

    @property
    def ingredient_lines(self) -> List[str]:
        """Return the ingredient lines, stripped."""
        return [ln.text.strip() for ln in self.lines if ln.kind == 'ingredient']

    def step_of(self, offset: int) -> int:
        """Return the step index containing ``offset`` (0-based)."""
        for i, (s, e) in enumerate(self.steps):
            if s <= offset < e:
                return i
        return max(0, len(self.steps) - 1)


def validate(text, limits: Limits) -> str:
    """Check the input and return it; raise :class:`InputError` with a clear message."""
    if isinstance(text, (bytes, bytearray)):
        try:
            text = bytes(text).decode('utf-8')
        except UnicodeDecodeError:
            raise InputError('input is binary data, not UTF-8 text') from None
    if not isinstance(text, str):
        raise InputError(f'input must be text, got {type(text).__name__}')
    nbytes = len(text.encode('utf-8', errors='surrogatepass'))
    if nbytes > limits.max_bytes:
        raise InputError(f'input is {nbytes} bytes, more than the limit of {limits.max_bytes} bytes')
    if not text.strip():
        raise InputError('input is empty')
    if '\x00' in text:
        raise InputError('input is binary data (contains NUL bytes), not text')
    if text.isascii():
        ctrl = len(_ASCII_CTRL_RE.findall(text))
    else:
        ctrl = sum(1 for c in text if unicodedata.category(c) in ('Cc', 'Cs', 'Co', 'Cn')
                   and c not in '\n\r\t')
    if ctrl > max(2, 0.01 * len(text)):
        raise InputError('input looks like binary data (control characters), not text')
    if text.count('\ufffd') > max(2, 0.01 * len(text)):
        raise InputError('input looks like binary data (undecodable bytes), not text')
    if len(_HTML_RE.findall(text)) >= 2:
        raise InputError('input looks like HTML markup; send the plain recipe text')
    if text.isascii():
        if not re.search(r'[A-Za-z]', text):
            raise InputError('input has no words (only digits, symbols or emoji)')
        _check_english_words(text)
        return text
    letters = [c for c in text if c.isalpha()]
    if not letters:
        raise InputError('input has no words (only digits, symbols or emoji)')
    latin = sum(1 for c in letters if c.isascii() or 'LATIN' in unicodedata.name(c, ''))
    if latin >= 0.6 * len(letters):
        _check_english_words(text)
    if latin < 0.6 * len(letters):
        raise InputError('input does not look like English text (mostly non-Latin script)')
    return text


_ENGLISH_WORDS = frozenset('''
the a an and or of to in into on onto with for until till at from it them then over about
is are be this that each all until add mix stir bake cook pour put place heat remove cut
'''.split())


def _check_english_words(text: str) -> None:
    """Refuse longer Latin-script texts with almost no English function words."""
    words = re.findall(r"[^\W\d_]+", text.lower())
    if len(words) >= 12:
        hits = sum(1 for w in words if w in _ENGLISH_WORDS)
        if hits < 0.04 * len(words):
            raise InputError('input does not look like English text (too few English words)')


def _header_key(s: str) -> str:
    return re.sub(r'[^a-z ]', '', s.lower()).strip()


#: Ingredient lines without a leading number ("pinch of salt", "salt to taste", "oil for frying").
_UNQUANTIFIED_RE = re.compile(r'(?i)\b(to taste|pinch of|dash of|handful of|some|for (frying|greasing|'
                              r'dusting|garnish|serving)|as needed|optional)\b|^\s*[-*•]\s*\w')


def is_ingredient_line(s: str) -> bool:
    """Return True for lines like '200g (7 oz) butter', '2 cups flour', '- 1 egg'."""
    st = s.strip()
    if not st or len(st) > 90:
        return False
    m = _INGREDIENT_RE.match(st)
    if not m:
        return False
    # "15 minutes later, ..." or numbered steps "1) Preheat" are not ingredients
    if _STEP_RE.match(st) and re.match(r'^\s*\d{1,3}\s*[.):]', st):
        return False
    rest = st[m.end():].strip()
    return bool(rest) and not rest.endswith(('.', '!')) or len(st.split()) <= 4


def layout(text: str) -> Layout:
    """Classify lines, find steps and build the same-length parse text."""
    lines: List[Line] = []
    pos = 0
    for raw in text.split('\n'):
        end = pos + len(raw)
        lines.append(Line(kind='blank' if not raw.strip() else '', start=pos, end=end, text=raw))
        pos = end + 1
    section = ''
    saw_content = False
    n_nonblank = sum(1 for ln in lines if ln.kind != 'blank')
    for i, ln in enumerate(lines):
        if ln.kind == 'blank':
            continue
        s = ln.text.strip()
        key = _header_key(s.rstrip(':'))
        words = s.split()
        if key in _HEADER_WORDS and len(words) <= 4:
            ln.kind = 'header'
            if key in _INGREDIENT_HEADERS:
                section = 'ingredients'
            elif key in _INSTRUCTION_HEADERS:
                section = 'instructions'
            saw_content = True
            continue
        if re.fullmatch(r'(?i)step\s*\d{1,3}\s*[.:)\-]?', s):
            ln.kind = 'header'
            continue
        after_blank = i > 0 and lines[i - 1].kind == 'blank'
        if section == 'ingredients' and after_blank and s.endswith(('.', '!')) and len(words) > 2 \
                and not is_ingredient_line(s):
            section = ''   # a sentence after a blank line ends an ingredient section without a header
        if section == 'ingredients' and not re.match(r'^\s*\d{1,3}\s*[.)]\s+[A-Za-z]', s):
            ln.kind = 'ingredient'
            continue
        prev_ing = i > 0 and lines[i - 1].kind == 'ingredient'
        if section != 'instructions' and (is_ingredient_line(s) or prev_ing and _UNQUANTIFIED_RE.search(s)
                                          and len(words) <= 6 and not s.endswith(('.', '!'))):
            ln.kind = 'ingredient'
            saw_content = True
            continue
        if (not saw_content and n_nonblank > 1 and len(words) <= 8 and not s.endswith(('.', '!', ';'))
                and not _STEP_RE.match(s)):
            ln.kind = 'title'
            saw_content = True
            continue
        ln.kind = 'instruction'
        saw_content = True
        m = _STEP_RE.match(ln.text)
        ln.body_start = ln.start + (m.end() if m else len(ln.text) - len(ln.text.lstrip()))
        if m and re.search(r'\d+', m.group('num')):
            ln.step_number = int(re.search(r'\d+', m.group('num')).group(0))

    chars = [' ' if c != '\n' else '\n' for c in text]
    steps: List[Tuple[int, int]] = []
    cur: Optional[List[int]] = None
    numbered = any(ln.step_number is not None for ln in lines)
    for ln in lines:
        if ln.kind == 'instruction':
            body = text[ln.body_start:ln.end]
            for k, c in enumerate(body):
                chars[ln.body_start + k] = c
            j = ln.body_start
            while j < ln.end and not text[j].isalpha():
                j += 1
            if j < ln.end and text[j].isupper() and (j + 1 >= ln.end or not text[j + 1].isupper()):
                chars[j] = text[j].lower()
            new_step = (not numbered) or ln.step_number is not None or cur is None
            if new_step:
                if cur is not None:
                    steps.append((cur[0], cur[1]))
                cur = [ln.body_start, ln.end]
            else:
                cur[1] = ln.end
        elif ln.kind != 'blank' and cur is not None and numbered:
            steps.append((cur[0], cur[1]))
            cur = None
    if cur is not None:
        steps.append((cur[0], cur[1]))
    parse_text = ''.join(chars)
    # lowercase the first letter after sentence-final punctuation too ("... bowl. Peel the ...")
    parse_text = re.sub(r'(?<=[.!?;]\s)([A-Z])(?=[a-z])', lambda m: m.group(1).lower(), parse_text)
    parse_text = re.sub(r'(?<=[.!?;]\s\s)([A-Z])(?=[a-z])', lambda m: m.group(1).lower(), parse_text)
    parse_text = parse_text.replace('\t', ' ').replace('\r', ' ')
    assert len(parse_text) == len(text)
    return Layout(text=text, lines=lines, parse_text=parse_text, steps=steps)
