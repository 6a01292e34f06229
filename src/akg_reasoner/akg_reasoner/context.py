"""Evidence from the verb's sentence: noun readings, particles, light verbs and object-decided senses.

The executive passes the parser's lemma, its object and the sentence. The sentence tells what the lemma
alone cannot: 'vanilla extract' is a noun, 'turn the oven off' has the particle 'off', 'give it a stir'
means stir, 'reduce the heat' is heat control. The cue words are data in the graph; these functions only
look for them in the (already cleaned, lowercase ASCII) text.
"""
from __future__ import annotations

import re
from typing import Callable, Iterable, List, Mapping, Optional, Sequence, Tuple

_TOKEN_RE = re.compile(r"[a-z][a-z'\-]*|[,;:.!?()]")   # punctuation is kept: a comma ends a noun phrase
SEPARABLE = frozenset('off on down up out over'.split())   # particles that may follow the object
_VOWELS = 'aeiou'


def verb_forms(lemma: str) -> frozenset:
    """Return the regular surface forms of a verb ('dip' -> dip, dips, dipped, dipping, ...)."""
    w = lemma
    forms = {w, w + 's', w + 'es', w + 'ed', w + 'd', w + 'ing'}
    if w.endswith('e'):
        forms |= {w[:-1] + 'ing'}
    if w.endswith('y') and len(w) > 2 and w[-2] not in _VOWELS:
        forms |= {w[:-1] + 'ies', w[:-1] + 'ied'}
    if len(w) >= 3 and w[-1] not in _VOWELS + 'wxy' and w[-2] in _VOWELS and w[-3] not in _VOWELS:
        forms |= {w + w[-1] + 'ed', w + w[-1] + 'ing'}
    return frozenset(forms)


def tokens(text: str) -> List[str]:
    """Return the word and punctuation tokens of a cleaned text."""
    return _TOKEN_RE.findall(text)


def noun_reading(lemma: str, context: str, cues: Iterable[str]) -> str:
    """Return the cue word if every occurrence of the lemma's base form in the sentence reads as a noun, else ''.

    A base form ('extract', 'zest', 'egg') right after a determiner, a preposition or a food/tool name is a
    noun; participles ('the chopped onions') are left alone, and a sentence without the form says nothing.
    A name that closes a clause-opening prepositional phrase is no cue: "In a medium bowl combine the flour",
    "With a knife zest the lemon" - the verb starts the clause.
    """
    toks = tokens(context)
    bare = {lemma, lemma + 's', lemma + 'es'}
    cue_set = frozenset(cues)
    hits = [i for i, t in enumerate(toks) if t in bare]
    if not hits:
        return ''
    found = ''
    for i in hits:
        prev = toks[i - 1] if i > 0 else ''
        if prev not in cue_set or _closes_opening_phrase(toks, i - 1):
            return ''
        found = found or prev
    return found


_OPENING_PREPOSITIONS = frozenset('in into on onto using with'.split())
_FUNCTION_WORDS = frozenset('the a an some each every this that these those your its their his her my our any no '
                            'of in into with on onto from by for at'.split())


def _closes_opening_phrase(toks: Sequence[str], k: int) -> bool:
    """True if content word toks[k] ends a prepositional phrase that opens its clause (at most five words
    from the preposition, no punctuation between): 'in a large mixing bowl'."""
    if toks[k] in _FUNCTION_WORDS:
        return False
    j = k - 1
    while j >= 0 and k - j <= 5 and toks[j] not in ',;:.!?()':
        if toks[j] in _OPENING_PREPOSITIONS and (j == 0 or toks[j - 1] in ',;:.!?()'):
            return True
        j -= 1
    return False


def find_particle(lemma: str, context: str, particles: Sequence[str]) -> str:
    """Return the particle that follows a form of the verb in the sentence ('turn the oven off' -> 'off'), or ''.

    particles are those the lexicon knows with this verb; a separable one (off, on, down...) may come after
    a short object (at most two words), the others (in, together...) must follow the verb.
    """
    if not particles:
        return ''
    forms = verb_forms(lemma)
    toks = tokens(context)
    for i, t in enumerate(toks):
        if t not in forms:
            continue
        for p in particles:
            words = p.split(' ')
            n = len(words)
            if toks[i + 1:i + 1 + n] == words:
                return p
            if n == 1 and p in SEPARABLE:
                for gap in (2, 3):
                    if toks[i + gap:i + gap + 1] == words and not set(toks[i + 1:i + gap]) & forms:
                        return p
    return ''


def light_verb_target(obj: str, known: Callable[[str], bool]) -> str:
    """Return the verb noun of a light-verb object ('it a stir' -> 'stir'), or ''."""
    m = re.search(r"\b(?:a|an|another)\s+(?:good\s+|quick\s+|gentle\s+|final\s+)?([a-z]+)\b", obj)
    return m.group(1) if m and known(m.group(1)) else ''


def words_after(lemma: str, context: str, n: int = 5) -> List[str]:
    """Return up to n words after the first form of the verb, within its clause (empty if it is not there)."""
    forms = verb_forms(lemma)
    toks = tokens(context)
    for i, t in enumerate(toks):
        if t in forms:
            after = []
            for w in toks[i + 1:]:
                if w in ';.!?' or len(after) == n:
                    break
                if w[0].isalpha():
                    after.append(w)
            return after
    return []


def context_sense(keys: Sequence[str], head: str, obj: str, context: str,
                  senses: Mapping[str, List[Tuple[frozenset, str]]]) -> Optional[Tuple[str, str, str]]:
    """Return (group IRI, verb key, cue) of the first sense whose cue is the verb's object (or follows it), or None."""
    cands = [(k, senses[k]) for k in keys if k in senses]
    if not cands:
        return None
    evidence = tokens(obj) if obj else words_after(head, context)
    for key, options in cands:
        for cues, group in options:
            hit = next((w for w in evidence if w in cues), '')
            if hit:
                return group, key, hit
    return None
