"""The AKG under the IRIs of the published cutting and mixing knowledge graphs.

published_links.ttl links our classes and properties to the published graphs' IRIs with
owl:equivalentClass / owl:equivalentProperty (and rdfs:subClassOf for the published graph's verb
classes such as cut:Mincing). rdflib does no OWL reasoning, so at load time this module materialises
what those links entail, in two forms:

1. a small RDFS/OWL closure over the links (OWL 2 RL rules scm-eqc1, scm-eqp1, prp-eqp1/2, cax-eqc1/2):
   equivalences become subClassOf / subPropertyOf both ways, a statement with an equivalent property
   also holds with the published property, and, for a node with a published equivalent, the statements
   in the published vocabulary hold of the published IRI too (our action groups and foods are OWL 2
   puns: individuals in the AKG, classes in the published graphs), e.g. cut:Quartering cut:hasInputObject
   cut:Halve;
2. the class axioms in the shape the published cutting graph states them, so that its own queries
   (rdfs:subClassOf* to an owl:Restriction on cut:hasInputObject, cut:hasResultObject with
   owl:qualifiedCardinality, cut:affordsPosition, cut:requiresPriorTask, cut:repetitions; a food's
   cut:hasPart with a cut:hasEdibility, a food's soma:hasDisposition that affords a task with a tool)
   run unchanged on /akg/query. Mixing motions get their radius bounds as owl:hasValue restrictions
   as in the published mixing graph.

All facts come from the graph; only the published graphs' modelling pattern (which property nests in
which) is written here.
"""
from __future__ import annotations

from typing import Dict, Iterable, List, Optional, Set, Tuple

import rdflib
from rdflib import BNode, Literal, Namespace, URIRef
from rdflib.collection import Collection
from rdflib.namespace import OWL, RDF, RDFS, XSD

AKG = Namespace('http://bakebot-akg.invalid/akg#')
CUT = Namespace('http://www.ease-crc.org/ont/food_cutting#')
SOMA = Namespace('http://www.ease-crc.org/ont/SOMA.owl#')
DUL = Namespace('http://www.ontologydesignpatterns.org/ont/dul/DUL.owl#')
MIX = Namespace('http://www.ease-crc.org/ont/mixing#')

#: prefixes of the published graphs, known to every /akg/query (a query's own PREFIX lines win); the
#: published graphs' example queries are written with these names and no PREFIX lines
PUBLISHED_PREFIXES: Dict[str, str] = {
    'akg': str(AKG), 'cut': str(CUT), 'soma': str(SOMA), 'dul': str(DUL), 'mix': str(MIX),
    'obo': 'http://purl.obolibrary.org/obo/', 'foodon': 'http://purl.obolibrary.org/obo/',
    'sit_aware': 'http://www.ease-crc.org/ont/situation_awareness#',
    'owl': str(OWL), 'rdf': str(RDF), 'rdfs': str(RDFS), 'xsd': str(XSD),
}

# the published cutting graph's pattern for a food's disposition (SOMA/DUL): hasDisposition some
# (Disposition and affordsTask some Task and affordsTrigger only (classifies only Tool))
_HAS_DISPOSITION = SOMA.hasDisposition
_AFFORDS_TASK = SOMA.affordsTask
_CLASSIFIES = DUL.classifies


def _ours(node) -> bool:
    return isinstance(node, URIRef) and str(node).startswith(str(AKG))


class _Closure:
    """Equivalence classes over the links, and the published IRIs of each of our nodes."""

    def __init__(self, g: rdflib.Graph):
        self.g = g
        self.parent: Dict[URIRef, URIRef] = {}
        for pred in (OWL.equivalentClass, OWL.equivalentProperty, OWL.sameAs):
            for a, b in g.subject_objects(pred):
                if isinstance(a, URIRef) and isinstance(b, URIRef):
                    self._union(a, b)
        members: Dict[URIRef, Set[URIRef]] = {}
        for n in list(self.parent):
            members.setdefault(self._find(n), set()).add(n)
        self.published: Dict[URIRef, Tuple[URIRef, ...]] = {}
        self.equivalents: Dict[URIRef, Set[URIRef]] = {}
        for group in members.values():
            pub = tuple(sorted((n for n in group if not _ours(n)), key=str))
            for n in group:
                self.equivalents[n] = group - {n}
                if _ours(n) and pub:
                    self.published[n] = pub

    def _find(self, x: URIRef) -> URIRef:
        self.parent.setdefault(x, x)
        while self.parent[x] != x:
            self.parent[x] = self.parent[self.parent[x]]
            x = self.parent[x]
        return x

    def _union(self, a: URIRef, b: URIRef) -> None:
        ra, rb = self._find(a), self._find(b)
        if ra != rb:
            self.parent[rb] = ra

    def pub(self, node):
        """The published IRI of one of our nodes (the first, if several), else the node itself."""
        return self.published.get(node, (node,))[0]

    def pub_prop(self, prop: URIRef) -> Optional[URIRef]:
        """The published property equivalent to one of ours, or None."""
        p = self.published.get(prop)
        return p[0] if p else None


def _list(g: rdflib.Graph, items: Iterable) -> BNode:
    head = BNode()
    Collection(g, head, list(items))
    return head


def _restriction(g: rdflib.Graph, prop, **facets) -> BNode:
    r = BNode()
    g.add((r, RDF.type, OWL.Restriction))
    g.add((r, OWL.onProperty, prop))
    for name, value in facets.items():
        g.add((r, OWL[name], value))
    return r


def _intersection(g: rdflib.Graph, items: List) -> BNode:
    c = BNode()
    g.add((c, RDF.type, OWL.Class))
    g.add((c, OWL.intersectionOf, _list(g, items)))
    return c


def _some(g: rdflib.Graph, prop, values: List) -> BNode:
    if len(values) == 1:
        return _restriction(g, prop, someValuesFrom=values[0])
    union = BNode()
    g.add((union, RDF.type, OWL.Class))
    g.add((union, OWL.unionOf, _list(g, values)))
    return _restriction(g, prop, someValuesFrom=union)


def _rule_closure(g: rdflib.Graph, cl: _Closure) -> None:
    """scm-eqc1, scm-eqp1, prp-eqp1/2, cax-eqc1/2 and the copy of published statements to the puns."""
    # statements with one of our properties that has a published equivalent, or with a sub-property
    # of it (prp-spo1: akg:hasEdiblePart is a kind of akg:hasPart), collected before the links add
    # subPropertyOf both ways
    prop_map = {p: pubs for p, pubs in cl.published.items()
                if (p, OWL.equivalentProperty, None) in g or (None, OWL.equivalentProperty, p) in g}
    stated: List[Tuple] = []
    for p, pubs in prop_map.items():
        subs = [sp for sp in g.transitive_subjects(RDFS.subPropertyOf, p) if _ours(sp)]
        for sp in subs:
            for s, o in g.subject_objects(sp):
                stated.append((p, pubs, s, o))
    for a, b in list(g.subject_objects(OWL.equivalentClass)):
        g.add((a, RDFS.subClassOf, b))
        g.add((b, RDFS.subClassOf, a))
    for a, b in list(g.subject_objects(OWL.equivalentProperty)):
        g.add((a, RDFS.subPropertyOf, b))
        g.add((b, RDFS.subPropertyOf, a))
    new: List[Tuple] = []
    for p, pubs, s, o in stated:      # prp-eqp1/2 (and prp-spo1 into our own property)
        new.append((s, p, o))
        objs = cl.published.get(o, (o,)) if isinstance(o, URIRef) else (o,)
        for q in pubs:
            new.append((s, q, o))
            # a node with a published equivalent: the same statement of the published IRI
            for s2 in cl.published.get(s, ()):
                for o2 in objs:
                    new.append((s2, q, o2))
    for t in new:
        g.add(t)
    # cax-eqc1/2: members of one of our classes are members of its published equivalents
    for cls, pubs in cl.published.items():
        for x in list(g.subjects(RDF.type, cls)):
            for c2 in pubs:
                g.add((x, RDF.type, c2))
    # labels of the puns, so a published IRI reads as its AKG node
    for n, pubs in cl.published.items():
        lab = g.value(n, RDFS.label)
        if lab is not None:
            for p in pubs:
                if g.value(p, RDFS.label) is None:
                    g.add((p, RDFS.label, lab))


def _task_axioms(g: rdflib.Graph, cl: _Closure, group: URIRef) -> None:
    cls = cl.pub(group)
    p_in, p_res = cl.pub_prop(AKG.hasInputObject), cl.pub_prop(AKG.hasResultObject)
    inputs = sorted((cl.pub(o) for o in g.objects(group, AKG.hasInputObject)), key=str)
    results = sorted(g.objects(group, AKG.hasResultObject), key=str)
    remainders = sorted(g.objects(group, AKG.hasRemainder), key=str)
    if p_in and p_res and inputs:
        count = g.value(group, AKG.resultCount)
        items = [_some(g, p_in, inputs)]
        for r in results:
            n = int(count.toPython()) if count is not None else 1
            items.append(_restriction(g, p_res, qualifiedCardinality=Literal(n, datatype=XSD.nonNegativeInteger),
                                      onClass=cl.pub(r)))
        for r in remainders:
            items.append(_restriction(g, p_res, qualifiedCardinality=Literal(1, datatype=XSD.nonNegativeInteger),
                                      onClass=cl.pub(r)))
        g.add((cls, RDFS.subClassOf, _intersection(g, items)))
    for prop in (AKG.affordsPosition, AKG.requiresPriorTask):
        q = cl.pub_prop(prop)
        if q is None:
            continue
        for o in g.objects(group, prop):
            g.add((cls, RDFS.subClassOf, _restriction(g, q, someValuesFrom=cl.pub(o))))
    q = cl.pub_prop(AKG.repetitions)
    if q is not None:
        least = g.value(group, AKG.minRepetitions)
        reps = g.value(group, AKG.repetitions)
        if least is not None:
            g.add((cls, RDFS.subClassOf, _restriction(
                g, q, minQualifiedCardinality=Literal(int(least.toPython()), datatype=XSD.nonNegativeInteger),
                onDataRange=XSD.int)))
        elif reps is not None:
            g.add((cls, RDFS.subClassOf, _restriction(g, q, hasValue=Literal(int(reps.toPython())))))


def _food_axioms(g: rdflib.Graph, cl: _Closure, food: URIRef, part_props, disposition_props) -> None:
    cls = cl.pub(food)
    p_part, p_edib = cl.pub_prop(AKG.hasPart), cl.pub_prop(AKG.edibility)
    if p_part is not None and p_edib is not None:
        for sub, edibility in part_props:
            for part in sorted(g.objects(food, sub), key=str):
                inner = _intersection(g, [cl.pub(part), _restriction(g, p_edib, someValuesFrom=cl.pub(edibility))])
                g.add((cls, RDFS.subClassOf, _restriction(g, p_part, someValuesFrom=inner)))
    trigger = cl.pub_prop(AKG.affordsTrigger)
    if trigger is None:
        return
    for fprop, disposition, task in disposition_props:
        for tool in sorted(g.objects(food, fprop), key=str):
            inner = _intersection(g, [
                disposition,
                _restriction(g, _AFFORDS_TASK, someValuesFrom=task),
                _restriction(g, trigger, allValuesFrom=_restriction(g, _CLASSIFIES, allValuesFrom=cl.pub(tool))),
            ])
            g.add((cls, RDFS.subClassOf, _restriction(g, _HAS_DISPOSITION, someValuesFrom=inner)))


def _motion_axioms(g: rdflib.Graph, cl: _Closure, motion: URIRef) -> None:
    items = []
    for p, o in sorted(g.predicate_objects(motion), key=lambda t: str(t[0])):
        q = cl.pub_prop(p)
        if q is not None and isinstance(o, Literal) and str(q).startswith(str(MIX)):
            items.append(_restriction(g, q, hasValue=o))
    if items:
        g.add((cl.pub(motion), RDFS.subClassOf, _intersection(g, items)))


def materialise(g: rdflib.Graph) -> int:
    """Add to g what the links to the published graphs entail; return the number of triples added."""
    before = len(g)
    for k, v in PUBLISHED_PREFIXES.items():
        if k not in ('foodon',):
            g.bind(k, Namespace(v), override=False)
    cl = _Closure(g)
    if not cl.published:
        return 0
    # the axioms are written from our statements, before the closure adds the published ones
    groups = sorted(g.subjects(RDF.type, AKG.ActionGroup), key=str)
    foods = sorted(set(g.subjects(RDF.type, AKG.Food)), key=str)
    motions = sorted(set(g.subjects(RDF.type, AKG.Motion)), key=str)
    part_props = sorted(((sub, g.value(sub, AKG.edibility)) for sub in g.subjects(RDFS.subPropertyOf, AKG.hasPart)
                         if g.value(sub, AKG.edibility) is not None), key=lambda t: str(t[0]))
    disposition_props = sorted(((p, g.value(p, AKG.publishedDisposition), g.value(p, AKG.publishedTask))
                                for p in g.subjects(AKG.publishedDisposition, None)
                                if g.value(p, AKG.publishedTask) is not None), key=lambda t: str(t[0]))
    for grp in groups:   # every group: a published-style query also runs on akg:Wedging
        _task_axioms(g, cl, grp)
    for food in foods:
        if food in cl.published:
            _food_axioms(g, cl, food, part_props, disposition_props)
    for m in motions:
        if m in cl.published:
            _motion_axioms(g, cl, m)
    _rule_closure(g, cl)
    return len(g) - before
