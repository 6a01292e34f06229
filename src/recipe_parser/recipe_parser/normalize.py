"""Verb normalisation as in the AKG paper (section 3.1).

lowercase -> special characters dropped -> spell check (only for words not in the verb
lexicon, cached) -> lemma -> prefixes that only change the meaning in time, place or negation
trimmed (un-, re-, pre-, post-, de-) when the rest is itself a verb and the verb is not
lexicalised ("remove", "return", "prepare", ... keep their prefix).
"""
from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path
from typing import Callable, FrozenSet, Optional

DATA_DIR = Path(__file__).resolve().parent / 'data'

# Cooking verbs the generic lexicon might miss or that the spell checker does not know.
COOKING_VERBS = frozenset('''
add bake baste beat blanch blend boil braise bread broil brown brush butter caramelize caramelise
chill chop coat combine cool core cover cream crimp crumble crush cube cut debone deglaze devein
dice dip dissolve dollop dot drain dredge drizzle drop dust flambe flip flour fold freeze frost fry
garnish glaze grate grease grill grind heat julienne knead ladle layer line marinate mash measure
melt microwave mince mix moisten oil pan-fry pare peel pipe pit place poach pound pour preheat
prick puree puree quarter refrigerate reheat rinse roast roll rub salt saute sauté scald score
scrape sear season separate serve shake shape shell shred sieve sift simmer skewer skim slice
smear soak soften spoon spray spread sprinkle squeeze steam steep stir strain stuff sweeten
thaw thicken toast top toss transfer trim turn unmold unwrap warm wash whip whisk wipe wrap zest
halve mix-in set put take remove return arrange press spoon scoop sautee sautee stand rest rise
let leave keep repeat divide form flatten invert pulse process puree mound cook bring lower reduce
increase adjust taste check test insert pierce seal tie secure pat dry cube deseed hull stem
'''.split())

# Prefix trimming: prefixes that change only time, place or negation.
TRIM_PREFIXES = ('post', 'pre', 're', 'un', 'de')
# Verbs whose prefix is lexicalised: trimming would change the meaning.
NO_TRIM = frozenset('''
remove return replace prepare present press preserve reserve rest release repeat recover refresh
relax request retain result reduce refine remain render report require resist respond restore
review revive reveal reach read ready receive record rely renew rent repair reply represent
rescue research resolve retire retreat retrieve reverse roll rub unite undergo understand
undertake defrost deliver debone deglaze devein deseed depend describe design desire destroy
detect determine develop dense deflate decorate decant decrease define delay demand deny deposit
uncork undo unfold unmold unstick predict prefer preach precede presume pretend prevent prepare
premix preside prevail repel regard regret relate remind rest resume reveal rinse rise rival
roast uncover unwrap unpack unroll untie unclip unseal
'''.split()) - frozenset('uncover unwrap unpack unroll untie unseal unclip unmold'.split())


@lru_cache(maxsize=1)
def wordnet_verbs() -> FrozenSet[str]:
    """Return the single-word WordNet verb lemmas shipped in data/wordnet_verbs.txt."""
    path = DATA_DIR / 'wordnet_verbs.txt'
    words = set()
    with open(path, encoding='utf-8') as f:
        for line in f:
            w = line.strip()
            if w and not w.startswith('#'):
                words.add(w)
    return frozenset(words) | COOKING_VERBS


def is_known_verb(lemma: str) -> bool:
    """Return True when ``lemma`` is a verb lemma of the lexicon."""
    return lemma in wordnet_verbs()


def clean(word: str) -> str:
    """Lowercase and drop special characters (keep letters, inner hyphens)."""
    w = word.lower().replace('é', 'e').replace('è', 'e')
    w = re.sub(r'[^a-z\-]', '', w).strip('-')
    return w


def trim_prefix(lemma: str) -> str:
    """Trim un-/re-/pre-/post-/de- when the rest is a verb and the verb is not lexicalised."""
    if lemma in NO_TRIM:
        return lemma
    for p in TRIM_PREFIXES:
        if lemma.startswith(p) and len(lemma) - len(p) >= 3:
            rest = lemma[len(p):].lstrip('-')
            if rest in wordnet_verbs():
                return rest
    return lemma


_ALL_PREFIXES = ('over', 'under', 'post', 'pre', 're', 'un', 'de', 'mis', 'out')


def _prefixed_verb(w: str) -> bool:
    """Return True for 'overbake', 'precook', 're-heat': a prefix plus a known verb."""
    for p in _ALL_PREFIXES:
        if w.startswith(p) and len(w) - len(p) >= 3 and w[len(p):].lstrip('-') in wordnet_verbs():
            return True
    return False


class SpellFixer:
    """Spell-correct only words unknown to the verb lexicon; results are cached."""

    def __init__(self, enabled: bool = True, max_distance: int = 1):
        """Create lazily: pyspellchecker's dictionary is only loaded on the first unknown word."""
        self.enabled = enabled
        self.max_distance = max_distance
        self._checker = None
        self._cache = {}

    def _get(self):
        if self._checker is None:
            from spellchecker import SpellChecker
            self._checker = SpellChecker(distance=self.max_distance)
        return self._checker

    def fix(self, word: str) -> str:
        """Return ``word`` or its correction when that correction is a known verb."""
        if not self.enabled or not word or word in wordnet_verbs() or len(word) < 4:
            return word
        if word in self._cache:
            return self._cache[word]
        result = word
        sc = self._get()
        if word not in sc:
            cands = sc.candidates(word) or set()
            best = None
            for c in sorted(cands, key=lambda c: -sc.word_usage_frequency(c)):
                if c in wordnet_verbs():
                    best = c
                    break
            if best:
                result = best
        self._cache[word] = result
        return result


def normalize_verb(surface: str, lemmatize: Callable[[str], str],
                   speller: Optional[SpellFixer] = None) -> tuple:
    """Return ``(lemma, lemma_untrimmed)`` for a verb surface form.

    ``lemmatize(word)`` returns the verb lemma of a lowercase word (the spaCy lemmatizer).
    """
    w = clean(surface)
    if not w:
        return '', ''
    if speller is not None and w not in wordnet_verbs():
        lem0 = lemmatize(w)
        if lem0 not in wordnet_verbs() and not _prefixed_verb(lem0) and not _prefixed_verb(w):
            w = speller.fix(w)
    lem = lemmatize(w) or w
    if lem not in wordnet_verbs() and w in wordnet_verbs():
        lem = w
    return trim_prefix(lem), lem
