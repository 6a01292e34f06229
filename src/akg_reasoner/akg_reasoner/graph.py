"""Load the Actionable Knowledge Graph (Turtle, rdflib) and build read-only Python indexes.

The indexes (lexicon, groups with their parameters, foods) are built once from the graph, so a
resolve call never runs SPARQL and never builds a query from user text.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Dict, Iterable, List, Optional, Sequence, Tuple

import rdflib
from rdflib import Literal, Namespace, URIRef
from rdflib.collection import Collection
from rdflib.namespace import RDF, RDFS

AKG = Namespace('http://bakebot-akg.invalid/akg#')
PROV = Namespace('http://www.w3.org/ns/prov#')

DATA_DIR = Path(__file__).resolve().parent / 'data'
DEFAULT_GRAPH_FILES = ('akg_schema.ttl', 'action_cores.ttl', 'cutting.ttl', 'mixing.ttl', 'food.ttl', 'produce.ttl',
                      'published_links.ttl')


@dataclass(frozen=True)
class Parameter:
    """One parameter of an action group, with its unit (REP-103) and its source IRI."""

    name: str
    value: str
    unit: str = ''
    numeric: Optional[float] = None
    source: str = ''

    def to_dict(self) -> dict:
        """Return the JSON form: name, value, unit, has_numeric, numeric_value, source."""
        return {
            'name': self.name,
            'value': self.value,
            'unit': self.unit,
            'has_numeric': self.numeric is not None,
            'numeric_value': self.numeric if self.numeric is not None else 0.0,
            'source': self.source,
        }


@dataclass(frozen=True)
class FoodInfo:
    """What the graph knows about one food."""

    iri: str
    label: str
    symbol: str
    consistency: str = ''
    tools: Tuple[Tuple[str, str], ...] = ()   # (food property IRI, tool symbol)

    def tool_for(self, prop: str) -> str:
        """Return the tool symbol that the food property (e.g. akg:peelWith) names, or ''."""
        for p, tool in self.tools:
            if p == prop:
                return tool
        return ''


@dataclass(frozen=True)
class GroupInfo:
    """An action group with everything a resolve call needs, precomputed."""

    iri: str
    label: str
    core_iri: str
    core_label: str
    verbs: Tuple[str, ...]
    prior_tasks: Tuple[str, ...]            # transitive, in execution order (first first)
    slots: Tuple[str, ...]                  # Table 4 action parameters
    parameters: Tuple[Parameter, ...]       # fixed parameters from core, group and motion
    tool_from_food: str = ''                # food property IRI that picks the tool
    default_consistency: str = ''
    pouring_profiles: Tuple[Tuple[str, Tuple[Parameter, ...]], ...] = ()

    def profile_for(self, consistency: str) -> Tuple[Parameter, ...]:
        """Return the pouring parameters for a consistency symbol (empty if none)."""
        for cons, params in self.pouring_profiles:
            if cons == consistency:
                return params
        return ()


@dataclass
class GraphIndex:
    """Pure-Python indexes over the graph."""

    groups: Dict[str, GroupInfo] = field(default_factory=dict)        # IRI -> group
    lexicon: Dict[str, str] = field(default_factory=dict)             # verb/phrase -> group IRI
    non_actions: Dict[str, str] = field(default_factory=dict)         # verb -> reason
    non_action_classes: Dict[str, str] = field(default_factory=dict)  # verb -> class label ('Waiting')
    no_prefix_trim: frozenset = frozenset()
    foods: Dict[str, FoodInfo] = field(default_factory=dict)          # label/alt label -> food
    cores: Dict[str, str] = field(default_factory=dict)               # IRI -> label
    core_names: Dict[str, str] = field(default_factory=dict)          # Table-1 name -> core label
    context_senses: Dict[str, List[Tuple[frozenset, str]]] = field(default_factory=dict)  # verb -> (cues, group)
    light_verbs: frozenset = frozenset()
    noun_cues: frozenset = frozenset()                                 # words that make the next word a noun


def _num(lit: Literal) -> Optional[float]:
    try:
        return float(lit.toPython())
    except (TypeError, ValueError):
        return None


def format_number(x: float) -> str:
    """Format a number compactly: 10 -> '10', 0.7 -> '0.7'."""
    if float(x).is_integer():
        return str(int(x))
    return repr(round(float(x), 6))


class AkgGraph:
    """The AKG: an rdflib graph loaded from Turtle files plus indexes built from it."""

    def __init__(self, graph: rdflib.Graph, materialised: int = 0):
        self.graph = graph
        self.materialised = materialised     # triples added by the links to the published graphs
        self.index = self._build_index()

    # ------------------------------------------------------------------ loading
    @classmethod
    def load(cls, files: Optional[Sequence[Path]] = None) -> 'AkgGraph':
        """Parse the Turtle files (default: the package's data/*.ttl) into one graph, then materialise
        what the links to the published cutting and mixing graphs entail (akg_reasoner.published)."""
        g = rdflib.Graph()
        g.bind('akg', AKG)
        g.bind('prov', PROV)
        for f in files or [DATA_DIR / name for name in DEFAULT_GRAPH_FILES]:
            g.parse(str(f), format='turtle')
        from .published import materialise
        return cls(g, materialise(g))

    # ------------------------------------------------------------------ helpers
    def label(self, node) -> str:
        """Return rdfs:label of a node, or its IRI fragment."""
        lab = self.graph.value(node, RDFS.label)
        if lab is not None:
            return str(lab)
        s = str(node)
        return s.rsplit('#', 1)[-1]

    def symbol(self, node) -> str:
        """Return akg:symbol of a node, or its label made symbolic."""
        sym = self.graph.value(node, AKG.symbol)
        if sym is not None:
            return str(sym)
        return self.label(node).lower().replace(' ', '_')

    def _param_properties(self) -> Dict[URIRef, Tuple[str, str]]:
        props = {}
        for p, name in self.graph.subject_objects(AKG.parameterName):
            unit = self.graph.value(p, AKG.unitSymbol)
            props[p] = (str(name), str(unit) if unit is not None else '')
        return props

    def _params_of(self, node, props) -> List[Parameter]:
        out: List[Parameter] = []
        for p, o in self.graph.predicate_objects(node):
            if p not in props:
                continue
            name, unit = props[p]
            if isinstance(o, Literal):
                x = _num(o)
                if x is None:
                    out.append(Parameter(name, str(o), unit, None, str(node)))
                else:
                    out.append(Parameter(name, format_number(x), unit, x, str(node)))
            else:
                out.append(Parameter(name, self.symbol(o), unit, None, str(o)))
                if p == AKG.requiresMotion:
                    out.extend(self._params_of(o, props))
        return out

    def _prior_chain(self, group) -> Tuple[str, ...]:
        chain: List[str] = []
        seen = {group}
        node = self.graph.value(group, AKG.requiresPriorTask)
        while node is not None and node not in seen:
            seen.add(node)
            chain.append(self.label(node))
            node = self.graph.value(node, AKG.requiresPriorTask)
        return tuple(reversed(chain))

    def _profiles(self, node, props) -> Dict[str, Tuple[Parameter, ...]]:
        out = {}
        for prof in self.graph.objects(node, AKG.hasPouringProfile):
            cons = self.graph.value(prof, AKG.forConsistency)
            if cons is None:
                continue
            out[self.symbol(cons)] = tuple(self._params_of(prof, props))
        return out

    # ------------------------------------------------------------------ index
    def _build_index(self) -> GraphIndex:
        g = self.graph
        idx = GraphIndex()
        props = self._param_properties()
        for core in g.subjects(RDF.type, AKG.ActionCore):
            idx.cores[str(core)] = self.label(core)
            for name in g.objects(core, AKG.coreName):
                idx.core_names[str(name)] = self.label(core)
        for grp in sorted(g.subjects(RDF.type, AKG.ActionGroup), key=str):
            core = g.value(grp, AKG.partOfCore)
            if core is None:
                continue
            merged: Dict[str, Parameter] = {}
            for p in self._params_of(core, props):
                merged[p.name] = p
            for p in self._params_of(grp, props):
                merged[p.name] = p
            profiles = self._profiles(core, props)
            profiles.update(self._profiles(grp, props))
            slots_node = g.value(grp, AKG.actionParameters)
            slots = tuple(str(x) for x in Collection(g, slots_node)) if slots_node is not None else ()
            cons = g.value(grp, AKG.defaultConsistency) or g.value(core, AKG.defaultConsistency)
            tff = g.value(grp, AKG.toolFromFood)
            verbs = tuple(sorted(str(v).lower() for v in g.objects(grp, AKG.verb)))
            info = GroupInfo(
                iri=str(grp), label=self.label(grp), core_iri=str(core), core_label=self.label(core),
                verbs=verbs, prior_tasks=self._prior_chain(grp), slots=slots,
                parameters=tuple(merged[k] for k in sorted(merged)),
                tool_from_food=str(tff) if tff is not None else '',
                default_consistency=self.symbol(cons) if cons is not None else '',
                pouring_profiles=tuple(sorted(profiles.items())),
            )
            idx.groups[info.iri] = info
            for v in verbs:
                idx.lexicon.setdefault(v, info.iri)
        for nav in g.subjects(RDF.type, AKG.NonActionVerb):
            reason = str(g.value(nav, AKG.reason) or 'not an action verb')
            for v in g.objects(nav, AKG.verb):
                idx.non_actions[str(v).lower()] = reason
                idx.non_action_classes[str(v).lower()] = self.label(nav)
        for sense in g.subjects(RDF.type, AKG.ContextSense):
            grp = g.value(sense, AKG.senseGroup)
            cues = frozenset(str(c).lower() for c in g.objects(sense, AKG.cueWord))
            if grp is None or str(grp) not in idx.groups or not cues:
                continue
            for v in g.objects(sense, AKG.verb):
                idx.context_senses.setdefault(str(v).lower(), []).append((cues, str(grp)))
        idx.light_verbs = frozenset(str(v).lower() for lv in g.subjects(RDF.type, AKG.LightVerb)
                                    for v in g.objects(lv, AKG.verb))
        things = [self.label(t) for cls in (AKG.Tool, AKG.Device, AKG.Container) for t in g.subjects(RDF.type, cls)]
        idx.noun_cues = frozenset([str(w).lower() for w in g.objects(None, AKG.nounCueWord)]
                                  + [t.lower().split(' ')[-1] for t in things])
        idx.no_prefix_trim = frozenset(str(o).lower() for o in g.objects(None, AKG.noPrefixTrim))
        food_props = sorted(set(g.objects(None, AKG.toolFromFood)), key=str)   # cutWith, peelWith, ...
        for food in g.subjects(RDF.type, AKG.Food):
            label = self.label(food)
            cons = g.value(food, AKG.hasConsistency)
            tools = tuple((str(p), self.symbol(t)) for p in food_props for t in g.objects(food, p))
            info = FoodInfo(str(food), label, label.lower().replace(' ', '_'),
                            self.symbol(cons) if cons is not None else '', tools)
            names = [label] + [str(a) for a in g.objects(food, AKG.altLabel)]
            for n in names:
                idx.foods.setdefault(n.lower(), info)
        return idx

    # ------------------------------------------------------------------ learned verbs
    def learned_verbs(self) -> Dict[str, Tuple[str, float, str]]:
        """Return verb -> (group IRI or '', confidence, provenance note) of akg:LearnedVerb nodes."""
        out = {}
        g = self.graph
        for node in g.subjects(RDF.type, AKG.LearnedVerb):
            verb = g.value(node, AKG.verb)
            if verb is None:
                continue
            grp = g.value(node, AKG.assignedGroup)
            conf = g.value(node, AKG.confidence)
            agent = g.value(node, PROV.wasAttributedTo)
            out[str(verb)] = (str(grp) if grp is not None else '',
                              _num(conf) if conf is not None else 0.0,
                              str(agent) if agent is not None else '')
        return out

    def group_by_label(self, label: str) -> Optional[GroupInfo]:
        """Return the group whose label equals label (case-insensitive)."""
        low = label.strip().lower()
        for info in self.index.groups.values():
            if info.label.lower() == low:
                return info
        return None

    def all_verbs(self) -> Iterable[str]:
        """Return every lexicon verb or phrase."""
        return self.index.lexicon.keys()
