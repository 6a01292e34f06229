"""The reasoner: verb (+ object, context) -> action core, group, parameters, via a matching cascade.

Cascade: direct (normalized lemma or phrase in the lexicon) -> prefix_trimmed (un-, re-, pre-,
post-) -> synonym (WordNet synonyms, hypernym paths, Wu-Palmer similarity) -> similarity
(embedding cosine >= a threshold calibrated on the labelled verbs) -> llm (optional, cached in the
graph with provenance) -> none. Resolving uses Python indexes built once from the graph; no SPARQL
is ever built from user text.
"""
from __future__ import annotations

import hashlib
import logging
import threading
import time
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Dict, List, Optional, Sequence, Tuple

from rdflib import Literal, URIRef
from rdflib.namespace import RDF, XSD

from . import context as ctxev
from . import quantities
from .graph import AKG, PROV, AkgGraph, FoodInfo, GroupInfo, Parameter, format_number
from .llm import LlmClassifier, LlmError
from .normalize import (InputError, NormalizedVerb, clean_text, destination_from, normalize_verb,
                        object_candidates, object_symbol, spell_correct, trim_prefix)
from .query import BoundedQueryRunner, QueryResult

log = logging.getLogger(__name__)

MATCH_KINDS = ('direct', 'prefix_trimmed', 'synonym', 'similarity', 'llm', 'none')
STAGES = ('direct', 'prefix_trimmed', 'synonym', 'similarity', 'llm')
OBJECT_SLOTS = ('object', 'ingredient', 'ingredients')


@dataclass
class ReasonerConfig:
    """Typed configuration of the reasoner (mirrors config/akg_reasoner.yaml)."""

    prefixes: Tuple[str, ...] = ('post', 'pre', 'un', 're')
    spell_check: bool = True                  # one-edit correction of non-verbs to a lexicon verb
    wordnet_enabled: bool = True              # WordNet for lemmas, spelling and morphology
    synonym_stage_enabled: bool = False       # WordNet synonym stage: < 90% on a held-out fold (akg-eval-precision --folds)
    wordnet_index_senses: int = 3
    wordnet_query_senses: int = 3
    wordnet_hypernym_depth: int = 2
    wordnet_wup_threshold: float = 0.9
    wordnet_max_hyponyms: int = 150            # hypernym matches skip senses with more troponyms (0 = off)
    wordnet_relations: Tuple[str, ...] = ('synonym',)   # of synonym, hypernym, wup (akg-eval-precision: >= 90% only)
    wordnet_lexnames: Tuple[str, ...] = ('verb.contact', 'verb.change', 'verb.consumption')  # physical senses
    embedding_enabled: bool = True
    embedding_backend: str = 'table'          # table | minilm | auto
    similarity_threshold: float = 0.8         # cosine; >= 90% precise with the margin (akg-eval)
    similarity_margin: float = 0.1            # cosine lead over the best verb of any other core
    llm_enabled: bool = False
    llm_base_url: str = ''
    llm_model: str = ''
    llm_api_key_env: str = 'AKG_LLM_API_KEY'
    llm_timeout_s: float = 10.0
    llm_cache_path: str = ''                  # Turtle file the LLM answers are persisted to ('' = memory)
    max_verb_chars: int = 64
    max_object_chars: int = 256
    max_context_chars: int = 2000
    query_max_rows: int = 1000
    query_timeout_s: float = 2.0
    cache_size: int = 4096

    @classmethod
    def from_kwargs(cls, **kwargs) -> 'ReasonerConfig':
        """Build from keyword arguments, refusing unknown names."""
        names = {f.name for f in fields(cls)}
        unknown = sorted(set(kwargs) - names)
        if unknown:
            raise TypeError(f'unknown reasoner config keys: {unknown}')
        for name in ('prefixes', 'wordnet_relations', 'wordnet_lexnames'):
            if name in kwargs:
                kwargs[name] = tuple(kwargs[name])
        return cls(**kwargs)


#: why a NonActionVerb of the AKG is not placed (also how resolve() tells it from a noun reading)
NOT_AN_ACTION = 'is not an action verb'


@dataclass
class Resolution:
    """What a verb means for the robot. to_dict() is the `akg-resolve --json` contract."""

    verb: str
    action_core: str = ''
    action_group: str = ''
    match_kind: str = 'none'
    score: float = 0.0
    parameters: List[Parameter] = field(default_factory=list)
    prior_tasks: List[str] = field(default_factory=list)
    explanation: str = ''
    ok: bool = True
    error: str = ''
    input_verb: str = ''
    via: str = ''
    object: str = ''
    non_action: str = ''    # the AKG's class of a verb that is no robot action ('Waiting'), else ''

    @property
    def placed(self) -> bool:
        """True when the verb was placed in an action group."""
        return self.match_kind != 'none'

    def parameter(self, name: str) -> Optional[Parameter]:
        """Return the parameter called name, or None."""
        return next((p for p in self.parameters if p.name == name), None)

    def to_dict(self) -> dict:
        """Return the JSON contract (verb, action_core, action_group, match_kind, score, parameters...)."""
        d = asdict(self)
        d['parameters'] = [p.to_dict() for p in self.parameters]
        d['score'] = round(self.score, 4)
        return d


@dataclass(frozen=True)
class _Match:
    group_iri: str
    kind: str
    score: float
    via: str
    why: str


class Reasoner:
    """Resolve recipe verbs against the AKG; bounded read-only SPARQL over it."""

    def __init__(self, akg: AkgGraph, config: Optional[ReasonerConfig] = None, wordnet=None,
                 embedder=None, llm: Optional[LlmClassifier] = None):
        self.akg = akg
        self.config = config or ReasonerConfig()
        self.index = akg.index
        self.lock = threading.RLock()
        self._runner = BoundedQueryRunner(akg.graph, self.lock)
        self._cache: Dict[str, Tuple[Optional[_Match], str]] = {}
        self._learned: Dict[str, Tuple[str, float, str]] = akg.learned_verbs()
        self.wordnet = wordnet
        self._embedder = embedder
        self.similarity = None
        if embedder is not None:
            from .embedding import SimilarityMatcher
            self.similarity = SimilarityMatcher(embedder, self.index.lexicon,
                                                {g: i.core_label for g, i in self.index.groups.items()})
        self.llm = llm
        self._wn_lemmas = wordnet.lemmas if wordnet is not None else (lambda w: [w])
        # particles the lexicon and the context senses know per verb ('turn' -> off, on, out, over...)
        self._particles: Dict[str, Tuple[str, ...]] = {}
        for phrase in list(self.index.lexicon) + list(self.index.context_senses):
            head, _, rest = phrase.partition(' ')
            if rest and not phrase.startswith(('reduce ', 'lower ', 'increase ', 'raise ', 'adjust ')):
                self._particles.setdefault(head, ())
                self._particles[head] = tuple(sorted(set(self._particles[head]) | {rest}, key=lambda p: (-len(p), p)))

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_default_graph(cls, **config) -> 'Reasoner':
        """Load the package's Turtle files, WordNet and the embedding table; build indexes once."""
        cfg = ReasonerConfig.from_kwargs(**config)
        akg = AkgGraph.load()
        if cfg.llm_cache_path and Path(cfg.llm_cache_path).is_file():
            akg.graph.parse(cfg.llm_cache_path, format='turtle')
        wordnet = None
        if cfg.wordnet_enabled:
            from .wordnet_stage import WordNetMatcher
            wordnet = WordNetMatcher(akg.index.lexicon, index_senses=cfg.wordnet_index_senses,
                                     query_senses=cfg.wordnet_query_senses,
                                     hypernym_depth=cfg.wordnet_hypernym_depth,
                                     wup_threshold=cfg.wordnet_wup_threshold,
                                     max_hyponyms=cfg.wordnet_max_hyponyms,
                                     relations=cfg.wordnet_relations, lexnames=cfg.wordnet_lexnames)
        embedder = None
        if cfg.embedding_enabled:
            from .embedding import make_embedder
            embedder = make_embedder(cfg.embedding_backend)
        llm = None
        if cfg.llm_enabled:
            groups = [(g.core_label, g.label, g.verbs) for g in akg.index.groups.values()]
            llm = LlmClassifier(cfg.llm_base_url, cfg.llm_model, groups, cfg.llm_api_key_env, cfg.llm_timeout_s)
        return cls(akg, cfg, wordnet, embedder, llm)

    # ------------------------------------------------------------------ lexicon helpers
    def _known(self, word: str) -> bool:
        return word in self.index.lexicon

    def normalize(self, verb: object) -> NormalizedVerb:
        """Check and normalize a verb (raises InputError)."""
        return normalize_verb(verb, self._wn_lemmas, self._known, self.config.max_verb_chars)

    # ------------------------------------------------------------------ stages
    def _stage_direct(self, nv: NormalizedVerb) -> Optional[_Match]:
        lex = self.index.lexicon
        for cand in (nv.text, nv.phrase):
            if cand in lex:
                return _Match(lex[cand], 'direct', 1.0, cand, f"'{cand}' is in the AKG lexicon")
        if nv.head in lex:
            note = f" (particle '{' '.join(nv.rest)}' ignored)" if nv.rest else ''
            return _Match(lex[nv.head], 'direct', 1.0, nv.head, f"lemma '{nv.head}' is in the AKG lexicon{note}")
        # spell check (as the paper's preprocessing): only words that are no English verb
        if self.config.spell_check and (self.wordnet is None or not self.wordnet.is_verb(nv.head)):
            fixed = spell_correct(nv.head, self._known)
            if fixed is not None:
                return _Match(lex[fixed], 'direct', 0.9, fixed,
                              f"spell-corrected '{nv.head}' -> '{fixed}', which is in the AKG lexicon")
        return None

    def _stage_prefix(self, nv: NormalizedVerb) -> Optional[_Match]:
        hit = trim_prefix(nv.head, self._known, self.index.no_prefix_trim, self.config.prefixes)
        if hit is None:
            return None
        prefix, stem = hit
        return _Match(self.index.lexicon[stem], 'prefix_trimmed', 0.95, stem,
                      f"trimmed prefix '{prefix}-': '{nv.head}' -> '{stem}', which is in the AKG lexicon")

    def _stage_wordnet(self, nv: NormalizedVerb) -> Optional[_Match]:
        if self.wordnet is None:
            return None
        m = self.wordnet.match(nv.head)
        if m is None:
            return None
        how = {'synonym': 'shares the WordNet sense', 'hypernym': 'has the WordNet hypernym',
               'wup': 'is Wu-Palmer-similar to'}[m.how]
        return _Match(m.group_iri, 'synonym', m.score, m.via,
                      f"WordNet: '{nv.head}' {how} {m.synset} of lexicon verb '{m.via}'")

    def _stage_similarity(self, nv: NormalizedVerb) -> Tuple[Optional[_Match], str]:
        if self.similarity is None:
            return None, 'embedding stage disabled'
        m = self.similarity.nearest(nv.head)
        if m is None:
            return None, f"no embedding for '{nv.head}' ({self._embedder.name} backend)"
        thr, margin = self.config.similarity_threshold, self.config.similarity_margin
        if m.score < thr:
            return None, f"nearest lexicon verb '{m.via}' has cosine {m.score:.3f} < threshold {thr:g}"
        if m.margin < margin:
            return None, (f"nearest lexicon verb '{m.via}' (cosine {m.score:.3f}) leads the other cores by only "
                          f"{m.margin:.3f} < margin {margin:g}")
        if self.wordnet is not None and self.wordnet.noun_dominant(nv.head):
            return None, f"'{nv.head}' is mostly a noun (WordNet counts): no similarity placement"
        return _Match(m.group_iri, 'similarity', m.score, m.via,
                      f"embedding ({self._embedder.name}): nearest lexicon verb '{m.via}', "
                      f"cosine {m.score:.3f} >= threshold {thr:g}, lead {m.margin:.3f} over other cores"), ''

    def _stage_llm(self, nv: NormalizedVerb) -> Tuple[Optional[_Match], str]:
        cached = self._learned.get(nv.head)
        if cached is not None:
            grp, conf, agent = cached
            if not grp:
                return None, f"LLM ({agent}) answered earlier that '{nv.head}' fits no group (cached in the graph)"
            return _Match(grp, 'llm', conf, '', f"LLM ({agent}) placed '{nv.head}' earlier (cached in the graph)"), ''
        if self.llm is None:
            return None, 'LLM stage disabled'
        try:
            ans = self.llm.classify(nv.head)
        except LlmError as exc:
            return None, str(exc)
        info = self.akg.group_by_label(ans.group) if ans.group else None
        agent = f'{self.llm.model}@{self.llm.url}'
        self._remember(nv.head, info.iri if info else '', ans.confidence, agent, ans.raw)
        if info is None:
            return None, f"LLM ({agent}) answered that '{nv.head}' fits no group"
        return _Match(info.iri, 'llm', ans.confidence, '', f"LLM ({agent}) placed '{nv.head}' (now cached in the graph)"), ''

    def _remember(self, verb: str, group_iri: str, conf: float, agent: str, raw: str) -> None:
        """Store an LLM answer in the graph with provenance (and in the cache file if configured)."""
        node = AKG['LearnedVerb_' + hashlib.sha1(verb.encode()).hexdigest()[:16]]
        triples = [(node, RDF.type, AKG.LearnedVerb), (node, RDF.type, PROV.Entity),
                   (node, AKG.verb, Literal(verb)), (node, AKG.confidence, Literal(float(conf))),
                   (node, PROV.wasAttributedTo, Literal(agent)),
                   (node, PROV.generatedAtTime, Literal(time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime()),
                                                        datatype=XSD.dateTime)),
                   (node, AKG.rawAnswer, Literal(raw))]
        triples.append((node, AKG.assignedGroup, URIRef(group_iri)) if group_iri
                       else (node, AKG.assignedNone, Literal(True)))
        if not self.lock.acquire(timeout=1.0):
            log.warning('graph busy: LLM answer for %r kept in memory only', verb)
        else:
            try:
                for t in triples:
                    self.akg.graph.add(t)
                if self.config.llm_cache_path:
                    self._persist_learned()
            finally:
                self.lock.release()
        self._learned[verb] = (group_iri, float(conf), agent)

    def _persist_learned(self) -> None:
        import rdflib
        out = rdflib.Graph()
        out.bind('akg', AKG)
        out.bind('prov', PROV)
        g = self.akg.graph
        for node in g.subjects(RDF.type, AKG.LearnedVerb):
            for p, o in g.predicate_objects(node):
                out.add((node, p, o))
        path = Path(self.config.llm_cache_path)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(path.suffix + '.tmp')
        tmp.write_text(out.serialize(format='turtle'), encoding='utf-8')
        tmp.replace(path)

    def non_action_of(self, nv: NormalizedVerb) -> str:
        """The AKG's class of a verb that is no robot action ('Waiting' for 'stand'), or ''."""
        if nv.head in self.index.non_actions and nv.text not in self.index.lexicon:
            return self.index.non_action_classes.get(nv.head, '')
        return ''

    # ------------------------------------------------------------------ cascade
    def place(self, nv: NormalizedVerb, stages: Sequence[str] = STAGES) -> Tuple[Optional[_Match], str]:
        """Run the cascade stages in order; return (match or None, why-not notes)."""
        notes: List[str] = []
        if self.non_action_of(nv):
            return None, f"'{nv.head}' {NOT_AN_ACTION}: {self.index.non_actions[nv.head]}"
        for stage in stages:
            if stage == 'direct':
                m = self._stage_direct(nv)
                if m is None:
                    notes.append('not in the AKG lexicon')
            elif stage == 'prefix_trimmed':
                m = self._stage_prefix(nv)
            elif stage == 'synonym':
                m = self._stage_wordnet(nv)
                if m is None:
                    notes.append('WordNet relates it to no lexicon verb' if self.wordnet else 'WordNet stage disabled')
            elif stage == 'similarity':
                m, why = self._stage_similarity(nv)
                if why:
                    notes.append(why)
            elif stage == 'llm':
                m, why = self._stage_llm(nv)
                if why:
                    notes.append(why)
            else:
                raise ValueError(f'unknown stage {stage!r}')
            if m is not None:
                return m, ''
        return None, '; '.join(notes)

    def _enabled_stages(self) -> Tuple[str, ...]:
        out = ['direct', 'prefix_trimmed']
        if self.wordnet is not None and self.config.synonym_stage_enabled:
            out.append('synonym')
        if self.similarity is not None:
            out.append('similarity')
        out.append('llm')   # also serves answers cached in the graph while the endpoint is off
        return tuple(out)

    def _match_cached(self, nv: NormalizedVerb) -> Tuple[Optional[_Match], str]:
        key = nv.text
        hit = self._cache.get(key)
        if hit is None:
            hit = self.place(nv, self._enabled_stages())
            if len(self._cache) >= self.config.cache_size:
                self._cache.clear()
            # an LLM transport failure is not cached, so a later call can retry
            if hit[0] is not None or 'failed' not in hit[1]:
                self._cache[key] = hit
        return hit

    # ------------------------------------------------------------------ food and parameters
    def food(self, obj: str) -> Optional[FoodInfo]:
        """Return the food an object phrase names ('the softened butter' -> butter), or None."""
        if not obj:
            return None
        foods = self.index.foods
        if obj in foods:
            return foods[obj]
        sing = (lambda w: self.wordnet.wn.morphy(w, 'n') or w) if self.wordnet is not None else (lambda w: w)
        for cand in object_candidates(obj, sing):
            if cand in foods:
                return foods[cand]
        return None

    def parameters(self, group: GroupInfo, obj: str = '', context: str = '') -> List[Parameter]:
        """Return the group's parameters, specialised by the object's food knowledge and the context."""
        params: Dict[str, Parameter] = {p.name: p for p in group.parameters}
        food = self.food(obj)
        if food is not None and group.tool_from_food:
            tool = food.tool_for(group.tool_from_food)
            if tool:
                params['tool'] = Parameter('tool', tool, '', None, food.iri)
        if group.pouring_profiles:
            cons = food.consistency if food is not None and food.consistency else group.default_consistency
            src = food.iri if food is not None and food.consistency else 'default'
            profile = group.profile_for(cons)
            if profile:
                params['consistency'] = Parameter('consistency', cons, '', None, src)
                for p in profile:
                    params[p.name] = p
        elif food is not None and food.consistency:
            params['consistency'] = Parameter('consistency', food.consistency, '', None, food.iri)
        if context:
            d = quantities.duration_s(context)
            if d is not None and 'duration' in params:
                params['duration'] = Parameter('duration', format_number(d), 's', d, 'recipe')
            t = quantities.temperature_c(context)
            if t is not None and 'temperature_c' in params:
                params['temperature_c'] = Parameter('temperature_c', format_number(t), 'degC', t, 'recipe')
        out: List[Parameter] = []
        for slot in group.slots:
            if slot in params:
                out.append(params.pop(slot))
            elif slot in OBJECT_SLOTS:
                if slot == 'ingredients':
                    names = [object_symbol(x) for x in obj.replace(' and ', ',').split(',')]
                    value = ','.join(n for n in names if n)
                else:
                    value = food.symbol if food is not None else object_symbol(obj)
                out.append(Parameter(slot, value, '', None, 'recipe' if value else 'unfilled'))
            elif slot == 'destination' and destination_from(context, self._known):
                out.append(Parameter(slot, destination_from(context, self._known), '', None, 'recipe'))
            else:
                out.append(Parameter(slot, '', '', None, 'unfilled'))
        out.extend(params[k] for k in sorted(params))
        return out

    # ------------------------------------------------------------------ sentence evidence
    def place_in_context(self, nv: NormalizedVerb, obj: str = '', ctx: str = '') -> Tuple[Optional[_Match], str, NormalizedVerb]:
        """Place a verb with its object and sentence as evidence; return (match or None, why not, verb used).

        Order: a noun reading of the token is no action; a particle in the sentence joins the verb; a light
        verb lends its action to its object's verb noun; an object-decided sense (reduce + heat) wins over the
        verb's lexicon group; otherwise the cascade on the verb alone.
        """
        idx = self.index
        if ctx and not nv.rest:
            cue = ctxev.noun_reading(nv.head, ctx, idx.noun_cues)
            if cue:
                return None, (f"'{nv.head}' reads as a noun in its sentence (after '{cue}'), "
                              f"not as an action"), nv
            particle = ctxev.find_particle(nv.head, ctx, self._particles.get(nv.head, ()))
            if particle:
                nv = NormalizedVerb(nv.raw, f'{nv.head} {particle}', nv.head, tuple(particle.split(' ')))
        lead = ''
        if nv.head in idx.light_verbs:
            target = ctxev.light_verb_target(obj or ' '.join(ctxev.words_after(nv.head, ctx, 5)), self._known)
            if target:
                lead = f"light verb '{nv.head}' with '{target}': "
                nv = NormalizedVerb(nv.raw, target, target, ())
        sense = ctxev.context_sense(list(dict.fromkeys((nv.text, nv.phrase, nv.head))), nv.head, obj, ctx,
                                    idx.context_senses)
        if sense is not None:
            group, key, cue = sense
            return _Match(group, 'direct', 1.0, key, f"{lead}'{key}' with '{cue}' is a sense in the AKG"), '', nv
        m, why = self._match_cached(nv)
        if m is not None and lead:
            m = _Match(m.group_iri, m.kind, m.score, m.via, lead + m.why)
        return m, why, nv

    # ------------------------------------------------------------------ public API
    def resolve(self, verb: object, object: object = '', context: object = '') -> Resolution:  # noqa: A002
        """Resolve a verb (+ optional object and context sentence); never raises on bad input."""
        try:
            nv = self.normalize(verb)
            obj = clean_text(object if object is not None else '', 'object', self.config.max_object_chars, True)
            ctx = clean_text(context if context is not None else '', 'context', self.config.max_context_chars, True)
        except InputError as exc:
            return Resolution(verb='', ok=False, error=str(exc), input_verb=_preview(verb),
                              explanation=f'bad input: {exc}')
        m, why, nv = self.place_in_context(nv, obj, ctx)
        if m is None:
            # a waiting verb read as a noun in its sentence is no waiting
            non_action = self.non_action_of(nv) if NOT_AN_ACTION in why else ''
            return Resolution(verb=nv.phrase, input_verb=nv.raw, object=obj, non_action=non_action,
                              explanation=f"'{nv.phrase}' could not be placed: {why}. Ask a human.")
        group = self.index.groups[m.group_iri]
        return Resolution(
            verb=nv.phrase, action_core=group.core_label, action_group=group.label, match_kind=m.kind,
            score=float(m.score), parameters=self.parameters(group, obj, ctx), prior_tasks=list(group.prior_tasks),
            explanation=f'{m.why}; group {group.label} of core {group.core_label}.',
            input_verb=nv.raw, via=m.via, object=obj)

    def query(self, sparql: str, max_rows: Optional[int] = None, timeout_s: Optional[float] = None,
              bindings: Optional[Dict[str, object]] = None) -> QueryResult:
        """Run a read-only SELECT or ASK with a row and time limit (server defaults when 0/None); bindings:
        initBindings. An ASK answers one row in column 'ask' (an xsd:boolean) and QueryResult.ask."""
        rows = int(max_rows) if max_rows else self.config.query_max_rows
        rows = max(1, min(rows, self.config.query_max_rows))
        tmo = float(timeout_s) if timeout_s else self.config.query_timeout_s
        tmo = max(0.01, min(tmo, self.config.query_timeout_s))
        return self._runner.run(sparql, rows, tmo, bindings)

    def graph_size(self) -> int:
        """Return the number of triples in the graph."""
        return len(self.akg.graph)


def _preview(value: object) -> str:
    s = value if isinstance(value, str) else repr(value)
    return s[:40] + ('...' if len(s) > 40 else '')
