"""WordNet stage of the cascade: synonyms, hypernym paths and Wu-Palmer similarity to group verbs.

Uses NLTK's WordNet reader (data under $NLTK_DATA). The lexicon's verbs are indexed by their
first senses once; a lookup walks the unknown verb's first senses and their hypernyms.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Dict, List, Mapping, Optional, Tuple


@dataclass(frozen=True)
class WordNetMatch:
    """A WordNet placement of a verb into a group."""

    group_iri: str
    score: float
    how: str          # 'synonym', 'hypernym' or 'wup'
    via: str          # the lexicon verb reached
    synset: str


def load_wordnet():
    """Return NLTK's WordNet corpus reader, loaded (raises LookupError if the data is missing)."""
    from nltk.corpus import wordnet as wn
    wn.ensure_loaded()
    return wn


class WordNetMatcher:
    """Place a verb through WordNet relations to the lexicon's verbs."""

    def __init__(self, lexicon: Mapping[str, str], wn=None, index_senses: int = 2,
                 query_senses: int = 2, hypernym_depth: int = 2, wup_threshold: float = 0.9,
                 max_hyponyms: int = 0, relations: Tuple[str, ...] = ('synonym', 'hypernym', 'wup'),
                 lexnames: Tuple[str, ...] = ()):
        self.wn = wn if wn is not None else load_wordnet()
        self.relations = tuple(relations)
        self.lexnames = frozenset(lexnames)       # empty: any lexicographer file
        self.lexicon = dict(lexicon)
        self.query_senses = query_senses
        self.hypernym_depth = hypernym_depth
        self.wup_threshold = wup_threshold
        self.max_hyponyms = max_hyponyms
        # synset name -> (rank of that sense for the lexicon verb, verb, group)
        self.sense_index: Dict[str, Tuple[int, str, str]] = {}
        for verb, group in sorted(self.lexicon.items()):
            if ' ' in verb:
                continue
            own = [s for s in self.wn.synsets(verb, pos='v') if verb in s.lemma_names()]
            for rank, syn in enumerate(own[:index_senses]):
                key = syn.name()
                old = self.sense_index.get(key)
                if old is None or rank < old[0]:
                    self.sense_index[key] = (rank, verb, group)
        self._index_synsets = [self.wn.synset(n) for n in sorted(self.sense_index)]
        # Hub senses (move.v.02, change_state.v.01...) have hundreds of troponyms: reaching one of
        # them through a hypernym path says little, so hypernym matches skip them.
        # (0 = no hub filter; the labelled set favoured none: see akg-eval)
        self.hubs = frozenset(s.name() for s in self._index_synsets
                              if max_hyponyms > 0 and self._descendants(s, max_hyponyms) > max_hyponyms)

    @staticmethod
    def _descendants(syn, limit: int) -> int:
        seen, stack = set(), [syn]
        while stack and len(seen) <= limit:
            for h in stack.pop().hyponyms():
                if h not in seen:
                    seen.add(h)
                    stack.append(h)
        return len(seen)

    def lemmas(self, word: str) -> List[str]:
        """Return WordNet's base forms of a verb form ('stirring' -> ['stir'])."""
        try:
            forms = self.wn._morphy(word, 'v')
        except Exception:   # noqa: BLE001 - a reader error must not break resolving
            forms = []
        return list(dict.fromkeys(forms + [word]))

    def is_verb(self, word: str) -> bool:
        """Return True if WordNet knows the word as a verb."""
        return bool(self.wn.synsets(word, pos='v'))

    def noun_dominant(self, word: str) -> bool:
        """True when the word is far more often a noun than a verb in WordNet's tagged counts ('egg', 'room')."""
        def count(pos: str) -> int:
            return sum(lem.count() for s in self.wn.synsets(word, pos=pos) for lem in s.lemmas()
                       if lem.name() == word)
        verb = count('v')
        return count('n') > 2 * verb + 1

    def match(self, word: str) -> Optional[WordNetMatch]:
        """Return the best WordNet placement of word, or None.

        Only senses in the allowed lexicographer files (verb.contact, verb.change...: physical actions) and
        the allowed relations count, and a word mostly used as a noun gets no placement.
        """
        senses = []
        for w in dict.fromkeys((word.replace(' ', '_'), word.replace(' ', '_').replace('-', '_'))):
            senses = [s for s in self.wn.synsets(w, pos='v') if w in s.lemma_names()][:self.query_senses]
            if senses:
                break
        if self.lexnames:
            senses = [s for s in senses if s.lexname() in self.lexnames]
        if not senses or self.noun_dominant(word):
            return None
        best: Optional[WordNetMatch] = None

        def offer(m: WordNetMatch) -> None:
            nonlocal best
            if best is None or m.score > best.score:
                best = m

        for rank, syn in enumerate(senses):
            hit = self.sense_index.get(syn.name())
            if hit is not None and 'synonym' in self.relations:
                offer(WordNetMatch(hit[2], round(0.95 - 0.1 * rank - 0.05 * hit[0], 3), 'synonym',
                                   hit[1], syn.name()))
                continue
            frontier = [syn]
            for depth in range(1, self.hypernym_depth + 1 if 'hypernym' in self.relations else 1):
                nxt = []
                for s in frontier:
                    nxt.extend(s.hypernyms())
                for h in nxt:
                    hit = None if h.name() in self.hubs else self.sense_index.get(h.name())
                    if hit is not None:
                        offer(WordNetMatch(hit[2], round(0.85 - 0.1 * depth - 0.1 * rank - 0.05 * hit[0], 3),
                                           'hypernym', hit[1], h.name()))
                frontier = nxt
                if best is not None and best.how == 'hypernym':
                    break
        if best is not None or 'wup' not in self.relations:
            return best
        # Wu-Palmer similarity to the indexed senses of the lexicon verbs.
        top = None
        for syn in senses:
            for other in self._index_synsets:
                sim = syn.wup_similarity(other) or 0.0
                if top is None or sim > top[0]:
                    top = (sim, other)
        if top is not None and top[0] >= self.wup_threshold:
            hit = self.sense_index[top[1].name()]
            return WordNetMatch(hit[2], round(0.6 * top[0], 3), 'wup', hit[1], top[1].name())
        return None
