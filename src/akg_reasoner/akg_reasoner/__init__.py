"""The Actionable Knowledge Graph (RDF/Turtle) and the reasoner that maps verbs to action cores, groups and motion parameters.

    from akg_reasoner import Reasoner
    r = Reasoner.from_default_graph()
    r.resolve('chop', object='the onions').to_dict()
"""
from .graph import AkgGraph, Parameter
from .query import QueryResult
from .reasoner import MATCH_KINDS, Reasoner, ReasonerConfig, Resolution

__all__ = ['AkgGraph', 'MATCH_KINDS', 'Parameter', 'QueryResult', 'Reasoner', 'ReasonerConfig', 'Resolution']
