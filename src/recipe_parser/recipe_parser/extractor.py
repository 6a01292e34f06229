"""Instruction verbs and their arguments from a spaCy ``Doc`` (rules over tags and parse).

The doc is parsed from :attr:`recipe_parser.text.Layout.parse_text`, which has the same length
as the input, so every token offset is an offset into the original text.

Verbs: tokens tagged VERB that act as instructions (not auxiliaries, not participles used as
adjectives, not inside "until ..." conditions or "To make ..." purpose clauses, not finite verbs
with their own subject), plus clause-initial imperatives the tagger mis-tags (NOUN/PROPN/ADJ)
when the word is a verb of the lexicon. Arguments: the tokens from the verb to the next verb are
chunked linearly into noun phrases, prepositional phrases, quantities (durations,
temperatures), conditions and manner adverbs; the preposition decides the role. The linear
chunker does not trust the dependency tree, which the small model often gets wrong for
imperatives.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Sequence, Set, Tuple

from . import ingredients as ingr
from .data import (ArgumentData, ROLE_CONDITION, ROLE_DESTINATION, ROLE_DURATION, ROLE_MANNER,
                   ROLE_OBJECT, ROLE_SOURCE, ROLE_TEMPERATURE, ROLE_TOOL, SentenceData, VerbData)
from .normalize import (COOKING_VERBS, SpellFixer, _prefixed_verb, clean, is_known_verb,
                        normalize_verb)
from .quantities import Quantity, find_durations, find_temperatures

NON_ACTION = frozenset('''
be have do let allow continue begin start need want may might should can could will would
must shall remain try wish like prefer please seem use get become go make_sure see ensure
note depend yield serve_hot give
'''.split()) - {'serve', 'give'}
# Words that look like verbs at the start of a line but are headers or nouns there.
# Verbs that are rarely nouns in recipes: accepted after "and"/"," before a preposition.
CONJ_SAFE_VERBS = frozenset('''
place put cool transfer pour stir mix cook bake chill heat set serve remove simmer refrigerate
freeze fry boil drain whisk beat fold blend knead toss bring reduce let sprinkle spread arrange
wrap cover uncover seal shake sift combine add melt saute brown roast grill broil steam poach
return repeat continue discard reserve slice chop dice mince peel rinse wash dry pat marinate
soak rest stand sit shape form press flatten spoon scoop top garnish store keep turn flip
pulse process puree blend grate
'''.split())
CONJ_NOUNISH = frozenset('top brown dry steam form rest stand sit turn keep store press spoon '
                         'scoop return set continue add'.split())
NOT_INITIAL_VERB = frozenset('''
note notes tip tips step steps ingredients method directions yield serves makes total time
variation option optional salt_and_pepper oven water
'''.split())
PHRASAL = frozenset('''
stir_in mix_in fold_in beat_in whisk_in blend_in add_in pour_in drop_in knead_in cut_in
set_aside put_aside lay_aside roll_out roll_up cut_out turn_off turn_down turn_up lay_out
warm_up heat_up spoon_off drain_off burn_off strain_out tuck_in pinch_together cut_away set_out
take_out pour_off skim_off cool_down break_up chop_up mash_up mix_together stir_together
whisk_together fold_over top_off roll_down mix_up cut_up fill_up shake_off wipe_off cut_off
pour_out scoop_out squeeze_out press_down pat_down beat_together blend_together toss_together
stir_through roll_in dredge_in boil_down cook_down thin_out spread_out even_out level_off trim_off peel_off
pull_apart break_apart cut_apart set_up whip_up
'''.split())
CONTAINERS = frozenset('''
bowl bowls pan pans saucepan skillet pot dish dishes oven blender processor mixer microwave
sheet sheets tray trays tin tins jar jars container plate plates platter casserole wok griddle
grill colander sieve bag mold mould ramekin ramekins cup cups glass glasses board rack
'''.split())
TOOLS = frozenset('''
fork forks knife knives spoon spoons whisk spatula mixer beater beaters blender processor
grater peeler sieve colander foil wrap lid paper towel towels brush cutter cutters masher pin
tongs ladle scoop toothpick skewer skewers thermometer bag scissors shears hand hands fingers
film parchment cloth press machine mandoline zester
'''.split())
LOCATIVE_WITH = frozenset('''
season sprinkle top garnish dust coat brush line fill stuff rub grease spray drizzle dot frost
baste glaze spread smear butter oil flour cover decorate
'''.split())
NOT_NOUN_ADVERBS = frozenset('''
then up down once twice again now back out off away over in on through together aside apart
later first also just only even still here there continue so very too almost already right
immediately always instead well more less further thoroughly completely
'''.split())
DISTANCE_UNITS = frozenset('inch inches in cm centimeters centimetres mm millimeters'.split())
HEAT_WORDS = frozenset('low medium high medium-high medium-low moderate simmer warm'.split())
STATE_NOUNS = frozenset('''
boil simmer cream paste froth peak peaks consistency crumb crumbs thickness texture
'''.split())
DEST_PREPS = ('into', 'in', 'to', 'onto', 'on', 'over', 'in to', 'inside', 'atop', 'on top of',
              'among', 'under', 'around', 'across', 'through', 'between', 'throughout', 'within',
              'beside', 'onto the', 'along', 'against', 'upon')
SOURCE_PREPS = ('from', 'out of', 'off', 'off of', 'away from')
TOOL_PREPS = ('using', 'via', 'by means of')
WITH_PREPS = ('with', 'together with', 'along with')
CONDITION_MARKERS = ('until', 'till', 'til', 'unless', 'if', 'when', 'as soon as', 'before', 'after',
                     'while')
MANNER_PHRASES = ('to taste', 'as needed', 'as desired', 'by hand', 'at once', 'in batches',
                  'in half', 'in thirds', 'in quarters', 'in a single layer', 'in one layer',
                  'one at a time', 'two at a time', 'a few at a time', 'a little at a time',
                  'at a time')
MANNER_WORDS = frozenset('''
well together again aside apart back smooth soft hot warm cold thick thin tender golden
lengthwise crosswise halfway overnight more less firm fluffy light creamy evenly through
'''.split())
# Food words that are verbs in the lexicon but nouns when not at the start of a clause.
FOOD_NOUNS = frozenset('''
squash pepper salt oil butter flour sugar water milk cream ginger corn sour juice zest
dressing filling shortening frosting topping icing seasoning stuffing coating batter
'''.split())
_FIRST_WORDS: Dict[tuple, Dict[str, List[List[str]]]] = {}
NP_POS = frozenset({'DET', 'NUM', 'ADJ', 'NOUN', 'PROPN', 'PRON'})
NP_HEAD_POS = frozenset({'NOUN', 'PROPN', 'PRON', 'NUM'})
CLAUSE_BREAK = frozenset({';', ':', '.', '!', '?'})


@dataclass
class _Verb:
    tok: int  # token index in doc
    particle_tok: Optional[int] = None
    args: List[ArgumentData] = field(default_factory=list)


@dataclass
class ExtractorConfig:
    """Tunable rules."""

    spell_check: bool = True
    include_purpose_infinitives: bool = True  # "water to cover them" -> cover (AKG Table 4)
    share_conjoined_objects: bool = True  # "Peel and core the apple" -> apple for both


class Extractor:
    """Rule-based extraction over spaCy docs."""

    def __init__(self, lemmatize: Callable[[str], str], config: Optional[ExtractorConfig] = None):
        """``lemmatize(word) -> verb lemma`` is provided by the parser (spaCy's lemmatizer)."""
        self.config = config or ExtractorConfig()
        self._lemmatize = lemmatize
        self.speller = SpellFixer(enabled=self.config.spell_check)
        self._norm_cache: Dict[str, Tuple[str, str]] = {}
        self._cand_cache: Dict[str, str] = {}
        self._intro_key: Tuple[int, int] = (0, -1)
        self._intro_idx = -1

    # ------------------------------------------------------------------ normalisation
    def normalize(self, surface: str) -> Tuple[str, str]:
        """Return ``(lemma, lemma_untrimmed)`` with a per-extractor cache."""
        key = surface.lower()
        r = self._norm_cache.get(key)
        if r is None:
            r = normalize_verb(key, self._lemmatize, self.speller)
            if len(self._norm_cache) < 50_000:
                self._norm_cache[key] = r
        return r

    # ------------------------------------------------------------------ spans
    @staticmethod
    def _marker_spans(toks, markers: Sequence[str]) -> List[Tuple[int, int]]:
        """Spans (token index range) starting at a marker and running to the clause end."""
        spans = []
        lows = [t.lower_ for t in toks]
        n = len(toks)
        firsts = _FIRST_WORDS.get(tuple(markers))
        if firsts is None:
            firsts = {}
            for m in markers:
                parts = m.split()
                firsts.setdefault(parts[0], []).append(parts)
            for v in firsts.values():
                v.sort(key=len, reverse=True)
            _FIRST_WORDS[tuple(markers)] = firsts
        i = 0
        while i < n:
            hit = 0
            for parts in firsts.get(lows[i], ()):
                if lows[i:i + len(parts)] == parts:
                    hit = len(parts)
                    break
            if hit:
                j = i + hit
                while j < n and lows[j] not in CLAUSE_BREAK and lows[j] != ',' and \
                        lows[j] != 'then' and \
                        not (lows[j] in ('and', 'or') and j + 1 < n and lows[j + 1] == 'then'):
                    j += 1
                spans.append((i, j))
                i = j
                continue
            i += 1
        return spans

    # ------------------------------------------------------------------ verbs
    def _candidate_lemma(self, t) -> str:
        """Verb lemma of a token for the rules; spell check only for tokens tagged VERB."""
        key = t.lower_
        r = self._cand_cache.get(key)
        if r is None:
            w = clean(key)
            r = self._lemmatize(w) if w else ''
            if r and not is_known_verb(r) and is_known_verb(w):
                r = w
            if len(self._cand_cache) < 50_000:
                self._cand_cache[key] = r
        if t.pos_ == 'VERB' and r and not is_known_verb(r):
            return self.normalize(t.text)[1]
        return r

    def _clause_position(self, toks, i: int) -> str:
        """'start' (sentence start, after ; : then, let/allow to), 'conj' (after and/or/,) or ''."""
        j = i - 1
        while j >= 0 and (toks[j].is_space or toks[j].is_punct and toks[j].text in '"\'(*-•'):
            j -= 1
        if j < 0:
            return 'start'
        p = toks[j]
        if p.text in (';', ':', '.', '!', '?') or p.lower_ == 'then' or \
                (len(p.text) > 1 and p.text.endswith('.') and p.text[0].isupper()):
            return 'start'
        if p.lower_ in ('let', 'allow', 'leave') or (
                p.lower_ == 'to' and j > 0 and toks[j - 1].lower_ in ('allow', 'allowed', 'leave')):
            return 'start'
        if p.lower_ in ('and', 'or', ',', '&'):
            if j > 0 and toks[j - 1].lower_ == 'then':
                return 'start'
            if p.text == ',' and j == self._intro_comma(toks):
                return 'start'
            return 'conj'
        if p.lower_ in ('gently', 'carefully', 'quickly', 'slowly', 'lightly', 'roughly', 'finely',
                        'also', 'again', 'thoroughly', 'immediately', 'just', 'first',
                        'next', 'finally', 'meanwhile', 'now', 'coarsely', 'thinly', 'evenly',
                        'generously', 'well', 'simply', 'gradually', 'carefully', 'quickly',
                        'lightly', 'vigorously', 'continuously', 'constantly', 'carefully',
                        'slightly', 'partially', 'completely', 'firmly', 'briefly', 'uncovered',
                        'covered', 'alternately', 'always', 'occasionally', 'together'):
            return self._clause_position(toks, j)
        return ''

    def _intro_comma(self, toks) -> int:
        """Index of the comma closing an introductory phrase ("In a bowl, cream ..."), or -1."""
        key = (id(toks), len(toks))
        if self._intro_key == key:
            return self._intro_idx
        idx = -1
        j = next((k for k, x in enumerate(toks) if x.text == ','), -1)
        if j > 0:
            first = next((x for x in toks[:j] if not x.is_space and not x.is_punct), None)
            subord = first is not None and first.lower_ in (
                'when', 'once', 'after', 'while', 'using', 'if', 'as', 'before', 'working')
            if first is not None and (first.pos_ in ('ADP', 'SCONJ') or first.lower_ in (
                    'meanwhile', 'when', 'once', 'after', 'while', 'using', 'if', 'for')) and \
                    not any(x.pos_ == 'VERB' and x.tag_ != 'VBN' and not subord
                            and x.dep_ not in ('amod', 'compound') for x in toks[:j]):
                idx = j
        self._intro_key, self._intro_idx = key, idx
        return idx

    def _is_clause_initial(self, toks, i: int) -> bool:
        return self._clause_position(toks, i) != ''

    def _next_content(self, toks, i: int):
        j = i + 1
        while j < len(toks) and (toks[j].is_space or toks[j].lower_ in (',', 'and', 'or', '&')):
            j += 1
        return toks[j] if j < len(toks) else None

    def _is_verb(self, toks, i: int, blocked: Set[int]) -> bool:
        t = toks[i]
        if i in blocked or t.is_space or t.is_punct or not t.text[:1].isalpha():
            return False
        low = clean(t.text)
        if not low or len(low) < 2:
            return False
        lemma = self._candidate_lemma(t)
        if lemma in NON_ACTION or low in NON_ACTION:
            return False
        if not is_known_verb(lemma) and not (t.pos_ == 'VERB' and _prefixed_verb(lemma)):
            return False
        nxt = toks[i + 1] if i + 1 < len(toks) else None
        prev = toks[i - 1] if i > 0 else None
        pos = self._clause_position(toks, i)
        if low in FOOD_NOUNS and pos != 'start':
            return False
        if lemma == 'make' and nxt is not None and nxt.lower_ == 'sure':
            return False
        if prev is not None and prev.lower_ == 'to' and any(
                x.lower_ in ('allow', 'allowed', 'let', 'leave') for x in toks[max(0, i - 5):i - 1]):
            return True  # "allow cookies to cool"
        if prev is not None and prev.lower_ == 'to':
            # infinitive: "water to cover them" is kept (AKG Table 4) when the verb is a cooking
            # verb with an object; "shake to coat", "rack to cool" are purpose clauses
            if not self.config.include_purpose_infinitives or lemma not in COOKING_VERBS:
                return False
            if nxt is None or nxt.pos_ not in ('PRON', 'DET'):
                return False
            return True
        if t.tag_ == 'VBG' and nxt is not None and nxt.pos_ in ('NOUN', 'PROPN') and \
                nxt.dep_ != 'dobj' and pos == '':
            return False  # "baking dish", "cooking spray"
        if t.dep_ in ('amod', 'compound') and t.head.i > t.i and t.head.pos_ in ('NOUN', 'PROPN') \
                and pos != 'start':
            return False  # "brown sugar", "mixed fruit"
        if t.pos_ == 'VERB' and low == lemma and t.tag_ in ('VBN', 'VBD') and pos == 'start' \
                and t.dep_ not in ('amod', 'compound'):
            return True  # "Set aside", "Put into": base form read as a past tense
        if t.pos_ == 'VERB' and low == lemma and t.tag_ in ('VBN', 'VBD') and pos == 'conj' \
                and lemma in CONJ_SAFE_VERBS and nxt is not None and \
                nxt.pos_ in ('ADP', 'DET', 'PRON', 'PART', 'ADV'):
            return True  # "..., put into freezer"

        if t.pos_ == 'VERB':
            if t.tag_ == 'VBZ' or (t.tag_ == 'VBD' and low != lemma):
                return False
            if t.tag_ == 'VBN' and not (pos == 'start' and low == lemma):
                return False  # participles: "bake uncovered", "mixed fruit", "sprinkled with"
            if t.dep_ in ('amod', 'compound', 'nsubj', 'nsubjpass', 'poss', 'pobj', 'dobj', 'attr') \
                    and t.tag_ in ('VBG', 'JJ'):
                return False
            if t.tag_ == 'VBG' and prev is not None and prev.pos_ in ('DET', 'ADJ', 'NUM', 'ADP') \
                    and nxt is not None and nxt.pos_ in ('NOUN', 'PROPN', 'ADJ'):
                return False
            if low in ('remaining', 'boiling', 'following', 'desired', 'according', 'filling',
                       'shortening', 'dressing', 'frosting', 'topping', 'icing', 'seasoning',
                       'stuffing', 'coating', 'baking', 'cooking', 'serving', 'rolling'):
                if pos != 'start' or (nxt is not None and nxt.pos_ in ('NOUN', 'PROPN')):
                    if not (low in ('baking', 'cooking', 'serving') and prev is not None and
                            prev.lower_ in ('continue', 'while', 'before', 'after', 'keep')):
                        return False
            subj = [c for c in t.children if c.dep_ in ('nsubj', 'nsubjpass', 'expl')]
            if subj and all(s.lower_ not in ('you',) for s in subj):
                # a finite clause with its own subject ("the mixture thickens"), unless the
                # "subject" is itself a mis-tagged clause-initial imperative
                if not (pos == 'start' and t.tag_ == 'VB'):
                    if not all(self._clause_position(toks, s.i - toks[0].i) == 'start'
                               and is_known_verb(self._candidate_lemma(s)) for s in subj
                               if 0 <= s.i - toks[0].i < len(toks)):
                        return False
            if pos == 'conj' and t.tag_ not in ('VB', 'VBP', 'VBG') and nxt is not None \
                    and nxt.pos_ in ('NOUN', 'PROPN'):
                return False
            return True
        if t.pos_ in ('NOUN', 'PROPN', 'ADJ', 'ADV', 'X', 'INTJ', 'ADP', 'SCONJ', 'NUM'):
            if not pos or low in NOT_INITIAL_VERB:
                return False
            if low != lemma:
                return False  # "uncovered", "chopped": not a base-form imperative
            if t.tag_ in ('NNS', 'NNPS') or (low.endswith('s') and lemma != low):
                return False
            if nxt is None:
                return pos == 'start'
            if nxt.pos_ in ('AUX',) or (nxt.pos_ == 'VERB' and nxt.tag_ in ('VBZ', 'VBD', 'VBN')
                                        and pos != 'start'):
                return False
            if nxt.lower_ in ('of', "'s", 'is', 'are', 'should', 'will', 'can', 'may'):
                return False
            if pos == 'conj':
                # "and core the apple" yes; "salt and pepper", "and brown sugar" no
                if nxt.pos_ in ('DET', 'PRON') or nxt.lower_ in ('until', 'till', 'well'):
                    return lemma in COOKING_VERBS
                if lemma in CONJ_SAFE_VERBS and (nxt.pos_ in ('ADP', 'ADV', 'PUNCT', 'PART', 'NUM')
                                                 or nxt.is_punct):
                    return True
                if lemma in COOKING_VERBS and nxt.lower_ == 'with':
                    return True
                if lemma in COOKING_VERBS and nxt.lower_ in (',', 'and', 'or'):
                    n2 = self._next_content(toks, i)
                    if n2 is not None and n2.pos_ == 'VERB' and n2.tag_ in ('VB', 'VBP') and \
                            self._candidate_lemma(n2) in COOKING_VERBS:
                        return True  # "Peel, core, and slice the apples"
                if lemma in CONJ_SAFE_VERBS and lemma not in CONJ_NOUNISH and \
                        nxt.pos_ in ('NOUN', 'PROPN', 'ADJ'):
                    return True
                return False
            if nxt.text == ',' and pos == 'start':
                return True  # "Cover, and reduce heat"; "simmer, uncovered, for 10 minutes"
            if nxt.lower_ in ('and', 'or', ','):
                n2 = self._next_content(toks, i)
                if n2 is None:
                    return True
                n2l = self._candidate_lemma(n2)
                if not (n2.pos_ == 'VERB' or n2l in COOKING_VERBS):
                    return False
            return True
        return False

    # ------------------------------------------------------------------ main
    def extract(self, doc, text: str, sentences: List[SentenceData], sent_tokens: List[List],
                step_of: Callable[[int], int], ingredient_names: Sequence[str]) -> List[VerbData]:
        """Extract the verbs of all sentences in text order."""
        self._original = text
        durations = find_durations(text)
        temps = find_temperatures(text)
        quantities = sorted(durations + temps, key=lambda q: (q.start, -q.end))
        verbs_out: List[VerbData] = []
        used: List[str] = []
        for sent, toks in zip(sentences, sent_tokens):
            verbs_out.extend(self._sentence(toks, sent, quantities, step_of, ingredient_names,
                                            used, len(verbs_out)))
        return verbs_out

    def _sentence(self, toks, sent: SentenceData, quantities: List[Quantity], step_of,
                  names: Sequence[str], used: List[str], base_index: int) -> List[VerbData]:
        n = len(toks)
        if n == 0:
            return []
        self._intro_key = (0, -1)  # per-sentence cache of _intro_comma
        cond_spans = self._marker_spans(toks, CONDITION_MARKERS)
        first_tok = next((k for k, t in enumerate(toks) if not t.is_space), None)
        if first_tok is not None and toks[first_tok].lower_ == 'once':
            once = [sp for sp in self._marker_spans(toks, ('once',)) if sp[0] == first_tok]
            cond_spans = sorted(cond_spans + once)
        blocked: Set[int] = set()
        for a, b in cond_spans:
            blocked.update(range(a, b))
        # "To make the filling, ..." / "so that ..." / "in order to ...": not actions
        first = next((k for k, t in enumerate(toks) if not t.is_space and not t.is_punct), None)
        purpose: List[Tuple[int, int]] = []
        if first is not None and toks[first].lower_ == 'to':
            j = first
            while j < n and toks[j].text not in (',', ';', ':', '.'):
                j += 1
            purpose.append((first, j))
        for k, t in enumerate(toks):
            if t.lower_ in ('so', 'order') and k + 1 < n and toks[k + 1].lower_ in ('that', 'to'):
                j = k
                while j < n and toks[j].text not in (',', ';', '.'):
                    j += 1
                purpose.append((k, j))
        for a, b in purpose:
            blocked.update(range(a, b))
        qspans: List[Tuple[int, int, Quantity]] = []
        for q in quantities:
            if q.start >= sent.start and q.end <= sent.end:
                idx = [k for k, t in enumerate(toks) if t.idx < q.end and t.idx + len(t.text) > q.start]
                if idx:
                    if any(idx[0] <= a < idx[-1] + 1 for a, _, _ in qspans):
                        continue
                    qspans.append((idx[0], idx[-1] + 1, q))
                    blocked.update(idx)
        # parentheses are skipped
        paren: Set[int] = set()
        depth = 0
        for k, t in enumerate(toks):
            if t.text == '(':
                depth += 1
            if depth:
                paren.add(k)
            if t.text == ')' and depth:
                depth -= 1
        # verbs
        verbs: List[_Verb] = []
        k = 0
        while k < n:
            if k not in paren and self._is_verb(toks, k, blocked):
                v = _Verb(tok=k)
                if k + 1 < n and self._is_particle(toks, k):
                    v.particle_tok = k + 1
                verbs.append(v)
                k = v.particle_tok + 1 if v.particle_tok is not None else k + 1
                continue
            k += 1
        if not verbs:
            return []
        # regions
        starts = [v.tok for v in verbs]
        for vi, v in enumerate(verbs):
            lo = (v.particle_tok if v.particle_tok is not None else v.tok) + 1
            hi = starts[vi + 1] if vi + 1 < len(verbs) else n
            self._arguments(toks, lo, hi, v, qspans, cond_spans, paren)
        # pre-verb material of the sentence ("In a large bowl, combine ...") -> first verb
        self._pre_arguments(toks, 0, verbs[0].tok, verbs[0], qspans, cond_spans, paren)
        # conjoined verbs share objects: "Peel and core the apple"
        if self.config.share_conjoined_objects:
            for vi in range(len(verbs) - 2, -1, -1):
                v, w = verbs[vi], verbs[vi + 1]
                lo = (v.particle_tok if v.particle_tok is not None else v.tok) + 1
                between = [t for t in toks[lo:w.tok] if not t.is_space]
                if not v.args and between and all(t.lower_ in ('and', 'or', ',', '&') for t in between):
                    v.args = [ArgumentData(a.role, a.text, a.start, a.end, a.value, a.unit,
                                           list(a.resolved))
                              for a in w.args if a.role == ROLE_OBJECT]
        # "bring (the water) to a boil" -> the action is "boil" (RISeC, and what the robot does)
        for v in verbs:
            if self._candidate_lemma(toks[v.tok]) != 'bring':
                continue
            lo = v.tok + 1
            hi = next((w.tok for w in verbs if w.tok > v.tok), n)
            for j in range(lo, min(hi, n)):
                if toks[j].lower_ in ('boil', 'simmer') and j > 0 and any(
                        x.lower_ == 'to' for x in toks[max(lo, j - 4):j]):
                    v.tok = j
                    v.particle_tok = None
                    v.args = [a for a in v.args if not (a.start <= toks[j].idx < a.end)]
                    break
        out = []
        for vi, v in enumerate(verbs):
            t = toks[v.tok]
            surface = self._original[t.idx:t.idx + len(t.text)]
            lemma, untrimmed = self.normalize(surface)
            particle = toks[v.particle_tok].lower_ if v.particle_tok is not None else ''
            for a in v.args:
                if a.role == ROLE_OBJECT and names:
                    a.resolved = ingr.resolve(a.text, names, used)
            for a in v.args:
                if a.role == ROLE_OBJECT:
                    for r in a.resolved:
                        if r not in used:
                            used.append(r)
            v.args.sort(key=lambda a: (a.start, a.end))
            negated = any(x.lower_ in ('not', "n't", 'never', 'avoid')
                          for x in toks[max(0, v.tok - 3):v.tok])
            out.append(VerbData(index=base_index + vi, sentence_index=sent.index, negated=negated,
                                step_index=sent.step_index, surface=surface, lemma=lemma,
                                lemma_untrimmed=untrimmed, particle=particle, start=t.idx,
                                end=t.idx + len(t.text), arguments=v.args))
        return out

    def _is_particle(self, toks, k: int) -> bool:
        t, p = toks[k], toks[k + 1]
        lemma = self._candidate_lemma(t)
        key = f'{lemma}_{p.lower_}'
        if p.lower_ not in ('in', 'aside', 'out', 'up', 'off', 'down', 'together', 'away', 'over',
                            'apart', 'through', 'back'):
            return False
        nxt = [x for x in toks[k + 2:k + 6] if not x.is_space]
        if key in PHRASAL and nxt and nxt[0].pos_ == 'NUM':
            return True  # "Stir in 1/2 cup cheese"
        if p.lower_ in ('in', 'over', 'through', 'off') and nxt:
            # "stir in a bowl" / "Bake in the oven": a preposition before a container
            np_heads = []
            for x in nxt:
                if x.pos_ in NP_POS or x.tag_ in ('VBN',):
                    np_heads.append(x.lower_)
                else:
                    break
            if any(h in CONTAINERS for h in np_heads):
                return False
        if key in PHRASAL:
            return True
        return p.dep_ == 'prt' and p.head.i == t.i and p.lower_ in ('aside', 'out', 'up', 'off',
                                                                     'down', 'together', 'away')

    # ------------------------------------------------------------------ arguments
    def _quantity_arg(self, q: Quantity) -> ArgumentData:
        role = ROLE_DURATION if q.kind == 'duration' else ROLE_TEMPERATURE
        return ArgumentData(role=role, text=q.text, start=q.start, end=q.end, value=q.value,
                            unit=q.unit)

    def _pre_arguments(self, toks, lo: int, hi: int, v: _Verb, qspans, cond_spans, paren) -> None:
        if hi <= lo:
            return
        tmp = _Verb(tok=v.tok)
        self._arguments(toks, lo, hi, tmp, qspans, cond_spans, paren, pre=True)
        for a in tmp.args:
            if a.role in (ROLE_DESTINATION, ROLE_TOOL, ROLE_DURATION, ROLE_TEMPERATURE,
                          ROLE_CONDITION, ROLE_MANNER, ROLE_SOURCE):
                v.args.append(a)

    def _arguments(self, toks, lo: int, hi: int, v: _Verb, qspans, cond_spans, paren,
                   pre: bool = False) -> None:
        """Chunk toks[lo:hi] into the arguments of verb ``v``."""
        verb_lemma = self._candidate_lemma(toks[v.tok]) if v.tok < len(toks) else ''
        prep: Optional[str] = None
        k = lo
        nps: List[Tuple[Optional[str], int, int]] = []  # (prep, start_tok, end_tok)
        manner: List[Tuple[int, int]] = []
        while k < hi:
            t = toks[k]
            q = next((s for s in qspans if s[0] == k), None)
            if q is not None:
                v.args.append(self._quantity_arg(q[2]))
                k = q[1]
                prep = None
                continue
            if t.is_space or k in paren:
                k += 1
                continue
            c = next((s for s in cond_spans if s[0] == k), None)
            if c is not None:
                end = min(c[1], hi)
                toks_c = [x for x in toks[c[0]:end] if not x.is_space]
                if toks_c:
                    s0, e0 = toks_c[0].idx, toks_c[-1].idx + len(toks_c[-1].text)
                    v.args.append(ArgumentData(ROLE_CONDITION, self._original[s0:e0], s0, e0))
                k = end
                prep = None
                continue
            low = t.lower_
            mp = self._match_phrase(toks, k, hi, MANNER_PHRASES)
            if mp:
                manner.append((k, k + mp))
                k += mp
                continue
            if t.text in CLAUSE_BREAK:
                prep = None
                k += 1
                continue
            if low in (',', 'and', 'or', '&', 'and/or', 'plus'):
                k += 1
                continue
            two = ' '.join(x.lower_ for x in toks[k:k + 2])
            three = ' '.join(x.lower_ for x in toks[k:k + 3])
            if three in ('on top of', 'by means of'):
                prep, k = three, k + 3
                continue
            if two in ('out of', 'off of', 'in to', 'together with', 'along with', 'away from'):
                prep, k = two, k + 2
                continue
            if t.pos_ in ('ADP', 'SCONJ') or low in ('using', 'via', 'into', 'onto', 'to', 'with'):
                prep = low
                k += 1
                continue
            if low in HEAT_WORDS and prep in ('to', 'on', 'over', 'at') and \
                    not self._np_follows(toks, k, hi):
                e = k + 1
                while e < hi and (toks[e].text == '-' or toks[e].lower_ in HEAT_WORDS):
                    e += 1
                v.args.append(self._arg(ROLE_TEMPERATURE, toks, k, e))  # "cook on low"
                k = e
                prep = None
                continue
            if t.pos_ in ('ADV', 'ADJ') and not self._np_follows(toks, k, hi) and \
                    not low.endswith('ly') and low not in MANNER_WORDS:
                nx = toks[k + 1].lower_ if k + 1 < hi else ''
                in_list = (k > lo and toks[k - 1].lower_ in (',', 'and', 'or') and nps) or \
                    nx in (',', 'and', 'or')
                direct = prep is None and not nps and t.pos_ == 'ADV' and k == lo
                if (in_list or direct) and low not in NOT_NOUN_ADVERBS:
                    # a noun the tagger read as adverb/adjective: "parsley, cilantro, salt",
                    # "Turn off oven", "spoon off fat"
                    nps.append((prep, k, k + 1))
                    k += 1
                    continue
            if t.pos_ == 'ADV' or (t.pos_ == 'ADJ' and not self._np_follows(toks, k, hi)):
                if low not in ('then', 'also', 'again', 'together', 'now', 'first', 'next', 'just',
                               'meanwhile', 'finally', 'about', 'approximately', 'not', 'only',
                               'even', 'too', 'last', 'aside', 'back', 'so', 'there', 'here',
                               'later', 'immediately', 'occasionally', 'frequently', 'constantly'):
                    manner.append((k, k + 1))
                elif low in ('occasionally', 'frequently', 'constantly', 'immediately'):
                    manner.append((k, k + 1))
                k += 1
                continue
            if t.pos_ in ('VERB', 'ADV', 'ADJ') and (t.lower_ in CONTAINERS or t.lower_ in TOOLS):
                # "Preheat oven": a container the tagger read as a verb or adverb
                nps.append((prep, k, k + 1))
                k += 1
                continue
            if t.pos_ == 'VERB' and t.tag_ in ('VB', 'VBP', 'VBZ') and k > lo and \
                    toks[k - 1].lower_ in (',', 'and', 'or') and nps and \
                    self._candidate_lemma(t) not in NON_ACTION | COOKING_VERBS:
                # a noun the tagger read as a verb inside a list: "sugar, vanilla, and syrup"
                nps.append((nps[-1][0], k, k + 1))
                k += 1
                continue
            if t.pos_ in NP_POS or (t.pos_ == 'VERB' and t.tag_ in ('VBN', 'VBG')) or \
                    (t.pos_ == 'X') or (t.pos_ == 'VERB' and t.lower_ in FOOD_NOUNS) or \
                    (t.pos_ == 'VERB' and t.tag_ == 'VBD' and k + 1 < hi
                                        and toks[k + 1].pos_ in ('NOUN', 'ADJ')):
                e = self._np_end(toks, k, hi, paren)
                if e > k and (any(toks[j].pos_ in NP_HEAD_POS or toks[j].pos_ == 'X'
                                  for j in range(k, e))
                              or (e - k >= 2 and toks[k].pos_ == 'DET')):
                    # (a determiner + adjective is a noun phrase whose noun was mis-tagged:
                    # "Remove the lid/ADJ")
                    nps.append((prep, k, e))
                elif e > k and any(toks[j].lower_ in FOOD_NOUNS for j in range(k, e)):
                    nps.append((prep, k, e))  # "Pour filling into", "butter and shortening"
                elif e > k and all(toks[j].pos_ in ('ADJ', 'VERB') for j in range(k, e)):
                    manner.append((k, e))
                k = max(e, k + 1)
                continue
            k += 1
        # roles
        with_objs = any(p in WITH_PREPS and not self._is_tool(toks, s, e) for p, s, e in nps)
        locative = verb_lemma in LOCATIVE_WITH and with_objs and not pre
        for p, s, e in nps:
            role = self._role(p, toks, s, e, locative)
            if role is None:
                continue
            if pre and p is None:
                continue
            v.args.append(self._arg(role, toks, s, e))
        for s, e in manner:
            v.args.append(self._arg(ROLE_MANNER, toks, s, e))

    def _role(self, prep: Optional[str], toks, s: int, e: int, locative: bool) -> Optional[str]:
        head = self._head(toks, s, e)
        if head in DISTANCE_UNITS and toks[s].pos_ == 'NUM':
            return ROLE_MANNER  # "2 inches apart", "1/2 inch thick"
        if prep is None:
            return ROLE_DESTINATION if locative else ROLE_OBJECT
        if prep in WITH_PREPS:
            if self._is_tool(toks, s, e):
                return ROLE_TOOL
            return ROLE_OBJECT
        if prep in TOOL_PREPS:
            return ROLE_TOOL
        if prep in SOURCE_PREPS:
            return ROLE_SOURCE
        if prep == 'to' and head in STATE_NOUNS:
            return ROLE_CONDITION
        if prep in ('to', 'on', 'over', 'at') and all(
                toks[j].lower_ in HEAT_WORDS or toks[j].text == '-' for j in range(s, e)
                if not toks[j].is_space):
            return ROLE_TEMPERATURE  # "reduce heat to medium-low", "cook on high"
        if prep in DEST_PREPS:
            return ROLE_DESTINATION
        if prep == 'at' and head in ('temperature', 'heat'):
            return ROLE_TEMPERATURE
        if prep == 'by':
            return ROLE_MANNER
        return None

    @staticmethod
    def _head(toks, s: int, e: int) -> str:
        for j in range(e - 1, s - 1, -1):
            if toks[j].pos_ in NP_HEAD_POS and toks[j].lower_ != 'of':
                # head of "both sides of each steak" is "sides"
                k = j
                for m in range(s, e):
                    if toks[m].lower_ == 'of' and m > s:
                        k = m - 1
                        break
                return toks[k].lower_
        return toks[e - 1].lower_

    def _is_tool(self, toks, s: int, e: int) -> bool:
        return any(toks[j].lower_ in TOOLS for j in range(s, e))

    @staticmethod
    def _np_follows(toks, k: int, hi: int) -> bool:
        j = k + 1
        while j < hi and (toks[j].is_space or toks[j].pos_ in ('ADJ', 'ADV') or toks[j].text == '-'):
            j += 1
        return j < hi and toks[j].pos_ in ('NOUN', 'PROPN', 'NUM')

    @staticmethod
    def _np_end(toks, k: int, hi: int, paren) -> int:
        j = k
        last_good = k

        def nxt_pos(m):
            m += 1
            while m < hi and toks[m].is_space:
                m += 1
            return toks[m].pos_ if m < hi else ''

        while j < hi:
            t = toks[j]
            if j in paren:
                break
            if t.is_space:
                j += 1
                continue
            after_of = j > k and toks[j - 1].lower_ == 'of'
            if t.lower_ in FOOD_NOUNS and t.pos_ == 'VERB':
                j += 1  # "Pour dressing over", "butter and shortening"
                last_good = j
                continue
            if t.pos_ == 'NUM' and j > k and toks[j - 1].pos_ in ('NOUN', 'PROPN'):
                break  # "cookies 2 inches apart"
            if t.pos_ == 'VERB' and t.tag_ in ('VBZ', 'NNS') and j > k and \
                    toks[j - 1].pos_ in ('NOUN', 'PROPN', 'ADJ') and nxt_pos(j) not in ('DET', 'PRON'):
                j += 1  # "artichoke hearts", "swordfish steaks": a plural noun read as a verb
                last_good = j
                continue
            participle = t.pos_ == 'VERB' and t.tag_ in ('VBN', 'VBG', 'VBD') and (
                t.dep_ in ('amod', 'compound') or j == k or toks[j - 1].pos_ in ('DET', 'ADJ', 'NUM', 'ADV')
                or nxt_pos(j) in ('NOUN', 'PROPN'))
            if t.pos_ in NP_POS or t.pos_ == 'X' or participle or (
                    t.lower_ in CONTAINERS and t.pos_ in ('VERB', 'ADV')):
                if t.pos_ == 'PRON' and j > k and not after_of:
                    break
                if t.lower_ in ('last', 'first', 'well', 'more', 'again', 'each', 'all') and j > k \
                        and not after_of and not (t.lower_ == 'more' and toks[j - 1].pos_ == 'NUM'):
                    break
                if t.pos_ == 'VERB' and t.lower_ not in CONTAINERS and \
                        nxt_pos(j) not in ('NOUN', 'PROPN', 'ADJ', 'VERB', 'NUM'):
                    if j == k:
                        return k
                    break
                j += 1
                last_good = j
                continue
            if t.pos_ == 'ADV' and t.lower_.endswith('ly') and nxt_pos(j) in ('ADJ', 'VERB', 'NOUN') \
                    and j + 1 < hi and (j > k or nxt_pos(j) != 'NOUN'):
                j += 1  # "a lightly floured surface"
                continue
            if t.lower_ == 'can' and j > k and (toks[j - 1].pos_ == 'NUM' or
                                                 toks[j - 1].lower_.endswith('ounce')):
                j += 1  # "1 14.5-ounce can diced tomatoes"
                last_good = j
                continue
            if t.lower_ in ('to', 'or', '-') and j > k and toks[j - 1].pos_ == 'NUM' and \
                    nxt_pos(j) == 'NUM':
                j += 1  # "2 to 3 slices of avocado"
                continue
            if t.text in ('-', '/', '"', "''", 'x') and j > k and nxt_pos(j) in NP_POS:
                j += 1
                continue
            if t.lower_ == 'of' and j > k and nxt_pos(j) in NP_POS | {'VERB'}:
                j += 1
                continue
            if t.text == "'s" or t.tag_ == 'POS':
                j += 1
                continue
            break
        # do not end on a determiner / number-only tail
        while last_good > k and toks[last_good - 1].pos_ in ('DET',):
            last_good -= 1
        return last_good

    @staticmethod
    def _match_phrase(toks, k: int, hi: int, phrases: Sequence[str]) -> int:
        first = toks[k].lower_
        for ph in phrases:
            parts = ph.split()
            if parts[0] != first:
                continue
            if k + len(parts) <= hi and [t.lower_ for t in toks[k:k + len(parts)]] == parts:
                return len(parts)
        return 0

    def _arg(self, role: str, toks, s: int, e: int) -> ArgumentData:
        ts = [t for t in toks[s:e] if not t.is_space]
        s0, e0 = ts[0].idx, ts[-1].idx + len(ts[-1].text)
        while e0 > s0 + 1 and self._original[e0 - 1] in '.,;:!?':
            e0 -= 1
        return ArgumentData(role=role, text=self._original[s0:e0], start=s0, end=e0)

    _original: str = ''
